// Tuning files: overrides applied, every problem named by file and line.
#include "foon/skills/tuning_file.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace foon::skills {
namespace {

/// The error parse_tuning_yaml throws for `text` (fails the test when it throws none).
TuningFileError error_of(const std::string& text) {
  try {
    parse_tuning_yaml(text, "my.yaml");
  } catch (const TuningFileError& e) {
    return e;
  }
  ADD_FAILURE() << "no TuningFileError for: " << text;
  return TuningFileError("", 0, "");
}

const TuningParameter& first_parameter() { return skill_tuning_parameters().front(); }

TEST(TuningFile, AnEmptyFileKeepsTheDefaults) {
  const SkillTuning tuning = parse_tuning_yaml("", "empty.yaml");
  for (const TuningParameter& p : skill_tuning_parameters())
    EXPECT_EQ(tuning.*(p.field), p.default_value) << p.name;
  const SkillTuning commented = parse_tuning_yaml("# nothing changed\n", "comment.yaml");
  for (const TuningParameter& p : skill_tuning_parameters())
    EXPECT_EQ(commented.*(p.field), p.default_value);
}

TEST(TuningFile, AValueInBoundsOverridesItsParameterOnly) {
  const TuningParameter& p = first_parameter();
  const double value = p.min + 0.5 * (p.max - p.min);
  const SkillTuning tuning =
      parse_tuning_yaml(p.name + ": " + tuning_number_text(value) + "\n", "t.yaml");
  EXPECT_EQ(tuning.*(p.field), value);
  for (const TuningParameter& other : skill_tuning_parameters()) {
    if (other.name != p.name) {
      EXPECT_EQ(tuning.*(other.field), other.default_value) << other.name;
    }
  }
}

TEST(TuningFile, TheBoundsAreInclusive) {
  const TuningParameter& p = first_parameter();
  EXPECT_EQ(parse_tuning_yaml(p.name + ": " + tuning_number_text(p.min), "t.yaml").*(p.field),
            p.min);
  EXPECT_EQ(parse_tuning_yaml(p.name + ": " + tuning_number_text(p.max), "t.yaml").*(p.field),
            p.max);
}

TEST(TuningFile, AnUnknownKeyIsNamedWithItsLine) {
  const TuningFileError e =
      error_of("# tuning\n" + first_parameter().name + ": " +
               tuning_number_text(first_parameter().default_value) + "\nno_such_knob_m: 1\n");
  EXPECT_EQ(e.file(), "my.yaml");
  EXPECT_EQ(e.line(), 3u);
  EXPECT_NE(e.message().find("unknown tuning parameter 'no_such_knob_m'"), std::string::npos)
      << e.what();
  EXPECT_EQ(std::string(e.what()).rfind("my.yaml:3: ", 0), 0u) << e.what();
}

TEST(TuningFile, AValueOutOfBoundsIsNamedWithItsLineAndBounds) {
  const TuningParameter& p = first_parameter();
  const TuningFileError e =
      error_of("\n\n" + p.name + ": " + tuning_number_text(p.max + 1.0) + "\n");
  EXPECT_EQ(e.line(), 3u);
  EXPECT_NE(e.message().find("out of its bounds [" + tuning_number_text(p.min) + ", " +
                             tuning_number_text(p.max) + "]"),
            std::string::npos)
      << e.what();
  const TuningFileError below = error_of(p.name + ": " + tuning_number_text(p.min - 1.0));
  EXPECT_EQ(below.line(), 1u);
}

TEST(TuningFile, AValueThatIsNotANumberIsRefused) {
  const std::string name = first_parameter().name;
  EXPECT_NE(error_of(name + ": high\n").message().find("is not a number"), std::string::npos);
  EXPECT_NE(error_of(name + ": 0.1m\n").message().find("is not a number"), std::string::npos);
  EXPECT_NE(error_of(name + ": .nan\n").message().find("is not a number"), std::string::npos);
  EXPECT_NE(error_of(name + ": [1, 2]\n").message().find("must be a number"), std::string::npos);
  EXPECT_EQ(error_of("x: 1\n" + name + ":\n").line(), 1u);  // the first problem is reported
}

TEST(TuningFile, AKeyGivenTwiceIsRefused) {
  const TuningParameter& p = first_parameter();
  const std::string line = p.name + ": " + tuning_number_text(p.default_value) + "\n";
  const TuningFileError e = error_of(line + line);
  EXPECT_EQ(e.line(), 2u);
  EXPECT_NE(e.message().find("given twice"), std::string::npos) << e.what();
}

TEST(TuningFile, TextThatIsNotAMapOrNotYamlIsRefusedWithALine) {
  EXPECT_NE(error_of("- 1\n- 2\n").message().find("a map"), std::string::npos);
  const TuningFileError e = error_of("a: 1\nb: [1, 2\n");
  EXPECT_GE(e.line(), 2u) << e.what();
  EXPECT_NE(e.message().find("not YAML"), std::string::npos) << e.what();
}

TEST(TuningFile, AFileThatCannotBeReadIsAnErrorWithLineZero) {
  try {
    load_tuning_file("/nonexistent/tuning.yaml");
    FAIL() << "no error";
  } catch (const TuningFileError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/tuning.yaml");
    EXPECT_EQ(e.line(), 0u);
  }
}

TEST(TuningFile, ThePrintedTableListsEveryParameterAndReadsBackAsATuningFile) {
  const TuningParameter& p = first_parameter();
  SkillTuning changed;
  changed.*(p.field) = p.max;
  std::ostringstream out;
  print_tuning(out, changed);
  const std::string text = out.str();
  for (const TuningParameter& q : skill_tuning_parameters()) {
    EXPECT_NE(text.find("\n" + q.name + ": "), std::string::npos) << q.name;
    EXPECT_NE(text.find(q.help), std::string::npos) << q.name;
  }
  EXPECT_NE(text.find("# " + p.unit + "; default " + tuning_number_text(p.default_value)),
            std::string::npos);
  const SkillTuning again = parse_tuning_yaml(text, "printed.yaml");
  for (const TuningParameter& q : skill_tuning_parameters())
    EXPECT_EQ(again.*(q.field), changed.*(q.field)) << q.name;
}

TEST(TuningFile, NumbersArePrintedShortAndExact) {
  EXPECT_EQ(tuning_number_text(0.05), "0.05");
  EXPECT_EQ(tuning_number_text(1.0), "1");
  EXPECT_EQ(tuning_number_text(-0.8), "-0.8");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(tuning_number_text(third)), third);
}

}  // namespace
}  // namespace foon::skills
