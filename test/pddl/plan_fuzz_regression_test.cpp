// The checks of the sas_plan fuzz target (fuzz/plan_fuzz_checks.hpp) on the
// fuzzer's seed corpus (fuzz/corpus/sas_plan) and on the inputs it once failed
// on (test/data/pddl/plan_fuzz), plus what those inputs taught us.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../../fuzz/plan_fuzz_checks.hpp"
#include "foon/error.hpp"
#include "foon/pddl/plan.hpp"
#include "support/fuzz_inputs.hpp"

namespace {

namespace fs = std::filesystem;

/// Runs every file of `dir` through the checks; returns how many parsed.
std::size_t check_all(const fs::path& dir, std::size_t at_least) {
  const auto files = foon::test::fuzz_inputs_in(dir, ".plan");
  EXPECT_GE(files.size(), at_least) << dir;
  std::size_t parsed = 0;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.filename().string());
    try {
      parsed += foon::fuzz::check_sas_plan_input(foon::test::read_fuzz_input(f)).parsed ? 1 : 0;
    } catch (const foon::fuzz::CheckFailure& e) {
      ADD_FAILURE() << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected exception: " << e.what();
    }
  }
  return parsed;
}

TEST(SasPlanFuzzRegression, RegressionInputs) {
  check_all(fs::path(FOON_TEST_DATA_DIR) / "pddl" / "plan_fuzz", 5);
}

TEST(SasPlanFuzzRegression, SeedCorpus) {
  // The corpus holds Fast Downward's own plans: most of it must parse.
  EXPECT_GE(check_all(fs::path(FOON_SOURCE_DIR) / "fuzz" / "corpus" / "sas_plan", 15), 10u);
}

TEST(SasPlanFuzzRegression, KitchenPlanIsValid) {
  const std::string text = foon::test::read_fuzz_input(
      fs::path(FOON_SOURCE_DIR) / "fuzz" / "corpus" / "sas_plan" / "validator_kitchen_valid.plan");
  EXPECT_TRUE(foon::fuzz::check_sas_plan_input(text).valid_for_kitchen);
}

// Found by the fuzzer: "; cost = 61e308" overflowed to an infinite cost. A
// cost line whose number is not a finite number >= 0 is an error at its column.
TEST(SasPlanFuzzRegression, CostThatIsNoFiniteNonNegativeNumberIsAnError) {
  struct Case {
    const char* text;
    std::size_t column;
  };
  for (const Case& c : {Case{"(a)\n; cost = 1e999 (unit cost)\n", 10},
                        Case{"(a)\n; cost = nan\n", 10}, Case{"(a)\n;cost=-3 (unit cost)\n", 7},
                        Case{"(a)\n;  cost =  inf\n", 12}, Case{"(a)\n; cost = -0x1p3\n", 10}}) {
    SCOPED_TRACE(c.text);
    try {
      (void)foon::pddl::parse_sas_plan(c.text, "p.plan");
      ADD_FAILURE() << "no error";
    } catch (const foon::ParseError& e) {
      EXPECT_EQ(e.file(), "p.plan");
      EXPECT_EQ(e.line(), 2u);
      EXPECT_EQ(e.column(), c.column) << e.what();
      EXPECT_NE(e.message().find("finite number >= 0"), std::string::npos) << e.what();
    }
  }
  // Zero, integers and decimals stay costs.
  EXPECT_EQ(foon::pddl::parse_sas_plan("(a)\n; cost = 0 (unit cost)\n").cost, 0.0);
  EXPECT_EQ(foon::pddl::parse_sas_plan("(a)\n; cost = 12.5 (general cost)\n").cost, 12.5);
}

}  // namespace
