// HierarchicalPlanner on a symbolic world: a goal reached through units of two
// different subgraphs of a universal FOON; a failure report naming the macro
// step, the micro action and why.
#include "foon/planning/hierarchical_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "drinks_world.hpp"
#include "foon/error.hpp"
#include "foon/exec/symbolic_world.hpp"
#include "foon/graph/foon_reader.hpp"
#include "micro_test_support.hpp"

namespace foon {
namespace {

using test::Drinks;
using test::drinks;
using test::kData;

/// Refuses every action with the given name.
class RefusingExecutor : public SkillExecutor {
 public:
  RefusingExecutor(SkillExecutor& inner, std::string refused)
      : inner_(inner), refused_(std::move(refused)) {}
  SkillResult execute(const pddl::PlanStep& action) override {
    if (action.action == refused_) {
      SkillResult slipped(SkillFailure::GraspMissed, "gripper slipped");
      slipped.strategy = "more-clearance";
      slipped.rejected = {{"checked", "top grasp", "link_5 touches 'box'", "box"}};
      return slipped;
    }
    return inner_.execute(action);
  }

 private:
  SkillExecutor& inner_;
  std::string refused_;
};

TEST(HierarchicalPlanner, GoalThroughUnitsOfTwoSubgraphs) {
  const Drinks d = drinks();
  const InstanceMap map(d.world);
  const FoonGraph water = read_foon_file(kData + "water_glass.txt");
  const FoonGraph syrup = read_foon_file(kData + "syrup_glass.txt");
  const MacroTranslation macro = scene_macro_problem({water, syrup}, syrup, map);
  // The start node "glass contains syrup" is not in the scene: its atom is dropped.
  for (const pddl::Atom& atom : macro.problem.init)
    EXPECT_NE(atom, (pddl::Atom{"in", {"glass", "syrup"}}));

  FastDownwardPlanner planner(test::validating_options());
  const std::filesystem::path dir =
      std::filesystem::path(std::getenv("FOON_TEST_TMP") ? std::getenv("FOON_TEST_TMP") : "/tmp") /
      "hierarchical_two_subgraphs";
  std::filesystem::remove_all(dir);
  HierarchicalPlannerOptions options;
  options.problem_directory = dir;
  HierarchicalPlanner hierarchical(planner, planner, MicroProblemBuilder(test::micro_domain(), map),
                                   options);
  SymbolicWorld world(test::micro_domain(), d.world, d.state);
  const HierarchicalResult result = hierarchical.run(macro, world, world);
  ASSERT_TRUE(result.success) << result.failure_text();
  ASSERT_EQ(result.macro_plan.size(), 2u);
  // First the unit of water_glass.txt (needs the empty glass), then the one of
  // syrup_glass.txt (needs the syrup in its cup).
  const auto precondition_of = [&](const std::string& name) {
    for (const pddl::Action& a : macro.domain.actions)
      if (a.name == name) return a.precondition;
    return pddl::Condition::make_true();
  };
  const auto has = [](const pddl::Condition& c, const pddl::Atom& atom) {
    for (const pddl::Condition& child : c.children)
      if (child.kind == pddl::Condition::Kind::Atom && child.atom == atom) return true;
    return c.kind == pddl::Condition::Kind::Atom && c.atom == atom;
  };
  EXPECT_TRUE(has(precondition_of(result.macro_plan[0].action), {"in", {"glass", "air"}}));
  EXPECT_TRUE(has(precondition_of(result.macro_plan[1].action), {"in", {"cup", "syrup"}}));
  EXPECT_TRUE(world.state().count({"in", {"glass", "water"}}));
  EXPECT_TRUE(world.state().count({"in", {"glass", "syrup"}}));
  EXPECT_EQ(result.micro_length(), world.history().size());
  EXPECT_EQ(result.micro_length(), 6u);  // pick, pour, place twice
  EXPECT_TRUE(std::filesystem::exists(dir / "micro_domain.pddl"));
  EXPECT_TRUE(std::filesystem::exists(dir / ("step_2_" + result.macro_plan[1].action + ".pddl")));
}

TEST(HierarchicalPlanner, ReportsFailingMacroStepMicroActionAndReason) {
  const Drinks d = drinks();
  const InstanceMap map(d.world);
  const FoonGraph water = read_foon_file(kData + "water_glass.txt");
  const FoonGraph syrup = read_foon_file(kData + "syrup_glass.txt");
  const MacroTranslation macro = scene_macro_problem({water, syrup}, syrup, map);
  FastDownwardPlanner planner(test::validating_options());
  HierarchicalPlanner hierarchical(planner, planner,
                                   MicroProblemBuilder(test::micro_domain(), map));
  SymbolicWorld world(test::micro_domain(), d.world, d.state);
  RefusingExecutor refusing(world, "pour");
  const HierarchicalResult result = hierarchical.run(macro, world, refusing);
  EXPECT_FALSE(result.success);
  ASSERT_TRUE(result.failed_step.has_value());
  EXPECT_EQ(*result.failed_step, 0u);
  ASSERT_TRUE(result.failed_micro_action.has_value());
  EXPECT_EQ(result.failed_micro_action->text(), "(pour jug_water glass water)");
  // Each refusal is re-planned from the perceived state, up to the bound.
  EXPECT_EQ(result.reason, "gripper slipped (after 3 micro repairs)");
  ASSERT_EQ(result.repairs.size(), 3u);
  for (const RepairRecord& repair : result.repairs) {
    EXPECT_EQ(repair.level, RepairRecord::Level::Micro);
    EXPECT_TRUE(repair.replanned);
    EXPECT_EQ(repair.cause.reason, "gripper slipped");
  }
  EXPECT_NE(result.failure_text().find("macro step 1 (" + result.macro_plan[0].action + ")"),
            std::string::npos);
  // The same as fields: the status, the skill's failure kind, the reason without the step.
  EXPECT_EQ(result.status, HierarchicalStatus::RepairsExhausted);
  EXPECT_EQ(result.skill_failure, SkillFailure::GraspMissed);
  EXPECT_EQ(result.failure_kind(), "grasp-missed");
  EXPECT_EQ(result.failed_macro_action, result.macro_plan[0].action);
  EXPECT_EQ(result.failure_reason(),
            "micro action (pour jug_water glass water): gripper slipped (after 3 micro repairs)");
  EXPECT_EQ(result.failure_text(),
            "macro step 1 (" + result.macro_plan[0].action + "), " + result.failure_reason());
  for (const RepairRecord& repair : result.repairs)
    EXPECT_EQ(repair.cause.skill_failure, SkillFailure::GraspMissed);
  // Every micro action tried is kept with its result: four refused pours, each
  // with the strategy and the candidates its search rejected.
  ASSERT_FALSE(result.steps.empty());
  std::size_t refused = 0;
  for (const MicroActionRecord& tried : result.steps.back().actions) {
    if (tried.result.success) continue;
    ++refused;
    EXPECT_EQ(tried.action.text(), "(pour jug_water glass water)");
    EXPECT_EQ(tried.result.strategy, "more-clearance");
    ASSERT_EQ(tried.result.rejected.size(), 1u);
    EXPECT_EQ(tried.result.rejected[0].blocking_object, "box");
  }
  EXPECT_EQ(refused, 4u);

  // Without repairs the first refusal ends the run.
  HierarchicalPlannerOptions open_loop;
  open_loop.max_micro_repairs = 0;
  open_loop.max_macro_replans = 0;
  const HierarchicalPlanner no_repair(planner, planner,
                                      MicroProblemBuilder(test::micro_domain(), map), open_loop);
  SymbolicWorld fresh(test::micro_domain(), d.world, d.state);
  RefusingExecutor refusing_fresh(fresh, "pour");
  const HierarchicalResult once = no_repair.run(macro, fresh, refusing_fresh);
  EXPECT_EQ(once.reason, "gripper slipped");
  EXPECT_TRUE(once.repairs.empty());
  EXPECT_EQ(once.status, HierarchicalStatus::SkillFailed);
  EXPECT_EQ(once.failure_kind(), "grasp-missed");

  // Without monitoring too.
  HierarchicalPlannerOptions unmonitored;
  unmonitored.monitor = false;
  const HierarchicalPlanner blind(planner, planner, MicroProblemBuilder(test::micro_domain(), map),
                                  unmonitored);
  SymbolicWorld third(test::micro_domain(), d.world, d.state);
  RefusingExecutor refusing_third(third, "pour");
  const HierarchicalResult blind_result = blind.run(macro, third, refusing_third);
  EXPECT_EQ(blind_result.status, HierarchicalStatus::SkillFailed);
  EXPECT_EQ(blind_result.skill_failure, SkillFailure::GraspMissed);
  ASSERT_TRUE(blind_result.failed_step.has_value());
  EXPECT_EQ(*blind_result.failed_step, 0u);
}

TEST(HierarchicalPlanner, ASuccessfulRunHasStatusSuccessAndNoFailureFields) {
  const Drinks d = drinks();
  const InstanceMap map(d.world);
  const FoonGraph water = read_foon_file(kData + "water_glass.txt");
  const FoonGraph syrup = read_foon_file(kData + "syrup_glass.txt");
  const MacroTranslation macro = scene_macro_problem({water, syrup}, syrup, map);
  FastDownwardPlanner planner(test::validating_options());
  HierarchicalPlanner hierarchical(planner, planner,
                                   MicroProblemBuilder(test::micro_domain(), map));
  SymbolicWorld world(test::micro_domain(), d.world, d.state);
  const HierarchicalResult result = hierarchical.run(macro, world, world);
  ASSERT_TRUE(result.success) << result.failure_text();
  EXPECT_EQ(result.status, HierarchicalStatus::Success);
  EXPECT_EQ(result.failure_kind(), "success");
  EXPECT_EQ(result.failure_reason(), "");
  EXPECT_FALSE(result.failed_step.has_value());
  EXPECT_EQ(result.skill_failure, SkillFailure::None);
  // Each step keeps its micro actions with their results, in order.
  for (const MacroStepRecord& step : result.steps) {
    ASSERT_EQ(step.actions.size(), step.executed.size());
    for (std::size_t i = 0; i < step.actions.size(); ++i) {
      EXPECT_EQ(step.actions[i].action, step.executed[i]);
      EXPECT_TRUE(step.actions[i].result.success);
      EXPECT_EQ(step.actions[i].result.failure, SkillFailure::None);
    }
  }
}

TEST(HierarchicalPlanner, AMicroDomainWithoutAWordTheCodeUsesIsRefusedNamingIt) {
  const Drinks d = drinks();
  const InstanceMap map(d.world);
  FastDownwardPlanner planner(test::validating_options());
  pddl::Domain domain = test::micro_domain();
  domain.predicates.erase(
      std::remove_if(domain.predicates.begin(), domain.predicates.end(),
                     [](const pddl::PredicateSchema& p) { return p.name == "on-table"; }),
      domain.predicates.end());
  try {
    HierarchicalPlanner hierarchical(planner, planner, MicroProblemBuilder(domain, map));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lacks the predicate (on-table ?a)"), std::string::npos)
        << e.what();
  }
  pddl::Domain no_hand = test::micro_domain();
  no_hand.constants.erase(std::remove_if(no_hand.constants.begin(), no_hand.constants.end(),
                                         [](const pddl::TypedName& c) { return c.name == "hand"; }),
                          no_hand.constants.end());
  EXPECT_THROW(HierarchicalPlanner(planner, planner, MicroProblemBuilder(no_hand, map)),
               InputError);
}

/// Before the n-th action (1-based) it executes, changes the world by `disturb`.
class DisturbingExecutor : public SkillExecutor {
 public:
  DisturbingExecutor(SymbolicWorld& world, std::size_t n,
                     std::function<void(SymbolicWorld&)> disturb)
      : world_(world), n_(n), disturb_(std::move(disturb)) {}
  SkillResult execute(const pddl::PlanStep& action) override {
    if (++count_ == n_) disturb_(world_);
    return world_.execute(action);
  }

