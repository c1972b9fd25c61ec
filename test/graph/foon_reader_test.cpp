// Reader: format variants, every error class with its exact position, robustness
// against arbitrary bytes, object lists, and the public dataset.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <random>
#include <string>

#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/graph/foon_writer.hpp"
#include "test_support.hpp"

namespace foon {
namespace {

using test::data_path;

std::string states_of(const FoonGraph& g, const UnitObject& o) {
  std::string out = g.object(o.node).type;
  for (const auto& s : g.object(o.node).states) {
    out += "|" + s.name;
    if (s.relative_object) out += "[" + *s.relative_object + "]";
    if (s.ingredients) {
      out += "{";
      for (const auto& i : *s.ingredients) out += i + ";";
      out += "}";
    }
  }
  return out;
}

TEST(FoonReader, FormatVariants) {
  const FoonGraph g = read_foon_file(data_path("format_variants.txt"));
  EXPECT_EQ(g.sources(), (std::vector<std::string>{"https://example.org/variants.mp4",
                                                   "https://example.org/second"}));
  ASSERT_EQ(g.units().size(), 6u);  // leading `//` ignored, last unit without `//` kept
  EXPECT_EQ(g.objects().size(), 12u);

  const auto& attach = g.units()[0];
  EXPECT_EQ(attach.motion.type_id, "1");
  EXPECT_EQ(attach.motion.type, "attach");
  EXPECT_EQ(attach.motion.time, (std::vector<std::string>{"<1:06-1:10>"}));
  ASSERT_EQ(attach.inputs.size(), 2u);
  EXPECT_TRUE(attach.inputs[0].in_motion);
  EXPECT_FALSE(attach.inputs[1].in_motion);
  EXPECT_EQ(states_of(g, attach.inputs[1]), "mixer|off (ready)");
  EXPECT_EQ(states_of(g, attach.outputs[0]), "mixer|off (ready)|with[mixing bowl]");
  EXPECT_EQ(states_of(g, attach.outputs[1]), "mixing bowl|empty|attached to[mixer]");

  const auto& pour = g.units()[1];
  EXPECT_EQ(pour.motion.time, (std::vector<std::string>{"<Assumed>"}));
  EXPECT_EQ(states_of(g, pour.inputs[0]), "mixer|on");  // state without relative object
  // Ingredients trimmed, written order kept.
  EXPECT_EQ(states_of(g, pour.inputs[1]), "carton|contains{heavy cream;refined sugar;}");
  EXPECT_EQ(states_of(g, pour.outputs[0]), "measuring cup|contains[parchment paper]");
  EXPECT_EQ(pour.outputs[0].annotation, "8");
  EXPECT_FALSE(g.object(pour.outputs[0].node).is_goal);

  const auto& wait = g.units()[2];
  EXPECT_EQ(wait.motion.time, (std::vector<std::string>{"1:07", "1:14"}));
  EXPECT_EQ(wait.inputs[0].node, pour.outputs[0].node);  // shared node
  EXPECT_EQ(wait.inputs[0].annotation, "");              // annotation is per appearance
  EXPECT_TRUE(g.object(wait.outputs[0].node).is_goal);
  EXPECT_EQ(wait.outputs[0].annotation, "");

  EXPECT_EQ(g.units()[3].motion.time, (std::vector<std::string>{"Assumed", "Assumed"}));
  EXPECT_EQ(g.units()[3].inputs[0].annotation, "");
  EXPECT_EQ(g.units()[3].outputs[0].annotation, "3");
  EXPECT_EQ(states_of(g, g.units()[3].inputs[0]), "whisk");  // object without states
  EXPECT_EQ(g.units()[4].motion.time, (std::vector<std::string>{"0:4s5"}));
  EXPECT_TRUE(g.units()[5].motion.time.empty());
  EXPECT_EQ(g.goal_node_count(), 1u);
}

TEST(FoonReader, CrlfTrailingBlanksAndBlankLinesAreTolerated) {
  const std::string lf = test::read_text(data_path("format_variants.txt"));
  std::string messy;
  for (char c : lf) {
    if (c == '\n')
      messy += " \t\r\n\r\n";
    else
      messy += c;
  }
  messy = "\xEF\xBB\xBF" + messy;  // and a byte order mark
  EXPECT_EQ(read_foon_string(messy), read_foon_string(lf));
}

TEST(FoonReader, BlanksInsideFieldsAreTrimmed) {
  const FoonGraph a = read_foon_string(
      "O1\t bowl \t 0 \t ! \nS2\t contains \t { salt , sugar } \nM3\t pour \t Assumed "
      "\nO1\tbowl\t1\nS4\tin\t[ box ]\n");
  const FoonGraph b = read_foon_string(
      "O1\tbowl\t0\t!\nS2\tcontains\t{salt,sugar}\nM3\tpour\tAssumed\nO1\tbowl\t1\nS4\tin\t[box]\n/"
      "/\n");
  EXPECT_EQ(a, b);
}

TEST(FoonReader, EmptyInputIsAnEmptyGraph) {
  EXPECT_EQ(read_foon_string(""), FoonGraph());
  EXPECT_EQ(read_foon_string("\n\r\n  \t\n//\n//\n"), FoonGraph());
  const FoonGraph only_comments = read_foon_string("# Source:\thttps://x\n# notes\n");
  EXPECT_TRUE(only_comments.units().empty());
  EXPECT_EQ(only_comments.sources(), std::vector<std::string>{"https://x"});
}

TEST(FoonReader, GoalAndAnnotationInEitherOrder) {
  const FoonGraph g = read_foon_string(
      "O1\tcream\t1\nM1\twhip\nO2\twhipped cream\t1\t8\t!\nO3\tbowl\t0\t!\t4\n//\n");
  const auto& out = g.units()[0].outputs;
  EXPECT_EQ(out[0].annotation, "8");
  EXPECT_EQ(out[1].annotation, "4");
  EXPECT_TRUE(g.object(out[0].node).is_goal);
  EXPECT_TRUE(g.object(out[1].node).is_goal);
  EXPECT_FALSE(g.object(g.units()[0].inputs[0].node).is_goal);
}

TEST(FoonReader, EmptyRelativeObjectAndIngredientEdgeCases) {
  const FoonGraph g = read_foon_string(
      "O1\tstove\t0\nS1\ton\t[]\nS2\tcontains\t{}\nS3\tcontains\t{salt,garlic powder,}\nM1\twait\n"
      "O1\tstove\t0\nS4\toff\n");
  const auto& states = g.object(g.units()[0].inputs[0].node).states;
  ASSERT_EQ(states.size(), 3u);
  EXPECT_EQ(states[0].relative_object, std::optional<std::string>(""));
  EXPECT_EQ(states[1].ingredients,
            std::optional<std::vector<std::string>>(std::vector<std::string>{}));
  EXPECT_EQ(states[2].ingredients, std::optional<std::vector<std::string>>(
                                       std::vector<std::string>{"salt", "garlic powder"}));
}

TEST(FoonReader, SourceLines) {
  const FoonGraph g = read_foon_string(
      "# Source:\thttps://a \n#Source: https://b\n# source:\thttps://a\n# Sources are videos\n"
      "# Source:\n");
  EXPECT_EQ(g.sources(), (std::vector<std::string>{"https://a", "https://b"}));
}

// ---- errors -------------------------------------------------------------------

std::string error_of(const std::string& text, const std::string& name = "t.txt") {
  try {
    read_foon_string(text, name);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FoonReaderErrors, FileErrorNamesFileLineAndColumn) {
  const auto path = data_path("error_unknown_line_start.txt");
  try {
    read_foon_file(path);
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() + ":14:1: expected 'O', 'S', 'M' or '//' but found 'X'");
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.line(), 14u);
    EXPECT_EQ(e.column(), 1u);
    EXPECT_EQ(e.message(), "expected 'O', 'S', 'M' or '//' but found 'X'");
  }
}

TEST(FoonReaderErrors, MissingFileIsAnIoError) {
  EXPECT_THROW(read_foon_file(data_path("no_such_file.txt")), IoError);
  EXPECT_THROW(read_foon_file(data_path("")), IoError);  // a folder
  EXPECT_THROW(read_object_list_file(data_path("no_such_file.txt")), IoError);
}

TEST(FoonReaderErrors, UnknownLineStart) {
  EXPECT_EQ(error_of("O1\tbowl\t0\nX1\tbowl\t0\n"),
            "t.txt:2:1: expected 'O', 'S', 'M' or '//' but found 'X'");
  EXPECT_EQ(error_of(" O1\tbowl\t0\n"), "t.txt:1:1: expected 'O', 'S', 'M' or '//' but found ' '");
  EXPECT_EQ(error_of("\tO1\n"), "t.txt:1:1: expected 'O', 'S', 'M' or '//' but found tab");
  EXPECT_EQ(error_of(std::string("\0x", 2)),
            "t.txt:1:1: expected 'O', 'S', 'M' or '//' but found '\\x00'");
  EXPECT_EQ(error_of("\xff\xfe"), "t.txt:1:1: expected 'O', 'S', 'M' or '//' but found '\\xff'");
  EXPECT_EQ(error_of("/x\n"), "t.txt:1:2: expected '//' but found 'x'");
  EXPECT_EQ(error_of("//x\n"), "t.txt:1:3: expected end of line after '//' but found 'x'");
  // CRLF does not shift positions.
  EXPECT_EQ(error_of("O1\tbowl\t0\r\nX1\r\n"),
            "t.txt:2:1: expected 'O', 'S', 'M' or '//' but found 'X'");
}

TEST(FoonReaderErrors, StateBeforeAnyObject) {
  EXPECT_EQ(error_of("S1\tempty\n"),
            "t.txt:1:1: expected an 'O' line before 'S' (states follow their object)");
  EXPECT_EQ(error_of("# c\nO1\ta\t0\nM1\tm\nO1\ta\t0\n//\nS1\tx\n"),
            "t.txt:6:1: expected an 'O' line before 'S' (states follow their object)");
  EXPECT_EQ(error_of("O1\ta\t0\nM1\tm\nS1\tx\n"),
            "t.txt:3:1: expected an 'O' line before 'S' (states follow their object; the "
            "previous line is an 'M' line)");
  // The position error wins over errors in the S line itself.
  EXPECT_EQ(error_of("S1\tin\t[unterminated\n"),
            "t.txt:1:1: expected an 'O' line before 'S' (states follow their object)");
}

TEST(FoonReaderErrors, ObjectWithoutType) {
  EXPECT_EQ(error_of("O1\n"),
            "t.txt:1:3: expected tab and object type after the object id but found end of line");
  EXPECT_EQ(error_of("O1\t\t0\n"), "t.txt:1:4: expected object type but found tab");
  EXPECT_EQ(error_of("O1\t  \t0\n"), "t.txt:1:4: expected object type but found blank field");
  EXPECT_EQ(error_of("O12 bowl\t0\n"),
            "t.txt:1:4: expected tab and object type after the object id but found ' '");
}

TEST(FoonReaderErrors, BadMotionFlag) {
  EXPECT_EQ(error_of("O1\tbowl\t2\n"),
            "t.txt:1:9: expected motion identifier '0' or '1' but found '2'");
  EXPECT_EQ(error_of("O1\tbowl\tyes\n"),
            "t.txt:1:9: expected motion identifier '0' or '1' but found 'yes'");
  EXPECT_EQ(error_of("O1\tbowl\n"),
            "t.txt:1:8: expected tab and motion identifier '0' or '1' but found end of line");
  EXPECT_EQ(error_of("O1\tbowl\t\t1\n"),
            "t.txt:1:9: expected motion identifier '0' or '1' but found tab");
  EXPECT_EQ(error_of("O1\tbowl\t0\tx\ty\n"),
            "t.txt:1:13: expected '!' or end of line after the annotation but found 'y'");
}

TEST(FoonReaderErrors, MissingMotion) {
  EXPECT_EQ(error_of("O1\tbowl\t0\nS1\tempty\nO2\tspoon\t1\n//\n"),
            "t.txt:4:1: expected an 'M' line before '//' (the unit has 2 object(s) but no motion)");
  // At the end of the file the position is the end of the text.
  EXPECT_EQ(error_of("O1\tbowl\t0\n"),
            "t.txt:2:1: expected an 'M' line before end of file (the unit has 1 object(s) but no "
            "motion)");
  EXPECT_EQ(error_of("O1\tbowl\t0"),
            "t.txt:1:10: expected an 'M' line before end of file (the unit has 1 object(s) but no "
            "motion)");
}

TEST(FoonReaderErrors, TwoMotionsInOneUnit) {
  EXPECT_EQ(error_of("O1\ta\t0\nM1\tm\nO1\ta\t1\nM2\tn\nO1\ta\t0\n//\n"),
            "t.txt:4:1: expected '//' to end the unit before another 'M' line (the unit's 'M' is "
            "on line 2)");
}

TEST(FoonReaderErrors, UnitWithoutInputsOrOutputs) {
  EXPECT_EQ(error_of("M1\tpour\nO1\ta\t0\n//\n"),
            "t.txt:1:1: expected at least one input 'O' line before 'M'");
  EXPECT_EQ(error_of("O1\ta\t0\nM1\tm\nO2\tb\t0\n//\nM1\tpour\n"),
            "t.txt:5:1: expected at least one input 'O' line before 'M'");
  EXPECT_EQ(error_of("O1\ta\t0\nM1\tm\n//\n"),
            "t.txt:3:1: expected at least one output 'O' line after 'M' (line 2) but found '//'");
  EXPECT_EQ(
      error_of("O1\ta\t0\nM1\tm\n"),
      "t.txt:3:1: expected at least one output 'O' line after 'M' (line 2) but found end of file");
}

TEST(FoonReaderErrors, NonDigitIds) {
  EXPECT_EQ(error_of("Ox\ta\t0\n"),
            "t.txt:1:2: expected digits of the object id after 'O' but found 'x'");
  EXPECT_EQ(error_of("O\ta\t0\n"),
            "t.txt:1:2: expected digits of the object id after 'O' but found tab");
  EXPECT_EQ(error_of("O1\ta\t0\nS1a\tx\n"),
            "t.txt:2:3: expected tab and state name after the state id but found 'a'");
  EXPECT_EQ(error_of("O1\ta\t0\nSx\tx\n"),
            "t.txt:2:2: expected digits of the state id after 'S' but found 'x'");
  EXPECT_EQ(error_of("O1\ta\t0\nM-1\tpour\n"),
            "t.txt:2:2: expected digits of the motion id after 'M' but found '-'");
  EXPECT_EQ(error_of("O1\ta\t0\nM1\n"),
            "t.txt:2:3: expected tab and motion type after the motion id but found end of line");
  EXPECT_EQ(error_of("O1\ta\t0\nM1\t\tAssumed\n"), "t.txt:2:4: expected motion type but found tab");
  EXPECT_EQ(error_of("O1\ta\t0\nS1\t\n"),
            "t.txt:2:3: expected tab and state name after the state id but found end of line");
}

TEST(FoonReaderErrors, UnterminatedBrackets) {
  EXPECT_EQ(error_of("O1\ta\t0\nS1\tin\t[bowl\n"),
            "t.txt:2:7: expected ']' to close '[' but found end of line");
  EXPECT_EQ(error_of("O1\ta\t0\nS1\tcontains\t{salt,sugar\n"),
            "t.txt:2:13: expected '}' to close '{' but found end of line");
  EXPECT_EQ(error_of("O1\ta\t0\nS1\tin\t[bowl\tx]\n"),
            "t.txt:2:7: expected ']' to close '[' but found tab");
  EXPECT_EQ(error_of("O1\ta\t0\nS1\tcontains\t  {salt\r\n"),
            "t.txt:2:15: expected '}' to close '{' but found end of line");
}

TEST(FoonReaderErrors, OtherStateLineErrors) {
  EXPECT_EQ(error_of("O1\ta\t0\nS1\tin\tbowl\n"),
            "t.txt:2:7: expected '[' (relative object) or '{' (ingredients) but found 'b'");
  EXPECT_EQ(error_of("O1\ta\t0\nS1\tin\t[a]x\n"),
            "t.txt:2:10: expected end of line after ']' but found 'x'");
  EXPECT_EQ(error_of("O1\ta\t0\nS1\tin\t[a]\t[b]\n"),
            "t.txt:2:11: expected end of line after ']' but found '[b]'");
}

TEST(FoonReaderErrors, QuotedTextShowsControlCharactersAndKeepsUtf8) {
  EXPECT_EQ(error_of("O1\tbowl\t2\r5\n"),
            "t.txt:1:9: expected motion identifier '0' or '1' but found '2\\r5'");
  EXPECT_EQ(error_of("O1\tbowl\t\xc3\xa9\n"),
            "t.txt:1:9: expected motion identifier '0' or '1' but found '\xc3\xa9'");
  // Shortened on a character boundary: no half of a character is shown.
  const std::string message = error_of("O1\tbowl\t" + std::string(23, 'z') + "\xc3\xa9zz\n");
  EXPECT_NE(message.find("'" + std::string(23, 'z') + "...'"), std::string::npos) << message;
}

TEST(FoonReaderErrors, LongValuesAreShortenedInMessages) {
  const std::string message = error_of("O1\tbowl\t" + std::string(100000, 'z') + "\n");
  EXPECT_LT(message.size(), 200u);
  EXPECT_NE(message.find("'zzzzzzzzzzzzzzzzzzzzzzzz...'"), std::string::npos) << message;
}

// ---- malformed units can be skipped -----------------------------------------

TEST(FoonReader, InvalidUnitsThrowByDefault) {
  const auto path = data_path("invalid_units.txt");
  try {
    read_foon_file(path);
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        path.string() +
            ":14:1: expected at least one output 'O' line after 'M' (line 13) but found '//'");
  }
}

