// Tests of the plan validator: valid plans, deliberately broken plans (one per
// failure kind, from test/data/pddl/validator), the explanation of failed
// conditions (and/or/not/exists/=, type hierarchy), and the plans Fast Downward
// finds for the parser's sample problems.
#include "foon/pddl/plan_validator.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "foon/error.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/planning/fast_downward_planner.hpp"

namespace {

namespace fs = std::filesystem;
using foon::pddl::Atom;
using foon::pddl::Domain;
using foon::pddl::GroundLiteral;
using foon::pddl::PlanFailure;
using foon::pddl::PlanStep;
using foon::pddl::PlanValidation;
using foon::pddl::PlanValidator;
using foon::pddl::Problem;
using foon::pddl::validate_plan;
using foon::pddl::validate_plan_text;

const fs::path kParserData = fs::path(FOON_TEST_DATA_DIR) / "pddl" / "parser";
const fs::path kValidatorData = fs::path(FOON_TEST_DATA_DIR) / "pddl" / "validator";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Task {
  Domain domain;
  Problem problem;
};

Task sample(const std::string& name) {
  Task t;
  t.domain = foon::pddl::parse_domain_file(kParserData / (name + "_domain.pddl"));
  t.problem = foon::pddl::parse_problem_file(kParserData / (name + "_problem.pddl"), t.domain);
  return t;
}

PlanValidation validate_file(const Task& t, const std::string& plan_file) {
  const fs::path path = kValidatorData / plan_file;
  return validate_plan_text(t.domain, t.problem, read_text(path), path.string());
}

PlanStep step(std::string action, std::vector<std::string> args = {}) {
  return PlanStep{std::move(action), std::move(args)};
}

GroundLiteral lit(std::string p, std::vector<std::string> args, bool positive = true) {
  return GroundLiteral{Atom{std::move(p), std::move(args)}, positive};
}

// ---- sample plans ------------------------------------------------------------------

TEST(PlanValidatorSamples, ValidPlansAreAccepted) {
  for (const auto& [name, plan] : std::vector<std::pair<std::string, std::string>>{
           {"blocksworld_typed", "blocksworld_typed_valid.plan"},
           {"logistics", "logistics_valid.plan"},
           {"kitchen", "kitchen_valid.plan"}}) {
    SCOPED_TRACE(plan);
    const PlanValidation r = validate_file(sample(name), plan);
    EXPECT_TRUE(r.valid) << r.message;
    EXPECT_TRUE(static_cast<bool>(r));
    EXPECT_EQ(r.failure, PlanFailure::None);
    EXPECT_TRUE(r.failed_literals.empty());
  }
  const PlanValidation r =
      validate_file(sample("blocksworld_typed"), "blocksworld_typed_valid.plan");
  EXPECT_EQ(r.step, 6u);
  EXPECT_EQ(r.message, "plan valid: 6 steps, goal reached");
  // the final state: the tower and an empty hand
  const std::vector<Atom> expected = {{"clear", {"a"}},   {"handempty", {}},  {"on", {"a", "b"}},
                                      {"on", {"b", "c"}}, {"on", {"c", "d"}}, {"ontable", {"d"}}};
  EXPECT_EQ(r.final_state, expected);
}

TEST(PlanValidatorSamples, SwappedStepsFailAtTheFirstStep) {
  const PlanValidation r =
      validate_file(sample("blocksworld_typed"), "blocksworld_typed_swapped.plan");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failure, PlanFailure::PreconditionFailed);
  EXPECT_EQ(r.step, 0u);
  EXPECT_EQ(r.step_text, "(stack c d)");
  EXPECT_EQ(r.failed_condition, "(holding c)");
  EXPECT_FALSE(r.no_alternative_holds);
  EXPECT_EQ(r.failed_literals, (std::vector<GroundLiteral>{lit("holding", {"c"})}));
  EXPECT_EQ(r.message, "step 1 (stack c d): precondition (holding c) does not hold");
}

TEST(PlanValidatorSamples, MissingStepFailsWhereItIsNeeded) {
  const PlanValidation r =
      validate_file(sample("blocksworld_typed"), "blocksworld_typed_missing_step.plan");
  EXPECT_EQ(r.failure, PlanFailure::PreconditionFailed);
  EXPECT_EQ(r.step, 2u);
  EXPECT_EQ(r.step_text, "(stack b c)");
  EXPECT_EQ(r.failed_literals, (std::vector<GroundLiteral>{lit("holding", {"b"})}));
  EXPECT_EQ(r.message, "step 3 (stack b c): precondition (holding b) does not hold");
  // the state before the failing step
  EXPECT_NE(std::find(r.final_state.begin(), r.final_state.end(), Atom{"on", {"c", "d"}}),
            r.final_state.end());
}

