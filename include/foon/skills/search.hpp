// foon::skills::first_feasible(): the one search of the skill planner. A
// skill generates candidates (grasps, approach directions, tilts,
// headings...) in a fixed order; the search evaluates them in that order
// against the world queries and returns the first that is feasible. Every
// candidate it rejects is kept, with the strategy it was tried under and
// why (RejectedCandidate, foon/skill_executor.hpp), in the order tried.
//
// An evaluation may also stop the search (Verdict::stop): the candidates
// cannot be planned at all (the object is not in the world), and the later
// ones need not be tried.
//
// Throws nothing itself; what `evaluate` throws passes through.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "foon/skill_executor.hpp"

namespace foon::skills {

/// The evaluation of one candidate.
struct Verdict {
  enum class Kind { Feasible, Rejected, Stop };
  Kind kind = Kind::Rejected;
  std::string reason;           ///< Rejected, Stop: why, for people
  std::string blocking_object;  ///< Rejected: the object in the way, when one was

  static Verdict feasible() { return {Kind::Feasible, {}, {}}; }
  static Verdict rejected(std::string reason, std::string blocking_object = {}) {
    return {Kind::Rejected, std::move(reason), std::move(blocking_object)};
  }
  static Verdict stop(std::string reason) { return {Kind::Stop, std::move(reason), {}}; }
};

/// A candidate with the name the rejections report ("top grasp, yaw +90 deg").
template <class Value>
struct Candidate {
  std::string name;
  Value value;
};

/// Where the search ended.
struct SearchOutcome {
  std::optional<std::size_t> chosen;  ///< index of the first feasible candidate; nullopt: none
  bool stopped = false;       ///< an evaluation stopped the search (at index `evaluated - 1`)
  std::size_t evaluated = 0;  ///< how many candidates were evaluated
  std::string stop_reason;
};

/// Evaluates `candidates` in order with `evaluate(const Value&) -> Verdict`
/// until one is feasible or one stops the search; appends one
/// RejectedCandidate per rejected candidate to `rejected` (when not null).
template <class Value, class Evaluate>
SearchOutcome first_feasible(const std::vector<Candidate<Value>>& candidates,
                             const std::string& strategy, Evaluate&& evaluate,
                             std::vector<RejectedCandidate>* rejected) {
  SearchOutcome outcome;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    Verdict verdict = evaluate(candidates[i].value);
    ++outcome.evaluated;
    if (verdict.kind == Verdict::Kind::Feasible) {
      outcome.chosen = i;
      return outcome;
    }
    if (verdict.kind == Verdict::Kind::Stop) {
      outcome.stopped = true;
      outcome.stop_reason = std::move(verdict.reason);
      return outcome;
    }
    if (rejected)
      rejected->push_back(RejectedCandidate{strategy, candidates[i].name, std::move(verdict.reason),
                                            std::move(verdict.blocking_object)});
  }
  return outcome;
}

}  // namespace foon::skills