TEST(FoonReader, SkipInvalidUnitsLeavesThemOutAndReportsThem) {
  const auto path = data_path("invalid_units.txt");
  ReadOptions options;
  options.skip_invalid_units = true;
  std::vector<ParseError> skipped;
  const FoonGraph g = read_foon_file(path, options, &skipped);
  ASSERT_EQ(g.units().size(), 2u);
  EXPECT_EQ(g.units()[0].motion.type, "slice");
  EXPECT_EQ(g.units()[1].motion.type, "pick-and-place");
  ASSERT_EQ(skipped.size(), 2u);
  EXPECT_EQ(skipped[0].line(), 14u);
  EXPECT_EQ(skipped[1].line(), 23u);
  EXPECT_EQ(std::string(skipped[1].what()),
            path.string() +
                ":23:1: expected an 'M' line before '//' (the unit has 4 object(s) but no motion)");
  // Objects of skipped units are not added.
  for (const auto& node : g.objects()) EXPECT_NE(node.type, "egg");
  // Two M lines and a missing input: the rest of the unit up to `//` is dropped.
  const FoonGraph h = read_foon_string(
      "O1\ta\t0\nM1\tm\nO1\ta\t1\nM2\tn\nO2\tb\t0\n//\nM3\tp\nO3\tc\t0\n//\n"
      "O4\td\t0\nM4\tq\nO4\td\t1\n",
      "t", options, &skipped);
  ASSERT_EQ(h.units().size(), 1u);
  EXPECT_EQ(h.units()[0].motion.type, "q");
  EXPECT_EQ(skipped.size(), 4u);
  // Line syntax errors still throw.
  EXPECT_THROW(read_foon_string("O1\ta\t2\n", "t", options), ParseError);
}

