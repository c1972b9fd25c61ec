// The FOON linter: one test per check on small inline FOON texts (code and
// line of each finding), the line numbers the reader records, the output
// format, and the public dataset (FOON_DATASET_DIR).
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "foon/error.hpp"
#include "foon/graph/foon_lint.hpp"
#include "foon/graph/foon_reader.hpp"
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

// A consistent two-unit recipe with a goal: no findings.
const char* const kClean =
    "# Source: test\n"           // 1
    "O1\ttomato\t1\n"            // 2
    "S1\twhole\n"                // 3
    "O2\tknife\t0\n"             // 4
    "S2\tclean\n"                // 5
    "M1\tslice\tAssumed\n"       // 6
    "O1\ttomato\t1\n"            // 7
    "S3\tsliced\n"               // 8
    "S4\ton\t[cutting board]\n"  // 9
    "//\n"                       // 10
    "O1\ttomato\t1\n"            // 11
    "S3\tsliced\n"               // 12
    "O3\tbowl\t0\n"              // 13
    "S5\tempty\n"                // 14
    "M2\tpick-and-place\n"       // 15
    "O3\tbowl\t0\t!\n"           // 16
    "S6\tcontains\t{tomato}\n"   // 17
    "//\n";                      // 18

TEST(FoonLint, ConsistentRecipeHasNoFindings) {
  const auto findings = lint(kClean);
  EXPECT_TRUE(findings.empty()) << all(findings);
}

TEST(FoonLint, ReaderRecordsTheLinesOfEachUnit) {
  ReadOptions options;
  std::vector<UnitSourceLines> lines;
  const FoonGraph g = read_foon_string(kClean, "t.txt", options, nullptr, &lines);
  ASSERT_EQ(lines.size(), g.units().size());
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].first, 2u);
  EXPECT_EQ(lines[0].motion, 6u);
  EXPECT_EQ(lines[0].inputs, (std::vector<std::size_t>{2, 4}));
  EXPECT_EQ(lines[0].outputs, (std::vector<std::size_t>{7}));
  EXPECT_EQ(lines[1].first, 11u);
  EXPECT_EQ(lines[1].motion, 15u);
  EXPECT_EQ(lines[1].inputs, (std::vector<std::size_t>{11, 13}));
  EXPECT_EQ(lines[1].outputs, (std::vector<std::size_t>{16}));
  // Recording lines changes nothing in the graph.
  EXPECT_EQ(g, read_foon_string(kClean, "t.txt"));
}

TEST(FoonLint, ReaderRecordsNoLinesForSkippedUnits) {
  ReadOptions options;
  options.skip_invalid_units = true;
  std::vector<ParseError> skipped;
  std::vector<UnitSourceLines> lines;
  const FoonGraph g = read_foon_string("O1\ta\t1\n//\nO1\ta\t1\nM1\tcut\nO1\ta\t1\nS1\tcut\n//\n",
                                       "t.txt", options, &skipped, &lines);
  ASSERT_EQ(g.units().size(), 1u);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].first, 3u);
  EXPECT_EQ(skipped.size(), 1u);
}

TEST(FoonLint, InputInStatesNoEarlierUnitLeftItIn) {
  const auto findings = lint(
      "O1\ttomato\t1\n"       // 1
      "S1\twhole\n"           // 2
      "M1\tslice\n"           // 3
      "O1\ttomato\t1\n"       // 4
      "S2\tsliced\n"          // 5
      "//\n"                  // 6
      "O1\ttomato\t1\n"       // 7  whole again: the slicing did not carry over
      "S1\twhole\n"           // 8
      "M2\tpick-and-place\n"  // 9
      "O1\ttomato\t0\t!\n"    // 10
      "S3\tin\t[bowl]\n"      // 11
      "//\n");
  const auto found = with_code(findings, "input-not-produced");
  ASSERT_EQ(found.size(), 1u) << all(findings);
  EXPECT_EQ(found[0].line, 7u);
  EXPECT_EQ(found[0].severity, LintSeverity::Warning);
  EXPECT_NE(found[0].message.find("'tomato' (whole)"), std::string::npos) << found[0].message;
  EXPECT_NE(found[0].message.find("line 1 (slice)"), std::string::npos) << found[0].message;
  EXPECT_NE(found[0].message.find("(sliced)"), std::string::npos) << found[0].message;
  EXPECT_EQ(findings.size(), 1u) << all(findings);
}

