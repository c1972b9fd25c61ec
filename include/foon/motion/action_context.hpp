// foon::ActionContext and foon::ActionContextLibrary: which motion to play
// for a micro action, chosen by its context, as in Paulius, Agostini & Lee
// (RA-L 2023): ac = (a_prev, a_now, a_next, T).
//
// * a_prev, a_now, a_next: ground micro actions (pddl::PlanStep: the action
//   name and its arguments, e.g. (pick-from-cell tomato cell_0_3)); a_prev is
//   the action executed before a_now (none at the start of a run), a_next the
//   one planned after it (none at the end of a micro plan).
// * T: the motion, as DMP parameters: segments of CartesianDmpParameters in
//   the target frame of a_now (the frame of its target object or cell, as the
//   executor's ContextGeometry defines it), each followed by a gripper command
//   and a hold time, and optionally a rhythmic part (stirring).
//
// Lookup (ActionContextLibrary::lookup), in this order:
// 1. Exact: a stored context whose a_prev, a_now and a_next are equal to the
//    query's (names and arguments; absent equals absent).
// 2. Generalized: compared through each action's ActionSignature: the action
//    name, the class of each argument (an item's size category "small" /
//    "long" / "wide", a cell's "cell-small" / ..., "ingredient", ...: a black
//    pepper shaker stands for a salt shaker), and, for a_prev and a_next, the
//    grid direction from a_now's target cell to their target cell: the cell
//    offset (d_row, d_col) clamped to -1..1 per axis (the 3 x 3 neighbourhood
//    of the paper's Fig. 7 cell coordinates). a_now must have the same name
//    and classes; a_prev and a_next the same name, classes and direction (or
//    both be absent; an unknown offset, a cell not known, only matches an
//    unknown one). Of several, the one with the smallest L1 distance between
//    the exact offsets (summed over a_prev and a_next) wins, then the earliest
//    stored.
// 3. None.
//
// Storage: YAML (data/action_contexts/*.yaml), load(save(library)) is equal to
// the library exactly (doubles written with 17 significant digits). Format:
//   format: foon-action-contexts
//   version: 1
//   contexts:
//     - previous: "(pick-from-cell knife cell_1_1)"   # or null
//       current: "(slice knife tomato cutting_board)"
//       next: null
//       signature: {previous: {name: pick-from-cell, classes: [long, cell-long],
//                              offset: [0, -2]}, current: {...}, next: null}
//       target: tomato
//       segments:
//         - {label: approach, gripper_after: none, hold_s: 0.0, dmp: {...}}
//       rhythm: null   # or {after_segment: 1, duration_s: 3.0, dmp: {...}}
// (data/action_contexts/README.md lists every key.) Every key is required
// (null where optional), unknown and duplicate keys are errors; vectors are
// lists, quaternions [w, x, y, z], matrices lists of rows (3 x N weights for
// N centres); plan steps are "(name arg...)" strings, read lower-case.
// Errors: a file that cannot be read or written throws foon::IoError; a
// malformed one foon::ParseError naming the file, line and what was expected
// (also for inconsistent sizes and a rhythm after_segment that is not a
// segment). Writes are atomic (FILE.tmp-PID renamed into place; nothing is
// left behind on failure).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "foon/motion/demonstration.hpp"
#include "foon/motion/dmp.hpp"
#include "foon/pddl/plan.hpp"

namespace foon {

/// A cell of the table grid.
struct GridCell {
  int row = 0;
  int col = 0;
  bool operator==(const GridCell& other) const { return row == other.row && col == other.col; }
  bool operator!=(const GridCell& other) const { return !(*this == other); }
};

/// How the executor's world describes names and actions to the library.
class ContextGeometry {
 public:
  virtual ~ContextGeometry() = default;
  /// The argument of `action` its motion is relative to ("tomato" for
  /// (pick-from-cell tomato cell_0_3), "cell_0_3" for (place-small tomato cell_0_3)).
  virtual std::string target_of(const pddl::PlanStep& action) const = 0;
  /// The cell a name (a cell, or an object standing on or above one) is at now; none if unknown.
  virtual std::optional<GridCell> cell_of(const std::string& name) const = 0;
  /// The class a name is compared by: "small", "long", "wide", "cell-small", ... , "ingredient".
  virtual std::string class_of(const std::string& name) const = 0;
};

struct ActionSignature {
  std::string name;
  std::vector<std::string> classes;  ///< one per argument
  /// Cell of this action's target minus the cell of a_now's target (a_prev,
  /// a_next); none for a_now, or when a cell is unknown.
  std::optional<GridCell> offset;
  bool operator==(const ActionSignature& other) const;
};

struct ContextSignature {
  std::optional<ActionSignature> previous;
  ActionSignature current;
  std::optional<ActionSignature> next;
};

/// The signature of a context, from the geometry now.
ContextSignature context_signature(const std::optional<pddl::PlanStep>& previous,
                                   const pddl::PlanStep& current,
                                   const std::optional<pddl::PlanStep>& next,
                                   const ContextGeometry& geometry);

struct SkillSegment {
  std::string label;
  CartesianDmpParameters dmp;  ///< T_target_tcp
  GripperCommand gripper_after = GripperCommand::None;
  double hold_s = 0.0;
};

struct RhythmicSegment {
  std::size_t after_segment = 0;
  double duration_s = 1.0;
  RhythmicDmpParameters dmp;  ///< 3-D tcp positions in the target frame
};

struct ActionContext {
  std::optional<pddl::PlanStep> previous;
  pddl::PlanStep current;
  std::optional<pddl::PlanStep> next;
  ContextSignature signature;
  std::string target;
  std::vector<SkillSegment> segments;
  std::optional<RhythmicSegment> rhythm;
};

/// Learns T from a demonstration (a CartesianDmp per segment with
/// `basis_count` basis functions, a RhythmicDmp with 25 for the rhythmic part)
/// and records the context's signature from `geometry`; the target is the
/// demonstration's. Throws foon::InputError for no segments, rhythm samples
/// that are not M x 3, an after_segment that is not a segment, a non-positive
/// rhythm duration, or what the DMP learning rejects.
ActionContext learn_action_context(const std::optional<pddl::PlanStep>& previous,
                                   const pddl::PlanStep& current,
                                   const std::optional<pddl::PlanStep>& next,
                                   const Demonstration& demonstration,
                                   const ContextGeometry& geometry, std::size_t basis_count = 30);

enum class ContextMatch { Exact, Generalized };
/// "exact", "generalized".
const char* to_string(ContextMatch match);

struct ContextLookup {
  const ActionContext* context = nullptr;  ///< into the library; valid until it changes
  ContextMatch match = ContextMatch::Exact;
};

class ActionContextLibrary {
 public:
  ActionContextLibrary() = default;
  /// Throws foon::IoError / foon::ParseError (see above).
  static ActionContextLibrary load(const std::filesystem::path& file);
  /// Atomic write; creates parent directories. Throws foon::IoError.
  void save(const std::filesystem::path& file) const;

  void add(ActionContext context);
  /// See the file comment; std::nullopt when nothing matches.
  std::optional<ContextLookup> lookup(const std::optional<pddl::PlanStep>& previous,
                                      const pddl::PlanStep& current,
                                      const std::optional<pddl::PlanStep>& next,
                                      const ContextGeometry& geometry) const;

  const std::vector<ActionContext>& contexts() const { return contexts_; }
  std::size_t size() const { return contexts_.size(); }
  bool empty() const { return contexts_.empty(); }

 private:
  std::vector<ActionContext> contexts_;
};

}  // namespace foon
