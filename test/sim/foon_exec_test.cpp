// End-to-end tests of `foon_exec --perceive`: outputs, --json, --seed, exit codes;
// and of the symbolic trials' CLI: --jobs, --shard, merge-results, the summary.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;

using foon::test::lines;
using foon::test::RunResult;
using foon::test::slurp;

class FoonExecTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("foon_exec_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  RunResult run(const std::string& args) const {
    return foon::test::run_program(FOON_EXEC_PATH, args, dir_);
  }

  static std::string scene(const std::string& name) {
    return "'" + (fs::path(FOON_SOURCE_DIR) / "data/scenes" / (name + ".yaml")).string() + "'";
  }

  fs::path dir_;
};

TEST_F(FoonExecTest, PerceivePrintsOnePredicatePerLine) {
  const RunResult r = run("--scene " + scene("bloody_mary") + " --perceive");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = lines(r.out);
  EXPECT_GT(out.size(), 40u);
  for (const auto& l : out) {
    EXPECT_EQ(l.front(), '(') << l;
    EXPECT_EQ(l.back(), ')') << l;
  }
  auto has = [&](const std::string& atom) {
    return std::find(out.begin(), out.end(), atom) != out.end();
  };
  EXPECT_TRUE(has("(on cell_0_3 drinking_glass)")) << r.out;
  EXPECT_TRUE(has("(under drinking_glass cell_0_3)")) << r.out;
  EXPECT_TRUE(has("(in drinking_glass air)")) << r.out;
  EXPECT_TRUE(has("(is-upright bottle_vodka)")) << r.out;
  EXPECT_TRUE(has("(in hand air)")) << r.out;
  EXPECT_TRUE(has("(on cell_0_4 air)")) << r.out;
  EXPECT_TRUE(std::is_sorted(out.begin(), out.end()));
}

TEST_F(FoonExecTest, JsonIsTheSameList) {
  const RunResult text = run("--scene " + scene("greek_salad") + " --perceive");
  const RunResult j = run("--scene " + scene("greek_salad") + " --perceive --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const nlohmann::json doc = nlohmann::json::parse(j.out);
  ASSERT_TRUE(doc.is_array());
  EXPECT_EQ(doc.get<std::vector<std::string>>(), lines(text.out));
  EXPECT_NE(std::find(doc.begin(), doc.end(), "(on cell_1_2 cutting_board)"), doc.end()) << j.out;
}

TEST_F(FoonExecTest, SeedRandomizesDeterministically) {
  const RunResult plain = run("--scene " + scene("bloody_mary") + " --perceive");
  const RunResult a = run("--scene " + scene("bloody_mary") + " --perceive --seed 11");
  const RunResult b = run("--scene " + scene("bloody_mary") + " --perceive --seed 11");
  const RunResult c = run("--scene " + scene("bloody_mary") + " --perceive --seed 12");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, plain.out);
  EXPECT_NE(a.out, c.out);
}

TEST_F(FoonExecTest, BadSceneIsExit2WithEveryProblemsLine) {
  const std::string file = (fs::path(FOON_TEST_DATA_DIR) / "sim/bad_scene.yaml").string();
  const RunResult r = run("--scene '" + file + "' --perceive");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find(file + ":23:"), std::string::npos) << r.err;  // negative length
  EXPECT_NE(r.err.find(file + ":26:"), std::string::npos) << r.err;  // unknown cell
  EXPECT_NE(r.err.find(file + ":41:"), std::string::npos) << r.err;  // unknown key
  EXPECT_NE(r.err.find("unknown cell 'cell_5_0'"), std::string::npos) << r.err;
}