TEST(FoonLint, InputThatNamesOnlySomeOfTheStatesCarriesOver) {
  const auto findings = lint(
      "O1\ttomato\t1\nS1\twhole\nM1\tslice\nO1\ttomato\t1\nS2\tsliced\nS3\ton\t[board]\n//\n"
      "O1\ttomato\t1\nS2\tsliced\nM2\tpick-and-place\nO1\ttomato\t0\t!\nS4\tin\t[bowl]\n//\n");
  EXPECT_TRUE(findings.empty()) << all(findings);
}

TEST(FoonLint, InputMadeOnlyByALaterUnit) {
  const auto findings = lint(
      "O1\tcake\t1\n"     // 1
      "S1\traw\n"         // 2
      "O2\toven\t0\n"     // 3  on: only the later unit turns it on
      "S2\ton\n"          // 4
      "M1\tbake\n"        // 5
      "O1\tcake\t1\t!\n"  // 6
      "S3\tbaked\n"       // 7
      "//\n"              // 8
      "O2\toven\t0\n"     // 9
      "S4\toff\n"         // 10
      "M2\tturn on\n"     // 11
      "O2\toven\t0\n"     // 12
      "S2\ton\n"          // 13
      "//\n");
  const auto found = with_code(findings, "input-made-later");
  ASSERT_EQ(found.size(), 1u) << all(findings);
  EXPECT_EQ(found[0].line, 3u);
  EXPECT_NE(found[0].message.find("line 9 (turn on)"), std::string::npos) << found[0].message;
  EXPECT_EQ(findings.size(), 1u) << all(findings);
}

TEST(FoonLint, InputThatFirstAppearsPassingThroughItsUnit) {
  // The knife is an output of its own unit, so it is no start node.
  const auto findings = lint(
      "O1\ttomato\t1\nS1\twhole\n"
      "O2\tknife\t0\n"  // 3
      "S2\tclean\nM1\tslice\nO1\ttomato\t1\t!\nS3\tsliced\nO2\tknife\t0\nS2\tclean\n//\n");
  const auto found = with_code(findings, "input-made-later");
  ASSERT_EQ(found.size(), 1u) << all(findings);
  EXPECT_EQ(found[0].line, 3u);
  EXPECT_NE(found[0].message.find("only by this unit itself"), std::string::npos);
}

TEST(FoonLint, UnitWhoseOutputsEqualItsInputs) {
  const auto findings = lint(
      "O1\tpot\t1\nS1\thot\n"
      "O2\tlid\t0\nS2\tclean\n"
      "M1\twait\tAssumed\tAssumed\n"  // 5
      "O2\tlid\t1\nS2\tclean\n"       // order and motion identifier do not matter
      "O1\tpot\t0\t!\nS1\thot\n//\n");
  const auto found = with_code(findings, "unit-changes-nothing");
  ASSERT_EQ(found.size(), 1u) << all(findings);
  EXPECT_EQ(found[0].line, 5u);
  EXPECT_EQ(found[0].severity, LintSeverity::Warning);
  EXPECT_NE(found[0].message.find("'wait'"), std::string::npos);
}

TEST(FoonLint, DuplicateObjectIdNamingTwoTypes) {
  const auto findings = lint(
      "O5\tbowl\t1\nS1\tempty\n"
      "O5\tcup\t0\n"  // 3
      "S1\tempty\nM1\tstack\nO5\tbowl\t1\t!\nS2\tin\t[cup]\n"
      "O5\tcup\t0\nS3\tunder\t[bowl]\n//\n");
  const auto found = with_code(findings, "duplicate-object-id");
  ASSERT_EQ(found.size(), 1u) << all(findings);  // once per id and type
  EXPECT_EQ(found[0].line, 3u);
  EXPECT_NE(found[0].message.find("O5 names 'cup' here but 'bowl' on line 1"), std::string::npos)
      << found[0].message;
}