// ---- robustness ------------------------------------------------------------------

/// Either a graph that writes and reads back unchanged, or a ParseError.
void expect_graph_or_parse_error(const std::string& text, const ReadOptions& options = {}) {
  std::optional<FoonGraph> graph;
  try {
    graph = read_foon_string(text, "fuzz", options);
  } catch (const ParseError&) {
    return;
  }
  const std::string written = write_foon_string(*graph);
  ASSERT_EQ(read_foon_string(written), *graph) << "input:\n" << text << "\nwritten:\n" << written;
  ASSERT_EQ(write_foon_string(read_foon_string(written)), written);
}

/// The line-normalizing reading of `text`: what the strict reader reads it reads
/// the same, without warnings; each warning names a line of the text.
void expect_lenient_reading_consistent(const std::string& text) {
  std::optional<FoonGraph> strict;
  try {
    strict = read_foon_string(text, "fuzz");
  } catch (const ParseError&) {
  }
  ReadReport report;
  std::optional<FoonGraph> lenient;
  try {
    lenient = read_foon_string(text, "fuzz", lenient_read_options(), report);
  } catch (const ParseError& e) {
    ASSERT_FALSE(strict) << "the lenient reading rejects what the strict one reads: " << e.what();
    return;
  }
  const std::size_t lines =
      static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  for (const auto* list : {&report.normalized, &report.units_left_out})
    for (const ParseError& e : *list) ASSERT_LE(e.line(), lines + 1) << e.what();
  ASSERT_EQ(report.unit_lines.size(), lenient->units().size());
  if (strict) {
    ASSERT_EQ(*lenient, *strict) << text;
    ASSERT_TRUE(report.normalized.empty()) << report.normalized.front().what();
    ASSERT_TRUE(report.units_left_out.empty()) << report.units_left_out.front().what();
  }
  expect_graph_or_parse_error(text, lenient_read_options());
}