TEST_F(FoonExecTest, UsageErrorsAndMissingFiles) {
  EXPECT_EQ(run("--scene " + scene("bloody_mary")).exit_code, 2);  // no mode
  EXPECT_EQ(run("--perceive").exit_code, 2);                       // no scene
  EXPECT_EQ(run("--scene " + scene("bloody_mary") + " --perceive --seed abc").exit_code, 2);
  EXPECT_EQ(run("--scene " + scene("bloody_mary") + " --perceive --no-such-flag").exit_code, 2);
  const RunResult missing = run("--scene /nonexistent/scene.yaml --perceive");
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_NE(missing.err.find("/nonexistent/scene.yaml"), std::string::npos);
  EXPECT_EQ(run("--help").exit_code, 0);
}

TEST_F(FoonExecTest, PerceiveJsonToAFile) {
  const fs::path out = dir_ / "atoms.json";
  const RunResult r =
      run("--scene " + scene("bloody_mary") + " --perceive --json '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(out));
  ASSERT_TRUE(j.is_array());
  EXPECT_FALSE(j.empty());
  for (const auto& a : j) EXPECT_EQ(a.get<std::string>().front(), '(');
}

TEST_F(FoonExecTest, SymbolicModeRunsBothRecipesAndWritesTheReport) {
  for (const std::string recipe : {"bloody_mary", "greek_salad"}) {
    const fs::path out = dir_ / (recipe + ".json");
    const RunResult r =
        run("--recipe " + recipe + " --symbolic --trials 3 --seed 5 --json '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    const nlohmann::json j = nlohmann::json::parse(slurp(out));
    EXPECT_EQ(j["recipe"], recipe);
    EXPECT_DOUBLE_EQ(j["success_rate"].get<double>(), 1.0);
    ASSERT_EQ(j["trials"].size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& t = j["trials"][k];
      EXPECT_EQ(t["seed"], 5 + k);
      EXPECT_EQ(t["success"], true);
      EXPECT_TRUE(t["failure"].is_null());
      ASSERT_TRUE(t.contains("failure_kind"));
      EXPECT_TRUE(t["failure_kind"].is_null());
      EXPECT_TRUE(t["failed_step"].is_null());
      EXPECT_GE(t["macro_length"].get<int>(), recipe == "greek_salad" ? 12 : 9);
      EXPECT_GT(t["micro_length"].get<int>(), t["macro_length"].get<int>());
      EXPECT_TRUE(t["planning_s"].is_number());
    }
  }
}

TEST_F(FoonExecTest, SymbolicModeUsageErrors) {
  EXPECT_EQ(run("--symbolic").exit_code, 2);                              // no recipe
  EXPECT_EQ(run("--recipe greek_salad --symbolic --json").exit_code, 2);  // JSON needs a file
  EXPECT_EQ(run("--recipe greek_salad --symbolic --trials 0").exit_code, 2);
  EXPECT_EQ(run("--recipe no_such_recipe --symbolic").exit_code, 2);
  EXPECT_EQ(
      run("--recipe greek_salad --symbolic --perceive --scene " + scene("greek_salad")).exit_code,
      2);
}

/// The parameter lines of --print-tuning ("name: value  # unit; default ...").
std::vector<std::string> tuning_lines(const std::string& printed) {
  std::vector<std::string> out;
  for (const std::string& line : lines(printed))
    if (!line.empty() && line[0] != '#') out.push_back(line);
  return out;
}

TEST_F(FoonExecTest, PrintTuningListsEveryParameterAsATuningFile) {
  const RunResult r = run("--print-tuning");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> parameters = tuning_lines(r.out);
  ASSERT_FALSE(parameters.empty()) << r.out;
  for (const std::string& line : parameters) {
    EXPECT_NE(line.find(": "), std::string::npos) << line;
    EXPECT_NE(line.find("; default "), std::string::npos) << line;
    EXPECT_NE(line.find("; bounds ["), std::string::npos) << line;
  }
  // Its output is a valid tuning file, printed back the same.
  const fs::path printed = dir_ / "printed.yaml";
  std::ofstream(printed) << r.out;
  const RunResult again = run("--print-tuning --tuning '" + printed.string() + "'");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, r.out);
}

TEST_F(FoonExecTest, ABadTuningFileIsExit2WithFileAndLineBeforeAnyTrial) {
  const std::vector<std::string> parameters = tuning_lines(run("--print-tuning").out);
  ASSERT_FALSE(parameters.empty());
  const std::string name = parameters.front().substr(0, parameters.front().find(':'));
  const fs::path unknown = dir_ / "unknown.yaml";
  std::ofstream(unknown) << "# overrides\n" << parameters.front() << "\nno_such_knob_m: 1\n";
  const fs::path json = dir_ / "report.json";
  const RunResult r = run("--recipe greek_salad --symbolic --tuning '" + unknown.string() +
                          "' --json '" + json.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(unknown.string() + ":3: unknown tuning parameter 'no_such_knob_m'"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(json));  // nothing ran
  const fs::path out_of_bounds = dir_ / "bounds.yaml";
  std::ofstream(out_of_bounds) << "\n" << name << ": 1e300\n";
  const RunResult b = run("--print-tuning --tuning '" + out_of_bounds.string() + "'");
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find(out_of_bounds.string() + ":2: '" + name + "': 1e300"), std::string::npos)
      << b.err;
  EXPECT_NE(b.err.find("is out of its bounds"), std::string::npos) << b.err;
  const fs::path not_a_number = dir_ / "nan.yaml";
  std::ofstream(not_a_number) << name << ": high\n";
  EXPECT_EQ(run("--print-tuning --tuning '" + not_a_number.string() + "'").exit_code, 2);
  EXPECT_EQ(run("--print-tuning --tuning '" + (dir_ / "missing.yaml").string() + "'").exit_code, 2);
}

// The trials of a report without the wall-clock fields (which differ from run to run).
nlohmann::json timeless_trials(const nlohmann::json& report) {
  nlohmann::json trials = report.at("trials");
  for (auto& t : trials) {
    t.erase("planning_s");
    t.erase("wall_s");
    t.erase("planner_s");
    t.erase("slowest_planner_call");  // which call is slowest varies with the wall clock
  }
  return trials;
}

std::vector<std::string> trial_lines(const std::string& out) {
  std::vector<std::string> seeds;
  for (const std::string& l : lines(out))
    if (l.rfind("seed ", 0) == 0) seeds.push_back(l);
  return seeds;
}

TEST_F(FoonExecTest, JobsGiveTheSameTrialsAsOneProcess) {
  const std::string args = "--recipe greek_salad --symbolic --partial --trials 4 --seed 11 --json ";
  const RunResult one = run(args + "'" + (dir_ / "one.json").string() + "' --jobs 1");
  const RunResult two = run(args + "'" + (dir_ / "two.json").string() + "' --jobs 2");
  ASSERT_TRUE(one.exit_code == 0 || one.exit_code == 1) << one.err;
  EXPECT_EQ(two.exit_code, one.exit_code) << two.err;
  const nlohmann::json a = nlohmann::json::parse(slurp(dir_ / "one.json"));
  const nlohmann::json b = nlohmann::json::parse(slurp(dir_ / "two.json"));
  ASSERT_EQ(a["trials"].size(), 4u);
  EXPECT_EQ(timeless_trials(a), timeless_trials(b));
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(b["trials"][k]["seed"], 11 + k);
  for (const char* key : {"recipe", "mode", "partial", "seed", "trials_requested", "success_rate"})
    EXPECT_EQ(a[key], b[key]) << key;
  EXPECT_EQ(a["mode"], "symbolic");
  EXPECT_EQ(a["partial"], true);
  EXPECT_EQ(trial_lines(one.out), trial_lines(two.out));
  EXPECT_EQ(trial_lines(two.out).size(), 4u) << two.out;
}

TEST_F(FoonExecTest, ShardsMergeToTheFullRunWithASummary) {
  const std::string args = "--recipe bloody_mary --symbolic --trials 4 --seed 5 ";
  const fs::path full = dir_ / "full.json", s1 = dir_ / "s1.json", s2 = dir_ / "s2.json";
  const RunResult r = run(args + "--json '" + full.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The summary table: a header and the run's row.
  EXPECT_NE(r.out.find("bloody_mary: 4/4 trials succeeded"), std::string::npos) << r.out;
  const auto out = lines(r.out);
  const auto header = std::find_if(out.begin(), out.end(),
                                   [](const std::string& l) { return l.rfind("task ", 0) == 0; });
  ASSERT_NE(header, out.end()) << r.out;
  for (const char* column : {"execution", "micro-plan length", "successful trials", "% success",
                             "planning (s)", "simulated (s)", "wall (s)", "demonstrations"})
    EXPECT_NE(header->find(column), std::string::npos) << column;
  ASSERT_NE(header + 1, out.end());
  const std::string row = *(header + 1);
  EXPECT_EQ(row.rfind("bloody_mary ", 0), 0u) << row;
  EXPECT_NE(row.find("whole, symbolic"), std::string::npos) << row;
  EXPECT_NE(row.find("\u00b1"), std::string::npos) << row;
  EXPECT_NE(row.find("4/4"), std::string::npos) << row;
  EXPECT_NE(row.find("100.0"), std::string::npos) << row;
  EXPECT_EQ(r.out.find("failed trials:"), std::string::npos) << r.out;

  ASSERT_EQ(run(args + "--shard 1/2 --json '" + s1.string() + "'").exit_code, 0);
  const RunResult second = run(args + "--shard 2/2 --jobs 2 --json '" + s2.string() + "'");
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const nlohmann::json j1 = nlohmann::json::parse(slurp(s1));
  const nlohmann::json j2 = nlohmann::json::parse(slurp(s2));
  EXPECT_EQ(j1["shard"], "1/2");
  ASSERT_EQ(j1["trials"].size(), 2u);
  EXPECT_EQ(j1["trials"][0]["seed"], 5);
  EXPECT_EQ(j1["trials"][1]["seed"], 7);
  ASSERT_EQ(j2["trials"].size(), 2u);
  EXPECT_EQ(j2["trials"][0]["seed"], 6);
  EXPECT_EQ(j2["trials"][1]["seed"], 8);

  // In either order of the files.
  const fs::path merged = dir_ / "merged.json";
  const RunResult m = run("merge-results '" + s2.string() + "' '" + s1.string() + "' --json '" +
                          merged.string() + "'");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.out.find("4/4"), std::string::npos) << m.out;
  EXPECT_NE(m.out.find("whole, symbolic"), std::string::npos) << m.out;
  EXPECT_TRUE(m.err.empty()) << m.err;
  const nlohmann::json a = nlohmann::json::parse(slurp(full));
  const nlohmann::json b = nlohmann::json::parse(slurp(merged));
  EXPECT_EQ(timeless_trials(a), timeless_trials(b));
  for (const char* key : {"recipe", "mode", "partial", "seed", "trials_requested", "success_rate"})
    EXPECT_EQ(a[key], b[key]) << key;
  EXPECT_FALSE(b.contains("shard"));
  EXPECT_EQ(a["summary"]["micro_length_mean"], b["summary"]["micro_length_mean"]);

  // Without --json the report goes to stdout, the table to stderr; one shard
  // alone is merged with a warning naming the missing seeds.
  const RunResult alone = run("merge-results '" + s1.string() + "'");
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  EXPECT_EQ(nlohmann::json::parse(alone.out)["trials"].size(), 2u);
  EXPECT_NE(alone.err.find("no file holds seed 6 8"), std::string::npos) << alone.err;
  EXPECT_NE(alone.err.find("2/2"), std::string::npos) << alone.err;
}

TEST_F(FoonExecTest, AShardWithoutTrialsIsAnEmptyReport) {
  const fs::path out = dir_ / "empty.json";
  const RunResult r =
      run("--recipe greek_salad --symbolic --trials 1 --shard 2/2 --json '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(out));
  EXPECT_TRUE(j["trials"].empty());
  EXPECT_TRUE(j["success_rate"].is_null());
  EXPECT_NE(r.out.find("greek_salad: 0/0 trials succeeded"), std::string::npos) << r.out;
}

/// A hand-written report of `seeds` (every trial succeeded, except the seeds in `failed`).
nlohmann::json report_of(const std::string& recipe, const std::string& mode, bool partial,
                         const std::vector<int>& seeds, const std::vector<int>& failed = {}) {
  nlohmann::json trials = nlohmann::json::array();
  for (int seed : seeds) {
    const bool ok = std::find(failed.begin(), failed.end(), seed) == failed.end();
    nlohmann::json t{{"seed", seed},
                     {"success", ok},
                     {"macro_length", 9},
                     {"micro_length", 40 + seed},
                     {"planning_s", 0.5},
                     {"wall_s", 0.6},
                     {"left_out", nlohmann::json::array()}};
    if (ok) {
      t["failure"] = nullptr;
    } else {
      t["failure"] =
          "macro step 3 (pour_ice_1), micro action (pick-from-cell cup_ice cell_0_1): grasp missed";
      t["failed_step"] = 3;
      t["failed_macro_action"] = "pour_ice_1";
    }
    trials.push_back(t);
  }
  return nlohmann::json{
      {"recipe", recipe}, {"mode", mode}, {"partial", partial}, {"trials", trials}};
}

// The simulated robot's trials carry "knocked" (objects an action moved that
// it was not about); the summary gives them per 100 trials and prints a line.
TEST_F(FoonExecTest, KnockedObjectsAreSummedPer100Trials) {
  nlohmann::json a = report_of("bloody_mary", "bullet", false, {1, 2});
  nlohmann::json b = report_of("bloody_mary", "bullet", false, {3, 4});
  const int knocked[] = {0, 3, 1, 0};
  for (int i = 0; i < 4; ++i) {
    nlohmann::json& t = (i < 2 ? a : b)["trials"][i % 2];
    t["sim_s"] = 180.0;
    t["demonstrations"] = 30;
    t["knocked"] = knocked[i];
  }
  std::ofstream(dir_ / "ka.json") << a.dump();
  std::ofstream(dir_ / "kb.json") << b.dump();
  const RunResult r =
      run("merge-results '" + (dir_ / "ka.json").string() + "' '" + (dir_ / "kb.json").string() +
          "' --json '" + (dir_ / "k.json").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("knocked objects: 100.0 per 100 trials"), std::string::npos) << r.out;
  const nlohmann::json merged = nlohmann::json::parse(slurp(dir_ / "k.json"));
  EXPECT_DOUBLE_EQ(merged["summary"]["knocked_per_100_trials"].get<double>(), 100.0);
  // Symbolic trials have no such count: null, and no line.
  std::ofstream(dir_ / "s.json") << report_of("bloody_mary", "symbolic", false, {1}).dump();
  const RunResult s = run("merge-results '" + (dir_ / "s.json").string() + "' --json '" +
                          (dir_ / "s_out.json").string() + "'");
  EXPECT_EQ(s.out.find("knocked"), std::string::npos) << s.out;
  EXPECT_TRUE(nlohmann::json::parse(slurp(dir_ / "s_out.json"))["summary"]["knocked_per_100_trials"]
                  .is_null());
}

TEST_F(FoonExecTest, MergeResultsRejectsFilesThatDoNotFit) {
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return "'" + (dir_ / name).string() + "'";
  };
  const std::string a = write("a.json", report_of("bloody_mary", "symbolic", false, {1, 2}).dump());
  const std::string b =
      write("b.json", report_of("bloody_mary", "symbolic", false, {3, 4}, {4}).dump());
  const std::string other_recipe =
      write("r.json", report_of("greek_salad", "symbolic", false, {5}).dump());
  const std::string other_mode =
      write("m.json", report_of("bloody_mary", "bullet", false, {5}).dump());
  const std::string other_partial =
      write("p.json", report_of("bloody_mary", "symbolic", true, {5}).dump());
  const std::string duplicate =
      write("d.json", report_of("bloody_mary", "symbolic", false, {2, 9}).dump());
  const std::string broken = write("broken.json", "{\"recipe\": \"bloody_mary\", ");
  const std::string list = write("list.json", "[1, 2]");
  nlohmann::json bad_seed = report_of("bloody_mary", "symbolic", false, {5});
  bad_seed["trials"][0]["seed"] = "five";
  const std::string wrong_field = write("seed.json", bad_seed.dump());

  // Two files that fit: a failed trial gives exit 1 and a line with its seed, step and reason.
  const RunResult ok =
      run("merge-results " + a + " " + b + " --json '" + (dir_ / "ab.json").string() + "'");
  EXPECT_EQ(ok.exit_code, 1) << ok.err;
  EXPECT_NE(ok.out.find("3/4"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("75.0"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("failed trials:"), std::string::npos) << ok.out;
  const auto out = lines(ok.out);
  const bool named = std::any_of(out.begin(), out.end(), [](const std::string& l) {
    return l.rfind("  4 ", 0) == 0 && l.find("3 (pour_ice_1)") != std::string::npos &&
           l.find("micro action (pick-from-cell cup_ice cell_0_1): grasp missed") !=
               std::string::npos;
  });
  EXPECT_TRUE(named) << ok.out;
  const nlohmann::json ab = nlohmann::json::parse(slurp(dir_ / "ab.json"));
  ASSERT_EQ(ab["trials"].size(), 4u);
  EXPECT_EQ(ab["summary"]["successes"], 3);
  // Micro-plan length over the successful trials: 41, 42, 43.
  EXPECT_DOUBLE_EQ(ab["summary"]["micro_length_mean"].get<double>(), 42.0);
  EXPECT_DOUBLE_EQ(ab["summary"]["micro_length_std"].get<double>(), 1.0);

  struct Case {
    std::string files, named, says;
  };
  for (const Case& c : std::vector<Case>{{a + " " + other_recipe, "r.json", "recipe"},
                                         {a + " " + other_mode, "m.json", "mode"},
                                         {a + " " + other_partial, "p.json", "partial"},
                                         {a + " " + duplicate, "d.json", "seed 2 is also in"},
                                         {a + " " + broken, "broken.json", "not JSON"},
                                         {list, "list.json", "expected a foon_exec --json report"},
                                         {wrong_field, "seed.json", "trials[0]: \"seed\""}}) {
    const RunResult r = run("merge-results " + c.files);
    EXPECT_EQ(r.exit_code, 2) << c.files << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find(c.named), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
  }
  EXPECT_EQ(run("merge-results").exit_code, 2);
  const RunResult missing = run("merge-results " + a + " /nonexistent/x.json");
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_NE(missing.err.find("/nonexistent/x.json"), std::string::npos) << missing.err;
}

TEST_F(FoonExecTest, JobsAndShardUsageErrors) {
  const std::string recipe = "--recipe greek_salad --symbolic --trials 4 ";
  for (const std::string shard : {"0/2", "3/2", "2", "a/b", "1/0", "1/2/3", "-1/2", ""}) {
    const RunResult r = run(recipe + "--shard '" + shard + "'");
    EXPECT_EQ(r.exit_code, 2) << shard;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << shard << ": " << r.err;
  }
  EXPECT_EQ(run(recipe + "--jobs 0").exit_code, 2);
  EXPECT_EQ(run(recipe + "--jobs x").exit_code, 2);
  const RunResult learn = run("--recipe bloody_mary --trials 2 --learn --jobs 2");
  EXPECT_EQ(learn.exit_code, 2);
  EXPECT_NE(learn.err.find("--learn"), std::string::npos) << learn.err;
  EXPECT_EQ(run("--recipe bloody_mary --trials 2 --learn --shard 1/2").exit_code, 2);
  EXPECT_EQ(run("--scene " + scene("bloody_mary") + " --perceive --jobs 2").exit_code, 2);
}

}  // namespace
