// GroundTask: a propositional STRIPS task, the grounder's output (see
// foon/pddl/grounder.hpp) and the SAS writer's input.
//
// Atoms are the fluent ground atoms only (static ones are evaluated away);
// an atom is named by its id, the index into `atoms`. A ground action applies
// in a state when every `pre` atom is true and every `pre_negative` atom is
// false; it then makes the `del` atoms false and the `add` atoms true (`add`
// and `del` are disjoint: an atom both added and deleted by a PDDL action is
// only in `add`, as PDDL applies deletes first). The goal holds when every
// `goal` atom is true and every `goal_negative` atom false.
//
// A goal with `or` / `exists` becomes one goal atom (kGoalAtomPredicate) that
// goal actions (name kGoalActionName, no arguments) add, one per disjunct and
// witness; every other action then requires the goal atom to be false, so a
// goal action is always the last step of a plan. Such steps are not PDDL
// steps: plan_steps() drops them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foon/pddl/model.hpp"
#include "foon/pddl/plan.hpp"

namespace foon::pddl {

using AtomId = std::uint32_t;

/// Name of the goal actions; not a PDDL name, so it cannot clash with a schema.
inline constexpr const char* kGoalActionName = "@reach-goal";
/// Predicate of the goal atom; not a PDDL name either.
inline constexpr const char* kGoalAtomPredicate = "@goal-reached";

struct GroundAction {
  std::string name;                  ///< schema name, or kGoalActionName
  std::vector<std::string> args;     ///< values of the schema's parameters, in order
  std::vector<AtomId> pre;           ///< must be true (sorted, unique)
  std::vector<AtomId> pre_negative;  ///< must be false (sorted, unique, disjoint from pre)
  std::vector<AtomId> add;           ///< made true (sorted, unique)
  std::vector<AtomId> del;           ///< made false (sorted, unique, disjoint from add)

  bool is_goal_action() const { return name == kGoalActionName; }
  /// The PDDL step "(name arg...)" as a PlanStep.
  PlanStep step() const { return PlanStep{name, args}; }
  /// "(name arg...)"
  std::string text() const { return step().text(); }
};

struct GroundingStatistics {
  std::size_t schemas = 0;            ///< action schemas of the domain
  std::size_t static_predicates = 0;  ///< predicates no action changes (evaluated away)
  std::size_t reachable_atoms = 0;    ///< relaxed-reachable ground atoms of fluent predicates
  std::size_t constant_atoms =
      0;  ///< of those, never changed by a reachable action (evaluated away)
  std::size_t relaxed_layers = 0;  ///< iterations of the relaxed exploration
  std::size_t goal_actions = 0;    ///< actions compiled from an or/exists goal
  /// Ground actions per schema (index as in domain.actions), after pruning.
  std::vector<std::size_t> actions_per_schema;
  double time_s = 0.0;  ///< wall-clock time of ground()
};

struct GroundTask {
  std::vector<Atom> atoms;  ///< fluent atoms; sorted by predicate, then arguments
  std::vector<GroundAction> actions;
  std::vector<AtomId> init;           ///< true initially (sorted); all others false
  std::vector<AtomId> goal;           ///< must be true at the end (sorted)
  std::vector<AtomId> goal_negative;  ///< must be false at the end (sorted)
  /// False when the grounder proved that no plan exists (a goal atom is not
  /// even relaxed-reachable, ...); `unsolvable_reason` then says why.
  bool solvable = true;
  std::string unsolvable_reason;
  std::optional<AtomId> goal_atom;  ///< the goal atom, when the goal needed goal actions
  GroundingStatistics statistics;

  /// The id of an atom, if it is one of the task's atoms.
  std::optional<AtomId> find_atom(const Atom& atom) const;
  /// "(p a b)"
  std::string atom_text(AtomId id) const;
  /// Steps of a plan of ground actions (indices into `actions`) as PDDL steps,
  /// goal actions left out.
  std::vector<PlanStep> plan_steps(const std::vector<std::size_t>& action_indices) const;
};

}  // namespace foon::pddl
