// Tests of relevance pruning: actions and atoms that cannot matter for the
// goal are removed (directly, and through a chain of preconditions); an
// action that changes a relevant atom stays, also one that only deletes what
// a relevant action needs false; an effect the action's precondition already
// holds does not make it relevant; and on the sample tasks the pruned task
// has the same optimal plan length as the task (breadth-first search over
// both), its atoms and the goal named as before.
#include "foon/pddl/relevance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "foon/pddl/grounder.hpp"
#include "foon/pddl/parser.hpp"
#include "pddl/ground_text.hpp"

namespace {

namespace fs = std::filesystem;
using namespace foon::pddl;

const fs::path kData = fs::path(FOON_TEST_DATA_DIR);

using foon::pddl::test::ground_files;
using foon::pddl::test::ground_text;

bool holds_all(const std::vector<char>& state, const std::vector<AtomId>& ids, char value) {
  return std::all_of(ids.begin(), ids.end(), [&](AtomId id) { return state[id] == value; });
}

/// The length of a shortest plan (breadth-first search), none when there is none.
std::optional<std::size_t> optimal_length(const GroundTask& task) {
  if (!task.solvable) return std::nullopt;
  std::vector<char> init(task.atoms.size(), 0);
  for (AtomId id : task.init) init[id] = 1;
  std::map<std::vector<char>, std::size_t> depth{{init, 0}};
  std::deque<std::vector<char>> open{init};
  while (!open.empty()) {
    const std::vector<char> state = open.front();
    open.pop_front();
    const std::size_t d = depth[state];
    if (holds_all(state, task.goal, 1) && holds_all(state, task.goal_negative, 0)) return d;
    for (const GroundAction& a : task.actions) {
      if (!holds_all(state, a.pre, 1) || !holds_all(state, a.pre_negative, 0)) continue;
      std::vector<char> next = state;
      for (AtomId id : a.del) next[id] = 0;
      for (AtomId id : a.add) next[id] = 1;
      if (depth.emplace(next, d + 1).second) open.push_back(std::move(next));
    }
  }
  return std::nullopt;
}

std::vector<std::string> action_texts(const GroundTask& task) {
  std::vector<std::string> out;
  for (const GroundAction& a : task.actions) out.push_back(a.text());
  return out;
}

std::vector<std::string> atom_texts(const GroundTask& task, const std::vector<AtomId>& ids) {
  std::vector<std::string> out;
  for (AtomId id : ids) out.push_back(task.atom_text(id));
  return out;
}

/// A hand, a cup to move, a bowl to fill and a lamp: only some of it matters
/// for a goal.
const char* const kKitchenDomain = R"(
(define (domain small-kitchen)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place)
  (:predicates (hand-empty) (holding ?x - item) (at ?x - item ?p - place) (full ?x - item)
               (lamp-on) (door-open) (lit ?p - place))
  (:action pick
    :parameters (?x - item ?p - place)
    :precondition (and (hand-empty) (at ?x ?p))
    :effect (and (holding ?x) (not (hand-empty)) (not (at ?x ?p))))
  (:action place
    :parameters (?x - item ?p - place)
    :precondition (and (holding ?x) (not (door-open)))
    :effect (and (at ?x ?p) (hand-empty) (not (holding ?x))))
  (:action fill
    :parameters (?x - item ?p - place)
    :precondition (at ?x ?p)
    :effect (full ?x))
  (:action switch-lamp
    :parameters ()
    :precondition (not (lamp-on))
    :effect (lamp-on))
  (:action wipe
    :parameters (?x - item ?p - place)
    :precondition (at ?x ?p)
    :effect (and (at ?x ?p) (lit ?p)))
  (:action light
    :parameters (?p - place)
    :precondition (lamp-on)
    :effect (lit ?p))
  (:action open-door
    :parameters ()
    :precondition (lamp-on)
    :effect (door-open))
  (:action close-door
    :parameters ()
    :precondition (door-open)
    :effect (and (not (door-open)) (hand-empty) (lamp-on))))
)";

std::string kitchen_problem(const std::string& goal, const std::string& init_extra = "") {
  return "(define (problem p) (:domain small-kitchen)\n"
         "  (:objects cup bowl - item shelf table - place)\n"
         "  (:init (hand-empty) (at cup shelf) (at bowl table) " +
         init_extra + ")\n  (:goal " + goal + "))";
}

