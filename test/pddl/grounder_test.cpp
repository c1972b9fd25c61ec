// Tests of the grounder: types and constants, static predicates, relaxed
// reachability, negative preconditions, equality, or / exists / not-exists,
// goal compilation, errors and limits; and, on the sample tasks, a
// differential check against the PDDL semantics of foon::pddl::PlanValidator:
// in every state reached (breadth first), a PDDL step applies exactly when a
// ground action of the same name applies, and both lead to the same state.
#include "foon/pddl/grounder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "foon/error.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/pddl/plan_validator.hpp"

namespace {

namespace fs = std::filesystem;
using namespace foon::pddl;

struct Task {
  Domain domain;
  Problem problem;
};

Task parse(const std::string& domain, const std::string& problem) {
  Task t;
  t.domain = parse_domain(domain, "domain.pddl");
  t.problem = parse_problem(problem, t.domain, "problem.pddl");
  return t;
}

Task load(const fs::path& domain, const fs::path& problem) {
  Task t;
  t.domain = parse_domain_file(domain);
  t.problem = parse_problem_file(problem, t.domain);
  return t;
}

const fs::path kData = fs::path(FOON_TEST_DATA_DIR);

Task sample(const std::string& name) {
  return load(kData / "pddl" / "parser" / (name + "_domain.pddl"),
              kData / "pddl" / "parser" / (name + "_problem.pddl"));
}

/// Ground actions whose text is `text` ("(pick a b)").
std::vector<const GroundAction*> named(const GroundTask& g, const std::string& text) {
  std::vector<const GroundAction*> out;
  for (const GroundAction& a : g.actions) {
    if (a.text() == text) out.push_back(&a);
  }
  return out;
}

std::set<std::string> texts(const GroundTask& g, const std::vector<AtomId>& ids) {
  std::set<std::string> out;
  for (AtomId id : ids) out.insert(g.atom_text(id));
  return out;
}

std::set<std::string> atom_texts(const GroundTask& g) {
  std::set<std::string> out;
  for (AtomId i = 0; i < g.atoms.size(); ++i) out.insert(g.atom_text(i));
  return out;
}

std::set<std::string> action_texts(const GroundTask& g) {
  std::set<std::string> out;
  for (const GroundAction& a : g.actions) out.insert(a.text());
  return out;
}

// ---- differential check against the validator ----------------------------------------

/// Objects (constants and problem objects) of each type, subtypes included.
std::map<std::string, std::vector<std::string>> objects_by_type(const Domain& d, const Problem& p) {
  std::map<std::string, std::string> parent;
  for (const TypedName& t : d.types) parent[t.name] = t.type == "object" ? "" : t.type;
  std::map<std::string, std::vector<std::string>> out;
  std::vector<TypedName> all = d.constants;
  all.insert(all.end(), p.objects.begin(), p.objects.end());
  for (const TypedName& o : all) {
    std::string t = o.type == "object" ? "" : o.type;
    for (int guard = 0; guard < 100; ++guard) {
      out[t].push_back(o.name);
      if (t.empty()) break;
      t = parent[t];
    }
  }
  return out;
}

/// Every step of every schema with arguments of the parameters' types.
std::vector<PlanStep> all_steps(const Domain& d, const Problem& p) {
  const auto by_type = objects_by_type(d, p);
  std::vector<PlanStep> out;
  for (const Action& a : d.actions) {
    std::vector<const std::vector<std::string>*> domains;
    static const std::vector<std::string> none;
    for (const TypedName& param : a.parameters) {
      const auto it = by_type.find(param.type == "object" ? "" : param.type);
      domains.push_back(it == by_type.end() ? &none : &it->second);
    }
    std::vector<std::size_t> idx(domains.size(), 0);
    if (std::any_of(domains.begin(), domains.end(), [](const auto* v) { return v->empty(); }))
      continue;
    for (;;) {
      PlanStep s{a.name, {}};
      for (std::size_t i = 0; i < idx.size(); ++i) s.args.push_back((*domains[i])[idx[i]]);
      out.push_back(std::move(s));
      std::size_t k = 0;
      while (k < idx.size() && ++idx[k] == domains[k]->size()) idx[k++] = 0;
      if (k == idx.size()) break;
    }
  }
  return out;
}

bool applicable(const GroundAction& a, const std::vector<char>& s) {
  return std::all_of(a.pre.begin(), a.pre.end(), [&](AtomId i) { return s[i]; }) &&
         std::none_of(a.pre_negative.begin(), a.pre_negative.end(), [&](AtomId i) { return s[i]; });
}

std::vector<char> apply(const GroundAction& a, std::vector<char> s) {
  for (AtomId i : a.del) s[i] = 0;
  for (AtomId i : a.add) s[i] = 1;
  return s;
}

/// Breadth-first over the ground task's states (at most `max_states`),
/// comparing each state's transitions and goal with the validator's.
void expect_same_semantics(const Task& t, std::size_t max_states) {
  const GroundTask g = ground(t.domain, t.problem);
  const PlanValidator validator(t.domain, t.problem);
  const std::vector<PlanStep> steps = all_steps(t.domain, t.problem);
  std::unordered_map<std::string, std::vector<std::size_t>> by_text;
  for (std::size_t i = 0; i < g.actions.size(); ++i) by_text[g.actions[i].text()].push_back(i);

  // Atoms of the PDDL state that are no task atoms: static and constant ones.
  std::set<Atom> fixed;
  for (const Atom& a : t.problem.init) {
    if (!g.find_atom(a)) fixed.insert(a);
  }
  auto pddl_state = [&](const std::vector<char>& s) {
    std::set<Atom> out = fixed;
    for (AtomId i = 0; i < g.atoms.size(); ++i) {
      if (s[i] && g.atoms[i].predicate != kGoalAtomPredicate) out.insert(g.atoms[i]);
    }
    return out;
  };
  auto as_set = [](const std::vector<Atom>& v) { return std::set<Atom>(v.begin(), v.end()); };
  auto goal_holds = [&](const std::vector<char>& s) {
    if (!g.solvable) return false;
    if (g.goal_atom) {
      for (const GroundAction& a : g.actions) {
        if (a.is_goal_action() && applicable(a, s)) return true;
      }
      return false;
    }
    return std::all_of(g.goal.begin(), g.goal.end(), [&](AtomId i) { return s[i]; }) &&
           std::none_of(g.goal_negative.begin(), g.goal_negative.end(),
                        [&](AtomId i) { return s[i]; });
  };

  std::vector<char> init(g.atoms.size(), 0);
  for (AtomId i : g.init) init[i] = 1;
  const PlanValidation start = validator.validate(std::vector<PlanStep>{});
  ASSERT_EQ(as_set(start.final_state), pddl_state(init)) << "initial states differ";

  std::map<std::vector<char>, std::vector<PlanStep>> seen{{init, {}}};
  std::deque<std::vector<char>> queue{init};
  std::size_t checked = 0;
  while (!queue.empty() && checked < max_states) {
    const std::vector<char> s = queue.front();
    queue.pop_front();
    ++checked;
    std::vector<PlanStep> path = seen.at(s);
    const std::string where = "after " + std::to_string(path.size()) + " steps" +
                              (path.empty() ? "" : " (last " + path.back().text() + ")");
    EXPECT_EQ(goal_holds(s), validator.validate(path).valid) << "goal " << where;
    for (const PlanStep& step : steps) {
      path.push_back(step);
      const PlanValidation r = validator.validate(path);
      path.pop_back();
      const bool pddl_applies =
          !(r.failure == PlanFailure::PreconditionFailed && r.step == path.size());
      std::vector<std::size_t> ground_applies;
      for (std::size_t i : by_text[step.text()]) {
        if (applicable(g.actions[i], s)) ground_applies.push_back(i);
      }
      if (!pddl_applies) {
        EXPECT_TRUE(ground_applies.empty())
            << step.text() << " applies in the ground task only, " << where;
        continue;
      }
      if (ground_applies.empty()) {
        // Only an action that changes nothing may be missing.
        EXPECT_EQ(as_set(r.final_state), pddl_state(s))
            << step.text() << " applies in PDDL only, " << where << ": " << r.message;
        continue;
      }
      for (std::size_t i : ground_applies) {
        const std::vector<char> next = apply(g.actions[i], s);
        ASSERT_EQ(as_set(r.final_state), pddl_state(next))
            << step.text() << " leads elsewhere, " << where;
        if (!seen.count(next)) {
          std::vector<PlanStep> p = path;
          p.push_back(step);
          seen.emplace(next, std::move(p));
          queue.push_back(next);
        }
      }
    }
  }
  EXPECT_GT(checked, 0u);
}

const char* kLabDomain = R"(
(define (domain lab)
  (:requirements :strips :typing :negative-preconditions :equality
                 :disjunctive-preconditions :existential-preconditions)
  (:types place thing - object box ball - thing room - place)
  (:constants hall - room)
  (:predicates (at ?t - thing ?p - place) (robot ?p - place) (door ?a - place ?b - place)
               (locked ?a - place ?b - place) (has-key) (lit ?p - place) (carrying ?t - thing))
  (:action go :parameters (?from ?to - place)
    :precondition (and (robot ?from) (or (door ?from ?to) (door ?to ?from))
                       (not (locked ?from ?to)) (not (locked ?to ?from)) (not (= ?to ?from)))
    :effect (and (robot ?to) (not (robot ?from))))
  (:action unlock :parameters (?a ?b - place)
    :precondition (and (robot ?a) (locked ?a ?b) (has-key))
    :effect (not (locked ?a ?b)))
  (:action grab-key :parameters () :precondition (and (robot hall) (not (has-key))) :effect (has-key))
  (:action light :parameters (?p - place)
    :precondition (and (robot ?p) (not (lit ?p)) (not (exists (?b - ball) (at ?b ?p))))
    :effect (lit ?p))
  (:action pick :parameters (?t - thing ?p - place)
    :precondition (and (robot ?p) (at ?t ?p) (not (exists (?u - thing) (carrying ?u))))
    :effect (and (carrying ?t) (not (at ?t ?p))))
  (:action drop :parameters (?t - thing ?p - place)
    :precondition (and (robot ?p) (carrying ?t) (or (lit ?p) (= ?p hall)))
    :effect (and (at ?t ?p) (not (carrying ?t))))
  (:action shake :parameters (?t - thing ?p - place)
    :precondition (and (robot ?p) (at ?t ?p))
    :effect (and (at ?t ?p) (not (at ?t ?p)) (lit ?p))))
)";