TEST(FoonLint, ControlCharactersInNamesAreEscapedInFindings) {
  // A type, a state and a motion holding a carriage return (only trailing ones
  // are trimmed): the findings show \r, never the raw byte, which would send
  // the terminal back to the start of the line.
  const auto findings = lint(
      "O5\tbowl\t1\nS1\tempty\n"
      "O5\tc\rup\t0\n"  // 3
      "S1\tempty\nM1\tstack\nO5\tbowl\t1\t!\nS2\tin\t[cup]\n"
      "O5\tc\rup\t0\nS3\tunder\t[bowl]\n//\n"
      "O1\tpot\t1\nS1\tho\rt\nM2\twa\x1bit\nO1\tpot\t1\nS1\tho\rt\n//\n");  // 11-16
  const auto ids = with_code(findings, "duplicate-object-id");
  ASSERT_EQ(ids.size(), 1u) << all(findings);
  EXPECT_NE(ids[0].message.find("O5 names 'c\\rup' here but 'bowl'"), std::string::npos)
      << ids[0].message;
  const auto same = with_code(findings, "unit-changes-nothing");
  ASSERT_EQ(same.size(), 1u) << all(findings);
  EXPECT_NE(same[0].message.find("'wa\\x1bit'"), std::string::npos) << same[0].message;
  ASSERT_GE(findings.size(), 2u);
  for (const auto& f : findings) {
    const std::string line = format_finding(f);
    for (char c : line)
      EXPECT_GE(static_cast<unsigned char>(c), 0x20)
          << "raw control byte " << int(c) << ": " << line;
  }
  // A finding made from a reader error is escaped as well.
  LintFinding from_error = lint_finding_from(ParseError("t.txt", 1, 1, "found 'a\rb'"));
  EXPECT_EQ(from_error.message, "found 'a\\rb'");
}

TEST(FoonLint, GoalThatNoUnitMakes) {
  const auto findings = lint(
      "O1\ttomato\t1\t!\n"  // 1
      "S1\twhole\nM1\tslice\nO1\ttomato\t1\nS2\tsliced\n//\n");
  const auto found = with_code(findings, "goal-not-produced");
  ASSERT_EQ(found.size(), 1u) << all(findings);
  EXPECT_EQ(found[0].line, 1u);
  EXPECT_NE(found[0].message.find("'tomato' (whole)"), std::string::npos);
  EXPECT_TRUE(with_code(findings, "no-goal-marker").empty());
}

TEST(FoonLint, MissingGoalMarkerPointsAtTheLastUnit) {
  std::string text = kClean;
  text.replace(text.find("\t!"), 2, "");
  const auto findings = lint(text);
  ASSERT_EQ(findings.size(), 1u) << all(findings);
  EXPECT_EQ(findings[0].code, "no-goal-marker");
  EXPECT_EQ(findings[0].line, 11u);
  EXPECT_EQ(findings[0].severity, LintSeverity::Warning);
}

TEST(FoonLint, MalformedUnitIsAWarningAndTheRestIsChecked) {
  std::string text = "O9\tplate\t0\nS9\tempty\n//\n";  // no motion: '//' on line 3
  text += kClean;
  const auto findings = lint(text);
  const auto found = with_code(findings, "malformed-unit");
  ASSERT_EQ(found.size(), 1u) << all(findings);
  EXPECT_EQ(found[0].line, 3u);
  EXPECT_EQ(found[0].severity, LintSeverity::Warning);
  EXPECT_NE(found[0].message.find("expected an 'M' line"), std::string::npos);
  EXPECT_EQ(findings.size(), 1u) << all(findings);
}

TEST(FoonLint, NoUnitsIsAnError) {
  auto findings = lint("# Source: nothing\n");
  ASSERT_EQ(findings.size(), 1u) << all(findings);
  EXPECT_EQ(findings[0].code, "no-units");
  EXPECT_EQ(findings[0].severity, LintSeverity::Error);
  EXPECT_EQ(findings[0].line, 1u);

  findings = lint("\n\nO1\ta\t1\nS1\tx\n//\n");  // the only unit is malformed (line 5)
  ASSERT_EQ(findings.size(), 2u) << all(findings);
  EXPECT_EQ(findings[0].code, "malformed-unit");
  EXPECT_EQ(findings[1].code, "no-units");
  EXPECT_EQ(findings[1].line, 5u);
}

