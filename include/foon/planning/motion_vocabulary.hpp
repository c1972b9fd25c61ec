// foon::MotionVocabulary: the FOON motion names the robot can carry out, as
// data (data/vocabulary/motions.yaml). Each entry maps motion names, as FOON
// files write them, to the micro skills of pddl/micro_domain.pddl that a unit
// of that motion is made of and to the kind of micro goal its effects ground
// to (MicroProblemBuilder's rules).
//
// File format (YAML, read with yaml-cpp):
//
//   motions:
//     - names: [pick-and-place, pick-and-drop, "put inside"]
//       skills: [pick-from-cell, place-small, place-in-container]
//       goal: placement
//
//   names   one or more motion names; a name ending in '*' is a prefix
//           pattern ("pour*": pour, pour*, "pour and stir", ...)
//   skills  one or more action names of the micro domain
//   goal    placement | transfer | insertion | mixing | cutting
//
// Matching ignores case and treats runs of spaces, underscores and hyphens as
// one separator ("Pick and Place" is pick-and-place). find(): an exact name
// first, else the longest prefix pattern, else nothing. A name given twice (in
// the normalized form) is an error.
//
// Errors: foon::IoError when the file cannot be read; foon::ParseError
// "FILE:LINE:COLUMN: why" for anything else wrong in it (YAML syntax, unknown
// key, missing key, empty list, unknown goal kind, a name given twice). check_skills() throws
// foon::InputError naming the entry's line and the skill a domain lacks.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "foon/pddl/model.hpp"

namespace foon {

/// What a unit's effects ground to at the micro level.
enum class MicroGoalKind {
  Placement,  ///< an object rests on or in another: (on B X), (in C X)
  Transfer,   ///< an ingredient moves into a container: (in C I)
  Insertion,  ///< a long food item stands in a small container: (in C X)
  Mixing,     ///< a container's contents are mixed: (is-mixed C)
  Cutting,    ///< a food item's shape changes: (is-sliced X), (is-diced X), (is-chopped X)
};
/// "placement", "transfer", "insertion", "mixing", "cutting".
const char* to_string(MicroGoalKind kind);
/// The kind of a printable name; nullopt for any other text.
std::optional<MicroGoalKind> micro_goal_kind_from_string(const std::string& name);

struct MotionVocabularyEntry {
  std::string name;                 ///< the vocabulary's name that matched, as written
  std::vector<std::string> skills;  ///< micro domain actions, as written
  MicroGoalKind goal = MicroGoalKind::Placement;
  std::size_t line = 0;  ///< the entry's first line in its file (1-based)
};

class MotionVocabulary {
 public:
  /// Reads a vocabulary file (see above).
  static MotionVocabulary load(const std::filesystem::path& path);
  /// The same for text; `source_name` names it in messages.
  static MotionVocabulary parse(const std::string& text, const std::string& source_name);

  /// The entry a motion name (as a FOON file writes it) falls under; `name`
  /// is then the vocabulary's name or pattern that matched.
  std::optional<MotionVocabularyEntry> find(const std::string& motion_name) const;
  /// Every name and pattern of the file, as written, in file order.
  std::vector<std::string> supported_names() const;
  /// Throws foon::InputError ("FILE:LINE: skill 'x' is not an action of the
  /// micro domain 'foon-micro'") when an entry names a skill `micro_domain` lacks.
  void check_skills(const pddl::Domain& micro_domain) const;
  const std::string& source_name() const { return source_; }

 private:
  struct Entry {
    std::vector<std::string> names;  ///< as written
    std::vector<std::string> skills;
    MicroGoalKind goal = MicroGoalKind::Placement;
    std::size_t line = 0;
  };
  std::string source_;
  std::vector<Entry> entries_;
};

/// A motion name in the form matching compares: lower case, each run of
/// spaces, underscores and hyphens one '-', none at either end.
std::string normalized_motion_name(const std::string& name);

}  // namespace foon
