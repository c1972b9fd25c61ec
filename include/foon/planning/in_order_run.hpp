// InOrderRun: a macro translation's operators applied one after another in
// the order of the FOON's units (the order a cook reads the file), from the
// problem's :init: which operator first finds a precondition false, which
// atoms it misses, and what the state holds about each object then.
//
// This is not a planner: a FOON whose units do not follow in file order may
// still have a plan in another order. It is what explains a FOON that has no
// plan (a cook's file is written in the order it is done) and what tells the
// kitchen reading (kitchen_reading.hpp) that the literal translation holds.
//
// Preconditions and goals are read as conjunctions of atoms (what the macro
// translator writes); other condition kinds are misuse (foon::Error).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "foon/pddl/model.hpp"
#include "foon/planning/macro_translator.hpp"

namespace foon {

struct InOrderRun {
  /// Index into domain.actions of the first operator whose precondition does
  /// not hold when its turn comes; none when every one applies.
  std::optional<std::size_t> first_blocked;
  /// Its precondition atoms that do not hold (sorted).
  std::vector<pddl::Atom> missing;
  /// The state before it (or, when none is blocked, after the last operator).
  std::set<pddl::Atom> state;
  /// For each object constant: the index of the last operator before
  /// `first_blocked` whose add or delete effects mention it.
  std::map<std::string, std::size_t> last_changed_by;
  /// Goal atoms false after the last operator (empty when blocked).
  std::vector<pddl::Atom> goal_missing;

  bool follows() const { return !first_blocked && goal_missing.empty(); }
  /// The atoms of `state` that mention `object` (sorted).
  std::vector<pddl::Atom> about(const std::string& object) const;
};

/// Applies the operators in order; stops at the first blocked one.
InOrderRun run_in_order(const MacroTranslation& translation);

/// The atoms of a conjunction of atoms (foon::Error for other kinds).
std::vector<pddl::Atom> conjunction_atoms(const pddl::Condition& condition);

}  // namespace foon
