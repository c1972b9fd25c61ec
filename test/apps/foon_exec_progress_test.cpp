// End-to-end tests of foon_exec's progress output (apps/foon_exec/progress.hpp),
// --quiet and --out with --jobs: progress on stderr (stdout holds the results
// only), plain lines (no '\r') when stderr is not a terminal, a status line
// rewritten in place when it is, only the summary with --quiet, an --out that
// cannot be created is exit code 3 leaving nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;

using foon::test::lines;
using foon::test::RunResult;
using foon::test::slurp;

std::vector<std::string> starting_with(const std::string& text, const std::string& prefix) {
  std::vector<std::string> out;
  for (const std::string& l : lines(text))
    if (l.rfind(prefix, 0) == 0) out.push_back(l);
  return out;
}

bool contains(const std::vector<std::string>& list, const std::string& line) {
  return std::find(list.begin(), list.end(), line) != list.end();
}

class FoonExecProgressTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("foon_exec_progress_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  RunResult run(const std::string& args) const {
    return foon::test::run_program(FOON_EXEC_PATH, args, dir_);
  }

  fs::path dir_;
};

TEST_F(FoonExecProgressTest, PipedOutputHasPlainProgressLines) {
  const RunResult r = run("--recipe bloody_mary --symbolic --trials 2 --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string* stream : {&r.out, &r.err}) {
    EXPECT_EQ(stream->find('\r'), std::string::npos) << *stream;
    EXPECT_EQ(stream->find('\x1b'), std::string::npos) << *stream;
  }
  const std::vector<std::string> err = lines(r.err);
  EXPECT_TRUE(contains(err, "trial 1/2 (seed 3): started")) << r.err;
  EXPECT_TRUE(contains(err, "trial 2/2 (seed 4): started")) << r.err;
  EXPECT_TRUE(starting_with(r.out, "trial ").empty()) << r.out;  // progress is not a result
  // One line when each macro step starts and one when it ends, for both trials.
  for (const char* trial : {"trial 1/2 (seed 3): step ", "trial 2/2 (seed 4): step "}) {
    const std::vector<std::string> steps = starting_with(r.err, trial);
    const auto count = [&](const std::string& word) {
      return std::count_if(steps.begin(), steps.end(),
                           [&](const std::string& l) { return l.find(word) != std::string::npos; });
    };
    EXPECT_EQ(count(") started"), 9) << r.err;  // Bloody Mary: 9 macro steps
    EXPECT_EQ(count(") done after "), 9) << r.err;
  }
  // The per-trial result lines are unchanged and on stdout: "seed S: ...".
  const std::vector<std::string> out = lines(r.out);
  const std::vector<std::string> results = starting_with(r.out, "seed ");
  ASSERT_EQ(results.size(), 2u) << r.out;
  EXPECT_EQ(results[0].rfind("seed 3: success, macro 9 steps, micro ", 0), 0u) << results[0];
  EXPECT_EQ(results[1].rfind("seed 4: success, macro 9 steps, micro ", 0), 0u) << results[1];
  EXPECT_TRUE(contains(out, "bloody_mary: 2/2 trials succeeded")) << r.out;
}