const char* kLabProblem = R"(
(define (problem lab-1)
  (:domain lab)
  (:objects r1 r2 r3 - room box1 - box ball1 ball2 - ball)
  (:init (robot hall) (door hall r1) (door r1 r2) (door r2 r3) (locked r2 r3)
         (at box1 r1) (at ball1 hall) (at ball2 r2))
  (:goal (and (at box1 r3) (lit r1)
              (or (at ball1 r2) (at ball2 hall))
              (exists (?p - room) (and (lit ?p) (not (= ?p r1)))))))
)";

// ---- types, constants, statics, reachability ---------------------------------------------

TEST(Grounder, ParametersTakeObjectsOfTheirTypeAndSubtypesAndConstants) {
  const Task t = parse(
      R"(
(define (domain d) (:requirements :strips :typing)
  (:types vehicle place - object truck - vehicle)
  (:constants depot - place)
  (:predicates (at ?v - vehicle ?p - place))
  (:action go :parameters (?v - vehicle ?to - place) :precondition (and) :effect (at ?v ?to)))
)",
      "(define (problem p) (:domain d) (:objects t1 - truck v1 - vehicle home - place) (:init) "
      "(:goal (at t1 home)))");
  const GroundTask g = ground(t.domain, t.problem);
  EXPECT_EQ(action_texts(g), (std::set<std::string>{"(go t1 depot)", "(go t1 home)",
                                                    "(go v1 depot)", "(go v1 home)"}));
  EXPECT_TRUE(g.solvable);
  EXPECT_EQ(texts(g, g.goal), (std::set<std::string>{"(at t1 home)"}));
  EXPECT_TRUE(g.init.empty());
}