 private:
  SymbolicWorld& world_;
  std::size_t n_;
  std::size_t count_ = 0;
  std::function<void(SymbolicWorld&)> disturb_;
};

TEST(HierarchicalPlanner, ASlipBeforeThePourIsSeenAndTheStepIsPlannedAgain) {
  test::DrinksTable table;
  // Action 2 is the pour: the jug drops from the hand onto the free cell first.
  DisturbingExecutor slipping(table.world, 2, [](SymbolicWorld& w) {
    w.disturb({{"in", {"hand", "jug_water"}},
               {"under", {"jug_water", "hand"}},
               {"on", {"cell_0_3", "air"}}},
              {{"in", {"hand", "air"}},
               {"on", {"cell_0_3", "jug_water"}},
               {"under", {"jug_water", "cell_0_3"}}});
  });
  const HierarchicalResult result = table.run(slipping);
  ASSERT_TRUE(result.success) << result.failure_text();
  ASSERT_EQ(result.repairs.size(), 1u);
  const RepairRecord& repair = result.repairs[0];
  EXPECT_EQ(repair.level, RepairRecord::Level::Micro);
  EXPECT_TRUE(repair.replanned);
  ASSERT_TRUE(repair.cause.micro_action.has_value());
  EXPECT_EQ(repair.cause.micro_action->action, "pour");
  // The divergence as data: what the plan expected after the pour, what is seen.
  const auto has = [](const std::vector<pddl::Atom>& atoms, const pddl::Atom& atom) {
    return std::find(atoms.begin(), atoms.end(), atom) != atoms.end();
  };
  EXPECT_TRUE(has(repair.cause.expected_not_observed, {"in", {"glass", "water"}}));
  EXPECT_TRUE(has(repair.cause.expected_not_observed, {"in", {"hand", "jug_water"}}));
  EXPECT_TRUE(has(repair.cause.observed_not_expected, {"in", {"hand", "air"}}));
  EXPECT_TRUE(has(repair.cause.observed_not_expected, {"on", {"cell_0_3", "jug_water"}}));
  EXPECT_NE(repair.cause.text().find("after (pour jug_water glass water)"), std::string::npos)
      << repair.cause.text();
  // The repaired plan picked the jug up again from where it fell and poured.
  const PredicateSet& state = table.world.state();
  EXPECT_TRUE(state.count({"in", {"glass", "water"}}));
  EXPECT_TRUE(state.count({"in", {"glass", "syrup"}}));
  EXPECT_TRUE(state.count({"on-table", {"jug_water"}}));
  EXPECT_TRUE(state.count({"in", {"hand", "air"}}));
}

TEST(HierarchicalPlanner, AKnockThatTheRestOfThePlanDoesNotNeedIsNotRepaired) {
  test::DrinksTable table;
  // Before the pour, the syrup cup (not used by the step) is pushed to the free cell.
  DisturbingExecutor knocking(table.world, 2, [](SymbolicWorld& w) {
    w.disturb({{"on", {"cell_0_2", "cup_syrup"}},
               {"under", {"cup_syrup", "cell_0_2"}},
               {"on", {"cell_0_3", "air"}}},
              {{"on", {"cell_0_2", "air"}},
               {"on", {"cell_0_3", "cup_syrup"}},
               {"under", {"cup_syrup", "cell_0_3"}}});
  });
  const HierarchicalResult result = table.run(knocking);
  ASSERT_TRUE(result.success) << result.failure_text();
  EXPECT_TRUE(result.repairs.empty());
  EXPECT_TRUE(table.world.state().count({"in", {"glass", "water"}}));
}

TEST(HierarchicalPlanner, ASpilledIngredientEndsTheRunWithAReportNamingIt) {
  test::DrinksTable table;
  // During the first step the syrup cup falls over and its syrup is gone.
  DisturbingExecutor tipping(table.world, 2, [](SymbolicWorld& w) {
    w.disturb({{"is-upright", {"cup_syrup"}},
               {"in", {"cup_syrup", "syrup"}},
               {"under", {"syrup", "cup_syrup"}}},
              {});
  });
  const HierarchicalResult result = table.run(tipping);
  ASSERT_FALSE(result.success);
  ASSERT_TRUE(result.failed_step.has_value());
  EXPECT_EQ(*result.failed_step, 1u);
  EXPECT_NE(result.reason.find("no longer holds: (in cup_syrup syrup)"), std::string::npos)
      << result.reason;
  EXPECT_NE(result.reason.find("macro re-plan from the current state: unsolvable"),
            std::string::npos)
      << result.reason;
  EXPECT_EQ(result.status, HierarchicalStatus::MacroUnsolvable);
  EXPECT_EQ(result.failure_kind(), "macro-unsolvable");
  ASSERT_FALSE(result.repairs.empty());
  EXPECT_EQ(result.repairs.back().level, RepairRecord::Level::Macro);
  EXPECT_FALSE(result.repairs.back().replanned);
}

/// Refuses every pour while the box stands anywhere but cell_0_3, naming it
/// as in the way (as a robot's executor does when its arm meets an object
/// between its base and the glass).
class BlockedByTheBoxExecutor : public SkillExecutor {
 public:
  /// `box_slips`: so many picks of the box fail first.
  explicit BlockedByTheBoxExecutor(SymbolicWorld& world, int box_slips = 0)
      : world_(world), box_slips_(box_slips) {}
  SkillResult execute(const pddl::PlanStep& action) override {
    if (action.action == "pick-from-cell" && action.args.front() == "box" && box_slips_ > 0) {
      --box_slips_;
      return {false, "gripper slipped"};
    }
    if (action.action == "pour" && !world_.state().count({"on", {"cell_0_3", "box"}})) {
      SkillResult blocked{false, "blocked: link_5 touches 'box'"};
      blocked.blocked_by = "box";
      blocked.clear_to = "cell_0_3";
      return blocked;
    }
    return world_.execute(action);
  }