TEST_F(FoonExecProgressTest, QuietPrintsOnlyTheSummary) {
  const RunResult r = run("--recipe bloody_mary --symbolic --trials 2 --seed 3 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const std::vector<std::string> out = lines(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;  // the table's header and its one row (no failed trials)
  EXPECT_EQ(out[0].rfind("task ", 0), 0u) << r.out;
  EXPECT_EQ(out[1].rfind("bloody_mary ", 0), 0u) << r.out;
  EXPECT_NE(out[1].find("2/2"), std::string::npos) << r.out;
}

// On a terminal (script(1) of util-linux, in Debian's essential bsdutils, gives
// the program a pseudo-terminal): the status
// line is rewritten in place and erased before the result lines.
TEST_F(FoonExecProgressTest, TerminalOutputIsOneLineRewrittenInPlace) {
  const fs::path typescript = dir_ / "typescript";
  const std::string command =
      "'" + std::string(FOON_EXEC_PATH) + "' --recipe bloody_mary --symbolic --seed 3";
  const RunResult r = foon::test::run_program(
      "script", "-qec \"" + command + "\" '" + typescript.string() + "'", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const std::string& text = r.out;
  EXPECT_NE(text.find("\rtrial 1/1 seed 3 | step 1/9 "), std::string::npos) << text;
  EXPECT_NE(text.find("\x1b[K"), std::string::npos) << text;
  EXPECT_NE(text.find("\r\x1b[Kseed 3: success, macro 9 steps"), std::string::npos) << text;
  EXPECT_EQ(text.find("trial 1/1 (seed 3): step 1/9"), std::string::npos)
      << text;  // no plain lines
}

// --out with --jobs: each worker writes its own trial folder, the parent the
// report; the parent's progress names the trials as they finish.
TEST_F(FoonExecProgressTest, OutWithJobs) {
  const fs::path out = dir_ / "run";
  const RunResult r = run("--recipe bloody_mary --symbolic --trials 3 --seed 5 --jobs 2 --out '" +
                          out.string() + "' --json '" + (dir_ / "r.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_EQ(starting_with(r.err, "trials done ").size(), 3u) << r.err;
  EXPECT_EQ(starting_with(r.err, "trials done 3/3: seed ").size(), 1u) << r.err;
  EXPECT_EQ(starting_with(r.out, "seed ").size(), 3u) << r.out;
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "results.json"));
  EXPECT_EQ(report, nlohmann::json::parse(slurp(dir_ / "r.json")));
  ASSERT_EQ(report["trials"].size(), 3u);
  for (const auto& trial : report["trials"]) {
    const fs::path folder = out / ("trial_" + std::to_string(trial["seed"].get<std::uint64_t>()));
    const nlohmann::json record = nlohmann::json::parse(slurp(folder / "trial.json"));
    EXPECT_EQ(record["seed"], trial["seed"]);
    EXPECT_EQ(record["macro_plan"].size(), trial["macro_length"].get<std::size_t>());
    EXPECT_TRUE(fs::is_regular_file(folder / "macro_problem.pddl"));
    EXPECT_TRUE(fs::is_regular_file(
        folder /
        ("step_1_" + record["steps"][0]["macro_action"].get<std::string>() + ".before.txt")));
  }
  // A shard into the same DIR keeps its own report beside results.json.
  const RunResult shard =
      run("--recipe bloody_mary --symbolic --trials 3 --seed 5 --shard 2/2 --quiet --out '" +
          out.string() + "'");
  ASSERT_EQ(shard.exit_code, 0) << shard.err;
  const nlohmann::json shard_report =
      nlohmann::json::parse(slurp(out / "results_shard_2_of_2.json"));
  ASSERT_EQ(shard_report["trials"].size(), 1u);
  EXPECT_EQ(shard_report["trials"][0]["seed"], 6);
  EXPECT_EQ(shard_report["shard"], "2/2");
}

TEST_F(FoonExecProgressTest, UnwritableOutIsExitCode3AndLeavesNothing) {
  {
    std::ofstream file(dir_ / "plain_file");
    file << "not a directory\n";
  }
  const fs::path out = dir_ / "plain_file" / "run";
  const RunResult r = run("--recipe bloody_mary --symbolic --out '" + out.string() + "' --json '" +
                          (dir_ / "r.json").string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(dir_))
    left.push_back(entry.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"plain_file", "stderr.txt", "stdout.txt"}));
  EXPECT_EQ(slurp(dir_ / "plain_file"), "not a directory\n");
}

TEST_F(FoonExecProgressTest, OutAndQuietAreRefusedWithPerceive) {
  const std::string scene =
      "'" + (fs::path(FOON_SOURCE_DIR) / "data/scenes/bloody_mary.yaml").string() + "'";
  EXPECT_EQ(run("--scene " + scene + " --perceive --out '" + (dir_ / "o").string() + "'").exit_code,
            2);
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  EXPECT_EQ(run("--scene " + scene + " --perceive --quiet").exit_code, 2);
}

}  // namespace
