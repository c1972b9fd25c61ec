// `foon info`, `merge` and `lint` over files with irregular lines: the lenient
// reading (the default) warns with FILE:LINE:COLUMN and goes on, --strict
// exits 2 naming the same place. With FOON_DATASET_DIR, every dataset file plus
// a copy of one with a `00` motion identifier.
#include <gtest/gtest.h>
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
using nlohmann::json;

using foon::test::RunResult;

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

fs::path fixture() { return fs::path(FOON_TEST_DATA_DIR) / "graph" / "hand_written_irregular.txt"; }
fs::path cocktail() { return fs::path(FOON_TEST_DATA_DIR) / "graph" / "cocktail.txt"; }

class FoonLenientCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("foon_lenient_cli_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  RunResult run(const std::string& args) const {
    return foon::test::run_program(FOON_CLI_PATH, args, dir_);
  }

  fs::path dir_;
};

TEST_F(FoonLenientCliTest, InfoCountsAFileWithIrregularLinesWithWarnings) {
  const RunResult r = run("info --json " + quoted(fixture()) + " " + quoted(cocktail()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("foon: warning: " + fixture().string() +
                       ":5:17: expected motion identifier '0' or '1' but found '00'; read as '0' "
                       "(use --strict to fail)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("foon: warning: " + fixture().string() +
                       ":15:10: expected motion identifier '0' or '1' but found 'yes'; unit left "
                       "out (use --strict to fail)"),
            std::string::npos)
      << r.err;
  const json out = json::parse(r.out);
  EXPECT_EQ(out["files"][0]["functional_units"], 2);

  const RunResult strict = run("info --strict " + quoted(fixture()));
  EXPECT_EQ(strict.exit_code, 2);
  EXPECT_NE(strict.err.find(fixture().string() + ":5:17: expected motion identifier"),
            std::string::npos)
      << strict.err;
  EXPECT_TRUE(strict.out.empty()) << strict.out;
}

TEST_F(FoonLenientCliTest, MergeGoesOnOverAFileWithIrregularLines) {
  const fs::path merged = dir_ / "merged.txt";
  const RunResult r =
      run("merge " + quoted(cocktail()) + " " + quoted(fixture()) + " -o " + quoted(merged));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(":5:17: expected motion identifier '0' or '1' but found '00'"),
            std::string::npos)
      << r.err;
  // The merged file is regular FOON: --strict reads it.
  const RunResult info = run("info --strict --json " + quoted(merged));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const RunResult cocktail_info = run("info --json " + quoted(cocktail()));
  ASSERT_EQ(cocktail_info.exit_code, 0) << cocktail_info.err;
  EXPECT_EQ(json::parse(info.out)["functional_units"].get<int>(),
            json::parse(cocktail_info.out)["functional_units"].get<int>() + 2);

  const RunResult strict = run("merge --strict " + quoted(cocktail()) + " " + quoted(fixture()) +
                               " -o " + quoted(dir_ / "strict.txt"));
  EXPECT_EQ(strict.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "strict.txt"));
}

TEST_F(FoonLenientCliTest, LintReportsIrregularLinesAsWarnings) {
  const RunResult r = run("lint " + quoted(fixture()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(fixture().string() +
                       ":5:17: warning: expected motion identifier '0' or '1' but found '00'; "
                       "read as '0' (the strict reader rejects the line) [irregular-line]"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(fixture().string() + ":15: warning: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[malformed-unit]"), std::string::npos) << r.out;
}

TEST_F(FoonLenientCliTest, DatasetPlusACopyWithA00MotionIdentifier) {
  const char* dataset = std::getenv("FOON_DATASET_DIR");
  if (dataset == nullptr || *dataset == '\0') GTEST_SKIP() << "FOON_DATASET_DIR not set";
  ASSERT_TRUE(fs::is_directory(dataset)) << dataset;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dataset))
    if (entry.path().extension() == ".txt") files.push_back(entry.path());
  ASSERT_FALSE(files.empty());
  std::sort(files.begin(), files.end());
  std::string args;
  for (const auto& f : files) args += " " + quoted(f);

  std::ifstream in(files.front(), std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  std::size_t flag = text.find("\t0");
  while (flag != std::string::npos && flag + 2 < text.size() && text[flag + 2] != '\r' &&
         text[flag + 2] != '\n')
    flag = text.find("\t0", flag + 1);
  ASSERT_NE(flag, std::string::npos);
  text.replace(flag, 2, "\t00");
  const fs::path copy = dir_ / ("copy-" + files.front().filename().string());
  std::ofstream(copy, std::ios::binary) << text;

  const RunResult dataset_info = run("info --json" + args);
  ASSERT_EQ(dataset_info.exit_code, 0) << dataset_info.err;
  const RunResult with_copy = run("info --json" + args + " " + quoted(copy));
  ASSERT_EQ(with_copy.exit_code, 0) << with_copy.err;
  EXPECT_NE(with_copy.err.find(copy.string() + ":"), std::string::npos) << with_copy.err;
  const json a = json::parse(dataset_info.out);
  const json b = json::parse(with_copy.out);
  EXPECT_EQ(a["functional_units"], b["functional_units"]);  // the copy adds no new unit
  EXPECT_EQ(a["object_nodes"], b["object_nodes"]);
  EXPECT_EQ(b["files"].size(), files.size() + 1);

  const fs::path merged = dir_ / "universal.txt";
  const RunResult merge = run("merge" + args + " " + quoted(copy) + " -o " + quoted(merged));
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  const RunResult merged_info = run("info --strict --json " + quoted(merged));
  ASSERT_EQ(merged_info.exit_code, 0) << merged_info.err;
  EXPECT_EQ(json::parse(merged_info.out)["functional_units"], a["functional_units"]);
}

}  // namespace
