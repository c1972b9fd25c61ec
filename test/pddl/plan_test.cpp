// Tests of sas_plan parsing and PlanStep.
#include "foon/pddl/plan.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "foon/error.hpp"

namespace {

using foon::pddl::parse_sas_plan;
using foon::pddl::Plan;
using foon::pddl::PlanStep;

TEST(SasPlan, ParsesFastDownwardOutput) {
  const Plan plan = parse_sas_plan("(move a b)\n(move b c)\n; cost = 2 (unit cost)\n");
  EXPECT_EQ(plan.steps, (std::vector<PlanStep>{{"move", {"a", "b"}}, {"move", {"b", "c"}}}));
  ASSERT_TRUE(plan.cost.has_value());
  EXPECT_DOUBLE_EQ(*plan.cost, 2.0);
}

TEST(SasPlan, LowerCasesNamesAndSkipsCommentsAndBlankLines) {
  const Plan plan = parse_sas_plan(
      "; a comment\n"
      "\n"
      "  (PICK-UP Egg_1 TABLE)  \r\n"
      "\t(handEmpty)\n"
      "(  spaced   out  )  ; trailing comment\n"
      ";cost=5 (general cost)");
  EXPECT_EQ(plan.steps,
            (std::vector<PlanStep>{
                {"pick-up", {"egg_1", "table"}}, {"handempty", {}}, {"spaced", {"out"}}}));
  ASSERT_TRUE(plan.cost.has_value());
  EXPECT_DOUBLE_EQ(*plan.cost, 5.0);
}

TEST(SasPlan, CostIsOptionalAndOtherCommentsAreIgnored) {
  EXPECT_FALSE(parse_sas_plan("(a)\n").cost.has_value());
  EXPECT_FALSE(parse_sas_plan("; costs are high\n; cost = lots\n(a)\n").cost.has_value());
  EXPECT_DOUBLE_EQ(parse_sas_plan("; COST = 12.5 (general cost)\n").cost.value_or(-1), 12.5);
  const Plan empty = parse_sas_plan("");
  EXPECT_TRUE(empty.steps.empty());
  EXPECT_FALSE(empty.cost.has_value());
  EXPECT_DOUBLE_EQ(parse_sas_plan("; cost = 0 (unit cost)\n").cost.value_or(-1), 0.0);
}

struct BadPlan {
  const char* text;
  std::size_t line;
  std::size_t column;
  const char* message_part;
};

TEST(SasPlan, GarbageIsAParseErrorWithLineAndColumn) {
  const std::vector<BadPlan> cases = {
      {"move a b\n", 1, 1, "expected a plan step"}, {"(a)\n  (move a b\n", 2, 12, "missing ')'"},
      {"(move (a) b)\n", 1, 7, "unexpected '('"},   {"(move a b))\n", 1, 11, "unbalanced ')'"},
      {"(a)\n(b)\n()\n", 3, 1, "empty plan step"},  {"(move a b) x\n", 1, 12, "unexpected text"},
      {")\n", 1, 1, "expected a plan step"},        {"(move a ; b)\n", 1, 9, "missing ')'"},
  };
  for (const BadPlan& c : cases) {
    SCOPED_TRACE(c.text);
    try {
      parse_sas_plan(c.text, "plan.txt");
      ADD_FAILURE() << "no exception";
    } catch (const foon::ParseError& e) {
      EXPECT_EQ(e.file(), "plan.txt");
      EXPECT_EQ(e.line(), c.line);
      EXPECT_EQ(e.column(), c.column);
      EXPECT_NE(e.message().find(c.message_part), std::string::npos) << e.message();
      EXPECT_EQ(
          std::string(e.what()).rfind(
              "plan.txt:" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ", 0),
          0u)
          << e.what();
    }
  }
}

TEST(SasPlan, DefaultSourceNameIsSasPlan) {
  try {
    parse_sas_plan("(a)\nnonsense");
    FAIL() << "no exception";
  } catch (const foon::ParseError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("sas_plan:2:1: ", 0), 0u) << e.what();
  }
}

TEST(PlanStepTest, Text) {
  EXPECT_EQ((PlanStep{"move", {"a", "b"}}).text(), "(move a b)");
  EXPECT_EQ((PlanStep{"noop", {}}).text(), "(noop)");
  EXPECT_EQ(parse_sas_plan("(Move A B)").steps.at(0).text(), "(move a b)");
}

}  // namespace
