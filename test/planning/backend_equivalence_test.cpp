// The two backends of FastDownwardPlanner agree: every task is solved with
// the sas backend (foon's grounder and SAS writer, then `downward`) and with
// the pddl backend (the driver with Fast Downward's translator) under the same
// optimal search, and both give the same outcome: the same optimal cost and
// plans that foon::pddl::PlanValidator accepts, or both "unsolvable".
//
// Tasks: the macro tasks of the recipes (MacroTranslator), classic domains
// (blocksworld, gripper, a logistics-like one, a workshop with or / exists /
// negative / equality preconditions, the micro-size pick-and-place task), each
// with several problems including unsolvable ones; all under astar(lmcut()).
// Tasks whose goal has or / exists become axioms in Fast Downward's
// translator, which lmcut rejects: those run under astar(blind()).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "foon/graph/foon_reader.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/pddl/plan_validator.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "foon/planning/macro_translator.hpp"

namespace {

namespace fs = std::filesystem;
using foon::FastDownwardOptions;
using foon::PlanResult;
using foon::PlanStatus;
using Backend = FastDownwardOptions::Backend;

const fs::path kData = fs::path(FOON_TEST_DATA_DIR);
const fs::path kParser = kData / "pddl" / "parser";
const fs::path kEquivalence = kData / "planning" / "equivalence";

struct Task {
  std::string name;
  foon::pddl::Domain domain;
  foon::pddl::Problem problem;
  PlanStatus expected = PlanStatus::Solved;
  double expected_cost = -1;  ///< known optimum, when there is one (< 0: not checked)
};

Task pddl_task(const std::string& name, const fs::path& domain, const fs::path& problem,
               PlanStatus expected = PlanStatus::Solved, double cost = -1) {
  Task t;
  t.name = name;
  t.domain = foon::pddl::parse_domain_file(domain);
  t.problem = foon::pddl::parse_problem_file(problem, t.domain);
  t.expected = expected;
  t.expected_cost = cost;
  return t;
}

Task macro_task(const std::string& name, const fs::path& foon_file,
                PlanStatus expected = PlanStatus::Solved) {
  const foon::MacroTranslation m =
      foon::MacroTranslator().translate(foon::read_foon_file(foon_file));
  Task t;
  t.name = name;
  t.domain = m.domain;
  t.problem = m.problem;
  t.expected = expected;
  return t;
}

PlanResult solve(const Task& t, Backend backend, const std::string& search) {
  FastDownwardOptions options;
  options.backend = backend;
  options.search = search;
  options.validate_plans = true;
  options.timeout_s = 120;
  return foon::FastDownwardPlanner(options).solve(t.domain, t.problem);
}

std::string describe(const PlanResult& r) {
  std::ostringstream out;
  out << foon::to_string(r.status) << " (exit code "
      << (r.statistics.exit_code ? std::to_string(*r.statistics.exit_code) : "none")
      << "): " << r.message << "\n---- log ----\n"
      << r.log;
  return out.str();
}

void expect_equivalent(const std::vector<Task>& tasks, const std::string& search) {
  for (const Task& t : tasks) {
    SCOPED_TRACE(t.name + " with " + search);
    const PlanResult sas = solve(t, Backend::Sas, search);
    const PlanResult pddl = solve(t, Backend::Pddl, search);
    ASSERT_EQ(sas.status, t.expected) << "sas backend: " << describe(sas);
    ASSERT_EQ(pddl.status, t.expected) << "pddl backend: " << describe(pddl);
    std::cout << "[ backends ] " << std::left << std::setw(34) << t.name << std::right << " "
              << std::setw(10) << foon::to_string(sas.status);
    if (t.expected == PlanStatus::Solved) {
      EXPECT_DOUBLE_EQ(sas.cost, pddl.cost) << "optimal costs differ";
      if (t.expected_cost >= 0) {
        EXPECT_DOUBLE_EQ(sas.cost, t.expected_cost);
      }
      for (const PlanResult* r : {&sas, &pddl}) {
        const foon::pddl::PlanValidation v =
            foon::pddl::validate_plan(t.domain, t.problem, r->steps);
        EXPECT_TRUE(v.valid) << v.message;
        EXPECT_DOUBLE_EQ(r->cost, static_cast<double>(r->steps.size()));
      }
      std::cout << "  cost " << std::setw(3) << sas.cost;
    } else {
      EXPECT_TRUE(sas.steps.empty());
      EXPECT_TRUE(pddl.steps.empty());
      std::cout << "          ";
    }
    std::cout << "  sas " << std::fixed << std::setprecision(3) << sas.wall_time_s << " s, pddl "
              << pddl.wall_time_s << " s" << std::defaultfloat << "\n";
  }
}

const fs::path kBlocksworld = kParser / "blocksworld_typed_domain.pddl";
const fs::path kGripper = kParser / "gripper_domain.pddl";
const fs::path kLogistics = kParser / "logistics_domain.pddl";
const fs::path kWorkshop = kEquivalence / "workshop_domain.pddl";

fs::path eq(const std::string& name) { return kEquivalence / (name + ".pddl"); }

TEST(BackendEquivalence, MacroTasksOfTheRecipes) {
  const fs::path recipes = fs::path(FOON_SOURCE_DIR) / "data" / "recipes";
  expect_equivalent({macro_task("bloody_mary (macro)", recipes / "bloody_mary.txt"),
                     macro_task("greek_salad (macro)", recipes / "greek_salad.txt"),
                     macro_task("pour_vodka (macro)", kData / "planning" / "pour_vodka.txt"),
                     macro_task("knife_used_twice (macro)", kData / "apps" / "knife_used_twice.txt",
                                PlanStatus::Unsolvable)},
                    "astar(lmcut())");
}

TEST(BackendEquivalence, Blocksworld) {
  const PlanStatus U = PlanStatus::Unsolvable;
  expect_equivalent(
      {pddl_task("blocksworld tower-4", kBlocksworld, kParser / "blocksworld_typed_problem.pddl",
                 PlanStatus::Solved, 6),
       pddl_task("blocksworld sussman", kBlocksworld, eq("blocksworld_sussman"), PlanStatus::Solved,
                 6),
       pddl_task("blocksworld reverse-5", kBlocksworld, eq("blocksworld_reverse5")),
       pddl_task("blocksworld mixed-6", kBlocksworld, eq("blocksworld_mixed6")),
       pddl_task("blocksworld cycle (unsolvable)", kBlocksworld, eq("blocksworld_cycle_unsolvable"),
                 U),
       pddl_task("blocksworld self (unsolvable)", kBlocksworld, eq("blocksworld_self_unsolvable"),
                 U),
       pddl_task("blocksworld untyped sussman", kParser / "blocksworld_untyped_domain.pddl",
                 kParser / "blocksworld_untyped_problem.pddl", PlanStatus::Solved, 6)},
      "astar(lmcut())");
}

TEST(BackendEquivalence, Gripper) {
  const PlanStatus U = PlanStatus::Unsolvable;
  expect_equivalent(
      {pddl_task("gripper 2 balls", kGripper, eq("gripper_2"), PlanStatus::Solved, 5),
       pddl_task("gripper 4 balls", kGripper, kParser / "gripper_problem.pddl", PlanStatus::Solved,
                 11),
       pddl_task("gripper 3 rooms", kGripper, eq("gripper_3rooms")),
       pddl_task("gripper no gripper (unsolvable)", kGripper, eq("gripper_no_gripper_unsolvable"),
                 U),
       pddl_task("gripper one hand (unsolvable)", kGripper, eq("gripper_one_hand_unsolvable"), U)},
      "astar(lmcut())");
}

TEST(BackendEquivalence, Logistics) {
  expect_equivalent(
      {pddl_task("logistics 1 package", kLogistics, kParser / "logistics_problem.pddl"),
       pddl_task("logistics 2 packages", kLogistics, eq("logistics_two_packages")),
       pddl_task("logistics no truck (unsolvable)", kLogistics, eq("logistics_no_truck_unsolvable"),
                 PlanStatus::Unsolvable)},
      "astar(lmcut())");
}

TEST(BackendEquivalence, WorkshopWithOrExistsNegationEquality) {
  const PlanStatus U = PlanStatus::Unsolvable;
  expect_equivalent({pddl_task("workshop small", kWorkshop, eq("workshop_small")),
                     pddl_task("workshop broken tool", kWorkshop, eq("workshop_broken_tool")),
                     pddl_task("workshop no drill (unsolvable)", kWorkshop,
                               eq("workshop_no_drill_unsolvable"), U),
                     pddl_task("workshop paint twice (unsolvable)", kWorkshop,
                               eq("workshop_paint_twice_unsolvable"), U)},
                    "astar(lmcut())");
}

TEST(BackendEquivalence, MicroPickPlace) {
  const fs::path dir = kData / "planning";
  expect_equivalent(
      {pddl_task("micro pick-place (30 objects)", dir / "micro_pick_place_domain.pddl",
                 dir / "micro_pick_place_problem.pddl", PlanStatus::Solved, 11)},
      "astar(lmcut())");
}

TEST(BackendEquivalence, DisjunctiveAndExistentialGoalsUnderBlindSearch) {
  expect_equivalent(
      {pddl_task("kitchen (or/exists goal)", kParser / "kitchen_domain.pddl",
                 kParser / "kitchen_problem.pddl"),
       pddl_task("corridors (or goal)", kData / "pddl" / "move_domain.pddl",
                 kData / "pddl" / "move_disjunctive_goal_problem.pddl", PlanStatus::Solved, 1)},
      "astar(blind())");
}

// The public FOON dataset (FOON_DATASET_DIR, as in dataset_translation_test.cpp):
// every file's macro task, solved or proven unsolvable alike by both backends.
TEST(BackendEquivalence, DatasetMacroTasks) {
  const char* dir = std::getenv("FOON_DATASET_DIR");
  if (!dir || !*dir) GTEST_SKIP() << "FOON_DATASET_DIR not set";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".txt") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty()) << "no .txt files in " << dir;
  std::size_t solved = 0, unsolvable = 0;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.filename().string());
    foon::ReadOptions read;
    read.skip_invalid_units = true;  // the dataset's two malformed units
    const foon::MacroTranslation m =
        foon::MacroTranslator().translate(foon::read_foon_file(f, read));
    Task t;
    t.name = f.filename().string();
    t.domain = m.domain;
    t.problem = m.problem;
    const PlanResult sas = solve(t, Backend::Sas, "astar(lmcut())");
    const PlanResult pddl = solve(t, Backend::Pddl, "astar(lmcut())");
    ASSERT_TRUE(sas.status == PlanStatus::Solved || sas.status == PlanStatus::Unsolvable)
        << describe(sas);
    ASSERT_EQ(sas.status, pddl.status) << "sas: " << describe(sas) << "\npddl: " << describe(pddl);
    if (sas.solved()) {
      ++solved;
      EXPECT_DOUBLE_EQ(sas.cost, pddl.cost);
    } else {
      ++unsolvable;
    }
  }
  std::cout << "[ backends ] dataset: " << files.size() << " macro tasks, " << solved
            << " solved and " << unsolvable << " unsolvable by both backends, same optimal costs\n";
}

}  // namespace