TEST(Relevance, WhatNoGoalNeedsIsRemovedAndTheGoalIsNamedAsBefore) {
  GroundTask task = ground_text(kKitchenDomain, kitchen_problem("(at cup table)"));
  const std::vector<std::string> goal_before = atom_texts(task, task.goal);
  const std::vector<std::string> init_before = atom_texts(task, task.init);
  const RelevancePruning pruned = prune_irrelevant(task);
  EXPECT_GT(pruned.actions_removed, 0u);
  EXPECT_GT(pruned.atoms_removed, 0u);
  const std::vector<std::string> kept = action_texts(task);
  // Filling and lighting change nothing a move of the cup needs.
  for (const std::string& a : kept) {
    EXPECT_EQ(a.find("(fill"), std::string::npos) << a;
    EXPECT_EQ(a.find("(light"), std::string::npos) << a;
  }
  EXPECT_FALSE(task.find_atom({"full", {"cup"}}));
  EXPECT_FALSE(task.find_atom({"lit", {"table"}}));
  EXPECT_NE(std::find(kept.begin(), kept.end(), "(pick cup shelf)"), kept.end());
  EXPECT_NE(std::find(kept.begin(), kept.end(), "(place cup table)"), kept.end());
  EXPECT_EQ(atom_texts(task, task.goal), goal_before);
  for (const std::string& atom : atom_texts(task, task.init))
    EXPECT_NE(std::find(init_before.begin(), init_before.end(), atom), init_before.end()) << atom;
}

TEST(Relevance, AnActionThatOnlyDeletesWhatARelevantActionNeedsFalseStays) {
  // Placing needs the door closed: closing it matters, and opening it (which
  // only makes door-open true) changes that relevant atom too.
  GroundTask task =
      ground_text(kKitchenDomain, kitchen_problem("(at cup table)", "(door-open) (lamp-on)"));
  prune_irrelevant(task);
  const std::vector<std::string> kept = action_texts(task);
  EXPECT_NE(std::find(kept.begin(), kept.end(), "(close-door)"), kept.end());
  EXPECT_NE(std::find(kept.begin(), kept.end(), "(open-door)"), kept.end());
  ASSERT_EQ(optimal_length(task), std::optional<std::size_t>(3));  // close, pick, place
}

TEST(Relevance, AnEffectThePreconditionAlreadyHoldsMakesNoActionRelevant) {
  // `wipe` requires (at ?x ?p) and adds it again (and lights the place): for
  // a goal on `at` it changes nothing that matters.
  GroundTask task = ground_text(kKitchenDomain, kitchen_problem("(at cup table)"));
  prune_irrelevant(task);
  for (const std::string& a : action_texts(task))
    EXPECT_EQ(a.find("(wipe"), std::string::npos) << a;
  // A goal on `full` makes `fill` relevant through its effect, and what fill
  // needs (the item somewhere) keeps the moves.
  GroundTask fill_task = ground_text(kKitchenDomain, kitchen_problem("(full cup)"));
  const std::optional<std::size_t> before = optimal_length(fill_task);
  prune_irrelevant(fill_task);
  const std::vector<std::string> kept = action_texts(fill_task);
  EXPECT_NE(std::find(kept.begin(), kept.end(), "(fill cup shelf)"), kept.end());
  EXPECT_EQ(std::find(kept.begin(), kept.end(), "(fill bowl table)"), kept.end());
  EXPECT_EQ(optimal_length(fill_task), before);
}

TEST(Relevance, TheSampleTasksKeepTheirOptimalPlanLength) {
  for (const std::string name :
       {"blocksworld_typed", "blocksworld_untyped", "gripper", "kitchen", "logistics"}) {
    SCOPED_TRACE(name);
    GroundTask task = ground_files(kData / "pddl" / "parser" / (name + "_domain.pddl"),
                                   kData / "pddl" / "parser" / (name + "_problem.pddl"));
    const std::optional<std::size_t> before = optimal_length(task);
    prune_irrelevant(task);
    EXPECT_EQ(optimal_length(task), before);
    for (const GroundAction& a : task.actions) EXPECT_FALSE(a.add.empty() && a.del.empty());
  }
}

TEST(Relevance, KitchenGoalsKeepTheirOptimalPlanLength) {
  for (const std::string goal :
       {"(at cup table)", "(and (at cup table) (full bowl))", "(lit shelf)",
        "(and (holding bowl) (lit table))", "(and (at cup shelf) (not (hand-empty)))"}) {
    SCOPED_TRACE(goal);
    GroundTask task = ground_text(kKitchenDomain, kitchen_problem(goal));
    const std::optional<std::size_t> before = optimal_length(task);
    prune_irrelevant(task);
    EXPECT_EQ(optimal_length(task), before);
  }
}

TEST(Relevance, ATaskTheGrounderProvedUnsolvableIsLeftAsItIs) {
  GroundTask task = ground_files(kData / "pddl" / "move_domain.pddl",
                                 kData / "pddl" / "move_unsolvable_problem.pddl");
  ASSERT_FALSE(task.solvable);
  const std::size_t atoms = task.atoms.size();
  const std::size_t actions = task.actions.size();
  const RelevancePruning pruned = prune_irrelevant(task);
  EXPECT_EQ(pruned.atoms_removed, 0u);
  EXPECT_EQ(pruned.actions_removed, 0u);
  EXPECT_EQ(task.atoms.size(), atoms);
  EXPECT_EQ(task.actions.size(), actions);
}

}  // namespace