TEST(Grounder, StaticPredicatesAreEvaluatedAwayAndReachabilityPrunes) {
  const Task t =
      parse(R"(
(define (domain roads) (:requirements :strips)
  (:predicates (road ?a ?b) (at ?x) (visited ?x))
  (:action drive :parameters (?a ?b) :precondition (and (at ?a) (road ?a ?b))
    :effect (and (at ?b) (visited ?b) (not (at ?a)))))
)",
            "(define (problem p) (:domain roads) (:objects a b c d e) "
            "(:init (at a) (road a b) (road b c) (road d e) (road e d)) (:goal (visited c)))");
  const GroundTask g = ground(t.domain, t.problem);
  // d and e are not reachable from a: no atoms, no actions there.
  EXPECT_EQ(action_texts(g), (std::set<std::string>{"(drive a b)", "(drive b c)"}));
  EXPECT_EQ(atom_texts(g),
            (std::set<std::string>{"(at a)", "(at b)", "(at c)", "(visited b)", "(visited c)"}));
  EXPECT_EQ(g.statistics.static_predicates, 1u);
  EXPECT_EQ(g.statistics.schemas, 1u);
  EXPECT_EQ(g.statistics.actions_per_schema, std::vector<std::size_t>{2});
  EXPECT_EQ(g.statistics.relaxed_layers, 3u);  // a->b, b->c, nothing new
  for (const GroundAction& a : g.actions) EXPECT_TRUE(a.pre_negative.empty());
  const auto drive = named(g, "(drive a b)");
  ASSERT_EQ(drive.size(), 1u);
  EXPECT_EQ(texts(g, drive[0]->pre), (std::set<std::string>{"(at a)"}));  // (road a b) is gone
  EXPECT_EQ(texts(g, drive[0]->add), (std::set<std::string>{"(at b)", "(visited b)"}));
  EXPECT_EQ(texts(g, drive[0]->del), (std::set<std::string>{"(at a)"}));
}