TEST(PlanValidatorSamples, WrongObjectIsUnknownObject) {
  const PlanValidation r =
      validate_file(sample("blocksworld_typed"), "blocksworld_typed_wrong_object.plan");
  EXPECT_EQ(r.failure, PlanFailure::UnknownObject);
  EXPECT_EQ(r.step, 1u);
  EXPECT_EQ(r.step_text, "(stack c e)");
  EXPECT_EQ(r.message, "step 2 (stack c e): unknown object 'e' (argument 2)");
}

TEST(PlanValidatorSamples, WrongTypeIsTypeMismatch) {
  const PlanValidation r = validate_file(sample("logistics"), "logistics_wrong_type.plan");
  EXPECT_EQ(r.failure, PlanFailure::TypeMismatch);
  EXPECT_EQ(r.step, 1u);
  EXPECT_EQ(r.message,
            "step 2 (drive plane house1 airport1 city1): argument 1 'plane' is of type 'airplane', "
            "not 'truck' (parameter ?t)");
}

TEST(PlanValidatorSamples, SubtypesAreAcceptedForTheirAncestors) {
  // load takes ?v - vehicle and ?l - location: an airplane and an airport qualify.
  const Task t = sample("logistics");
  const PlanValidation r = validate_plan(
      t.domain, t.problem, std::vector<PlanStep>{step("load", {"parcel", "plane", "airport1"})});
  EXPECT_EQ(r.failure, PlanFailure::PreconditionFailed)
      << r.message;  // types fine; parcel is elsewhere
  EXPECT_EQ(r.failed_literals, (std::vector<GroundLiteral>{lit("at", {"parcel", "airport1"})}));
  // hub is a constant of the domain and a valid argument
  const PlanValidation r2 = validate_plan(
      t.domain, t.problem, std::vector<PlanStep>{step("fly-from-hub", {"plane", "hub"})});
  EXPECT_EQ(r2.failure, PlanFailure::PreconditionFailed);
  EXPECT_EQ(r2.message,
            "step 1 (fly-from-hub plane hub): precondition (at plane hub) does not hold");
}

TEST(PlanValidatorSamples, GoalNotReached) {
  const PlanValidation r =
      validate_file(sample("blocksworld_typed"), "blocksworld_typed_goal_not_reached.plan");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failure, PlanFailure::GoalNotReached);
  EXPECT_EQ(r.step, 4u);
  EXPECT_TRUE(r.step_text.empty());
  EXPECT_EQ(r.failed_literals, (std::vector<GroundLiteral>{lit("on", {"a", "b"})}));
  EXPECT_EQ(r.message, "goal not reached after 4 steps: (on a b) does not hold");
}

TEST(PlanValidatorSamples, ExistsWithNoWitness) {
  const PlanValidation r = validate_file(sample("kitchen"), "kitchen_unwashed.plan");
  EXPECT_EQ(r.failure, PlanFailure::PreconditionFailed);
  EXPECT_EQ(r.step, 1u);
  EXPECT_TRUE(r.no_alternative_holds);
  EXPECT_EQ(r.failed_condition,
            "(exists (?k - knife) (and (holding ?k) (or (sharp ?k) (clean ?k))))");
  EXPECT_EQ(r.message,
            "step 2 (chop tomato board): precondition (exists (?k - knife) (and (holding ?k) (or "
            "(sharp ?k) (clean ?k)))) does not hold: no objects for ?k make it true");
}

TEST(PlanValidatorSamples, EmptyPlan) {
  const Task t = sample("gripper");
  const PlanValidation r = validate_plan(t.domain, t.problem, std::vector<PlanStep>{});
  EXPECT_EQ(r.failure, PlanFailure::GoalNotReached);
  EXPECT_EQ(r.step, 0u);
  EXPECT_EQ(r.message, "goal not reached after 0 steps: (at ball1 roomb) does not hold");
}

TEST(PlanValidatorSamples, MalformedPlanTextThrows) {
  const Task t = sample("gripper");
  EXPECT_THROW(validate_plan_text(t.domain, t.problem, "(move rooma roomb\n"), foon::ParseError);
}

// ---- conditions in detail ---------------------------------------------------------------

