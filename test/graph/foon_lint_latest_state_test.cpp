// The linter's input-not-latest-state check (an input that matches an earlier
// output although a later unit changed that object) and its irregular-line
// findings (lines the lenient reader read normalized).
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "foon/graph/foon_lint.hpp"
#include "test_support.hpp"

namespace foon {
namespace {

std::vector<LintFinding> lint(const std::string& text) { return lint_foon_string(text, "t.txt"); }

std::vector<LintFinding> with_code(const std::vector<LintFinding>& findings,
                                   const std::string& code) {
  std::vector<LintFinding> out;
  for (const auto& f : findings)
    if (f.code == code) out.push_back(f);
  return out;
}

std::string all(const std::vector<LintFinding>& findings) {
  std::string out;
  for (const auto& f : findings) out += format_finding(f) + "\n";
  return out;
}

// Slice a tomato, dice it, then pour the *sliced* tomato into a bowl.
const char* const kSalad =
    "O1\ttomato\t1\n"           // 1
    "S1\twhole\n"               // 2
    "O2\tknife\t1\n"            // 3
    "S2\tclean\n"               // 4
    "M1\tslice\n"               // 5
    "O1\ttomato\t0\n"           // 6
    "S3\tsliced\n"              // 7
    "//\n"                      // 8
    "O1\ttomato\t1\n"           // 9
    "S3\tsliced\n"              // 10
    "O2\tknife\t1\n"            // 11
    "S2\tclean\n"               // 12
    "M2\tdice\n"                // 13
    "O1\ttomato\t0\n"           // 14
    "S4\tdiced\n"               // 15
    "//\n"                      // 16
    "O1\ttomato\t1\n"           // 17
    "S3\tsliced\n"              // 18
    "O3\tbowl\t0\n"             // 19
    "S5\tempty\n"               // 20
    "M3\tpour\n"                // 21
    "O3\tbowl\t0\t!\n"          // 22
    "S6\tcontains\t{tomato}\n"  // 23
    "//\n";                     // 24

TEST(FoonLintLatestState, InputInAStateALaterUnitChanged) {
  const auto findings = lint(kSalad);
  ASSERT_EQ(findings.size(), 1u) << all(findings);
  EXPECT_EQ(format_finding(findings[0]),
            "t.txt:17: warning: input 'tomato' (sliced) is not the latest state of 'tomato': the "
            "unit at line 9 (dice) left it (diced) on line 14, and no earlier 'tomato' in these "
            "states is left unused: the states do not carry over [input-not-latest-state]");
}

TEST(FoonLintLatestState, InputInTheLatestStateOrNamingSomeOfItsStatesIsFine) {
  std::string text = kSalad;
  // Unit 3 pours the diced tomato: its latest state.
  text.replace(text.rfind("S3\tsliced\n"), 10, "S4\tdiced\n");
  EXPECT_TRUE(lint(text).empty()) << all(lint(text));
  // The latest state has more states than the input names: it carries over.
  const std::string more = std::string(kSalad).replace(std::string(kSalad).find("S4\tdiced\n"), 9,
                                                       "S4\tdiced\nS3\tsliced\n");
  EXPECT_TRUE(with_code(lint(more), "input-not-latest-state").empty()) << all(lint(more));
}

// Two bowls come out of the cupboard (one empty, one clean). The empty one is
// filled; the clean one is still there for unit 3, the empty one is not.
TEST(FoonLintLatestState, AnotherObjectOfTheTypeLeftUnusedIsFine) {
  const std::string text =
      "O1\tcupboard\t0\nS1\tclosed\nM1\topen\n"                            // 1-3
      "O1\tcupboard\t0\nS2\topen\n"                                        // 4-5
      "O2\tbowl\t1\nS3\tempty\nO2\tbowl\t1\nS4\tclean\n"                   // 6-9
      "//\n"                                                               // 10
      "O2\tbowl\t0\nS3\tempty\nO3\tsalt\t1\nS5\tin\t[shaker]\nM2\tpour\n"  // 11-15
      "O2\tbowl\t0\nS6\tcontains\t{salt}\n//\n"                            // 16-18
      "O2\tbowl\t0\nS4\tclean\nO4\tsugar\t1\nS7\tin\t[bag]\nM3\tpour\n"    // 19-23
      "O2\tbowl\t0\t!\nS8\tcontains\t{sugar}\n//\n"                        // 24-26
      "O2\tbowl\t0\nS3\tempty\nO9\tspoon\t1\nM4\tstir\n"                   // 27-30
      "O2\tbowl\t0\nS9\tstirred\n//\n";                                    // 31-33
  const auto findings = with_code(lint(text), "input-not-latest-state");
  ASSERT_EQ(findings.size(), 1u) << all(lint(text));
  EXPECT_EQ(findings[0].line, 27u);
  EXPECT_NE(findings[0].message.find("input 'bowl' (empty)"), std::string::npos);
  EXPECT_NE(findings[0].message.find("the unit at line 19 (pour) left it (contains {sugar}) on "
                                     "line 24"),
            std::string::npos)
      << findings[0].message;
}

// A cup is filled, emptied and filled again; a unit then takes an empty cup: a
// second cup, which starts empty as the first did (a start node), is fine.
TEST(FoonLintLatestState, InputInTheStatesOfAStartNodeIsFine) {
  const std::string text =
      "O1\tcup\t0\nS1\tempty\nO2\twater\t1\nM1\tpour\nO1\tcup\t0\nS2\tcontains\t{water}\n//\n"
      "O1\tcup\t1\nS2\tcontains\t{water}\nM2\tdrain\nO1\tcup\t0\nS1\tempty\n//\n"
      "O1\tcup\t0\nS1\tempty\nO3\tmilk\t1\nM3\tpour\nO1\tcup\t0\nS3\tcontains\t{milk}\n//\n"
      "O1\tcup\t0\nS1\tempty\nO4\ttea\t1\nM4\tpour\nO1\tcup\t0\t!\nS4\tcontains\t{tea}\n//\n";
  EXPECT_TRUE(with_code(lint(text), "input-not-latest-state").empty()) << all(lint(text));
}

TEST(FoonLintLatestState, IrregularLineIsAWarningWithItsColumn) {
  const auto findings = lint("O12\tbaking tray\t00\nM1\tm\nO12\tbaking tray\t1\t!\nS1\thot\n");
  const auto irregular = with_code(findings, "irregular-line");
  ASSERT_EQ(irregular.size(), 1u) << all(findings);
  EXPECT_EQ(format_finding(irregular[0]),
            "t.txt:1:17: warning: expected motion identifier '0' or '1' but found '00'; read as "
            "'0' (the strict reader rejects the line) [irregular-line]");
  // A line that leaves its unit out is a malformed unit.
  const auto left_out = lint("O1\ta\t2\nM1\tm\nO1\ta\t1\n//\nO2\tb\t0\nM2\tn\nO2\tb\t1\t!\n");
  ASSERT_EQ(with_code(left_out, "malformed-unit").size(), 1u) << all(left_out);
  EXPECT_EQ(with_code(left_out, "malformed-unit")[0].line, 1u);
}

TEST(FoonLintLatestState, HandWrittenFixture) {
  const auto findings = lint_foon_file(test::data_path("hand_written_irregular.txt"));
  EXPECT_EQ(with_code(findings, "irregular-line").size(), 1u) << all(findings);
  EXPECT_EQ(with_code(findings, "malformed-unit").size(), 1u) << all(findings);
  for (const auto& f : findings) EXPECT_EQ(f.severity, LintSeverity::Warning) << format_finding(f);
}

// The public dataset (FOON_DATASET_DIR): the check finds objects used again in a
// state a later unit changed (a cutting board that holds garlic after it was
// scraped clean, an oven turned on after it was turned off), and stays rarer
// than the states that do not carry over at all.
TEST(FoonLintLatestStateDataset, FindsReusedStatesAndStaysRare) {
  const auto dir = test::dataset_dir();
  if (!dir) GTEST_SKIP() << "FOON_DATASET_DIR not set";
  ASSERT_TRUE(std::filesystem::is_directory(*dir)) << "FOON_DATASET_DIR=" << dir->string();
  std::size_t latest = 0;
  std::size_t not_produced = 0;
  std::size_t irregular = 0;
  for (const auto& file : test::dataset_files(*dir)) {
    const auto findings = lint_foon_file(file);
    latest += with_code(findings, "input-not-latest-state").size();
    not_produced += with_code(findings, "input-not-produced").size();
    irregular += with_code(findings, "irregular-line").size();
  }
  std::cout << "[ dataset  ] input-not-latest-state: " << latest << "\n";
  EXPECT_GT(latest, 0u);
  EXPECT_LT(latest * 5, not_produced);
  EXPECT_EQ(irregular, 0u);  // every dataset file is regular FOON
}

}  // namespace
}  // namespace foon