void expect_object_list_or_parse_error(const std::string& text) {
  try {
    read_object_list_string(text, "fuzz");
  } catch (const ParseError&) {
  }
}

TEST(FoonReaderFuzz, RandomBytes) {
  std::mt19937 rng(20240611);
  const std::string alphabet = "OSM/#!01\t\r\n []{},:abc<>-";
  for (int i = 0; i < 3000; ++i) {
    std::uniform_int_distribution<int> length(0, i % 10 == 0 ? 4000 : 200);
    std::string text(static_cast<std::size_t>(length(rng)), '\0');
    const bool biased = i % 2 == 0;
    for (char& c : text)
      c = biased ? alphabet[rng() % alphabet.size()] : static_cast<char>(rng() % 256);
    expect_graph_or_parse_error(text);
    expect_graph_or_parse_error(text, ReadOptions{true});
    expect_lenient_reading_consistent(text);
    expect_object_list_or_parse_error(text);
  }
}

TEST(FoonReaderFuzz, MutatedDatasetLikeText) {
  const std::vector<std::string> seeds = {test::read_text(data_path("format_variants.txt")),
                                          test::read_text(data_path("cocktail.txt")),
                                          test::read_text(data_path("invalid_units.txt"))};
  const std::vector<std::string> inserts = {"\t",
                                            "\r",
                                            "\n",
                                            "\r\n",
                                            "[",
                                            "]",
                                            "{",
                                            "}",
                                            ",",
                                            "!",
                                            "//",
                                            "O",
                                            "S",
                                            "M",
                                            "#",
                                            " ",
                                            std::string(1, '\0'),
                                            "\xff",
                                            "\xc3",
                                            "\xe2\x82",
                                            "0",
                                            "1",
                                            "9",
                                            "\t!",
                                            "\t8"};
  std::mt19937 rng(7);
  int parsed = 0;
  for (int i = 0; i < 4000; ++i) {
    std::string text = seeds[rng() % seeds.size()];
    const int mutations = 1 + static_cast<int>(rng() % 4);
    for (int m = 0; m < mutations && !text.empty(); ++m) {
      const std::size_t pos = rng() % text.size();
      switch (rng() % 6) {
        case 0:
          text[pos] = static_cast<char>(rng() % 256);
          break;
        case 1:
          text.insert(pos, inserts[rng() % inserts.size()]);
          break;
        case 2:
          text.erase(pos, 1 + rng() % 20);
          break;
        case 3: {  // duplicate a line
          const std::size_t start = text.rfind('\n', pos);
          const std::size_t s = start == std::string::npos ? 0 : start + 1;
          const std::size_t e = text.find('\n', pos);
          text.insert(s, text.substr(s, (e == std::string::npos ? text.size() : e + 1) - s));
          break;
        }
        case 4:
          text.resize(pos);
          break;  // truncate
        default:
          text.insert(pos, std::string(1 + rng() % 3000, inserts[rng() % inserts.size()][0]));
      }
    }
    try {
      read_foon_string(text, "fuzz");
      ++parsed;
    } catch (const ParseError&) {
    }
    expect_graph_or_parse_error(text);
    expect_graph_or_parse_error(text, ReadOptions{true});
    expect_lenient_reading_consistent(text);
    expect_object_list_or_parse_error(text);
  }
  EXPECT_GT(parsed, 100);  // the mutations do not only produce garbage
}