TEST(Grounder, GoalThatIsNotRelaxedReachableIsUnsolvable) {
  const Task t =
      parse(R"(
(define (domain roads) (:requirements :strips)
  (:predicates (road ?a ?b) (at ?x))
  (:action drive :parameters (?a ?b) :precondition (and (at ?a) (road ?a ?b)) :effect (and (at ?b) (not (at ?a)))))
)",
            "(define (problem p) (:domain roads) (:objects a b c) (:init (at a) (road a b)) "
            "(:goal (at c)))");
  const GroundTask g = ground(t.domain, t.problem);
  EXPECT_FALSE(g.solvable);
  EXPECT_NE(g.unsolvable_reason.find("(at c)"), std::string::npos) << g.unsolvable_reason;
  EXPECT_NE(g.unsolvable_reason.find("not reachable"), std::string::npos) << g.unsolvable_reason;
}

// ---- negative preconditions, equality ------------------------------------------------------

TEST(Grounder, NegativePreconditions) {
  const Task t = parse(
      R"(
(define (domain neg) (:requirements :strips :negative-preconditions)
  (:predicates (on ?x) (broken ?x) (ghost ?x) (stuck ?x) (done ?x))
  (:action toggle-on :parameters (?x) :precondition (and (not (on ?x)) (not (broken ?x)) (not (ghost ?x)))
    :effect (on ?x))
  (:action toggle-off :parameters (?x) :precondition (on ?x) :effect (not (on ?x)))
  (:action finish :parameters (?x) :precondition (and (on ?x) (not (stuck ?x))) :effect (done ?x))
  (:action make-ghost :parameters (?x) :precondition (done ?x) :effect (and (done ?x))))
)",
      "(define (problem p) (:domain neg) (:objects a b c) (:init (broken b) (stuck c) (done a)) "
      "(:goal (done c)))");
  const GroundTask g = ground(t.domain, t.problem);
  // (broken ?x) is static: b is never switched on. (ghost ?x) is never true:
  // the condition is dropped. (on ?x) is fluent: a negative precondition.
  EXPECT_EQ(named(g, "(toggle-on b)").size(), 0u);
  const auto on_a = named(g, "(toggle-on a)");
  ASSERT_EQ(on_a.size(), 1u);
  EXPECT_TRUE(on_a[0]->pre.empty());
  EXPECT_EQ(texts(g, on_a[0]->pre_negative), (std::set<std::string>{"(on a)"}));
  // (stuck c) holds initially and nothing deletes it (it is static here, so it
  // is decided at grounding): (finish c) never applies; the goal is unreachable.
  EXPECT_EQ(named(g, "(finish c)").size(), 0u);
  EXPECT_FALSE(g.solvable);
  // (done a) is constant-true: no atom, and (finish a), which can only add it, is dropped.
  EXPECT_FALSE(g.find_atom(Atom{"done", {"a"}}).has_value());
  EXPECT_EQ(named(g, "(finish a)").size(), 0u);
  // make-ghost changes nothing: never a ground action.
  for (const GroundAction& a : g.actions) EXPECT_NE(a.name, "make-ghost") << a.text();
  EXPECT_EQ(atom_texts(g).count("(ghost a)"), 0u);
}

TEST(Grounder, FluentAtomThatIsNeverDeletedIsConstant) {
  const Task t =
      parse(R"(
(define (domain c) (:requirements :strips :negative-preconditions)
  (:predicates (lamp ?x) (used ?x) (dark))
  (:action use :parameters (?x) :precondition (and (lamp ?x) (not (used ?x))) :effect (and (used ?x) (not (dark))))
  (:action install :parameters (?x) :precondition (and) :effect (lamp ?x)))
)",
            "(define (problem p) (:domain c) (:objects a b) (:init (lamp a) (used a) (dark)) "
            "(:goal (not (dark))))");
  const GroundTask g = ground(t.domain, t.problem);
  // (used a) holds and is never deleted: (use a) can never apply.
  EXPECT_EQ(named(g, "(use a)").size(), 0u);
  ASSERT_EQ(named(g, "(use b)").size(), 1u);
  // (lamp a) is constant-true: (install a) changes nothing and is dropped;
  // (lamp b) is an atom, (install b) adds it.
  EXPECT_EQ(named(g, "(install a)").size(), 0u);
  EXPECT_EQ(named(g, "(install b)").size(), 1u);
  EXPECT_EQ(atom_texts(g), (std::set<std::string>{"(dark)", "(lamp b)", "(used b)"}));
  EXPECT_EQ(g.statistics.constant_atoms, 2u);  // (lamp a) (used a)
  EXPECT_TRUE(g.goal.empty());
  EXPECT_EQ(texts(g, g.goal_negative), (std::set<std::string>{"(dark)"}));
}

