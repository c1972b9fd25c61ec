// Grounder: a typed PDDL domain and problem (foon/pddl/model.hpp) as a
// propositional task (foon/pddl/ground_task.hpp) that a search sees as plain
// STRIPS with negative preconditions.
//
// * Objects are the problem's objects and the domain's constants; a parameter
//   of type T takes the objects of T and of its subtypes.
// * Static predicates (in no action's effects) are evaluated against :init.
// * Relaxed reachability: starting from :init, actions are instantiated only
//   when their positive preconditions are reachable atoms (delete effects and
//   negative fluent preconditions ignored), until nothing new is reachable.
//   Bindings are enumerated parameter by parameter, each candidate drawn from
//   the reachable atoms of a precondition (semi-naive: every binding once).
// * Atoms that no reachable action deletes stay as they are in :init and are
//   evaluated away (an action needing one of them false is dropped), as are
//   atoms false initially that no reachable action adds. An action that cannot
//   change the state (each effect already holds when it applies) is dropped.
// * Conditions go to negation normal form; `not exists` becomes a conjunction
//   over the objects, `or` / `exists` in a precondition split the action into
//   one ground action per disjunct and existential witness (same name and
//   arguments, so plans map back to PDDL steps); `=` is decided here.
//   An or/exists goal becomes goal actions (see ground_task.hpp).
//
// Size: no recursion deeper than a condition's nesting (at most kMaxNesting,
// foon/pddl/parser.hpp, as the parser allows), whatever the number of atoms,
// variables, objects or types; memory linear in the reachable atoms and the
// ground actions' atoms (the fact index is sparse), type checks linear in the
// type hierarchy however deep. Precondition disjuncts with variables are
// joined with a plan per atom (quadratic in their atoms: max_join_atoms).
//
// Throws foon::InputError naming the action (or :init, :goal) on a model the
// parser would reject (undefined predicate / constant / type, wrong arity, an
// unbound variable); GroundingLimitExceeded (an InputError) when a size limit
// of GrounderOptions is exceeded; GroundingTimeout when its time limit is.
#pragma once

#include <cstddef>

#include "foon/error.hpp"
#include "foon/pddl/ground_task.hpp"
#include "foon/pddl/model.hpp"

namespace foon::pddl {

struct GrounderOptions {
  /// At most this many ground actions (before duplicates are removed).
  std::size_t max_ground_actions = 2'000'000;
  /// At most this many relaxed-reachable ground atoms (static ones included).
  std::size_t max_ground_atoms = 10'000'000;
  /// At most this many atoms in the preconditions and effects of all ground
  /// actions together (before duplicates are removed). With the two limits
  /// above it bounds the grounder's memory (roughly 100 bytes per atom and
  /// 20 per literal, a few GB at the limits) so that a task too large is an
  /// error naming the limit, not an exhausted memory.
  std::size_t max_ground_literals = 50'000'000;
  /// At most this many disjuncts in the normal form of one precondition or goal.
  std::size_t max_disjuncts = 10'000;
  /// At most this many positive atoms in one disjunct of a precondition (or
  /// goal) that has variables: its joins are planned once per atom, in time
  /// and memory quadratic in this number. A disjunct without variables (a
  /// FOON operator) has no such limit: it costs time and memory linear in its atoms.
  std::size_t max_join_atoms = 1'000;
  /// Wall-clock limit in seconds; 0 = none.
  double max_time_s = 0.0;
};

/// A size limit of GrounderOptions (or kMaxNesting) was exceeded: the task is
/// too large for the grounder, not malformed. An InputError, so callers that
/// treat all bad input alike need not know it.
class GroundingLimitExceeded : public InputError {
 public:
  using InputError::InputError;
};

/// Grounding took longer than GrounderOptions::max_time_s.
class GroundingTimeout : public Error {
 public:
  using Error::Error;
};

GroundTask ground(const Domain& domain, const Problem& problem,
                  const GrounderOptions& options = {});

}  // namespace foon::pddl
