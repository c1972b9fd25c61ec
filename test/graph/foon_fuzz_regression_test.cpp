// The checks of the FOON reader fuzz target (fuzz/foon_fuzz_checks.hpp) on the
// fuzzer's seed corpus (fuzz/corpus/foon) and on the inputs it once failed on
// (test/data/graph/fuzz), plus what those inputs taught us.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../../fuzz/foon_fuzz_checks.hpp"
#include "support/fuzz_inputs.hpp"

namespace {

namespace fs = std::filesystem;

struct Counts {
  std::size_t files = 0;
  std::size_t round_trips = 0;  ///< inputs whose graph went through write and read back
};

Counts check_all(const fs::path& dir) {
  Counts counts;
  for (const fs::path& f : foon::test::fuzz_inputs_in(dir, ".txt")) {
    SCOPED_TRACE(f.filename().string());
    ++counts.files;
    try {
      counts.round_trips +=
          foon::fuzz::check_foon_input(foon::test::read_fuzz_input(f)).written ? 1 : 0;
    } catch (const foon::fuzz::CheckFailure& e) {
      ADD_FAILURE() << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected exception: " << e.what();
    }
  }
  return counts;
}

TEST(FoonFuzzRegression, RegressionInputs) {
  const Counts c = check_all(fs::path(FOON_TEST_DATA_DIR) / "graph" / "fuzz");
  EXPECT_GE(c.files, 6u);
}

TEST(FoonFuzzRegression, SeedCorpus) {
  // The recipes and the reader's test files: the good ones make the round trip.
  const Counts c = check_all(fs::path(FOON_SOURCE_DIR) / "fuzz" / "corpus" / "foon");
  EXPECT_GE(c.files, 10u);
  EXPECT_GE(c.round_trips, 8u);
}

TEST(FoonFuzzRegression, ChecksRunOnAGoodAndABadFile) {
  // A one-unit recipe goes through every check; a line starting with 'X' is a
  // syntax error for both readers (and its location passes the checks).
  const auto ok = foon::fuzz::check_foon_input(
      "O1\tknife\t1\nS1\tclean\nM1\tpick\nO1\tknife\t1\nS2\theld\n//\n");
  EXPECT_TRUE(ok.strict_read && ok.lenient_read && ok.written);
  const auto bad = foon::fuzz::check_foon_input("O1\tknife\t1\nX1\tclean\n");
  EXPECT_FALSE(bad.strict_read || bad.lenient_read);
}

}  // namespace
