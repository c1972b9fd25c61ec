// Tests of the grounder (and of the parser and plan validator where they see
// the same input) on inputs of a size the input alone sets: many precondition
// atoms, many variables in a `not exists` or in the parameters, deep type
// hierarchies, many atoms over many objects. Each input is generated here.
// What is checked is the result (and that there is one: no stack overflow,
// no memory running out under a generous address-space limit, no quadratic
// loop that would not end within the test's time), never a duration.
#include "foon/pddl/grounder.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <string>
#include <vector>

#include "foon/error.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/pddl/plan_validator.hpp"
#include "limited_child.hpp"

namespace {

using namespace foon::pddl;

Atom atom(std::string predicate, std::vector<std::string> args = {}) {
  return Atom{std::move(predicate), std::move(args)};
}

struct Task {
  Domain domain;
  Problem problem;
};

/// One object `thing`, predicates (s0 ?x) ... (s<n-1> ?x) and (done ?x), one
/// parameterless action `stir` needing every (s<k> thing) and replacing them
/// by (done thing): the shape of a FOON operator with n input states.
Task many_states(std::size_t n) {
  Task t;
  t.domain.name = "many-states";
  t.domain.constants.push_back({"thing", ""});
  Action stir;
  stir.name = "stir";
  std::vector<Condition> pre;
  for (std::size_t k = 0; k < n; ++k) {
    const std::string p = "s" + std::to_string(k);
    t.domain.predicates.push_back({p, {{"?x", ""}}, ""});
    pre.push_back(Condition::make_atom(atom(p, {"thing"})));
    stir.del.push_back(atom(p, {"thing"}));
    t.problem.init.push_back(atom(p, {"thing"}));
  }
  t.domain.predicates.push_back({"done", {{"?x", ""}}, ""});
  stir.precondition = Condition::make_and(std::move(pre));
  stir.add.push_back(atom("done", {"thing"}));
  t.domain.actions.push_back(std::move(stir));
  t.problem.name = "many-states-problem";
  t.problem.domain_name = t.domain.name;
  t.problem.goal = Condition::make_atom(atom("done", {"thing"}));
  return t;
}

// 30,000 precondition atoms overflowed the stack of the recursive join (one
// frame per atom); the join is a loop now.
TEST(GrounderScale, FiftyThousandPreconditionAtomsOfOneAction) {
  const Task t = many_states(50'000);
  const GroundTask g = ground(t.domain, t.problem);
  ASSERT_EQ(g.actions.size(), 1u);
  EXPECT_EQ(g.actions[0].pre.size(), 50'000u);
  EXPECT_EQ(g.actions[0].del.size(), 50'000u);
  EXPECT_EQ(g.actions[0].add.size(), 1u);
  EXPECT_TRUE(g.solvable);
}

/// A chain: action step<i> needs (at<i> p<i> p0) and makes (at<i+1> p<i+1> p0):
/// a predicate and an object per step, as in a FOON chain of units.
Task chain(std::size_t steps) {
  Task t;
  Domain& d = t.domain;
  Problem& p = t.problem;
  d.name = "chain";
  p.name = "chain-problem";
  p.domain_name = d.name;
  auto at = [](std::size_t i) {
    return atom("at" + std::to_string(i), {"p" + std::to_string(i), "p0"});
  };
  for (std::size_t i = 0; i <= steps; ++i) {
    d.constants.push_back({"p" + std::to_string(i), ""});
    d.predicates.push_back({"at" + std::to_string(i), {{"?x", ""}, {"?y", ""}}, ""});
  }
  for (std::size_t i = 0; i < steps; ++i) {
    Action a;
    a.name = "step" + std::to_string(i);
    a.precondition = Condition::make_atom(at(i));
    a.del.push_back(at(i));
    a.add.push_back(at(i + 1));
    d.actions.push_back(std::move(a));
  }
  p.init.push_back(at(0));
  p.goal = Condition::make_atom(at(steps));
  return t;
}

// The fact index had a list per (predicate, argument position, object):
// quadratic in a chain, 2.4 GB for a FOON of 10,000 units (here 5,000 steps
// needed 1.2 GB). Now sparse: the chain grounds within 512 MB more address
// space (room for sanitizer builds).
// The exploration has one layer per step, each costing what is new in it
// (before, every layer visited every action and every predicate).
TEST(GrounderScale, LongChainGroundsInLittleMemory) {
  constexpr std::size_t kSteps = 5'000;
  constexpr rlim_t kMemoryBudget = rlim_t{512} << 20;
  const Task t = chain(kSteps);
  foon::test::ChildLimits limits;
  limits.memory_budget_bytes = kMemoryBudget;
  const int code = foon::test::exit_code_in_limited_child(limits, [&] {
    const GroundTask g = ground(t.domain, t.problem);
    return g.actions.size() == kSteps && g.atoms.size() == kSteps + 1 &&
           g.statistics.relaxed_layers == kSteps + 1 && g.solvable;
  });
  EXPECT_EQ(code, 0)
      << "1: wrong task, 2: out of memory (or another exception), 3: setrlimit failed";
}

/// Type `one` with the one object `o`, predicate (done), goal (done), and
/// `action` (to which the caller adds what it tests) making (done).
Task one_object_task(const std::string& name, Action action) {
  Task t;
  t.domain.name = name;
  t.domain.types.push_back({"one", ""});
  t.domain.constants.push_back({"o", "one"});
  t.domain.predicates.push_back({"done", {}, ""});
  action.add.push_back(atom("done"));
  t.domain.actions.push_back(std::move(action));
  t.problem.name = name + "-problem";
  t.problem.domain_name = name;
  t.problem.goal = Condition::make_atom(atom("done"));
  return t;
}

// `not exists` over many variables became a recursion one level per variable.
TEST(GrounderScale, NotExistsOverManyVariables) {
  constexpr std::size_t kVariables = 200'000;
  Action a;
  a.name = "check";
  std::vector<TypedName> vars;
  for (std::size_t i = 0; i < kVariables; ++i) vars.push_back({"?v" + std::to_string(i), "one"});
  a.precondition = Condition::make_not(
      Condition::make_exists(std::move(vars), Condition::make_atom(atom("q", {"?v0"}))));
  a.del.push_back(atom("q", {"o"}));
  Task t = one_object_task("forall", std::move(a));
  t.domain.predicates.push_back({"q", {{"?x", ""}}, ""});
  const GroundTask g = ground(t.domain, t.problem);
  ASSERT_EQ(g.actions.size(), 1u);
  EXPECT_TRUE(g.solvable);
}

// Parameters bound by no precondition atom are enumerated; that was a
// recursion one level per parameter.
TEST(GrounderScale, ManyParametersBoundByNoPrecondition) {
  constexpr std::size_t kParameters = 200'000;
  Action a;
  a.name = "wide";
  for (std::size_t i = 0; i < kParameters; ++i)
    a.parameters.push_back({"?v" + std::to_string(i), "one"});
  const Task t = one_object_task("params", std::move(a));
  const GroundTask g = ground(t.domain, t.problem);
  ASSERT_EQ(g.actions.size(), 1u);
  EXPECT_EQ(g.actions[0].args.size(), kParameters);
}

// Join plans are quadratic in the atoms of a disjunct with variables: past
// GrounderOptions::max_join_atoms a clear error, not hours of planning.
TEST(GrounderScale, TooManyAtomsWithVariablesIsAClearError) {
  Domain d;
  d.name = "wide-join";
  d.predicates.push_back({"p", {{"?x", ""}, {"?i", ""}}, ""});
  d.predicates.push_back({"done", {{"?x", ""}}, ""});
  Action a;
  a.name = "gather";
  a.parameters.push_back({"?x", ""});
  std::vector<Condition> pre;
  GrounderOptions options;
  for (std::size_t k = 0; k <= options.max_join_atoms; ++k) {
    d.constants.push_back({"i" + std::to_string(k), ""});
    pre.push_back(Condition::make_atom(atom("p", {"?x", "i" + std::to_string(k)})));
  }
  a.precondition = Condition::make_and(std::move(pre));
  a.add.push_back(atom("done", {"?x"}));
  d.actions.push_back(std::move(a));
  Problem p;
  p.name = "wide-join-problem";
  p.domain_name = d.name;
  p.goal = Condition::make_atom(atom("done", {"i0"}));
  try {
    ground(d, p, options);
    FAIL() << "expected a GroundingLimitExceeded";
  } catch (const GroundingLimitExceeded& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("action 'gather'"), std::string::npos) << what;
    EXPECT_NE(what.find("GrounderOptions::max_join_atoms"), std::string::npos) << what;
  }
  // Within the limit it grounds.
  options.max_join_atoms += 1;
  EXPECT_NO_THROW(ground(d, p, options));
}

// Past the size limits that bound the grounder's memory: an error naming the
// limit (a task too large), not an exhausted memory.
TEST(GrounderScale, SizeLimitsAreClearErrors) {
  const Task t = many_states(100);  // 101 atoms; one action with 100 + 100 + 1 atoms
  struct Case {
    const char* limit;
    GrounderOptions options;
  };
  GrounderOptions atoms;
  atoms.max_ground_atoms = 100;
  GrounderOptions literals;
  literals.max_ground_literals = 200;
  for (const Case& c : {Case{"GrounderOptions::max_ground_atoms", atoms},
                        Case{"GrounderOptions::max_ground_literals", literals}}) {
    try {
      ground(t.domain, t.problem, c.options);
      ADD_FAILURE() << "expected a GroundingLimitExceeded naming " << c.limit;
    } catch (const GroundingLimitExceeded& e) {
      EXPECT_NE(std::string(e.what()).find(c.limit), std::string::npos) << e.what();
    }
  }
  atoms.max_ground_atoms = 101;
  literals.max_ground_literals = 201;
  EXPECT_NO_THROW(ground(t.domain, t.problem, atoms));
  EXPECT_NO_THROW(ground(t.domain, t.problem, literals));
}

// A condition built in code is held to the parser's nesting limit.
TEST(GrounderScale, ConditionNestedDeeperThanTheParserAllowsIsAClearError) {
  Domain d;
  d.name = "deep";
  d.predicates.push_back({"p", {}, ""});
  d.predicates.push_back({"done", {}, ""});
  Action a;
  a.name = "deep";
  Condition c = Condition::make_atom(atom("p"));
  for (std::size_t i = 0; i < 2 * kMaxNesting; ++i) c = Condition::make_not(std::move(c));
  a.precondition = std::move(c);
  a.add.push_back(atom("done"));
  a.del.push_back(atom("p"));
  d.actions.push_back(std::move(a));
  Problem p;
  p.name = "deep-problem";
  p.domain_name = d.name;
  p.init.push_back(atom("p"));
  p.goal = Condition::make_atom(atom("done"));
  try {
    ground(d, p);
    FAIL() << "expected a GroundingLimitExceeded";
  } catch (const GroundingLimitExceeded& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("action 'deep'"), std::string::npos) << what;
    EXPECT_NE(what.find("kMaxNesting"), std::string::npos) << what;
  }
}

// ---- deep type hierarchies --------------------------------------------------------

/// Types t1 - object, t2 - t1, ..., t<depth> - t<depth-1> (declared bottom
/// up when `bottom_up`), an object o<k> of type t<k> every `every` levels;
/// action `mark` with a parameter of type t1 (every object) makes (marked ?x).
std::string type_chain_domain(std::size_t depth, bool bottom_up) {
  std::string out = "(define (domain chain)\n (:requirements :strips :typing)\n (:types\n";
  for (std::size_t i = 0; i < depth; ++i) {
    const std::size_t k = bottom_up ? depth - i : i + 1;
    out += "  t" + std::to_string(k) + " - " +
           (k == 1 ? std::string("object") : "t" + std::to_string(k - 1)) + "\n";
  }
  out += " )\n (:predicates (marked ?x))\n";
  out +=
      " (:action mark :parameters (?x - t1) :precondition (not (marked ?x)) :effect (marked "
      "?x)))\n";
  return out;
}

std::string type_chain_problem(std::size_t depth, std::size_t every) {
  std::string out = "(define (problem chain-problem) (:domain chain)\n (:objects\n";
  for (std::size_t k = every; k <= depth; k += every) {
    out += "  o" + std::to_string(k) + " - t" + std::to_string(k) + "\n";
  }
  out += " )\n (:init)\n (:goal (marked o" + std::to_string(depth) + ")))\n";
  return out;
}

// 100,000 levels took over two minutes: the parser's and the grounder's
// cycle checks walked to the root from every type, the grounder listed every
// object under every ancestor type (and kept a types x objects table), the
// validator walked up from every object for every type. Now depth-first
// numberings of the type tree: linear. 300,000 levels, declared bottom up (the
// worst order for a walk) and top down, within a CPU bound that the quadratic
// version exceeds many times over (it needs about 20 minutes).
TEST(GrounderScale, DeepTypeHierarchy) {
  constexpr std::size_t kDepth = 300'000;
  constexpr std::size_t kEvery = 1'000;
  constexpr rlim_t kCpuSeconds = 300;
  for (const bool bottom_up : {true, false}) {
    SCOPED_TRACE(bottom_up ? "declared bottom up" : "declared top down");
    const std::string domain_text = type_chain_domain(kDepth, bottom_up);
    const std::string problem_text = type_chain_problem(kDepth, kEvery);
    foon::test::ChildLimits limits;
    limits.cpu_seconds = kCpuSeconds;
    const std::vector<PlanStep> valid = {PlanStep{"mark", {"o" + std::to_string(kDepth)}}};
    const std::vector<PlanStep> unknown = {PlanStep{"mark", {"nothing"}}};
    const int code = foon::test::exit_code_in_limited_child(limits, [&] {
      const Domain d = parse_domain(domain_text, "domain.pddl");
      const Problem p = parse_problem(problem_text, d, "problem.pddl");
      const GroundTask g = ground(d, p);
      if (g.actions.size() != kDepth / kEvery || !g.solvable) return false;
      // The validator sees the same hierarchy: o<depth> (at the bottom) is a t1.
      return validate_plan(d, p, valid).valid &&
             validate_plan(d, p, unknown).failure == PlanFailure::UnknownObject;
    });
    EXPECT_EQ(code, 0) << "1: wrong result, 2: an exception, " << 128 + SIGXCPU
                       << ": out of CPU time";
  }
}

TEST(GrounderScale, TypeCycleIsStillFound) {
  Domain d;
  d.name = "cycle";
  d.types = {{"a", "b"}, {"b", "c"}, {"c", "a"}, {"d", ""}};
  d.predicates.push_back({"p", {}, ""});
  Problem p;
  p.name = "cycle-problem";
  p.domain_name = d.name;
  p.goal = Condition::make_atom(atom("p"));
  try {
    ground(d, p);
    FAIL() << "expected an InputError";
  } catch (const foon::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("type 'a' is its own ancestor"), std::string::npos)
        << e.what();
  }
}

}  // namespace