 private:
  SymbolicWorld& world_;
  int box_slips_ = 0;
};

TEST(HierarchicalPlanner, MovesAnObjectOutOfASkillsWayAndTriesTheSkillAgain) {
  test::DrinksTable table(test::drinks_with_an_obstacle());
  BlockedByTheBoxExecutor executor(table.world);
  const HierarchicalResult result = table.run(executor);
  ASSERT_TRUE(result.success) << result.failure_text();
  // The box stays where it was moved to (no put-back), the drinks are made.
  EXPECT_TRUE(table.world.state().count({"on", {"cell_0_3", "box"}}));
  EXPECT_TRUE(table.world.state().count({"in", {"glass", "water"}}));
  EXPECT_TRUE(table.world.state().count({"in", {"glass", "syrup"}}));
  // The held jug was set down on a cell (not poured to free the hand), the
  // box moved, the jug taken again and poured.
  std::vector<std::string> done;
  for (const pddl::PlanStep& step : table.world.history()) done.push_back(step.text());
  const auto at = [&](const std::string& text) {
    return std::find(done.begin(), done.end(), text) - done.begin();
  };
  const std::ptrdiff_t moved = at("(place-small box cell_0_3)");
  ASSERT_LT(moved, static_cast<std::ptrdiff_t>(done.size()));
  EXPECT_LT(at("(pick-from-cell box cell_0_4)"), moved);
  EXPECT_LT(moved, at("(pour jug_water glass water)"));
  EXPECT_EQ(std::count_if(done.begin(), done.end(),
                          [](const std::string& t) { return t.rfind("(pour", 0) == 0; }),
            2);
  bool recorded = false;
  for (const RepairRecord& repair : result.repairs)
    recorded = recorded || repair.detail == "moving box out of the way to cell_0_3";
  EXPECT_TRUE(recorded);
}

TEST(HierarchicalPlanner, AfterMovingAnObjectOutOfTheWayTheSkillIsTriedAgainEvenAtTheRepairBound) {
  // One repair allowed (and one more for the move): the first pick of the box
  // slips, so the move takes two attempts and ends at the bound; the pour is
  // still tried once more with the box out of the way.
  test::DrinksTable table(test::drinks_with_an_obstacle());
  BlockedByTheBoxExecutor executor(table.world, 1);
  HierarchicalPlannerOptions options;
  options.max_micro_repairs = 1;
  const HierarchicalResult result = table.run(executor, options);
  ASSERT_TRUE(result.success) << result.failure_text();
  EXPECT_TRUE(table.world.state().count({"on", {"cell_0_3", "box"}}));

  // Without repairs nothing is moved: the blocked pour ends the run.
  test::DrinksTable open_loop_table(test::drinks_with_an_obstacle());
  BlockedByTheBoxExecutor blocked(open_loop_table.world);
  HierarchicalPlannerOptions open_loop;
  open_loop.max_micro_repairs = 0;
  open_loop.max_macro_replans = 0;
  const HierarchicalResult once = open_loop_table.run(blocked, open_loop);
  EXPECT_FALSE(once.success);
  EXPECT_EQ(once.reason, "blocked: link_5 touches 'box'");
  EXPECT_TRUE(open_loop_table.world.state().count({"on", {"cell_0_4", "box"}}));
}

/// Refuses the first pour of the jug, asking to set it down on cell_0_3 and
/// grasp it again (as a robot's executor does when no path of the skill is
/// within reach with the jug held as it is).
class RegraspTheJugExecutor : public SkillExecutor {
 public:
  explicit RegraspTheJugExecutor(SymbolicWorld& world) : world_(world) {}
  SkillResult execute(const pddl::PlanStep& action) override {
    if (action.action == "pour" && action.args.front() == "jug_water" && !asked_) {
      asked_ = true;
      SkillResult unreachable{SkillFailure::IkUnreachable, "out of reach as held"};
      unreachable.blocked_by = "jug_water";
      unreachable.clear_to = "cell_0_3";
      unreachable.regrasp = true;
      return unreachable;
    }
    return world_.execute(action);
  }

