// End-to-end tests of the `foon` command-line tool: exit codes, outputs and
// the shape of its --json documents.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "foon/graph/foon_reader.hpp"

#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using foon::test::RunResult;
using foon::test::slurp;

class FoonCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("foon_cli_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `foon ARGS` (ARGS already shell-quoted) and captures its outputs.
  RunResult run(const std::string& args) const {
    return foon::test::run_program(FOON_CLI_PATH, args, dir_);
  }

  static std::string source(const std::string& rel) {
    return "'" + (fs::path(FOON_SOURCE_DIR) / rel).string() + "'";
  }
  static std::string data(const std::string& rel) {
    return "'" + (fs::path(FOON_TEST_DATA_DIR) / rel).string() + "'";
  }

  fs::path dir_;
};

TEST_F(FoonCliTest, HelpOnEverySubcommandExitsZero) {
  for (const std::string sub :
       {"info", "merge", "convert", "pddl", "plan", "tree", "dot", "lint", "scene", "coverage"}) {
    const RunResult r = run(sub + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub << ": " << r.out;
  }
  const RunResult top = run("--help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("Exit codes"), std::string::npos);
}

TEST_F(FoonCliTest, UsageErrorsExitTwo) {
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("frobnicate").exit_code, 2);
  EXPECT_EQ(run("info").exit_code, 2);
  EXPECT_EQ(run("info '" + (dir_ / "missing.txt").string() + "'").exit_code, 2);
  EXPECT_EQ(run("plan " + source("data/recipes/greek_salad.txt") +
                " --search 'astar(ff())' --alias lama-first")
                .exit_code,
            2);
  EXPECT_EQ(run("plan " + source("data/recipes/greek_salad.txt") + " --timeout 0").exit_code, 2);
}

TEST_F(FoonCliTest, InfoJsonHasTheDocumentedKeys) {
  const RunResult r = run("info --json " + source("data/recipes/bloody_mary.txt") + " " +
                          source("data/recipes/greek_salad.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key : {"functional_units", "object_nodes", "motion_nodes", "goal_nodes"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_TRUE(j[key].is_number_integer()) << key;
  }
  ASSERT_TRUE(j["files"].is_array());
  ASSERT_EQ(j["files"].size(), 2u);
  std::size_t sum_units = 0;
  for (const auto& f : j["files"]) {
    for (const char* key : {"functional_units", "object_nodes", "motion_nodes", "goal_nodes"})
      EXPECT_TRUE(f[key].is_number_integer()) << key;
    sum_units += f["functional_units"].get<std::size_t>();
    EXPECT_EQ(f["functional_units"], f["motion_nodes"]);
  }
  // The two recipes share no functional unit, so the universal FOON keeps them all.
  EXPECT_EQ(j["functional_units"].get<std::size_t>(), sum_units);
  const foon::FoonGraph salad =
      foon::read_foon_file(fs::path(FOON_SOURCE_DIR) / "data/recipes/greek_salad.txt");
  EXPECT_EQ(j["files"][1]["functional_units"].get<std::size_t>(), salad.units().size());
  EXPECT_EQ(j["files"][1]["object_nodes"].get<std::size_t>(), salad.objects().size());
  EXPECT_GE(j["goal_nodes"].get<int>(), 1);
}

TEST_F(FoonCliTest, InfoTextListsEachFileAndTheTotal) {
  const RunResult r = run("info " + source("data/recipes/bloody_mary.txt") + " " +
                          source("data/recipes/greek_salad.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("bloody_mary.txt"), std::string::npos);
  EXPECT_NE(r.out.find("greek_salad.txt"), std::string::npos);
  EXPECT_NE(r.out.find("total"), std::string::npos);
}

TEST_F(FoonCliTest, MalformedFileExitsTwoAndNamesFileLineColumn) {
  const RunResult r = run("info " + data("apps/bad_line.txt"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad_line.txt:4:1:"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST_F(FoonCliTest, ConvertRoundTripsAndMergeRemovesDuplicates) {
  const fs::path converted = dir_ / "salad.txt";
  ASSERT_EQ(
      run("convert " + source("data/recipes/greek_salad.txt") + " -o '" + converted.string() + "'")
          .exit_code,
      0);
  const foon::FoonGraph original =
      foon::read_foon_file(fs::path(FOON_SOURCE_DIR) / "data/recipes/greek_salad.txt");
  EXPECT_EQ(foon::read_foon_file(converted), original);

  const fs::path merged = dir_ / "merged.txt";
  ASSERT_EQ(run("merge " + source("data/recipes/greek_salad.txt") + " '" + converted.string() +
                "' -o '" + merged.string() + "'")
                .exit_code,
            0);
  EXPECT_EQ(foon::read_foon_file(merged).units().size(), original.units().size());
}

TEST_F(FoonCliTest, ConvertOfMalformedInputWritesNothing) {
  const fs::path target = dir_ / "out.txt";
  EXPECT_EQ(run("convert " + data("apps/bad_line.txt") + " -o '" + target.string() + "'").exit_code,
            2);
  EXPECT_FALSE(fs::exists(target));
}

TEST_F(FoonCliTest, PddlWritesDomainAndProblem) {
  const RunResult r = run("pddl " + source("data/recipes/bloody_mary.txt") + " -o '" +
                          (dir_ / "pddl").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string domain = slurp(dir_ / "pddl" / "domain.pddl");
  const std::string problem = slurp(dir_ / "pddl" / "problem.pddl");
  EXPECT_NE(domain.find("(define (domain"), std::string::npos);
  EXPECT_NE(domain.find(":constants"), std::string::npos);
  EXPECT_NE(problem.find("(:init"), std::string::npos);
  EXPECT_NE(problem.find("(:goal"), std::string::npos);
}

TEST_F(FoonCliTest, PlanJsonForTheSalad) {
  const RunResult r = run("plan " + source("data/recipes/greek_salad.txt") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["found"], true);
  ASSERT_TRUE(j["length"].is_number_integer());
  EXPECT_GE(j["length"].get<int>(), 12);
  ASSERT_TRUE(j["steps"].is_array());
  EXPECT_EQ(j["steps"].size(), j["length"].get<std::size_t>());
  for (const auto& s : j["steps"]) EXPECT_TRUE(s.is_string());
  EXPECT_TRUE(j["cost"].is_number());
  EXPECT_DOUBLE_EQ(j["cost"].get<double>(), j["length"].get<double>());  // unit costs
  EXPECT_TRUE(j["planner_s"].is_number());
  EXPECT_GT(j["planner_s"].get<double>(), 0.0);
}

TEST_F(FoonCliTest, PlanTextForTheCocktailWithAlias) {
  const RunResult r = run("plan " + source("data/recipes/bloody_mary.txt") + " --alias lama-first");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("plan found"), std::string::npos) << r.out;
}

TEST_F(FoonCliTest, PlanOfAnUnsolvableFoonExitsOne) {
  // The knife is used clean twice but becomes dirty after the first slice:
  // translated literally, there is no plan, and the explanation names the
  // second slice, the knife and what the first left.
  const RunResult r = run("plan " + data("apps/knife_used_twice.txt") + " --json --literal");
  EXPECT_EQ(r.exit_code, 1) << r.err << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["found"], false);
  EXPECT_EQ(j["length"], 0);
  EXPECT_EQ(j["status"], "unsolvable");
  EXPECT_TRUE(j["steps"].empty());
  EXPECT_TRUE(j["kitchen_rules"].empty());
  const json& blocked = j["explanation"]["blocked_unit"];
  EXPECT_EQ(blocked["unit"], 2) << j.dump(2);
  ASSERT_EQ(blocked["inputs"].size(), 1u) << j.dump(2);
  EXPECT_EQ(blocked["inputs"][0]["object"], "knife");
  EXPECT_EQ(blocked["inputs"][0]["missing"], json::array({"(is-clean knife)"}));
  EXPECT_NE(blocked["inputs"][0]["where"].get<std::string>().find("knife_used_twice.txt:"),
            std::string::npos);
  const RunResult text = run("plan " + data("apps/knife_used_twice.txt") + " --literal");
  EXPECT_EQ(text.exit_code, 1);
  EXPECT_NE(text.err.find("is the first whose inputs are not there"), std::string::npos)
      << text.err;
}

TEST_F(FoonCliTest, PlanReadsAToolUsedAgainAsACookWould) {
  // The same file read as a cook: the dirty knife is used again.
  const RunResult r = run("plan " + data("apps/knife_used_twice.txt") + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["found"], true);
  ASSERT_EQ(j["kitchen_rules"].size(), 1u) << j.dump(2);
  EXPECT_EQ(j["kitchen_rules"][0]["rule"], "ignore-cleanliness");
  EXPECT_EQ(j["kitchen_rules"][0]["object"], "knife");
  const RunResult explained = run("plan " + data("apps/knife_used_twice.txt") + " --explain");
  EXPECT_EQ(explained.exit_code, 0);
  EXPECT_NE(explained.err.find(": ignore-cleanliness: unit 2"), std::string::npos) << explained.err;
  // Without that rule, the second slice takes another knife; without both, no plan.
  const RunResult second =
      run("plan " + data("apps/knife_used_twice.txt") + " --no-ignore-cleanliness --json");
  EXPECT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(json::parse(second.out)["kitchen_rules"][0]["rule"], "second-instance");
  const RunResult off = run("plan " + data("apps/knife_used_twice.txt") +
                            " --no-ignore-cleanliness --no-second-instance");
  EXPECT_EQ(off.exit_code, 1) << off.err;
}

TEST_F(FoonCliTest, PlanWithMissingPlannerExitsThreeAndSaysHowToInstall) {
  const RunResult r = run("plan " + source("data/recipes/greek_salad.txt") + " --fast-downward '" +
                          (dir_ / "no" / "fast-downward.py").string() + "'");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("up-fast-downward"), std::string::npos) << r.err;
}

TEST_F(FoonCliTest, PlanGoalFromTheCommandLine) {
  const RunResult r =
      run("plan " + data("apps/knife_used_twice.txt") + " --goal 'tomato:sliced' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["length"], 1);
  EXPECT_EQ(run("plan " + data("apps/knife_used_twice.txt") + " --goal 'unicorn'").exit_code, 2);
}

TEST_F(FoonCliTest, TreeFindsTheUnitsOrNot) {
  const RunResult r =
      run("tree " + data("apps/knife_used_twice.txt") + " --goal 'tomato:sliced' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["found"], true);
  ASSERT_EQ(j["units"].size(), 1u);
  EXPECT_EQ(j["units"][0]["motion"], "slice");

  const RunResult text =
      run("tree " + data("apps/knife_used_twice.txt") + " --goal 'tomato:sliced'");
  ASSERT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("M1\tslice"), std::string::npos) << text.out;

  EXPECT_EQ(run("tree " + data("apps/knife_used_twice.txt") + " --goal 'tomato:pureed'").exit_code,
            1);
}

TEST_F(FoonCliTest, DotWritesGraphvizAndSvg) {
  const fs::path dot = dir_ / "salad.dot";
  ASSERT_EQ(
      run("dot " + source("data/recipes/greek_salad.txt") + " -o '" + dot.string() + "'").exit_code,
      0);
  EXPECT_NE(slurp(dot).find("digraph"), std::string::npos);
  const fs::path svg = dir_ / "salad.svg";
  const RunResult r =
      run("dot " + source("data/recipes/greek_salad.txt") + " -o '" + svg.string() + "'");
  if (std::system("command -v dot >/dev/null 2>&1") == 0) {
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
  } else {
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_FALSE(fs::exists(svg));
  }
}

}  // namespace

namespace {

TEST_F(FoonCliTest, MalformedUnitIsLeftOutWithAWarningUnlessStrict) {
  const RunResult r = run("info --json " + data("apps/unit_without_outputs.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["functional_units"], 1);
  EXPECT_NE(r.err.find("unit_without_outputs.txt:14:1:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;

  const RunResult strict = run("info --strict " + data("apps/unit_without_outputs.txt"));
  EXPECT_EQ(strict.exit_code, 2);
  EXPECT_NE(strict.err.find("unit_without_outputs.txt:14:1:"), std::string::npos) << strict.err;
}

}  // namespace

// ---- plan --backend, validate, ground ----------------------------------------------------

namespace {

TEST_F(FoonCliTest, HelpOfValidateAndGround) {
  for (const std::string sub : {"validate", "ground"}) {
    const RunResult r = run(sub + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub << ": " << r.out;
  }
  const RunResult plan = run("plan --help");
  EXPECT_NE(plan.out.find("--backend"), std::string::npos) << plan.out;
  EXPECT_NE(plan.out.find("--validate"), std::string::npos) << plan.out;
}

TEST_F(FoonCliTest, PlanBackendsGiveTheSameOptimalCost) {
  const RunResult sas =
      run("plan " + source("data/recipes/greek_salad.txt") + " --backend sas --validate --json");
  const RunResult pddl =
      run("plan " + source("data/recipes/greek_salad.txt") + " --backend pddl --validate --json");
  ASSERT_EQ(sas.exit_code, 0) << sas.err << sas.out;
  ASSERT_EQ(pddl.exit_code, 0) << pddl.err << pddl.out;
  const json s = json::parse(sas.out);
  const json p = json::parse(pddl.out);
  EXPECT_EQ(s["found"], true);
  EXPECT_EQ(s["cost"], p["cost"]);
  EXPECT_EQ(s["length"], p["length"]);
  EXPECT_EQ(s["status"], "solved");
  // The default is the sas backend: same answer without the option.
  const RunResult def =
      run("plan " + source("data/recipes/greek_salad.txt") + " --no-validate --json");
  ASSERT_EQ(def.exit_code, 0) << def.err;
  EXPECT_EQ(json::parse(def.out)["cost"], s["cost"]);
}

TEST_F(FoonCliTest, PlanBackendErrors) {
  EXPECT_EQ(run("plan " + source("data/recipes/greek_salad.txt") + " --backend fast").exit_code, 2);
  // Portfolios need the driver.
  const RunResult r =
      run("plan " + source("data/recipes/greek_salad.txt") + " --alias seq-opt-fdss-1");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("portfolio"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--backend pddl"), std::string::npos) << r.err;
  // A missing search binary: exit 3 with help.
  const RunResult m =
      run("plan " + source("data/recipes/greek_salad.txt") + " --backend sas --fast-downward '" +
          (dir_ / "no" / "fast-downward.py").string() + "'");
  EXPECT_EQ(m.exit_code, 3);
  EXPECT_NE(m.err.find("FOON_DOWNWARD"), std::string::npos) << m.err;
}

TEST_F(FoonCliTest, PlanKeepWithTheSasBackendKeepsTheSasTask) {
  const fs::path keep = dir_ / "kept";
  const RunResult r =
      run("plan " + source("data/recipes/bloody_mary.txt") + " --keep '" + keep.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(keep / "output.sas").rfind("begin_version\n3\nend_version\n", 0), 0u);
  EXPECT_NE(slurp(keep / "sas_plan").find("; cost = 9 (unit cost)"), std::string::npos);
  EXPECT_NE(slurp(keep / "domain.pddl").find("(define (domain foon-macro)"), std::string::npos);
}

TEST_F(FoonCliTest, ValidateExitCodesAndOutput) {
  const std::string domain = data("pddl/parser/blocksworld_typed_domain.pddl");
  const std::string problem = data("pddl/parser/blocksworld_typed_problem.pddl");
  const RunResult ok = run("validate " + domain + " " + problem + " " +
                           data("pddl/validator/blocksworld_typed_valid.plan"));
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("plan valid: 6 steps"), std::string::npos) << ok.out;

  const RunResult bad = run("validate " + domain + " " + problem + " " +
                            data("pddl/validator/blocksworld_typed_swapped.plan"));
  EXPECT_EQ(bad.exit_code, 1) << bad.err;
  EXPECT_NE(bad.out.find("step 1 (stack c d): precondition (holding c) does not hold"),
            std::string::npos)
      << bad.out;

  const RunResult j = run("validate --json " + domain + " " + problem + " " +
                          data("pddl/validator/blocksworld_typed_swapped.plan"));
  EXPECT_EQ(j.exit_code, 1);
  const json v = json::parse(j.out);
  EXPECT_EQ(v["valid"], false);
  EXPECT_EQ(v["failure"], "precondition-failed");
  EXPECT_EQ(v["step"], 1);
  EXPECT_EQ(v["step_text"], "(stack c d)");
  EXPECT_EQ(v["failed_condition"], "(holding c)");

  // Bad input: a problem where the domain should be, a plan that is no plan, a missing file.
  const RunResult wrong = run("validate " + problem + " " + problem + " " +
                              data("pddl/validator/blocksworld_typed_valid.plan"));
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_NE(wrong.err.find("blocksworld_typed_problem.pddl:"), std::string::npos) << wrong.err;
  std::ofstream(dir_ / "garbage.plan") << "(pick-up a)\nnot a step\n";
  const RunResult garbage =
      run("validate " + domain + " " + problem + " '" + (dir_ / "garbage.plan").string() + "'");
  EXPECT_EQ(garbage.exit_code, 2);
  EXPECT_NE(garbage.err.find("garbage.plan:2:1:"), std::string::npos) << garbage.err;
  EXPECT_EQ(
      run("validate " + domain + " " + problem + " '" + (dir_ / "missing.plan").string() + "'")
          .exit_code,
      2);
}

TEST_F(FoonCliTest, GroundStatsTextAndJson) {
  const std::string domain = data("planning/micro_pick_place_domain.pddl");
  const std::string problem = data("planning/micro_pick_place_problem.pddl");
  const RunResult text = run("ground " + domain + " " + problem + " --stats");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("atoms    "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("actions  "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(" ms"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("handover"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find(";; actions"), std::string::npos) << "--stats lists no actions";

  const RunResult j = run("ground --json --stats " + domain + " " + problem);
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const json s = json::parse(j.out);
  for (const char* key :
       {"atoms", "actions", "time_ms", "schemas", "static_predicates", "relaxed_layers"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  EXPECT_EQ(s["schemas"], 3);
  EXPECT_EQ(s["solvable"], true);
  std::size_t sum = 0;
  for (const auto& [name, n] : s["actions_per_schema"].items()) sum += n.get<std::size_t>();
  EXPECT_EQ(sum, s["actions"].get<std::size_t>());
  EXPECT_FALSE(s.contains("action_list"));

  const fs::path sas = dir_ / "task.sas";
  const RunResult full =
      run("ground --json " + domain + " " + problem + " --sas '" + sas.string() + "'");
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const json f = json::parse(full.out);
  ASSERT_TRUE(f["action_list"].is_array());
  EXPECT_EQ(f["action_list"].size(), s["actions"].get<std::size_t>());
  EXPECT_EQ(f["atom_list"].size(), s["atoms"].get<std::size_t>());
  EXPECT_EQ(slurp(sas).rfind("begin_version\n3\nend_version\nbegin_metric\n0\nend_metric\n", 0),
            0u);

  const RunResult listing =
      run("ground " + data("pddl/move_domain.pddl") + " " + data("pddl/move_problem.pddl"));
  ASSERT_EQ(listing.exit_code, 0) << listing.err;
  EXPECT_NE(listing.out.find("(move a b)\n    pre (at a)\n    add (at b)\n    del (at a)\n"),
            std::string::npos)
      << listing.out;
  EXPECT_NE(listing.out.find("* (at a)"), std::string::npos) << listing.out;

  const RunResult unsolvable = run("ground " + data("pddl/move_domain.pddl") + " " +
                                   data("pddl/move_unsolvable_problem.pddl") + " --stats");
  EXPECT_EQ(unsolvable.exit_code, 0);
  EXPECT_NE(unsolvable.out.find("unsolvable: the goal can never hold"), std::string::npos)
      << unsolvable.out;

  const RunResult bad = run("ground " + data("pddl/move_domain.pddl") + " " +
                            data("pddl/move_syntax_error_problem.pddl"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("move_syntax_error_problem.pddl:"), std::string::npos) << bad.err;
}

}  // namespace

// ---- lint ---------------------------------------------------------------------------------

namespace {

// A unit whose '!' goal is only an input: one warning, on line 1.
constexpr const char* kGoalNeverMade =
    "O1\ttomato\t1\t!\nS1\twhole\nM1\tslice\nO1\ttomato\t1\nS2\tsliced\n//\n";

TEST_F(FoonCliTest, LintOfCleanRecipesPrintsNothingAndExitsZero) {
  const RunResult r = run("lint " + source("data/recipes/greek_salad.txt") + " " +
                          source("data/recipes/bloody_mary.txt"));
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("0 errors, 0 warnings in 2 files"), std::string::npos) << r.err;
}

TEST_F(FoonCliTest, LintWarningsExitZeroWithFileAndLine) {
  const fs::path file = dir_ / "goal.txt";
  std::ofstream(file) << kGoalNeverMade;
  const RunResult r = run("lint '" + file.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind(file.string() + ":1: warning: goal 'tomato' (whole)", 0), 0u) << r.out;
  EXPECT_NE(r.out.find(" [goal-not-produced]\n"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("0 errors, 1 warning in 1 file"), std::string::npos) << r.err;
}

TEST_F(FoonCliTest, LintErrorFindingExitsOne) {
  const fs::path empty = dir_ / "empty.txt";
  std::ofstream(empty) << "# Source: nothing here\n";
  const fs::path warn = dir_ / "goal.txt";
  std::ofstream(warn) << kGoalNeverMade;
  const RunResult r = run("lint '" + warn.string() + "' '" + empty.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find(empty.string() + ":1: error: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[no-units]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[goal-not-produced]"), std::string::npos) << r.out;  // both files linted
  EXPECT_NE(r.err.find("1 error, 1 warning in 2 files"), std::string::npos) << r.err;
}

TEST_F(FoonCliTest, LintOfUnparsableFileExitsTwoWithTheReadersError) {
  const RunResult r =
      run("lint " + data("apps/bad_line.txt") + " " + source("data/recipes/greek_salad.txt"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.out.find("bad_line.txt:4:1: error: expected 'O', 'S', 'M' or '//'"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("[syntax-error]"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("1 error, 0 warnings in 2 files"), std::string::npos) << r.err;
}

TEST_F(FoonCliTest, LintMalformedUnitIsAWarning) {
  const RunResult r = run("lint " + data("apps/unit_without_outputs.txt"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("unit_without_outputs.txt:14: warning: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[malformed-unit]"), std::string::npos) << r.out;
}

TEST_F(FoonCliTest, LintUsageErrorsExitTwo) {
  EXPECT_EQ(run("lint").exit_code, 2);
  EXPECT_EQ(run("lint '" + (dir_ / "missing.txt").string() + "'").exit_code, 2);
}

// The public dataset (FOON_DATASET_DIR): every file is usable by the planner, so
// `foon lint` exits 0 on all of them at once, and it finds the dataset's defects.
TEST_F(FoonCliTest, LintOfTheDatasetExitsZeroAndFindsDefects) {
  const char* dataset = std::getenv("FOON_DATASET_DIR");
  if (dataset == nullptr || *dataset == '\0') GTEST_SKIP() << "FOON_DATASET_DIR not set";
  ASSERT_TRUE(fs::is_directory(dataset)) << dataset;
  std::string args = "lint";
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dataset))
    if (entry.path().extension() == ".txt") {
      args += " '" + entry.path().string() + "'";
      ++files;
    }
  ASSERT_GT(files, 0u);
  const RunResult r = run(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("0 errors, "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" in " + std::to_string(files) + " files"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find(": error: "), std::string::npos) << r.out.substr(0, 2000);
  EXPECT_NE(r.out.find(" [input-not-produced]\n"), std::string::npos);
  EXPECT_NE(r.out.find(" [no-goal-marker]\n"), std::string::npos);
}

}  // namespace