TEST(FoonReaderFuzz, HugeLines) {
  const std::string type(8'000'000, 'a');
  const FoonGraph g = read_foon_string("O1\t" + type + "\t0\nM1\tm\nO2\tb\t0\n");
  EXPECT_EQ(g.object(0).type.size(), type.size());
  EXPECT_THROW(read_foon_string(std::string(8'000'000, '\xff')), ParseError);
  EXPECT_THROW(read_foon_string("O" + std::string(8'000'000, '7')), ParseError);
  EXPECT_THROW(read_foon_string("O1\ta\t0\nS1\tin\t[" + std::string(8'000'000, 'x')), ParseError);
  const FoonGraph many = read_foon_string(std::string(2'000'000, '\n'));
  EXPECT_TRUE(many.units().empty());
}

// ---- object lists ---------------------------------------------------------------

TEST(ObjectList, ReadsKitchenFile) {
  const auto kitchen = read_object_list_file(data_path("kitchen.txt"));
  ASSERT_EQ(kitchen.size(), 7u);
  EXPECT_EQ(kitchen[0].type, "ice");
  EXPECT_EQ(kitchen[0].states.at(0).relative_object, std::optional<std::string>("freezer"));
  EXPECT_EQ(kitchen[6].type, "spoon");
  EXPECT_EQ(kitchen[6].states.size(), 1u);
}

