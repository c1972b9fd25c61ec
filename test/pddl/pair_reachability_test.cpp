// Tests of the pair-reachability check (h^2): it proves unsolvable a task
// whose goal needs two atoms that exclude each other (one hand holding two
// items), which relaxed reachability calls solvable; it never calls a pair of
// atoms unreachable that holds together in some reachable state (checked by
// breadth-first search over the sample tasks); its size and time limits skip
// the check instead of deciding; misuse throws.
#include "foon/pddl/pair_reachability.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "foon/error.hpp"
#include "foon/pddl/grounder.hpp"
#include "foon/pddl/parser.hpp"
#include "pddl/ground_text.hpp"

namespace {

namespace fs = std::filesystem;
using namespace foon::pddl;

const fs::path kData = fs::path(FOON_TEST_DATA_DIR);

using foon::pddl::test::ground_files;
using foon::pddl::test::ground_text;

GroundTask sample(const std::string& name) {
  return ground_files(kData / "pddl" / "parser" / (name + "_domain.pddl"),
                      kData / "pddl" / "parser" / (name + "_problem.pddl"));
}

/// One hand, two items on the table: a pick needs the hand empty.
const char* const kOneHandDomain = R"(
(define (domain one-hand)
  (:requirements :strips :typing)
  (:types item)
  (:predicates (hand-empty) (holding ?x - item) (on-table ?x - item))
  (:action pick
    :parameters (?x - item)
    :precondition (and (hand-empty) (on-table ?x))
    :effect (and (holding ?x) (not (hand-empty)) (not (on-table ?x))))
  (:action put
    :parameters (?x - item)
    :precondition (holding ?x)
    :effect (and (on-table ?x) (hand-empty) (not (holding ?x)))))
)";

std::string one_hand_problem(const std::string& goal) {
  return "(define (problem p) (:domain one-hand) (:objects cup spoon - item)"
         " (:init (hand-empty) (on-table cup) (on-table spoon)) (:goal " +
         goal + "))";
}

TEST(PairReachability, ProvesUnsolvableTwoItemsInOneHand) {
  const GroundTask task =
      ground_text(kOneHandDomain, one_hand_problem("(and (holding cup) (holding spoon))"));
  ASSERT_TRUE(task.solvable) << "relaxed reachability should not see it: "
                             << task.unsolvable_reason;
  const PairReachability r = check_pair_reachability(task);
  EXPECT_EQ(r.verdict, PairReachability::Verdict::Unsolvable);
  EXPECT_EQ(r.reason,
            "the goal atoms (holding cup) and (holding spoon) never hold together (pairs of atoms "
            "reachable together, h^2)");
  EXPECT_GE(r.layers, 1u);
  EXPECT_STREQ(to_string(r.verdict), "unsolvable");
}

TEST(PairReachability, SaysNoProofForSolvableGoalsOfTheSameDomain) {
  for (const char* goal : {"(holding cup)", "(and (holding spoon) (on-table cup))",
                           "(and (on-table cup) (on-table spoon) (hand-empty))"}) {
    const GroundTask task = ground_text(kOneHandDomain, one_hand_problem(goal));
    const PairReachability r = check_pair_reachability(task);
    EXPECT_EQ(r.verdict, PairReachability::Verdict::NoProof) << goal << ": " << r.reason;
    EXPECT_STREQ(to_string(r.verdict), "no-proof");
  }
}

TEST(PairReachability, SaysNoProofForTheSolvableSampleTasks) {
  for (const char* name :
       {"blocksworld_typed", "blocksworld_untyped", "gripper", "kitchen", "logistics"}) {
    const GroundTask task = sample(name);
    ASSERT_TRUE(task.solvable) << name;
    const PairReachability r = check_pair_reachability(task);
    EXPECT_EQ(r.verdict, PairReachability::Verdict::NoProof) << name << ": " << r.reason;
  }
  const GroundTask move =
      ground_files(kData / "pddl" / "move_domain.pddl", kData / "pddl" / "move_problem.pddl");
  EXPECT_EQ(check_pair_reachability(move).verdict, PairReachability::Verdict::NoProof);
}