TEST(Grounder, EqualityIsDecidedWhenGrounding) {
  const Task t =
      parse(R"(
(define (domain eq) (:requirements :strips :equality :typing)
  (:types thing)
  (:constants home - thing)
  (:predicates (pair ?x ?y - thing) (here ?x - thing))
  (:action pair-up :parameters (?x ?y - thing) :precondition (not (= ?x ?y)) :effect (pair ?x ?y))
  (:action same :parameters (?x ?y - thing) :precondition (= ?x ?y) :effect (pair ?x ?y))
  (:action go-home :parameters (?x - thing) :precondition (= ?x home) :effect (here ?x)))
)",
            "(define (problem p) (:domain eq) (:objects a b - thing) (:init) (:goal (here home)))");
  const GroundTask g = ground(t.domain, t.problem);
  std::set<std::string> pairs, sames, homes;
  for (const GroundAction& a : g.actions) {
    EXPECT_TRUE(a.pre.empty()) << a.text();
    (a.name == "pair-up" ? pairs : a.name == "same" ? sames : homes).insert(a.text());
  }
  EXPECT_EQ(pairs.size(), 6u);  // 3 x 3 - 3
  EXPECT_EQ(pairs.count("(pair-up a a)"), 0u);
  EXPECT_EQ(sames, (std::set<std::string>{"(same home home)", "(same a a)", "(same b b)"}));
  EXPECT_EQ(homes, (std::set<std::string>{"(go-home home)"}));
}

// ---- or, exists, not exists ----------------------------------------------------------------

TEST(Grounder, DisjunctiveAndExistentialPreconditionsSplitIntoGroundActions) {
  const Task t =
      parse(R"(
(define (domain split) (:requirements :strips :typing :disjunctive-preconditions :existential-preconditions)
  (:types key door)
  (:predicates (has ?k - key) (fits ?k - key ?d - door) (open ?d - door) (magic))
  (:action open-door :parameters (?d - door)
    :precondition (or (magic) (exists (?k - key) (and (has ?k) (fits ?k ?d))))
    :effect (open ?d))
  (:action get-magic :parameters () :precondition (and) :effect (magic)))
)",
            "(define (problem p) (:domain split) (:objects k1 k2 k3 - key d1 d2 - door) "
            "(:init (has k1) (has k2) (fits k1 d1) (fits k2 d1) (fits k3 d2)) (:goal (open d2)))");
  const GroundTask g = ground(t.domain, t.problem);
  // d1: magic, or the witness k1 or k2 (held keys are static here, so the
  // witnesses need nothing more); d2: magic only (k3 is not held).
  const auto d1 = named(g, "(open-door d1)");
  const auto d2 = named(g, "(open-door d2)");
  ASSERT_EQ(d2.size(), 1u);
  EXPECT_EQ(texts(g, d2[0]->pre), (std::set<std::string>{"(magic)"}));
  // With static witnesses the two key variants are the same action: kept once.
  ASSERT_EQ(d1.size(), 2u);
  std::set<std::set<std::string>> pres;
  for (const auto* a : d1) pres.insert(texts(g, a->pre));
  EXPECT_EQ(pres, (std::set<std::set<std::string>>{{"(magic)"}, {}}));
}

TEST(Grounder, FluentWitnessesGiveOneGroundActionEach) {
  const Task t = parse(R"(
(define (domain w) (:requirements :strips :existential-preconditions)
  (:predicates (holding ?k) (done))
  (:action grab :parameters (?k) :precondition (and) :effect (holding ?k))
  (:action work :parameters () :precondition (exists (?k) (holding ?k)) :effect (done)))
)",
                       "(define (problem p) (:domain w) (:objects a b c) (:init) (:goal (done)))");
  const GroundTask g = ground(t.domain, t.problem);
  const auto work = named(g, "(work)");
  ASSERT_EQ(work.size(), 3u);
  std::set<std::string> witnesses;
  for (const auto* a : work) {
    ASSERT_EQ(a->pre.size(), 1u);
    witnesses.insert(g.atom_text(a->pre[0]));
  }
  EXPECT_EQ(witnesses, (std::set<std::string>{"(holding a)", "(holding b)", "(holding c)"}));
}

