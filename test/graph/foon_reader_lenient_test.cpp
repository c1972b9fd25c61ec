// Lenient reading (ReadOptions::normalize_lines, lenient_read_options()): each
// irregularity of hand-written FOON files is read normalized or leaves its one
// unit out, with a warning naming FILE:LINE:COLUMN and what was expected, while
// the strict reader rejects it with the same message; what the format
// tolerates gives no warning in either mode; text that is no FOON still throws.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "test_support.hpp"

namespace foon {
namespace {

using test::data_path;

std::string strict_error_of(const std::string& text) {
  try {
    read_foon_string(text, "t.txt");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

FoonGraph read_lenient(const std::string& text, ReadReport& report) {
  return read_foon_string(text, "t.txt", lenient_read_options(), report);
}

std::string all(const std::vector<ParseError>& errors) {
  std::string out;
  for (const auto& e : errors) out += std::string(e.what()) + "\n";
  return out;
}

// One irregular line read normalized: `text` reads leniently as `regular` reads
// strictly, with one warning `warning`; the strict reader rejects `text` with
// `strict` (the warning without its "; read as ...").
struct NormalizedCase {
  const char* name;
  std::string text;
  std::string regular;
  std::string strict;
  std::string warning;
};

const std::string kUnitEnd = "M1\tm\nO9\tout\t0\n//\n";

std::vector<NormalizedCase> normalized_cases() {
  return {
      {"motion identifier 00", "O12\tbaking tray\t00\n" + kUnitEnd,
       "O12\tbaking tray\t0\n" + kUnitEnd,
       "t.txt:1:17: expected motion identifier '0' or '1' but found '00'", "; read as '0'"},
      {"motion identifier 01", "O1\tbowl\t01\n" + kUnitEnd, "O1\tbowl\t1\n" + kUnitEnd,
       "t.txt:1:9: expected motion identifier '0' or '1' but found '01'", "; read as '1'"},
      {"motion identifier 001", "O1\tbowl\t001\n" + kUnitEnd, "O1\tbowl\t1\n" + kUnitEnd,
       "t.txt:1:9: expected motion identifier '0' or '1' but found '001'", "; read as '1'"},
      {"goal mark glued to the motion identifier", "O1\tbowl\t1!\n" + kUnitEnd,
       "O1\tbowl\t1\t!\n" + kUnitEnd,
       "t.txt:1:9: expected motion identifier '0' or '1' but found '1!'",
       "; read as '1' and the goal mark '!'"},
      {"goal mark after a space", "O1\tbowl\t00 !\n" + kUnitEnd, "O1\tbowl\t0\t!\n" + kUnitEnd,
       "t.txt:1:9: expected motion identifier '0' or '1' but found '00 !'",
       "; read as '0' and the goal mark '!'"},
      {"goal mark instead of the motion identifier", "O1\tbowl\t!\n" + kUnitEnd,
       "O1\tbowl\t0\t!\n" + kUnitEnd,
       "t.txt:1:9: expected motion identifier '0' or '1' but found '!'",
       "; read as '0' and the goal mark '!'"},
      {"missing motion identifier", "O1\tbowl\n" + kUnitEnd, "O1\tbowl\t0\n" + kUnitEnd,
       "t.txt:1:8: expected tab and motion identifier '0' or '1' but found end of line",
       "; read as '0'"},
      {"empty column before the motion identifier", "O1\tbowl\t\t1\t!\n" + kUnitEnd,
       "O1\tbowl\t1\t!\n" + kUnitEnd,
       "t.txt:1:9: expected motion identifier '0' or '1' but found tab",
       "; read as the next column ('1')"},
      {"second annotation", "O1\tbowl\t0\tx\ty\n" + kUnitEnd, "O1\tbowl\t0\tx\n" + kUnitEnd,
       "t.txt:1:13: expected '!' or end of line after the annotation but found 'y'",
       "; read as the annotation 'x' alone (the column is ignored)"},
      {"spaces after the object id", "O12 \tbowl\t0\n" + kUnitEnd, "O12\tbowl\t0\n" + kUnitEnd,
       "t.txt:1:4: expected tab and object type after the object id but found ' '",
       "; read as the id without the spaces"},
      {"spaces after the motion id", "O1\tbowl\t0\nM1  \tm\nO9\tout\t0\n//\n",
       "O1\tbowl\t0\n" + kUnitEnd,
       "t.txt:2:3: expected tab and motion type after the motion id but found ' '",
       "; read as the id without the spaces"},
      {"indented line", "O1\tbowl\t0\n  S1\tempty\n" + kUnitEnd,
       "O1\tbowl\t0\nS1\tempty\n" + kUnitEnd,
       "t.txt:2:1: expected 'O', 'S', 'M' or '//' but found ' '",
       "; read as the line without what comes before 'S'"},
      {"byte order mark inside the file", "O1\tbowl\t0\n\xEF\xBB\xBFS1\tempty\n" + kUnitEnd,
       "O1\tbowl\t0\nS1\tempty\n" + kUnitEnd,
       "t.txt:2:1: expected 'O', 'S', 'M' or '//' but found '\\xef'",
       "; read as the line without what comes before 'S'"},
      {"unclosed relative object", "O1\tbowl\t0\nS1\tin\t[sink\n" + kUnitEnd,
       "O1\tbowl\t0\nS1\tin\t[sink]\n" + kUnitEnd,
       "t.txt:2:7: expected ']' to close '[' but found end of line", "; read as '[sink]'"},
      {"unclosed ingredients", "O1\tbowl\t0\nS1\tcontains\t{salt, sugar\n" + kUnitEnd,
       "O1\tbowl\t0\nS1\tcontains\t{salt,sugar}\n" + kUnitEnd,
       "t.txt:2:13: expected '}' to close '{' but found end of line", "; read as '{salt, sugar}'"},
      {"relative object closed with '}'", "O1\tbowl\t0\nS1\tin\t[sink}\n" + kUnitEnd,
       "O1\tbowl\t0\nS1\tin\t[sink]\n" + kUnitEnd,
       "t.txt:2:7: expected ']' to close '[' but found end of line", "; read as '[sink]'"},
      {"text after ']'", "O1\tbowl\t0\nS1\tin\t[sink]]\n" + kUnitEnd,
       "O1\tbowl\t0\nS1\tin\t[sink]\n" + kUnitEnd,
       "t.txt:2:13: expected end of line after ']' but found ']'",
       "; read as '[sink]' (the text after it is ignored)"},
      {"second qualifier column", "O1\tbowl\t0\nS1\tin\t[sink]\t{water}\n" + kUnitEnd,
       "O1\tbowl\t0\nS1\tin\t[sink]\n" + kUnitEnd,
       "t.txt:2:14: expected end of line after ']' but found '{water}'",
       "; read as the state without this column"},
      {"single slash separator", "O1\tbowl\t0\n" + kUnitEnd + "/\n",
       "O1\tbowl\t0\n" + kUnitEnd + "//\n", "t.txt:5:2: expected '//' but found end of line",
       "; read as '//'"},
      {"separator with trailing text", "O1\tbowl\t0\nM1\tm\nO9\tout\t0\n// unit 1\n",
       "O1\tbowl\t0\n" + kUnitEnd, "t.txt:4:3: expected end of line after '//' but found ' unit 1'",
       "; read as '//' (the text after it is ignored)"},
      {"three slashes", "O1\tbowl\t0\nM1\tm\nO9\tout\t0\n///\n", "O1\tbowl\t0\n" + kUnitEnd,
       "t.txt:4:3: expected end of line after '//' but found '/'",
       "; read as '//' (the text after it is ignored)"},
  };
}

TEST(FoonReaderLenient, IrregularLinesAreReadNormalizedWithAWarningAndRejectedWhenStrict) {
  for (const auto& c : normalized_cases()) {
    SCOPED_TRACE(c.name);
    EXPECT_EQ(strict_error_of(c.text), c.strict);
    ReadReport report;
    FoonGraph g;
    ASSERT_NO_THROW(g = read_lenient(c.text, report));
    EXPECT_EQ(g, read_foon_string(c.regular, "t.txt"));
    EXPECT_TRUE(report.units_left_out.empty()) << all(report.units_left_out);
    ASSERT_EQ(report.normalized.size(), 1u) << all(report.normalized);
    EXPECT_EQ(std::string(report.normalized[0].what()), c.strict + c.warning);
    EXPECT_EQ(report.unit_lines.size(), g.units().size());
  }
}

TEST(FoonReaderLenient, ColumnsOfAnIndentedLineCountTheIndent) {
  ReadReport report;
  const FoonGraph g = read_lenient("  O1\tbowl\t00\n" + kUnitEnd, report);
  EXPECT_EQ(g, read_foon_string("O1\tbowl\t0\n" + kUnitEnd));
  ASSERT_EQ(report.normalized.size(), 2u) << all(report.normalized);
  EXPECT_EQ(report.normalized[0].column(), 1u);
  EXPECT_EQ(report.normalized[1].column(), 11u);  // '00' is the 11th byte of the line
}

// A line whose meaning is not clear: its unit is left out (one warning), the
// next unit is read; the strict reader throws the same message.
TEST(FoonReaderLenient, UnclearLineLeavesItsUnitOut) {
  const std::string good = "O5\tcup\t0\nM5\tfill\nO5\tcup\t0\nS5\tfull\n//\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"O1\tbowl\t2\n", "t.txt:1:9: expected motion identifier '0' or '1' but found '2'"},
      {"O1\tbowl\tyes\n", "t.txt:1:9: expected motion identifier '0' or '1' but found 'yes'"},
      {"O1\tbowl\t10\n", "t.txt:1:9: expected motion identifier '0' or '1' but found '10'"},
      {"Ox\tbowl\t0\n", "t.txt:1:2: expected digits of the object id after 'O' but found 'x'"},
      {"O12 bowl\t0\n",
       "t.txt:1:4: expected tab and object type after the object id but found ' '"},
      {"O1\t\t0\n", "t.txt:1:4: expected object type but found tab"},
      {"O1\tbowl\t0\nS1\tin\tsink\n",
       "t.txt:2:7: expected '[' (relative object) or '{' (ingredients) but found 's'"},
      {"O1\tbowl\t0\nS1\n",
       "t.txt:2:3: expected tab and state name after the state id but found end of line"},
      {"O1\tbowl\t0\nM1\t\tAssumed\n", "t.txt:2:4: expected motion type but found tab"},
  };
  for (const auto& [bad_start, message] : cases) {
    SCOPED_TRACE(bad_start);
    // The bad line, a second bad line in the same unit (no second warning), the rest of the unit.
    const std::string bad = bad_start + "O2\tpan\tx\nM1\tm\nO9\tout\t0\n//\n";
    const std::string text = bad + good;
    EXPECT_EQ(strict_error_of(text), message);
    ReadReport report;
    FoonGraph g;
    ASSERT_NO_THROW(g = read_lenient(text, report));
    EXPECT_EQ(g, read_foon_string(good));
    ASSERT_EQ(report.units_left_out.size(), 1u) << all(report.units_left_out);
    EXPECT_EQ(std::string(report.units_left_out[0].what()), message);
    EXPECT_TRUE(report.normalized.empty()) << all(report.normalized);
    ASSERT_EQ(report.unit_lines.size(), 1u);
    EXPECT_EQ(report.unit_lines[0].first,
              static_cast<std::size_t>(std::count(bad.begin(), bad.end(), '\n')) + 1);
  }
}

TEST(FoonReaderLenient, UnitMalformedAsAWholeIsLeftOutAsBefore) {
  ReadReport report;
  const FoonGraph g = read_lenient(
      "O1\ta\t0\nM1\tm\n//\nO1\ta\t0\nS1\tx\n//\nO2\tb\t00\nM2\tn\nO2\tb\t1\n", report);
  EXPECT_EQ(g.units().size(), 1u);
  ASSERT_EQ(report.units_left_out.size(), 2u) << all(report.units_left_out);
  EXPECT_EQ(report.units_left_out[0].line(), 3u);
  EXPECT_EQ(report.units_left_out[1].line(), 6u);
  ASSERT_EQ(report.normalized.size(), 1u);
  EXPECT_EQ(report.normalized[0].line(), 7u);
}

// What the format tolerates is no irregularity: both readers read it, no warning.
TEST(FoonReaderLenient, ToleratedVariantsGiveNoWarning) {
  const std::vector<std::string> texts = {
      "\xEF\xBB\xBFO1\tbowl\t0\r\nS1\tempty\t\r\nM1\tm\r\nO1\tbowl\t1 \r\n//\r\n",  // BOM, CRLF
      "O1\tbowl\t0\t\t\nS1\tempty  \n\n\nM1\tm\t\n\nO1\tbowl\t1\n",  // blanks, no final `//`
      "//\n//\nO1\tbowl\t0\nS1\tcontains\t{}\nM1\tm\nO1\tbowl\t1\n//\n//\n",  // `{}`, empty units
      "O1\tbowl\t 0 \t ! \nM1\tm\t1:00\t1:05\t1:10\nO2\tcup\t1\n",  // odd spacing, 3 times
      "O1\tbowl\t1\nM1\tm\nO1\tbowl\t0\n",  // objects without states, motion without times
  };
  for (const auto& text : texts) {
    SCOPED_TRACE(text);
    const FoonGraph strict = read_foon_string(text, "t.txt");
    ReadReport report;
    EXPECT_EQ(read_lenient(text, report), strict);
    EXPECT_TRUE(report.normalized.empty()) << all(report.normalized);
    EXPECT_TRUE(report.units_left_out.empty()) << all(report.units_left_out);
  }
}

// Not FOON at all, or a state line without its object: an error in both modes
// (`foon` exits 2; the bad-input catalogue of test/apps relies on it).
TEST(FoonReaderLenient, TextThatIsNoFoonThrowsInBothModes) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"O1\tbowl\t0\nX1\tbowl\t0\n", "t.txt:2:1: expected 'O', 'S', 'M' or '//' but found 'X'"},
      {"\x89PNG\r\n", "t.txt:1:1: expected 'O', 'S', 'M' or '//' but found '\\x89'"},
      {"  hello\n", "t.txt:1:1: expected 'O', 'S', 'M' or '//' but found ' '"},
      {"S1\twhole\nO1\ttomato\t0\n",
       "t.txt:1:1: expected an 'O' line before 'S' (states follow their object)"},
      {"O1\ta\t0\nM1\tm\nS1\tx\n",
       "t.txt:3:1: expected an 'O' line before 'S' (states follow their object; the previous "
       "line is an 'M' line)"},
  };
  for (const auto& [text, message] : cases) {
    SCOPED_TRACE(text);
    EXPECT_EQ(strict_error_of(text), message);
    ReadReport report;
    try {
      read_lenient(text, report);
      ADD_FAILURE() << "expected a ParseError";
    } catch (const ParseError& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  }
}

TEST(FoonReaderLenient, OverloadWithSkippedListReportsUnitsLeftOut) {
  std::vector<ParseError> skipped;
  std::vector<UnitSourceLines> lines;
  const FoonGraph g =
      read_foon_string("O1\ta\t2\nM1\tm\nO1\ta\t1\n//\nO2\tb\t00\nM2\tn\nO2\tb\t1\n", "t.txt",
                       lenient_read_options(), &skipped, &lines);
  EXPECT_EQ(g.units().size(), 1u);
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_EQ(skipped[0].line(), 1u);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].first, 5u);
  // Without normalize_lines a line error still throws, as before.
  ReadOptions units_only;
  units_only.skip_invalid_units = true;
  EXPECT_THROW(read_foon_string("O2\tb\t00\nM2\tn\nO2\tb\t1\n", "t.txt", units_only), ParseError);
}

TEST(FoonReaderLenient, HandWrittenFixture) {
  const auto path = data_path("hand_written_irregular.txt");
  try {
    read_foon_file(path);
    ADD_FAILURE() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() + ":5:17: expected motion identifier '0' or '1' but found '00'");
  }
  ReadReport report;
  const FoonGraph g = read_foon_file(path, lenient_read_options(), report);
  ASSERT_EQ(g.units().size(), 2u);
  EXPECT_EQ(g.units()[0].motion.type, "place");
  EXPECT_EQ(g.units()[1].motion.type, "bake");
  ASSERT_EQ(report.normalized.size(), 1u);
  EXPECT_EQ(
      std::string(report.normalized[0].what()),
      path.string() + ":5:17: expected motion identifier '0' or '1' but found '00'; read as '0'");
  ASSERT_EQ(report.units_left_out.size(), 1u);
  EXPECT_EQ(std::string(report.units_left_out[0].what()),
            path.string() + ":15:10: expected motion identifier '0' or '1' but found 'yes'");
}

}  // namespace
}  // namespace foon