 private:
  SymbolicWorld& world_;
  bool asked_ = false;
};

TEST(HierarchicalPlanner, ARegraspSetsTheHeldItemDownTakesItAgainAndNeedNotLeaveItThere) {
  test::DrinksTable table;
  RegraspTheJugExecutor executor(table.world);
  const HierarchicalResult result = table.run(executor);
  ASSERT_TRUE(result.success) << result.failure_text();
  std::vector<std::string> done;
  for (const pddl::PlanStep& step : table.world.history()) done.push_back(step.text());
  const auto at = [&](const std::string& text) {
    return std::find(done.begin(), done.end(), text) - done.begin();
  };
  const std::ptrdiff_t set_down = at("(place-small jug_water cell_0_3)");
  ASSERT_LT(set_down, static_cast<std::ptrdiff_t>(done.size()));
  EXPECT_LT(set_down, at("(pick-from-cell jug_water cell_0_3)"));
  EXPECT_LT(at("(pick-from-cell jug_water cell_0_3)"), at("(pour jug_water glass water)"));
  EXPECT_TRUE(table.world.state().count({"in", {"glass", "water"}}));
  // Not moved out of anything's way: the jug goes back where it stood.
  EXPECT_TRUE(table.world.state().count({"on", {"cell_0_1", "jug_water"}}));
  bool recorded = false;
  for (const RepairRecord& repair : result.repairs)
    recorded = recorded || repair.detail == "setting jug_water down on cell_0_3 to grasp it again";
  EXPECT_TRUE(recorded);
}

TEST(HierarchicalPlanner, MissingIngredientMakesGoalUnreachable) {
  Drinks d = drinks();
  d.world.items.pop_back();  // no syrup in the scene
  d.state.erase({"in", {"cup_syrup", "syrup"}});
  const InstanceMap map(d.world);
  const FoonGraph water = read_foon_file(kData + "water_glass.txt");
  const FoonGraph syrup = read_foon_file(kData + "syrup_glass.txt");
  const MacroTranslation macro = scene_macro_problem({water, syrup}, syrup, map);
  FastDownwardPlanner planner(test::validating_options());
  HierarchicalPlanner hierarchical(planner, planner,
                                   MicroProblemBuilder(test::micro_domain(), map));
  SymbolicWorld world(test::micro_domain(), d.world, d.state);
  const HierarchicalResult result = hierarchical.run(macro, world, world);
  EXPECT_FALSE(result.success);
  EXPECT_FALSE(result.failed_step.has_value());
  EXPECT_NE(result.failure_text().find("no macro plan: unsolvable"), std::string::npos)
      << result.failure_text();
  EXPECT_EQ(result.status, HierarchicalStatus::MacroUnsolvable);
  EXPECT_EQ(result.failure_reason(), result.reason);
  EXPECT_EQ(result.failure_text(), "macro planning: " + result.reason);
  // Partial recipe: leaving syrup out, the water alone is planned.
  const MacroTranslation partial = scene_macro_problem({water, syrup}, syrup, map, {"syrup"});
  const HierarchicalResult partial_result = hierarchical.run(partial, world, world);
  ASSERT_TRUE(partial_result.success) << partial_result.failure_text();
  EXPECT_EQ(partial_result.macro_plan.size(), 1u);
  EXPECT_TRUE(world.state().count({"in", {"glass", "water"}}));
}

/// A micro planner whose first calls end as scripted (after `seconds`); the
/// calls after them go to `inner`. Records the time limit of every call.
class ScriptedMicroPlanner : public Planner {
 public:
  ScriptedMicroPlanner(Planner& inner, std::vector<PlanStatus> first)
      : inner_(inner), first_(std::move(first)) {}
  PlanResult solve_text(const std::string& domain, const std::string& problem) override {
    return inner_.solve_text(domain, problem);
  }
  PlanResult solve_within(const pddl::Domain& domain, const pddl::Problem& problem,
                          double time_limit_s) override {
    limits.push_back(time_limit_s);
    if (limits.size() > first_.size()) return inner_.solve_within(domain, problem, time_limit_s);
    PlanResult r;
    r.status = first_[limits.size() - 1];
    r.message = "scripted";
    r.wall_time_s = 7.5;
    return r;
  }
  std::string name() const override { return "scripted"; }
  std::vector<double> limits;