TEST(Grounder, NegatedExistentialBecomesAConjunctionOverTheObjects) {
  const Task t =
      parse(R"(
(define (domain ne) (:requirements :strips :typing :negative-preconditions :existential-preconditions)
  (:types block)
  (:predicates (on ?x ?y - block) (top ?x - block))
  (:action put :parameters (?x ?y - block) :precondition (and) :effect (on ?x ?y))
  (:action crown :parameters (?x - block) :precondition (not (exists (?y - block) (on ?y ?x))) :effect (top ?x)))
)",
            "(define (problem p) (:domain ne) (:objects a b c - block) (:init) (:goal (top a)))");
  const GroundTask g = ground(t.domain, t.problem);
  const auto crown = named(g, "(crown a)");
  ASSERT_EQ(crown.size(), 1u);
  EXPECT_EQ(texts(g, crown[0]->pre_negative),
            (std::set<std::string>{"(on a a)", "(on b a)", "(on c a)"}));
}

TEST(Grounder, DisjunctiveGoalBecomesGoalActions) {
  const Task t = parse(R"(
(define (domain g) (:requirements :strips :disjunctive-preconditions :existential-preconditions)
  (:predicates (lit ?x) (done))
  (:action light :parameters (?x) :precondition (and) :effect (lit ?x))
  (:action finish :parameters () :precondition (and) :effect (done)))
)",
                       "(define (problem p) (:domain g) (:objects a b) (:init) "
                       "(:goal (or (done) (exists (?x) (lit ?x)))))");
  const GroundTask g = ground(t.domain, t.problem);
  ASSERT_TRUE(g.goal_atom.has_value());
  EXPECT_EQ(g.atoms[*g.goal_atom], (Atom{kGoalAtomPredicate, {}}));
  EXPECT_EQ(g.goal, std::vector<AtomId>{*g.goal_atom});
  EXPECT_TRUE(g.goal_negative.empty());
  std::set<std::set<std::string>> goal_pres;
  for (const GroundAction& a : g.actions) {
    if (a.is_goal_action()) {
      EXPECT_EQ(a.text(), std::string("(") + kGoalActionName + ")");
      EXPECT_EQ(a.add, std::vector<AtomId>{*g.goal_atom});
      goal_pres.insert(texts(g, a.pre));
    } else {
      // No step after the goal action.
      EXPECT_EQ(std::count(a.pre_negative.begin(), a.pre_negative.end(), *g.goal_atom), 1)
          << a.text();
    }
  }
  EXPECT_EQ(goal_pres, (std::set<std::set<std::string>>{{"(done)"}, {"(lit a)"}, {"(lit b)"}}));
  EXPECT_EQ(g.statistics.goal_actions, 3u);
  // Plans of goal actions are no PDDL steps.
  std::vector<std::size_t> plan;
  for (std::size_t i = 0; i < g.actions.size(); ++i) {
    if (g.actions[i].text() == "(finish)") plan.push_back(i);
  }
  for (std::size_t i = 0; i < g.actions.size(); ++i) {
    if (g.actions[i].is_goal_action() && texts(g, g.actions[i].pre).count("(done)"))
      plan.push_back(i);
  }
  EXPECT_EQ(g.plan_steps(plan), (std::vector<PlanStep>{{"finish", {}}}));
}

TEST(Grounder, GoalWithNoReachableDisjunctIsUnsolvable) {
  const Task t = parse(R"(
(define (domain g) (:requirements :strips :disjunctive-preconditions)
  (:predicates (p) (q) (r))
  (:action make-p :parameters () :precondition (r) :effect (p))
  (:action make-q :parameters () :precondition (r) :effect (q)))
)",
                       "(define (problem x) (:domain g) (:init) (:goal (or (p) (q))))");
  const GroundTask g = ground(t.domain, t.problem);
  EXPECT_FALSE(g.solvable);
  EXPECT_NE(g.unsolvable_reason.find("no disjunct"), std::string::npos) << g.unsolvable_reason;
}

TEST(Grounder, AnAtomBothDeletedAndAddedIsAdded) {
  const Task t = parse(R"(
(define (domain ad) (:requirements :strips)
  (:predicates (p) (q))
  (:action flip :parameters () :precondition (q) :effect (and (p) (not (p)) (not (q)))))
)",
                       "(define (problem x) (:domain ad) (:init (q)) (:goal (p)))");
  const GroundTask g = ground(t.domain, t.problem);
  ASSERT_EQ(g.actions.size(), 1u);
  EXPECT_EQ(texts(g, g.actions[0].add), (std::set<std::string>{"(p)"}));
  EXPECT_EQ(texts(g, g.actions[0].del), (std::set<std::string>{"(q)"}));
}

