// Pair reachability (h^2, Haslum and Geffner's h^m for m = 2) on a ground
// task: a stronger unsolvability check than the grounder's relaxed
// reachability, run before the search.
//
// Relaxed reachability ignores delete effects, so it cannot see that two
// atoms exclude each other: the single hand holding two items, two items on
// one cell. This check computes which pairs of atoms can hold together in
// some reachable state, over-approximated as h^2 does: {p, q} is reachable
// when both hold initially, or some action whose preconditions are pairwise
// reachable adds both, or adds p and neither adds nor deletes q while q is
// pairwise reachable with each of its preconditions. Negative preconditions
// and negative goals are ignored (a relaxation, so the check stays sound).
// When a goal atom, or a pair of goal atoms, is not reachable in this sense,
// no plan exists; otherwise the check proves nothing (the search decides).
//
// Cost: atoms^2 bits and actions x atoms bits of memory; time about
// layers x actions x preconditions x atoms / 64 (the atoms reachable with all
// of an action's preconditions are the AND of their rows in the pair table).
// Tasks above the size limits, or a check past its time limit, are Skipped
// (no verdict), never wrong.
#pragma once

#include <cstddef>
#include <string>

#include "foon/pddl/ground_task.hpp"

namespace foon::pddl {

/// Default of PairReachabilityOptions::max_atoms (atoms of the task; its
/// pair table is atoms^2 bits: 8 MB at this bound).
inline constexpr std::size_t kPairReachabilityMaxAtomsDefault = 8'192;
/// Default of PairReachabilityOptions::max_action_atoms (ground actions x
/// atoms; the per-action table is that many bits: 16 MB at this bound).
inline constexpr std::size_t kPairReachabilityMaxActionAtomsDefault = std::size_t{1} << 27;

/// Default of PairReachabilityOptions::max_time_s, in seconds: the check
/// takes milliseconds on the recipes' micro and macro tasks, and what it
/// spends is taken from the planner call's time limit.
inline constexpr double kPairReachabilityMaxTimeDefaultS = 1.0;

struct PairReachabilityOptions {
  /// Tasks with more atoms are not checked (Skipped). 0 turns the check off;
  /// at most 65,536 (the pair table would pass 512 MB).
  std::size_t max_atoms = kPairReachabilityMaxAtomsDefault;
  /// Tasks with more ground actions x atoms are not checked (Skipped), 0 to 2^32.
  std::size_t max_action_atoms = kPairReachabilityMaxActionAtomsDefault;
  /// Wall-clock limit of the check in seconds (0 = none, else > 0); past it: Skipped.
  double max_time_s = kPairReachabilityMaxTimeDefaultS;
};

struct PairReachability {
  enum class Verdict {
    Unsolvable,  ///< a goal atom or a pair of goal atoms is unreachable: no plan exists
    NoProof,     ///< every goal atom and pair is reachable in the h^2 sense
    Skipped,     ///< the task is past a size limit, or the time limit was reached
  };
  Verdict verdict = Verdict::NoProof;
  /// Unsolvable: which goal atoms, e.g. "the goal atoms (in hand cup) and
  /// (in hand spoon) never hold together (pairs of atoms reachable, h^2)";
  /// Skipped: why.
  std::string reason;
  std::size_t layers = 0;  ///< passes over the actions until nothing new was reachable
  double time_s = 0.0;     ///< wall clock of the check
};

/// "unsolvable", "no-proof", "skipped".
const char* to_string(PairReachability::Verdict verdict);

/// Throws foon::Error when options.max_atoms is past 65,536,
/// options.max_action_atoms past 2^32 or options.max_time_s is negative (or
/// not a number).
void validate(const PairReachabilityOptions& options);

/// The check on `task` (meant for a task the grounder found relaxed-solvable;
/// on one it proved unsolvable it says NoProof). Throws as validate() does.
PairReachability check_pair_reachability(const GroundTask& task,
                                         const PairReachabilityOptions& options = {});

}  // namespace foon::pddl