const char* kRoomsDomain = R"pddl(
(define (domain rooms)
  (:requirements :strips :typing :negative-preconditions :equality
                 :disjunctive-preconditions :existential-preconditions)
  (:types thing room - object robot - thing)
  (:predicates (at ?x - thing ?r - room) (open ?r - room) (locked ?r - room) (lit ?r - room))
  (:action go
    :parameters (?b - robot ?from ?to - room)
    :precondition (and (at ?b ?from) (not (= ?from ?to)) (not (locked ?to))
                       (or (open ?to) (lit ?to)))
    :effect (and (at ?b ?to) (not (at ?b ?from))))
  (:action light
    :parameters (?r - room)
    :precondition (exists (?b - robot) (at ?b ?r))
    :effect (lit ?r))
  (:action lock
    :parameters (?r - room)
    :precondition (not (exists (?t - thing) (at ?t ?r)))
    :effect (locked ?r))
  (:action darken
    :parameters (?r - room)
    :precondition (not (and (open ?r) (lit ?r)))
    :effect (not (lit ?r)))
  (:action peek
    :parameters (?r - room)
    :precondition (and (open ?r) (exists (?r - room) (lit ?r)))
    :effect ()))
)pddl";

const char* kRoomsProblem = R"pddl(
(define (problem rooms-1)
  (:domain rooms)
  (:objects r1 - robot box - thing k1 k2 k3 k4 - room)
  (:init (at r1 k1) (at box k3) (open k2) (locked k3))
  (:goal (and (at r1 k2) (or (lit k1) (lit k2)))))
)pddl";

class PlanValidatorRooms : public ::testing::Test {
 protected:
  PlanValidatorRooms()
      : domain_(foon::pddl::parse_domain(kRoomsDomain)),
        problem_(foon::pddl::parse_problem(kRoomsProblem, domain_)),
        validator_(domain_, problem_) {}

  PlanValidation run(const std::vector<PlanStep>& steps) const {
    return validator_.validate(steps);
  }

  Domain domain_;
  Problem problem_;
  PlanValidator validator_;
};

TEST_F(PlanValidatorRooms, ValidPlan) {
  const PlanValidation r = run({step("light", {"k1"}), step("go", {"r1", "k1", "k2"})});
  EXPECT_TRUE(r.valid) << r.message;
}

TEST_F(PlanValidatorRooms, NegatedEquality) {
  const PlanValidation r = run({step("go", {"r1", "k1", "k1"})});
  EXPECT_EQ(r.failure, PlanFailure::PreconditionFailed);
  EXPECT_EQ(r.failed_condition, "(not (= k1 k1))");
  EXPECT_EQ(r.failed_literals, (std::vector<GroundLiteral>{lit("=", {"k1", "k1"}, false)}));
  EXPECT_EQ(r.message, "step 1 (go r1 k1 k1): precondition (not (= k1 k1)) does not hold");
}

TEST_F(PlanValidatorRooms, NegatedAtom) {
  const PlanValidation r = run({step("go", {"r1", "k1", "k3"})});
  EXPECT_EQ(r.failed_literals, (std::vector<GroundLiteral>{lit("locked", {"k3"}, false)}));
  EXPECT_EQ(r.message, "step 1 (go r1 k1 k3): precondition (not (locked k3)) does not hold");
}

TEST_F(PlanValidatorRooms, DisjunctionWithNoAlternative) {
  const PlanValidation r = run({step("go", {"r1", "k1", "k4"})});
  EXPECT_TRUE(r.no_alternative_holds);
  EXPECT_EQ(r.failed_condition, "(or (open k4) (lit k4))");
  EXPECT_EQ(r.failed_literals,
            (std::vector<GroundLiteral>{lit("open", {"k4"}), lit("lit", {"k4"})}));
  EXPECT_EQ(r.message,
            "step 1 (go r1 k1 k4): precondition (or (open k4) (lit k4)) does not hold: no "
            "alternative holds");
}

TEST_F(PlanValidatorRooms, ExistentialWithNoWitness) {
  const PlanValidation r = run({step("light", {"k2"})});
  EXPECT_TRUE(r.no_alternative_holds);
  EXPECT_TRUE(r.failed_literals.empty());
  EXPECT_EQ(r.message,
            "step 1 (light k2): precondition (exists (?b - robot) (at ?b k2)) does not hold: no "
            "objects for ?b make it true");
}

