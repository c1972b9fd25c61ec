// The checks of fuzz/sas_plan_fuzz.cpp, shared with the regression test of the
// inputs the fuzzer found (test/pddl/plan_fuzz_regression_test.cpp).
//
// check_sas_plan_input(text), for any bytes:
// * parse_sas_plan throws nothing but foon::ParseError, naming the source, a
//   line of the text and a column no further than one past that line's end;
// * a parsed plan has steps of lower-case tokens without blanks, parentheses
//   or ';', and a cost (when given) that is a finite number >= 0;
// * the plan written back as sas_plan text (one "(step)" per line, then
//   "; cost = C (general cost)") parses to the same plan;
// * foon::pddl::PlanValidator on a small kitchen task (test/data/pddl/parser/
//   kitchen_*.pddl, held below) returns an outcome that agrees with itself:
//   a valid plan reports every step, an invalid one a failure, the failing
//   step's index and text.
// A failed check throws CheckFailure (the fuzzer lets it escape: a crash).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "check_failure.hpp"
#include "foon/error.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/pddl/plan.hpp"
#include "foon/pddl/plan_validator.hpp"

namespace foon::fuzz {

/// How far a sas_plan input got.
struct PlanCheckReport {
  bool parsed = false;
  bool valid_for_kitchen = false;  ///< a valid plan of the kitchen task
};

namespace plan_detail {

[[noreturn]] inline void fail(const char* what, const std::string& detail) {
  throw CheckFailure(std::string(what) + "\n" + detail);
}

/// The task plans are validated against (the parser test's kitchen).
constexpr const char* kKitchenDomain = R"((define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions
                 :disjunctive-preconditions :existential-preconditions :equality)
  (:types item place - object tool food - item knife - tool surface container - place)
  (:constants sink - surface)
  (:predicates (at ?i - item ?p - place) (holding ?i - item) (handempty) (chopped ?f - food)
               (sharp ?k - knife) (clean ?t - tool) (in ?f - food ?c - container)
               (seasoned ?f - food))
  (:action pick :parameters (?i - item ?p - place)
    :precondition (and (handempty) (at ?i ?p) (not (holding ?i)))
    :effect (and (holding ?i) (not (at ?i ?p)) (not (handempty))))
  (:action place :parameters (?i - item ?p - place)
    :precondition (holding ?i)
    :effect (and (at ?i ?p) (handempty) (not (holding ?i))))
  (:action chop :parameters (?f - food ?s - surface)
    :precondition (and (at ?f ?s) (not (chopped ?f))
                       (exists (?k - knife) (and (holding ?k) (or (sharp ?k) (clean ?k)))))
    :effect (chopped ?f))
  (:action transfer :parameters (?f - food ?from - surface ?to - container)
    :precondition (and (chopped ?f) (at ?f ?from) (or (handempty) (exists (?t - tool) (holding ?t))))
    :effect (and (in ?f ?to) (at ?f ?to) (not (at ?f ?from))))
  (:action wash :parameters (?t - tool)
    :precondition (and (at ?t sink) (not (clean ?t)))
    :effect (clean ?t))
  (:action season :parameters (?f - food ?c - container ?d - container)
    :precondition (and (in ?f ?c) (not (= ?c ?d)) (imply (chopped ?f) (not (seasoned ?f))))
    :effect (seasoned ?f))))";

constexpr const char* kKitchenProblem = R"((define (problem kitchen-salad)
  (:domain kitchen)
  (:objects knife1 - knife tomato - food board - surface bowl plate - container)
  (:init (handempty) (at knife1 sink) (at tomato board))
  (:goal (and (chopped tomato) (in tomato bowl) (seasoned tomato)
              (or (clean knife1) (sharp knife1))
              (exists (?p - place) (at knife1 ?p))
              (not (holding tomato))))))";