/// The states reachable from init (breadth first, at most `max_states`),
/// applying actions with their negative preconditions.
std::vector<std::vector<AtomId>> reachable_states(const GroundTask& task, std::size_t max_states) {
  std::set<std::vector<AtomId>> seen{task.init};
  std::deque<std::vector<AtomId>> open{task.init};
  std::vector<std::vector<AtomId>> out;
  while (!open.empty() && out.size() < max_states) {
    std::vector<AtomId> state = open.front();
    open.pop_front();
    out.push_back(state);
    const auto holds = [&](AtomId a) { return std::binary_search(state.begin(), state.end(), a); };
    for (const GroundAction& a : task.actions) {
      if (!std::all_of(a.pre.begin(), a.pre.end(), holds)) continue;
      if (std::any_of(a.pre_negative.begin(), a.pre_negative.end(), holds)) continue;
      std::vector<AtomId> next;
      for (AtomId p : state)
        if (!std::binary_search(a.del.begin(), a.del.end(), p)) next.push_back(p);
      next.insert(next.end(), a.add.begin(), a.add.end());
      std::sort(next.begin(), next.end());
      next.erase(std::unique(next.begin(), next.end()), next.end());
      if (seen.insert(next).second) open.push_back(std::move(next));
    }
  }
  return out;
}

TEST(PairReachability, NeverCallsUnreachableAPairThatHoldsInAReachableState) {
  for (const char* name : {"blocksworld_typed", "gripper", "kitchen", "logistics"}) {
    GroundTask task = sample(name);
    std::set<std::pair<AtomId, AtomId>> together;
    for (const std::vector<AtomId>& state : reachable_states(task, 20'000))
      for (std::size_t i = 0; i < state.size(); ++i)
        for (std::size_t j = i; j < state.size(); ++j) together.insert({state[i], state[j]});
    ASSERT_GT(together.size(), 10u) << name;
    task.goal_negative.clear();
    for (const auto& [p, q] : together) {
      task.goal = p == q ? std::vector<AtomId>{p} : std::vector<AtomId>{p, q};
      const PairReachability r = check_pair_reachability(task);
      ASSERT_NE(r.verdict, PairReachability::Verdict::Unsolvable)
          << name << ": " << task.atom_text(p) << " " << task.atom_text(q) << ": " << r.reason;
    }
  }
}

TEST(PairReachability, AMutexOfTheSampleTasksIsFound) {
  // Gripper: one gripper cannot carry two balls.
  GroundTask task = sample("gripper");
  const auto carry1 = task.find_atom({"carry", {"ball1", "left"}});
  const auto carry2 = task.find_atom({"carry", {"ball2", "left"}});
  ASSERT_TRUE(carry1 && carry2);
  task.goal = {std::min(*carry1, *carry2), std::max(*carry1, *carry2)};
  EXPECT_EQ(check_pair_reachability(task).verdict, PairReachability::Verdict::Unsolvable);
}

TEST(PairReachability, TasksPastTheSizeLimitsAreSkippedNotDecided) {
  const GroundTask task =
      ground_text(kOneHandDomain, one_hand_problem("(and (holding cup) (holding spoon))"));
  PairReachabilityOptions few_atoms;
  few_atoms.max_atoms = task.atoms.size() - 1;
  const PairReachability by_atoms = check_pair_reachability(task, few_atoms);
  EXPECT_EQ(by_atoms.verdict, PairReachability::Verdict::Skipped);
  EXPECT_NE(by_atoms.reason.find("size limits"), std::string::npos) << by_atoms.reason;
  EXPECT_STREQ(to_string(by_atoms.verdict), "skipped");
  PairReachabilityOptions few_action_atoms;
  few_action_atoms.max_action_atoms = task.atoms.size() * task.actions.size() - 1;
  EXPECT_EQ(check_pair_reachability(task, few_action_atoms).verdict,
            PairReachability::Verdict::Skipped);
}

TEST(PairReachability, ATaskTheGrounderProvedUnsolvableIsNoProof) {
  const GroundTask task = ground_files(kData / "pddl" / "move_domain.pddl",
                                       kData / "pddl" / "move_unsolvable_problem.pddl");
  ASSERT_FALSE(task.solvable);
  EXPECT_EQ(check_pair_reachability(task).verdict, PairReachability::Verdict::NoProof);
}

TEST(PairReachability, OptionsOutOfRangeAreMisuse) {
  const GroundTask task = ground_text(kOneHandDomain, one_hand_problem("(holding cup)"));
  PairReachabilityOptions too_many;
  too_many.max_atoms = 65'537;
  EXPECT_THROW(check_pair_reachability(task, too_many), foon::Error);
  PairReachabilityOptions too_many_action_atoms;
  too_many_action_atoms.max_action_atoms = (std::size_t{1} << 32) + 1;
  EXPECT_THROW(check_pair_reachability(task, too_many_action_atoms), foon::Error);
  PairReachabilityOptions negative_time;
  negative_time.max_time_s = -1.0;
  EXPECT_THROW(check_pair_reachability(task, negative_time), foon::Error);
}

}  // namespace
