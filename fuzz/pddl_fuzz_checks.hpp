// The checks of fuzz/pddl_parser_fuzz.cpp, shared with the regression test
// of the inputs the fuzzer found (test/pddl/fuzz_regression_test.cpp).
//
// check_pddl_input(input): the input is a domain, optionally followed by a
// line ";;;;" and a problem. Checked:
// * parse_domain / parse_problem throw nothing but foon::ParseError;
// * what parses is written (write_domain / write_problem) and read back to
//   the same model (comments and the order of requirements aside), and
//   writing that again gives the same text;
// * a domain and problem that parse together ground without any exception
//   but foon::InputError (a grounder limit), the task is written as SAS, and
//   on a walk of a few ground actions from the initial state
//   foon::pddl::PlanValidator accepts every step and agrees on each state and
//   on whether the goal holds.
// A failed check throws CheckFailure (the fuzzer lets it escape: a crash).
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "check_failure.hpp"
#include "foon/error.hpp"
#include "foon/pddl/grounder.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/pddl/plan_validator.hpp"
#include "foon/pddl/sas_writer.hpp"
#include "foon/pddl/writer.hpp"

namespace foon::fuzz {

/// How far an input got.
struct CheckReport {
  bool domain_parsed = false;
  bool problem_parsed = false;  ///< with the domain
  bool grounded = false;
};

namespace detail {

using namespace foon::pddl;

[[noreturn]] inline void fail(const char* what, const std::string& detail) {
  throw CheckFailure(std::string(what) + "\n" + detail);
}

inline void clear_comments(Domain& d) {
  for (Action& a : d.actions) a.comment.clear();
  for (PredicateSchema& p : d.predicates) p.comment.clear();
}

/// Grounding is exponential in the number of parameters: inputs that could
/// take long are not grounded (objects^parameters above this).
constexpr double kMaxBindings = 2e5;

inline bool small_enough(const Domain& d, const Problem& p) {
  const double objects = std::max(static_cast<double>(d.constants.size() + p.objects.size()), 1.0);
  for (const Action& a : d.actions) {
    double bindings = 1;
    for (std::size_t i = 0; i < a.parameters.size() && bindings <= kMaxBindings; ++i)
      bindings *= objects;
    if (bindings > kMaxBindings) return false;
  }
  return true;
}

inline bool applies(const GroundAction& a, const std::vector<char>& s) {
  for (AtomId i : a.pre) {
    if (!s[i]) return false;
  }
  for (AtomId i : a.pre_negative) {
    if (s[i]) return false;
  }
  return true;
}

inline bool goal_holds(const GroundTask& g, const std::vector<char>& s) {
  if (!g.solvable) return false;
  if (g.goal_atom) {
    for (const GroundAction& a : g.actions) {
      if (a.is_goal_action() && applies(a, s)) return true;
    }
    return false;
  }
  for (AtomId i : g.goal) {
    if (!s[i]) return false;
  }
  for (AtomId i : g.goal_negative) {
    if (s[i]) return false;
  }
  return true;
}

/// A walk of up to `steps` ground actions from the initial state (the k-th
/// step takes an applicable action chosen by k), replayed by the validator
/// after each step: every step applies, the states and the goal agree.
inline void walk(const Domain& d, const Problem& p, const GroundTask& g, std::size_t steps) {
  const PlanValidator validator(d, p);
  std::vector<Atom> fixed;  // atoms of the PDDL state that are no task atoms
  for (const Atom& a : p.init) {
    if (!g.find_atom(a)) fixed.push_back(a);
  }
  std::vector<char> s(g.atoms.size(), 0);
  for (AtomId i : g.init) s[i] = 1;
  std::vector<PlanStep> path;
  for (std::size_t k = 0;; ++k) {
    const PlanValidation v = validator.validate(path);
    std::string where = "after";
    for (const PlanStep& st : path) where += " " + st.text();
    if (!v.valid && v.failure != PlanFailure::GoalNotReached) {
      fail("the validator rejects a step of the ground task", where + ": " + v.message);
    }
    if (v.valid != goal_holds(g, s)) {
      fail("grounder and validator disagree on the goal",
           where + ": validator " + (v.valid ? "reached" : "not reached") + " (" + v.message + ")");
    }
    std::vector<Atom> state = fixed;
    for (AtomId i = 0; i < g.atoms.size(); ++i) {
      if (s[i] && g.atoms[i].predicate != kGoalAtomPredicate) state.push_back(g.atoms[i]);
    }
    std::sort(state.begin(), state.end());
    state.erase(std::unique(state.begin(), state.end()), state.end());
    if (state != v.final_state) fail("grounder and validator disagree on the state", where);
    if (k == steps) return;
    std::vector<std::size_t> candidates;
    for (std::size_t i = 0; i < g.actions.size(); ++i) {
      if (!g.actions[i].is_goal_action() && applies(g.actions[i], s)) candidates.push_back(i);
    }
    if (candidates.empty()) return;
    const GroundAction& a = g.actions[candidates[(k * 7919 + 13) % candidates.size()]];
    for (AtomId i : a.del) s[i] = 0;
    for (AtomId i : a.add) s[i] = 1;
    path.push_back(a.step());
  }
}

inline bool check_task(const Domain& d, const Problem& p) {
  if (!small_enough(d, p)) return false;
  GrounderOptions limits;
  limits.max_ground_actions = 20000;
  limits.max_disjuncts = 2000;
  limits.max_time_s = 2.0;
  GroundTask g;
  try {
    g = ground(d, p, limits);
  } catch (const foon::InputError&) {
    return false;  // a size limit; the parser checked everything else
  } catch (const GroundingTimeout&) {
    return false;
  }
  const std::string sas = write_sas(g);
  if (sas.rfind("begin_version\n3\nend_version\n", 0) != 0)
    fail("SAS output without its header", sas);
  walk(d, p, g, 8);
  return true;
}

}  // namespace detail

inline CheckReport check_pddl_input(std::string_view input) {
  using namespace detail;
  CheckReport report;
  const std::size_t sep = input.find("\n;;;;\n");
  const std::string_view domain_text = sep == std::string_view::npos ? input : input.substr(0, sep);
  const std::string_view problem_text =
      sep == std::string_view::npos ? input : input.substr(sep + 6);

  std::optional<Domain> domain;
  try {
    domain = parse_domain(domain_text, "domain.pddl");
  } catch (const foon::ParseError&) {
  }
  report.domain_parsed = domain.has_value();
  if (domain) {
    const std::string written = write_domain(*domain);
    Domain again;
    try {
      again = parse_domain(written, "written-domain.pddl");
    } catch (const foon::ParseError& e) {
      fail("a written domain does not parse", std::string(e.what()) + "\n" + written);
    }
    // The writer lists :strips first and adds requirements the model uses.
    for (const std::string& r : domain->requirements) {
      if (std::find(again.requirements.begin(), again.requirements.end(), r) ==
          again.requirements.end()) {
        fail("a requirement is lost when a domain is written", r + "\n" + written);
      }
    }
    if (write_domain(again) != written)
      fail("writing a domain twice is not a fixed point", written);
    Domain a = *domain;
    a.requirements = again.requirements;
    clear_comments(a);
    clear_comments(again);
    if (a != again)
      fail("a domain changes when written and read back", written + "\n" + write_domain(again));
  }

  try {
    const Problem alone = parse_problem(problem_text, "problem.pddl");
    const std::string written = write_problem(alone);
    try {
      const Problem again = parse_problem(written, "written-problem.pddl");
      if (again != alone) fail("a problem changes when written and read back", written);
      if (write_problem(again) != written)
        fail("writing a problem twice is not a fixed point", written);
    } catch (const foon::ParseError& e) {
      fail("a written problem does not parse", std::string(e.what()) + "\n" + written);
    }
  } catch (const foon::ParseError&) {
  }

  if (domain && sep != std::string_view::npos) {
    std::optional<Problem> problem;
    try {
      problem = parse_problem(problem_text, *domain, "problem.pddl");
    } catch (const foon::ParseError&) {
    }
    report.problem_parsed = problem.has_value();
    if (problem) report.grounded = check_task(*domain, *problem);
  }
  return report;
}

}  // namespace foon::fuzz