TEST(ObjectList, Errors) {
  EXPECT_EQ(read_object_list_string("").size(), 0u);
  try {
    read_object_list_string("O1\tbowl\t0\nM1\tpour\n", "k.txt");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "k.txt:2:1: expected 'O', 'S' or '//' but found 'M' (an object list has no motion lines)");
  }
  try {
    read_object_list_string("O1\tbowl\t0\n//\nS1\tempty\n", "k.txt");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              "k.txt:3:1: expected an 'O' line before 'S' (states follow their object)");
  }
  EXPECT_THROW(read_object_list_string("O1\tbowl\t5\n"), ParseError);
  EXPECT_THROW(read_object_list_string("Z\n"), ParseError);
}

// ---- the public dataset (FOON_DATASET_DIR) -----------------------------------------

TEST(FoonDataset, EveryFileLoads) {
  const auto dir = test::dataset_dir();
  if (!dir) GTEST_SKIP() << "FOON_DATASET_DIR not set";
  ASSERT_TRUE(std::filesystem::is_directory(*dir)) << "FOON_DATASET_DIR=" << dir->string();
  const auto files = test::dataset_files(*dir);
  ASSERT_FALSE(files.empty()) << "no *.txt in " << dir->string();
  std::size_t units = 0;
  std::vector<ParseError> skipped;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    std::vector<ParseError> skipped_here;
    FoonGraph g;
    ASSERT_NO_THROW(g = test::read_dataset_file(file, &skipped_here));
    EXPECT_FALSE(g.units().empty());
    units += g.units().size();
    // The strict reader fails exactly on the first unit the lenient one skipped.
    if (skipped_here.empty()) {
      EXPECT_EQ(read_foon_file(file), g);
    } else {
      try {
        read_foon_file(file);
        ADD_FAILURE() << "strict reading should fail";
      } catch (const ParseError& e) {
        EXPECT_EQ(std::string(e.what()), skipped_here[0].what());
      }
    }
    skipped.insert(skipped.end(), skipped_here.begin(), skipped_here.end());
  }
  // The malformed units of the dataset, each left out and reported.
  for (const auto& e : skipped) std::cout << "[ dataset  ] skipped unit: " << e.what() << "\n";
  EXPECT_LE(skipped.size(), 2u);
  std::cout << "[ dataset  ] " << files.size() << " files, " << units << " units\n";
}

}  // namespace
}  // namespace foon