TEST(Grounder, ParameterlessActionsAndZeroArityPredicates) {
  const Task t =
      parse(R"(
(define (domain macro) (:requirements :strips)
  (:constants glass vodka bottle)
  (:predicates (in ?a ?b) (ready))
  (:action pour :parameters () :precondition (in bottle vodka) :effect (and (in glass vodka) (not (in bottle vodka))))
  (:action serve :parameters () :precondition (in glass vodka) :effect (ready)))
)",
            "(define (problem x) (:domain macro) (:init (in bottle vodka)) (:goal (ready)))");
  const GroundTask g = ground(t.domain, t.problem);
  EXPECT_EQ(action_texts(g), (std::set<std::string>{"(pour)", "(serve)"}));
  EXPECT_EQ(atom_texts(g),
            (std::set<std::string>{"(in bottle vodka)", "(in glass vodka)", "(ready)"}));
}

// ---- determinism ---------------------------------------------------------------------------

TEST(Grounder, OutputIsSortedAndDeterministic) {
  const Task t = sample("logistics");
  const GroundTask a = ground(t.domain, t.problem);
  const GroundTask b = ground(t.domain, t.problem);
  ASSERT_EQ(a.atoms, b.atoms);
  ASSERT_EQ(a.actions.size(), b.actions.size());
  for (std::size_t i = 0; i < a.actions.size(); ++i) {
    EXPECT_EQ(a.actions[i].text(), b.actions[i].text());
    EXPECT_EQ(a.actions[i].pre, b.actions[i].pre);
    EXPECT_EQ(a.actions[i].add, b.actions[i].add);
  }
  EXPECT_TRUE(std::is_sorted(a.atoms.begin(), a.atoms.end()));
  for (AtomId i = 0; i < a.atoms.size(); ++i) EXPECT_EQ(a.find_atom(a.atoms[i]), i);
  EXPECT_FALSE(a.find_atom(Atom{"at", {"nothing", "nowhere"}}).has_value());
  // Schemas in domain order.
  std::vector<std::string> order;
  for (const GroundAction& x : a.actions) {
    if (order.empty() || order.back() != x.name) order.push_back(x.name);
  }
  EXPECT_EQ(order,
            (std::vector<std::string>{"load", "unload", "drive", "fly-to-hub", "fly-from-hub"}));
  EXPECT_THROW(a.atom_text(static_cast<AtomId>(a.atoms.size())), foon::Error);
}

// ---- errors and limits ---------------------------------------------------------------------

