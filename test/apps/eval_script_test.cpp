// scripts/eval.sh run with a stand-in foon_exec (a shell script that records
// its arguments and writes a report with no trials): which arguments each row
// gets, by default and with --layout-variations, and what table.md says.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;

class EvalScript : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("eval_script_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fake_ = dir_ / "fake_foon_exec";
    // Appends its arguments as one line to args.txt; writes the --json report.
    std::ofstream(fake_)
        << "#!/usr/bin/env bash\n"
           "echo \"$*\" >> '"
        << (dir_ / "args.txt").string()
        << "'\n"
           "while (($#)); do\n"
           "  if [[ $1 == --json ]]; then\n"
           "    echo '{\"summary\": {\"successes\": 0, \"trials\": 0, \"success_percent\": 0,"
           " \"knocked_per_100_trials\": 0, \"sim_s_mean\": 0}, \"trials\": []}' > \"$2\"\n"
           "  fi\n"
           "  shift\n"
           "done\n";
    fs::permissions(fake_, fs::perms::owner_all);
  }
  void TearDown() override { fs::remove_all(dir_); }

  foon::test::RunResult run(const std::string& args) {
    return foon::test::run_program((fs::path(FOON_SOURCE_DIR) / "scripts" / "eval.sh").string(),
                                   "--bin '" + fake_.string() + "' --seed 7 --trials 2 --out '" +
                                       (dir_ / "out").string() + "' " + args,
                                   dir_);
  }
  std::vector<std::string> calls() const {
    return foon::test::lines(foon::test::slurp(dir_ / "args.txt"));
  }

  fs::path dir_;
  fs::path fake_;
};

TEST_F(EvalScript, RunsTheScenesAsWrittenByDefault) {
  const foon::test::RunResult r = run("--rows bloody_mary,greek_salad-partial");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> c = calls();
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].rfind("--recipe bloody_mary --trials 2 --seed 7 --jobs 2 --quiet --json ", 0), 0u)
      << c[0];
  EXPECT_EQ(c[1].rfind("--recipe greek_salad --partial --trials 2", 0), 0u) << c[1];
  for (const std::string& line : c) EXPECT_EQ(line.find("--layout-variations"), std::string::npos);
  const std::string table = foon::test::slurp(dir_ / "out" / "table.md");
  EXPECT_EQ(table.find("foon_exec arguments"), std::string::npos) << table;
}

TEST_F(EvalScript, LayoutVariationsReachEveryRowAndTheTable) {
  const foon::test::RunResult r = run("--rows bloody_mary,greek_salad --layout-variations");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> c = calls();
  ASSERT_EQ(c.size(), 2u);
  for (const std::string& line : c)
    EXPECT_NE(line.find(" --layout-variations"), std::string::npos) << line;
  const std::string table = foon::test::slurp(dir_ / "out" / "table.md");
  EXPECT_NE(table.find("foon_exec arguments for every run: `--layout-variations`"),
            std::string::npos)
      << table;
}

TEST_F(EvalScript, HelpDocumentsTheSwitch) {
  const foon::test::RunResult r = run("--help");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("--layout-variations"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("set -euo"), std::string::npos) << "usage runs past the comment";
  EXPECT_NE(r.out.find("arguments, 3 when a run could not be made."), std::string::npos);
}

}  // namespace