inline const pddl::PlanValidator& kitchen_validator() {
  static const pddl::Domain domain = pddl::parse_domain(kKitchenDomain, "kitchen_domain.pddl");
  static const pddl::Problem problem =
      pddl::parse_problem(kKitchenProblem, domain, "kitchen_problem.pddl");
  static const pddl::PlanValidator validator(domain, problem);
  return validator;
}

/// The length of line `line` (1-based) of `text`, without its '\n'.
inline std::size_t line_length(std::string_view text, std::size_t line) {
  std::size_t start = 0;
  for (std::size_t l = 1; l < line; ++l) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) return 0;
    start = nl + 1;
  }
  const std::size_t end = text.find('\n', start);
  return (end == std::string_view::npos ? text.size() : end) - start;
}

inline bool is_token_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return c != ' ' && c != '\t' && c != '\r' && c != '\f' && c != '\v' && c != '\n' && c != '(' &&
         c != ')' && c != ';' && !(u >= 'A' && u <= 'Z');
}

inline void check_token(const std::string& token, const pddl::PlanStep& step) {
  if (token.empty()) fail("a plan step with an empty token", step.text());
  for (char c : token) {
    if (!is_token_char(c))
      fail("a plan step token with a blank, parenthesis, ';' or capital", step.text());
  }
}

inline std::string write_plan(const pddl::Plan& plan) {
  std::string out;
  for (const pddl::PlanStep& s : plan.steps) out += s.text() + "\n";
  if (plan.cost) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "; cost = %.17g (general cost)\n", *plan.cost);
    out += buf;
  }
  return out;
}

inline void check_validation(const pddl::Plan& plan, PlanCheckReport& report) {
  const pddl::PlanValidation v = kitchen_validator().validate(plan);
  const std::string where = write_plan(plan) + "-> " + v.message;
  if (v.valid != (v.failure == pddl::PlanFailure::None)) fail("valid and failure disagree", where);
  if (v.valid || v.failure == pddl::PlanFailure::GoalNotReached) {
    if (v.step != plan.steps.size()) fail("a finished replay does not report every step", where);
    if (!v.step_text.empty()) fail("a finished replay names a failing step", where);
  } else {
    if (v.step >= plan.steps.size()) fail("a failing step beyond the plan", where);
    if (v.step_text != plan.steps[v.step].text())
      fail("the failing step's text is not the step's", where);
  }
  if (!v.valid && v.message.empty()) fail("an invalid plan without a message", where);
  report.valid_for_kitchen = v.valid;
}

}  // namespace plan_detail

inline PlanCheckReport check_sas_plan_input(std::string_view text) {
  using namespace plan_detail;
  const std::string source = "fuzz.plan";
  PlanCheckReport report;
  pddl::Plan plan;
  try {
    plan = pddl::parse_sas_plan(text, source);
  } catch (const ParseError& e) {
    const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
    if (e.file() != source) fail("a ParseError names another source", e.what());
    if (e.line() == 0 || e.line() > lines)
      fail("a ParseError names a line outside the text", e.what());
    if (e.column() > line_length(text, e.line()) + 1) {
      fail("a ParseError names a column past the end of its line", e.what());
    }
    if (e.message().empty()) fail("a ParseError without a message", e.what());
    return report;
  }
  report.parsed = true;
  for (const pddl::PlanStep& s : plan.steps) {
    check_token(s.action, s);
    for (const std::string& a : s.args) check_token(a, s);
  }
  if (plan.cost && !(std::isfinite(*plan.cost) && *plan.cost >= 0)) {
    fail("a plan cost that is not a finite number >= 0", write_plan(plan));
  }
  const std::string written = write_plan(plan);
  pddl::Plan again;
  try {
    again = pddl::parse_sas_plan(written, "written.plan");
  } catch (const ParseError& e) {
    fail("a written plan does not parse", std::string(e.what()) + "\n" + written);
  }
  if (again.steps != plan.steps || again.cost != plan.cost) {
    fail("a plan changes when written and read back", written);
  }
  check_validation(plan, report);
  return report;
}

}  // namespace foon::fuzz