TEST_F(PlanValidatorRooms, NegatedExistentialNamesTheWitness) {
  const PlanValidation r = run({step("lock", {"k3"})});
  EXPECT_FALSE(r.no_alternative_holds);
  EXPECT_EQ(r.failed_literals, (std::vector<GroundLiteral>{lit("at", {"box", "k3"}, false)}));
  // r1 is a robot, a subtype of thing: it is a witness too.
  const PlanValidation r2 = run({step("lock", {"k1"})});
  EXPECT_EQ(r2.message, "step 1 (lock k1): precondition (not (at r1 k1)) does not hold");
  EXPECT_TRUE(run({step("lock", {"k4"})}).failure == PlanFailure::GoalNotReached);
}

TEST_F(PlanValidatorRooms, NegatedConjunctionHasNoAlternative) {
  const PlanValidation r = run({step("light", {"k1"}), step("go", {"r1", "k1", "k2"}),
                                step("light", {"k2"}), step("darken", {"k2"})});
  EXPECT_EQ(r.step, 3u);
  EXPECT_TRUE(r.no_alternative_holds);
  EXPECT_EQ(r.failed_condition, "(not (and (open k2) (lit k2)))");
  EXPECT_EQ(r.failed_literals,
            (std::vector<GroundLiteral>{lit("open", {"k2"}, false), lit("lit", {"k2"}, false)}));
}

TEST_F(PlanValidatorRooms, ShadowedVariableInExists) {
  // (exists (?r - room) (lit ?r)) ignores the parameter ?r
  EXPECT_EQ(run({step("peek", {"k2"})}).failed_condition, "(exists (?r - room) (lit ?r))");
  const PlanValidation r = run({step("light", {"k1"}), step("peek", {"k2"})});
  EXPECT_EQ(r.failure, PlanFailure::GoalNotReached) << r.message;
}

TEST_F(PlanValidatorRooms, GroundingErrors) {
  PlanValidation r = run({step("fly", {"r1"})});
  EXPECT_EQ(r.failure, PlanFailure::UnknownAction);
  EXPECT_EQ(r.message, "step 1 (fly r1): unknown action 'fly'");
  r = run({step("light", {"k1"}), step("go", {"r1", "k2"})});
  EXPECT_EQ(r.failure, PlanFailure::WrongArity);
  EXPECT_EQ(r.step, 1u);
  EXPECT_EQ(r.message, "step 2 (go r1 k2): action 'go' takes 3 arguments, not 2");
  r = run({step("go", {"box", "k3", "k2"})});
  EXPECT_EQ(r.failure, PlanFailure::TypeMismatch);
  EXPECT_EQ(
      r.message,
      "step 1 (go box k3 k2): argument 1 'box' is of type 'thing', not 'robot' (parameter ?b)");
  r = run({step("light", {"r1"})});
  EXPECT_EQ(r.failure, PlanFailure::TypeMismatch);
}

TEST_F(PlanValidatorRooms, GoalDisjunction) {
  const PlanValidation r = run({step("go", {"r1", "k1", "k2"})});
  EXPECT_EQ(r.failure, PlanFailure::GoalNotReached);
  EXPECT_EQ(r.step, 1u);
  EXPECT_TRUE(r.no_alternative_holds);
  EXPECT_EQ(r.failed_literals,
            (std::vector<GroundLiteral>{lit("lit", {"k1"}), lit("lit", {"k2"})}));
  EXPECT_EQ(r.message,
            "goal not reached after 1 step: (or (lit k1) (lit k2)) does not hold: no alternative "
            "holds");
}

TEST_F(PlanValidatorRooms, StepNamesAreCaseInsensitive) {
  EXPECT_TRUE(run({step("LIGHT", {"K1"}), step("Go", {"r1", "k1", "K2"})}).valid);
}

TEST(PlanValidatorNames, FailureNames) {
  EXPECT_EQ(foon::pddl::to_string(PlanFailure::None), "none");
  EXPECT_EQ(foon::pddl::to_string(PlanFailure::UnknownAction), "unknown-action");
  EXPECT_EQ(foon::pddl::to_string(PlanFailure::WrongArity), "wrong-arity");
  EXPECT_EQ(foon::pddl::to_string(PlanFailure::UnknownObject), "unknown-object");
  EXPECT_EQ(foon::pddl::to_string(PlanFailure::TypeMismatch), "type-mismatch");
  EXPECT_EQ(foon::pddl::to_string(PlanFailure::PreconditionFailed), "precondition-failed");
  EXPECT_EQ(foon::pddl::to_string(PlanFailure::GoalNotReached), "goal-not-reached");
  EXPECT_EQ(lit("p", {"a"}, false).text(), "(not (p a))");
  EXPECT_EQ(lit("=", {"a", "b"}).text(), "(= a b)");
}