TEST(FoonLint, SyntaxErrorThrowsAndBecomesAnErrorFinding) {
  try {
    lint("O1\tapple\t0\nS1\twhole\nX1\tslice\n//\n");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    const LintFinding f = lint_finding_from(e);
    EXPECT_EQ(f.severity, LintSeverity::Error);
    EXPECT_EQ(f.code, "syntax-error");
    EXPECT_EQ(f.line, 3u);
    EXPECT_EQ(f.column, 1u);
    EXPECT_EQ(format_finding(f),
              "t.txt:3:1: error: expected 'O', 'S', 'M' or '//' but found 'X' [syntax-error]");
  }
}

TEST(FoonLint, FormatAndOrderOfFindings) {
  LintFinding f;
  f.file = "a.txt";
  f.line = 12;
  f.code = "no-goal-marker";
  f.message = "no goal";
  EXPECT_EQ(format_finding(f), "a.txt:12: warning: no goal [no-goal-marker]");
  f.line = 0;
  EXPECT_EQ(format_finding(f), "a.txt: warning: no goal [no-goal-marker]");

  // Findings come sorted by line, whatever check found them.
  const auto findings = lint(
      "O1\ttomato\t1\t!\nS1\twhole\nM1\tslice\nO1\ttomato\t1\nS1\twhole\n//\n"
      "O1\ttomato\t1\nS2\tsliced\nM2\tslice\nO1\ttomato\t1\nS3\tdiced\n//\n");
  ASSERT_GE(findings.size(), 2u) << all(findings);
  for (std::size_t i = 1; i < findings.size(); ++i)
    EXPECT_LE(findings[i - 1].line, findings[i].line) << all(findings);
}

TEST(FoonLint, WithoutLineInformationTheLinesAreZero) {
  const FoonGraph g = read_foon_string("O1\tpot\t1\nS1\thot\nM1\twait\nO1\tpot\t1\nS1\thot\n//\n");
  const auto findings = lint_foon(g, {}, "g");
  ASSERT_FALSE(findings.empty());
  for (const auto& f : findings) EXPECT_EQ(f.line, 0u) << format_finding(f);
  EXPECT_FALSE(with_code(findings, "unit-changes-nothing").empty());
}

TEST(FoonLint, LintFileNamesTheFileAndReportsUnreadableFiles) {
  const auto dir = test::temp_dir("foon_lint");
  test::write_text(dir / "r.txt", kClean);
  EXPECT_TRUE(lint_foon_file(dir / "r.txt").empty());
  std::string text = kClean;
  text.replace(text.find("\t!"), 2, "");
  test::write_text(dir / "w.txt", text);
  const auto findings = lint_foon_file(dir / "w.txt");
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_EQ(findings[0].file, (dir / "w.txt").string());
  EXPECT_THROW(lint_foon_file(dir / "missing.txt"), IoError);
}

// ---- the public dataset (FOON_DATASET_DIR) -----------------------------------------

TEST(FoonLintDataset, EveryFileLintsWithoutErrorsAndDefectsAreFound) {
  const auto dir = test::dataset_dir();
  if (!dir) GTEST_SKIP() << "FOON_DATASET_DIR not set";
  ASSERT_TRUE(std::filesystem::is_directory(*dir)) << "FOON_DATASET_DIR=" << dir->string();
  const auto files = test::dataset_files(*dir);
  ASSERT_FALSE(files.empty()) << "no *.txt in " << dir->string();
  std::map<std::string, std::size_t> per_code;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    std::vector<LintFinding> findings;
    ASSERT_NO_THROW(findings = lint_foon_file(file));
    for (const auto& f : findings) {
      EXPECT_EQ(f.severity, LintSeverity::Warning) << format_finding(f);
      EXPECT_GT(f.line, 0u) << format_finding(f);
      ++per_code[f.code];
    }
  }
  for (const auto& [code, n] : per_code) std::cout << "[ dataset  ] " << code << ": " << n << "\n";
  // The dataset's known defects: states that do not carry over between units,
  // the two malformed units, and no '!' goal anywhere.
  EXPECT_GT(per_code["input-not-produced"], 0u);
  EXPECT_EQ(per_code["malformed-unit"], 2u);
  EXPECT_GT(per_code["no-goal-marker"], 0u);
}

}  // namespace
}  // namespace foon