 private:
  Planner& inner_;
  std::vector<PlanStatus> first_;
};

/// The syrup recipe on the drinks table with a scripted micro planner.
HierarchicalResult run_with_micro(ScriptedMicroPlanner& micro, HierarchicalPlannerOptions options) {
  test::DrinksTable table;
  const HierarchicalPlanner hierarchical(
      table.planner, micro, MicroProblemBuilder(test::micro_domain(), table.map), options);
  return hierarchical.run(table.macro, table.world, table.world);
}

TEST(HierarchicalPlanner, RecordsEveryPlannerCallAndLimitsEachMicroCall) {
  test::DrinksTable table;
  ScriptedMicroPlanner micro(table.planner, {});
  HierarchicalPlannerOptions options;
  options.micro_timeout_s = 2.5;
  const HierarchicalResult result = run_with_micro(micro, options);
  ASSERT_TRUE(result.success) << result.failure_text();
  // The first macro plan, then one micro call per macro step.
  ASSERT_EQ(result.planner_calls.size(), 1 + result.macro_plan.size());
  EXPECT_EQ(result.planner_calls[0].level, PlanningLevel::Macro);
  EXPECT_FALSE(result.planner_calls[0].step.has_value());
  EXPECT_DOUBLE_EQ(result.planner_calls[0].seconds, result.macro_planning_s);
  for (std::size_t k = 0; k < result.macro_plan.size(); ++k) {
    const PlannerCallRecord& call = result.planner_calls[k + 1];
    EXPECT_EQ(call.level, PlanningLevel::Micro);
    EXPECT_EQ(call.step, k);
    EXPECT_EQ(call.status, PlanStatus::Solved);
    EXPECT_DOUBLE_EQ(call.seconds, result.steps[k].planning_s);
  }
  EXPECT_EQ(micro.limits, std::vector<double>(result.macro_plan.size(), 2.5));
  const std::optional<PlannerCallRecord> slowest = slowest_planner_call(result.planner_calls);
  ASSERT_TRUE(slowest.has_value());
  double total = 0.0;
  for (const PlannerCallRecord& call : result.planner_calls) {
    EXPECT_LE(call.seconds, slowest->seconds);
    total += call.seconds;
  }
  EXPECT_DOUBLE_EQ(planner_seconds(result.planner_calls), total);
  EXPECT_FALSE(slowest_planner_call({}).has_value());
  EXPECT_STREQ(to_string(PlanningLevel::Macro), "macro");
  EXPECT_STREQ(to_string(PlanningLevel::Micro), "micro");
}

TEST(HierarchicalPlanner, AMicroCallThatTimesOutIsRepairedAsOneWithoutAPlan) {
  test::DrinksTable table;
  ScriptedMicroPlanner timing_out(table.planner, {PlanStatus::Timeout});
  ScriptedMicroPlanner unsolvable(table.planner, {PlanStatus::Unsolvable});
  const HierarchicalResult timed = run_with_micro(timing_out, {});
  const HierarchicalResult proved = run_with_micro(unsolvable, {});
  // The same macro repair follows: the step's operator left out, a macro re-plan.
  ASSERT_FALSE(timed.repairs.empty());
  ASSERT_EQ(timed.repairs.size(), proved.repairs.size());
  for (std::size_t i = 0; i < timed.repairs.size(); ++i) {
    EXPECT_EQ(timed.repairs[i].level, proved.repairs[i].level);
    EXPECT_EQ(timed.repairs[i].step, proved.repairs[i].step);
    EXPECT_EQ(timed.repairs[i].detail, proved.repairs[i].detail);
    EXPECT_EQ(timed.repairs[i].replanned, proved.repairs[i].replanned);
  }
  EXPECT_EQ(timed.repairs[0].level, RepairRecord::Level::Macro);
  EXPECT_NE(timed.repairs[0].detail.find("left out"), std::string::npos) << timed.repairs[0].detail;
  EXPECT_EQ(timed.status, proved.status);
  EXPECT_EQ(timed.success, proved.success);
  EXPECT_NE(timed.reason.find("no micro plan: timeout scripted"), std::string::npos)
      << timed.reason;
  // The calls: the macro plan, the micro call that timed out, the macro re-plan.
  ASSERT_GE(timed.planner_calls.size(), 3u);
  EXPECT_EQ(timed.planner_calls[1].level, PlanningLevel::Micro);
  EXPECT_EQ(timed.planner_calls[1].status, PlanStatus::Timeout);
  EXPECT_DOUBLE_EQ(timed.planner_calls[1].seconds, 7.5);
  EXPECT_EQ(timed.planner_calls[2].level, PlanningLevel::Macro);
  EXPECT_EQ(timed.planner_calls[2].step, 0u);
  EXPECT_EQ(slowest_planner_call(timed.planner_calls)->status, PlanStatus::Timeout);

  // Without a macro re-plan left the run ends, typed as a time-out.
  HierarchicalPlannerOptions no_replan;
  no_replan.max_macro_replans = 0;
  ScriptedMicroPlanner timing_out_again(table.planner, {PlanStatus::Timeout});
  const HierarchicalResult ended = run_with_micro(timing_out_again, no_replan);
  EXPECT_FALSE(ended.success);
  EXPECT_EQ(ended.status, HierarchicalStatus::MicroTimeout);
  EXPECT_EQ(ended.failure_kind(), "micro-timeout");
  EXPECT_EQ(ended.failed_step, 0u);
  EXPECT_TRUE(ended.repairs.empty());
  ScriptedMicroPlanner unsolvable_again(table.planner, {PlanStatus::Unsolvable});
  EXPECT_EQ(run_with_micro(unsolvable_again, no_replan).status,
            HierarchicalStatus::MicroUnsolvable);
}

TEST(HierarchicalPlanner, AMicroTimeOutThatIsNotAPositiveNumberIsMisuse) {
  test::DrinksTable table;
  for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    HierarchicalPlannerOptions options;
    options.micro_timeout_s = bad;
    EXPECT_THROW(HierarchicalPlanner(table.planner, table.planner,
                                     MicroProblemBuilder(test::micro_domain(), table.map), options),
                 Error)
        << bad;
  }
}

}  // namespace
}  // namespace foon