// ---- Fast Downward's plans ---------------------------------------------------------------

struct Sample {
  const char* name;
  const char* search;
};
const Sample kSamples[] = {
    {"blocksworld_typed", "astar(lmcut())"}, {"blocksworld_untyped", "astar(lmcut())"},
    {"gripper", "astar(lmcut())"},           {"logistics", "astar(lmcut())"},
    {"kitchen", "astar(blind())"},
};

fs::path scratch_dir(const std::string& name) {
  const char* env = std::getenv("FOON_TEST_TMP");
  const fs::path base = env && *env ? fs::path(env) : fs::temp_directory_path();
  const fs::path dir = base / ("plan_validator_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(PlanValidatorFastDownward, PlansOfTheSampleProblemsValidate) {
  using Backend = foon::FastDownwardOptions::Backend;
  for (const Backend backend : {Backend::Sas, Backend::Pddl})
    for (const Sample& s : kSamples) {
      SCOPED_TRACE(std::string(s.name) + " (" + std::string(foon::to_string(backend)) +
                   " backend)");
      const Task t = sample(s.name);
      foon::FastDownwardOptions options;
      options.backend = backend;
      options.validate_plans = false;  // validated here
      options.search = s.search;
      options.timeout_s = 120;
      options.keep_directory = scratch_dir(s.name);
      const foon::PlanResult r = foon::FastDownwardPlanner(options).solve(t.domain, t.problem);
      ASSERT_EQ(r.status, foon::PlanStatus::Solved)
          << foon::to_string(r.status) << ": " << r.message << "\n"
          << r.log;
      ASSERT_FALSE(r.steps.empty());

      const PlanValidation ok = validate_plan(t.domain, t.problem, r.steps);
      EXPECT_TRUE(ok.valid) << ok.message;
      // Fast Downward's own sas_plan file, as text
      const fs::path sas_plan = *options.keep_directory / "sas_plan";
      ASSERT_TRUE(fs::exists(sas_plan));
      const PlanValidation from_text = validate_plan_text(t.domain, t.problem, read_text(sas_plan));
      EXPECT_TRUE(from_text.valid) << from_text.message;

      // Broken: without its last step the goal is not reached (the plans are optimal).
      std::vector<PlanStep> shorter(r.steps.begin(), r.steps.end() - 1);
      const PlanValidation no_last = validate_plan(t.domain, t.problem, shorter);
      EXPECT_EQ(no_last.failure, PlanFailure::GoalNotReached) << no_last.message;
      EXPECT_EQ(no_last.step, shorter.size());
      // Broken: without its first step some step's precondition fails, or the goal.
      std::vector<PlanStep> no_first(r.steps.begin() + 1, r.steps.end());
      EXPECT_FALSE(validate_plan(t.domain, t.problem, no_first).valid);
      fs::remove_all(*options.keep_directory);
    }
}

// ---- long plans (validation time is measured in bench/pddl_backends_bench.cpp) ------------

TEST(PlanValidatorScale, LongPlans) {
  const Task t = sample("blocksworld_typed");
  const PlanValidator v(t.domain, t.problem);
  auto plan_of = [](std::size_t cycles) {
    std::vector<PlanStep> steps;
    for (std::size_t i = 0; i < cycles; ++i) {
      steps.push_back(step("pick-up", {"a"}));
      steps.push_back(step("put-down", {"a"}));
    }
    for (const auto& [a, b] :
         std::vector<std::pair<std::string, std::string>>{{"c", "d"}, {"b", "c"}, {"a", "b"}}) {
      steps.push_back(step("pick-up", {a}));
      steps.push_back(step("stack", {a, b}));
    }
    return steps;
  };
  std::vector<PlanStep> steps = plan_of(40000);
  const PlanValidation r = v.validate(steps);
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.step, steps.size());
  // A failure deep in a long plan is found at its step.
  steps[70000] = step("stack", {"a", "b"});  // a is on the table there, not held
  const PlanValidation bad = v.validate(steps);
  EXPECT_EQ(bad.failure, PlanFailure::PreconditionFailed);
  EXPECT_EQ(bad.step, 70000u) << bad.message;
  EXPECT_EQ(bad.failed_condition, "(holding a)");
}

}  // namespace
