// The checks of the PDDL fuzz target (fuzz/pddl_fuzz_checks.hpp) on inputs
// that need no clang: the fuzzer's seed corpus (fuzz/corpus/pddl) and the
// regression inputs in test/data/pddl/fuzz (inputs the fuzzer once failed on,
// and hand-written corner cases).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../../fuzz/pddl_fuzz_checks.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".pddl") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `must_ground`: every file not named crash-* is a domain and problem that
/// parse and ground (so that all checks run on it).
void check_all(const fs::path& dir, std::size_t at_least, bool must_ground) {
  const std::vector<fs::path> files = files_in(dir);
  EXPECT_GE(files.size(), at_least) << dir;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.filename().string());
    const std::string text = read_text(f);
    try {
      const foon::fuzz::CheckReport r = foon::fuzz::check_pddl_input(text);
      if (must_ground && f.filename().string().rfind("crash-", 0) != 0) {
        EXPECT_TRUE(r.domain_parsed && r.problem_parsed && r.grounded) << "not every check ran";
      }
    } catch (const foon::fuzz::CheckFailure& e) {
      ADD_FAILURE() << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected exception: " << e.what();
    }
  }
}

TEST(PddlFuzzRegression, RegressionInputs) {
  check_all(fs::path(FOON_TEST_DATA_DIR) / "pddl" / "fuzz", 3, true);
}

TEST(PddlFuzzRegression, SeedCorpus) {
  check_all(fs::path(FOON_SOURCE_DIR) / "fuzz" / "corpus" / "pddl", 50, false);
}

}  // namespace