std::string error_of(const Domain& d, const Problem& p, const GrounderOptions& o = {}) {
  try {
    ground(d, p, o);
  } catch (const foon::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Grounder, ModelErrorsNameWhereTheyAre) {
  const Task base = parse(
      "(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :precondition (p ?x) "
      ":effect (not (p ?x))))",
      "(define (problem x) (:domain d) (:objects o) (:init (p o)) (:goal (not (p o))))");
  {
    Task t = base;
    t.domain.actions[0].precondition = Condition::make_atom({"q", {"?x"}});
    EXPECT_EQ(error_of(t.domain, t.problem), "action 'a': undefined predicate 'q'");
  }
  {
    Task t = base;
    t.domain.actions[0].precondition = Condition::make_atom({"p", {"?x", "?x"}});
    EXPECT_EQ(error_of(t.domain, t.problem), "action 'a': predicate 'p' takes 1 arguments, got 2");
  }
  {
    Task t = base;
    t.domain.actions[0].precondition = Condition::make_atom({"p", {"?y"}});
    EXPECT_EQ(error_of(t.domain, t.problem), "action 'a': unbound variable ?y");
  }
  {
    Task t = base;
    t.domain.actions[0].precondition = Condition::make_atom({"p", {"nobody"}});
    EXPECT_NE(error_of(t.domain, t.problem).find("action 'a': undefined constant 'nobody'"),
              std::string::npos);
  }
  {
    Task t = base;
    t.domain.actions[0].parameters[0].type = "unicorn";
    EXPECT_EQ(error_of(t.domain, t.problem),
              "action 'a': parameter ?x has the undefined type 'unicorn'");
  }
  {
    Task t = base;
    t.problem.init.push_back({"p", {"ghost"}});
    EXPECT_EQ(error_of(t.domain, t.problem), "problem :init: undefined object 'ghost' in (p ...)");
  }
  {
    Task t = base;
    t.problem.goal = Condition::make_atom({"r", {}});
    EXPECT_EQ(error_of(t.domain, t.problem), "problem :goal: undefined predicate 'r'");
  }
  {
    Task t = base;
    t.problem.objects.push_back({"o", ""});
    EXPECT_EQ(error_of(t.domain, t.problem), "problem :objects: object 'o' is declared twice");
  }
  {
    Task t = base;
    t.domain.types = {{"a", "b"}, {"b", "a"}};
    EXPECT_NE(error_of(t.domain, t.problem).find("cycle"), std::string::npos);
  }
}

TEST(Grounder, LimitsAreClearErrors) {
  const Task t = parse(
      "(define (domain d) (:predicates (p ?x ?y)) (:action a :parameters (?x ?y) "
      ":precondition (and) :effect (p ?x ?y)))",
      "(define (problem x) (:domain d) (:objects o1 o2 o3 o4) (:init) (:goal (p o1 o2)))");
  GrounderOptions small;
  small.max_ground_actions = 10;
  EXPECT_EQ(
      error_of(t.domain, t.problem, small),
      "grounding action 'a': more than 10 ground actions (GrounderOptions::max_ground_actions)");
  small.max_ground_actions = 16;
  EXPECT_EQ(ground(t.domain, t.problem, small).actions.size(), 16u);

  // (or (p a1 b1) (p a2 b2)) x 12 has 2^12 disjuncts.
  Task wide = t;
  std::vector<Condition> conj;
  for (int i = 0; i < 12; ++i) {
    conj.push_back(Condition::make_or(
        {Condition::make_atom({"p", {"o1", "o2"}}), Condition::make_atom({"p", {"o2", "o3"}})}));
  }
  wide.domain.actions[0].precondition = Condition::make_and(conj);
  GrounderOptions few;
  few.max_disjuncts = 1000;
  EXPECT_NE(error_of(wide.domain, wide.problem, few).find("more than 1000 disjuncts"),
            std::string::npos);
}

TEST(Grounder, TimeLimitIsAGroundingTimeout) {
  // 5 parameters over 30 objects, none of whose 24 million bindings passes:
  // long to enumerate.
  std::string objects;
  for (int i = 0; i < 30; ++i) objects += " o" + std::to_string(i);
  const Task t = parse(
      "(define (domain slow) (:requirements :strips :negative-preconditions)"
      " (:predicates (blocked ?a) (p ?a ?b ?c ?d ?e))"
      " (:action a :parameters (?a ?b ?c ?d ?e) :precondition (not (blocked ?e))"
      " :effect (p ?a ?b ?c ?d ?e)))",
      "(define (problem x) (:domain slow) (:objects" + objects + ") (:init" +
          [&] {
            std::string init;
            for (int i = 0; i < 30; ++i) init += " (blocked o" + std::to_string(i) + ")";
            return init;
          }() +
          ") (:goal (p o1 o2 o3 o4 o5)))");
  GrounderOptions quick;
  quick.max_time_s = 0.02;
  try {
    ground(t.domain, t.problem, quick);
    ADD_FAILURE() << "no timeout";
  } catch (const GroundingTimeout& e) {
    EXPECT_NE(std::string(e.what()).find("GrounderOptions::max_time_s"), std::string::npos)
        << e.what();
  }
}

// ---- the PDDL semantics, state by state ---------------------------------------------------

TEST(GrounderSemantics, ParserSamples) {
  for (const char* name :
       {"blocksworld_typed", "blocksworld_untyped", "gripper", "logistics", "kitchen"}) {
    SCOPED_TRACE(name);
    expect_same_semantics(sample(name), 250);
  }
}

TEST(GrounderSemantics, LabWithEveryCondition) {
  const Task t = parse(kLabDomain, kLabProblem);
  const GroundTask g = ground(t.domain, t.problem);
  EXPECT_TRUE(g.solvable) << g.unsolvable_reason;
  EXPECT_TRUE(g.goal_atom.has_value());
  expect_same_semantics(t, 400);
}

TEST(GrounderSemantics, PlanningTestTasks) {
  const fs::path dir = kData / "planning";
  expect_same_semantics(
      load(dir / "micro_pick_place_domain.pddl", dir / "micro_pick_place_problem.pddl"), 40);
  for (const char* p :
       {"workshop_small", "workshop_broken_tool", "workshop_paint_twice_unsolvable"}) {
    SCOPED_TRACE(p);
    expect_same_semantics(load(dir / "equivalence" / "workshop_domain.pddl",
                               dir / "equivalence" / (std::string(p) + ".pddl")),
                          200);
  }
  const fs::path move = kData / "pddl";
  expect_same_semantics(load(move / "move_domain.pddl", move / "move_problem.pddl"), 100);
  expect_same_semantics(
      load(move / "move_domain.pddl", move / "move_disjunctive_goal_problem.pddl"), 100);
}

}  // namespace
