// Tests of the SAS writer: the exact output.sas of small tasks, the operator
// encoding cases (prevail conditions, pre -> post effects, an atom both added
// and deleted, effects that change nothing), unsolvable tasks and misuse.
// That Fast Downward's search reads what it writes is checked in
// test/planning (fast_downward_sas_backend_test.cpp, backend_equivalence_test.cpp).
#include "foon/pddl/sas_writer.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "foon/error.hpp"
#include "foon/pddl/grounder.hpp"
#include "foon/pddl/parser.hpp"

namespace {

using namespace foon::pddl;

GroundAction action(std::string name, std::vector<std::string> args, std::vector<AtomId> pre,
                    std::vector<AtomId> pre_negative, std::vector<AtomId> add,
                    std::vector<AtomId> del) {
  GroundAction a;
  a.name = std::move(name);
  a.args = std::move(args);
  a.pre = std::move(pre);
  a.pre_negative = std::move(pre_negative);
  a.add = std::move(add);
  a.del = std::move(del);
  return a;
}

/// atoms: 0 (at r1), 1 (at r2), 2 (lit r1 r2), 3 (ready)
GroundTask small_task() {
  GroundTask t;
  t.atoms = {{"at", {"r1"}}, {"at", {"r2"}}, {"lit", {"r1", "r2"}}, {"ready", {}}};
  t.init = {0};
  t.goal = {1};
  t.goal_negative = {3};
  return t;
}

std::string header(std::size_t vars) {
  return "begin_version\n3\nend_version\nbegin_metric\n0\nend_metric\n" + std::to_string(vars) +
         "\n";
}

const char* kSmallVariables =
    "begin_variable\nvar0\n-1\n2\nAtom at(r1)\nNegatedAtom at(r1)\nend_variable\n"
    "begin_variable\nvar1\n-1\n2\nAtom at(r2)\nNegatedAtom at(r2)\nend_variable\n"
    "begin_variable\nvar2\n-1\n2\nAtom lit(r1, r2)\nNegatedAtom lit(r1, r2)\nend_variable\n"
    "begin_variable\nvar3\n-1\n2\nAtom ready()\nNegatedAtom ready()\nend_variable\n"
    "0\n"
    "begin_state\n0\n1\n1\n1\nend_state\n"
    "begin_goal\n2\n1 0\n3 1\nend_goal\n";

TEST(SasWriter, WritesTheTranslatorFormat) {
  GroundTask t = small_task();
  t.actions.push_back(action("move", {"r1", "r2"}, {0}, {}, {1}, {0}));
  const std::string expected =
      header(4) + kSmallVariables +
      "1\n"
      "begin_operator\nmove r1 r2\n0\n2\n0 0 0 1\n0 1 -1 0\n1\nend_operator\n"
      "0\n";
  EXPECT_EQ(write_sas(t), expected);
  std::ostringstream out;
  write_sas(out, t);
  EXPECT_EQ(out.str(), expected);
  EXPECT_EQ(sas_operator_name(t.actions[0]), "move r1 r2");
}

TEST(SasWriter, OperatorEncodings) {
  struct Case {
    const char* what;
    GroundAction action;
    const char* body;  ///< prevail and effect lines
  };
  const Case cases[] = {
      {"negative precondition made true: 1 -> 0", action("a", {}, {}, {2}, {2}, {}),
       "0\n1\n0 2 1 0\n"},
      {"positive precondition not changed: prevail", action("b", {}, {1}, {}, {2}, {}),
       "1\n1 0\n1\n0 2 -1 0\n"},
      {"adding a precondition atom changes nothing: prevail", action("c", {}, {1}, {}, {1, 2}, {}),
       "1\n1 0\n1\n0 2 -1 0\n"},
      {"deleting an atom required false changes nothing: prevail",
       action("d", {}, {}, {0}, {1}, {0}), "1\n0 1\n1\n0 1 -1 0\n"},
      {"added and deleted: added (delete-then-add)", action("e", {}, {}, {}, {2}, {2}),
       "0\n1\n0 2 -1 0\n"},
      {"deleted precondition: 0 -> 1", action("f", {"r1"}, {0, 3}, {}, {}, {0}),
       "1\n3 0\n1\n0 0 0 1\n"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    GroundTask t = small_task();
    t.actions.push_back(c.action);
    const std::string expected = header(4) + kSmallVariables + "1\nbegin_operator\n" +
                                 sas_operator_name(c.action) + "\n" + c.body +
                                 "1\nend_operator\n0\n";
    EXPECT_EQ(write_sas(t), expected);
  }
}

TEST(SasWriter, UnsolvableTaskHasAnUnreachableGoalVariable) {
  GroundTask t = small_task();
  t.solvable = false;
  t.unsolvable_reason = "test";
  const std::string text = write_sas(t);
  EXPECT_NE(text.find(header(5)), std::string::npos) << text;
  EXPECT_NE(
      text.find(
          "begin_variable\nvar4\n-1\n2\nAtom @unreachable-goal()\nNegatedAtom @unreachable-goal()\n"
          "end_variable\n"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("begin_state\n0\n1\n1\n1\n1\nend_state\n"), std::string::npos) << text;
  EXPECT_NE(text.find("begin_goal\n3\n1 0\n3 1\n4 0\nend_goal\n"), std::string::npos) << text;
}

TEST(SasWriter, GroundedSampleHasOneVariablePerAtomAndOneOperatorPerAction) {
  const Domain d =
      parse_domain_file(std::string(FOON_TEST_DATA_DIR) + "/pddl/parser/kitchen_domain.pddl");
  const Problem p =
      parse_problem_file(std::string(FOON_TEST_DATA_DIR) + "/pddl/parser/kitchen_problem.pddl", d);
  const GroundTask g = ground(d, p);
  const std::string text = write_sas(g);
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t pos = text.find(what); pos != std::string::npos;
         pos = text.find(what, pos + 1))
      ++n;
    return n;
  };
  EXPECT_EQ(count("begin_variable\n"), g.atoms.size());
  EXPECT_EQ(count("begin_operator\n"), g.actions.size());
  EXPECT_EQ(count("\nAtom @goal-reached()\n"), 1u);  // the or/exists goal
  EXPECT_NE(text.find("begin_operator\n@reach-goal\n"), std::string::npos);
  EXPECT_EQ(write_sas(g), text);  // deterministic
}

TEST(SasWriter, MisuseThrows) {
  GroundTask t = small_task();
  t.actions.push_back(action("bad", {}, {7}, {}, {1}, {}));
  EXPECT_THROW(write_sas(t), foon::Error);
  GroundTask both = small_task();
  both.actions.push_back(action("both", {}, {1}, {1}, {2}, {}));
  EXPECT_THROW(write_sas(both), foon::Error);
  GroundTask goal = small_task();
  goal.goal_negative = {1};
  EXPECT_THROW(write_sas(goal), foon::Error);
}

}  // namespace
