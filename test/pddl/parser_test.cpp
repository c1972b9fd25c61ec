// Tests of the PDDL parser: the sample domains of test/data/pddl/parser (model
// contents, round trip through the writer, acceptance by Fast Downward), one bad
// file per error class (test/data/pddl/parser/bad: the first line of each names
// the expected "; expect: LINE:COLUMN: MESSAGE", an optional second line the
// domain a problem is checked against), and robustness on arbitrary input.
#include "foon/pddl/parser.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "foon/error.hpp"
#include "foon/pddl/model.hpp"
#include "foon/pddl/writer.hpp"
#include "foon/planning/fast_downward_planner.hpp"

namespace {

namespace fs = std::filesystem;
using foon::ParseError;
using foon::pddl::Atom;
using foon::pddl::Condition;
using foon::pddl::Domain;
using foon::pddl::parse_domain;
using foon::pddl::parse_domain_file;
using foon::pddl::parse_problem;
using foon::pddl::parse_problem_file;
using foon::pddl::Problem;
using foon::pddl::TypedName;
using Kind = Condition::Kind;

const fs::path kDataDir = fs::path(FOON_TEST_DATA_DIR) / "pddl" / "parser";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Sample {
  const char* name;
  const char* search;  ///< Fast Downward configuration that supports the sample
};

// kitchen's or/exists goal becomes an axiom in Fast Downward, which lmcut rejects.
const Sample kSamples[] = {
    {"blocksworld_typed", "astar(lmcut())"}, {"blocksworld_untyped", "astar(lmcut())"},
    {"gripper", "astar(lmcut())"},           {"logistics", "astar(lmcut())"},
    {"kitchen", "astar(blind())"},
};

fs::path domain_path(const std::string& sample) { return kDataDir / (sample + "_domain.pddl"); }
fs::path problem_path(const std::string& sample) { return kDataDir / (sample + "_problem.pddl"); }

const foon::pddl::Action* find_action(const Domain& d, const std::string& name) {
  for (const auto& a : d.actions) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

Atom atom(std::string p, std::vector<std::string> args = {}) {
  return Atom{std::move(p), std::move(args)};
}

/// The message of the ParseError that `f` throws ("" and a failure if none).
template <typename F>
ParseError parse_error_of(F f) {
  try {
    f();
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParseError thrown";
  return ParseError("", 0, 0, "");
}

// ---- sample domains: contents ---------------------------------------------------

TEST(ParserSamples, BlocksworldTyped) {
  const Domain d = parse_domain_file(domain_path("blocksworld_typed"));
  EXPECT_EQ(d.name, "blocksworld-typed");
  EXPECT_EQ(d.requirements, (std::vector<std::string>{"strips", "typing"}));
  EXPECT_EQ(d.types, (std::vector<TypedName>{{"block", ""}}));
  ASSERT_EQ(d.predicates.size(), 5u);
  EXPECT_EQ(d.predicates[0].name, "on");
  EXPECT_EQ(d.predicates[0].parameters, (std::vector<TypedName>{{"?x", "block"}, {"?y", "block"}}));
  EXPECT_EQ(d.predicates[0].comment, "?x is directly on ?y");
  EXPECT_TRUE(d.predicates[3].parameters.empty());
  ASSERT_EQ(d.actions.size(), 4u);

  const auto& pick = d.actions[0];
  EXPECT_EQ(pick.name, "pick-up");
  EXPECT_EQ(pick.comment, "Take a block from the table.");
  EXPECT_EQ(pick.parameters, (std::vector<TypedName>{{"?x", "block"}}));
  EXPECT_EQ(pick.precondition, Condition::make_and({Condition::make_atom(atom("clear", {"?x"})),
                                                    Condition::make_atom(atom("ontable", {"?x"})),
                                                    Condition::make_atom(atom("handempty"))}));
  EXPECT_EQ(pick.add, (std::vector<Atom>{atom("holding", {"?x"})}));
  EXPECT_EQ(pick.del,
            (std::vector<Atom>{atom("ontable", {"?x"}), atom("clear", {"?x"}), atom("handempty")}));
  // A single-atom precondition is that atom, not a conjunction.
  EXPECT_EQ(d.actions[1].precondition, Condition::make_atom(atom("holding", {"?x"})));

  const Problem p = parse_problem_file(problem_path("blocksworld_typed"), d);
  EXPECT_EQ(p.name, "bw-typed-4");
  EXPECT_EQ(p.domain_name, "blocksworld-typed");
  EXPECT_EQ(p.objects, (std::vector<TypedName>{
                           {"a", "block"}, {"b", "block"}, {"c", "block"}, {"d", "block"}}));
  EXPECT_EQ(p.init.size(), 9u);
  EXPECT_EQ(p.init.back(), atom("handempty"));
  EXPECT_EQ(p.goal, Condition::make_and({Condition::make_atom(atom("on", {"a", "b"})),
                                         Condition::make_atom(atom("on", {"b", "c"})),
                                         Condition::make_atom(atom("on", {"c", "d"}))}));
}

TEST(ParserSamples, BlocksworldUntypedIsCaseInsensitive) {
  const Domain d = parse_domain_file(domain_path("blocksworld_untyped"));
  EXPECT_EQ(d.name, "blocksworld");
  EXPECT_EQ(d.requirements,
            (std::vector<std::string>{"strips", "equality", "negative-preconditions"}));
  EXPECT_TRUE(d.types.empty());
  ASSERT_EQ(d.predicates.size(), 6u);
  EXPECT_EQ(d.predicates[1].name, "on-table");
  EXPECT_EQ(d.predicates[0].parameters, (std::vector<TypedName>{{"?x", ""}, {"?y", ""}}));
  const auto* put = find_action(d, "put");
  ASSERT_NE(put, nullptr);
  ASSERT_EQ(put->precondition.kind, Kind::And);
  ASSERT_EQ(put->precondition.children.size(), 5u);
  EXPECT_EQ(put->precondition.children[3], Condition::make_not(Condition::make_equals("?x", "?y")));
  EXPECT_EQ(put->precondition.children[4],
            Condition::make_not(Condition::make_atom(atom("holding", {"?y"}))));
  EXPECT_EQ(d.actions[0].comment, "");  // the file's header comment belongs to no action

  const Problem p = parse_problem_file(problem_path("blocksworld_untyped"), d);
  EXPECT_EQ(p.objects, (std::vector<TypedName>{{"a", ""}, {"b", ""}, {"c", ""}}));
}

TEST(ParserSamples, LogisticsTypeHierarchyAndConstants) {
  const Domain d = parse_domain_file(domain_path("logistics"));
  EXPECT_EQ(d.types, (std::vector<TypedName>{{"physobj", ""},
                                             {"city", ""},
                                             {"location", ""},
                                             {"package", "physobj"},
                                             {"vehicle", "physobj"},
                                             {"truck", "vehicle"},
                                             {"airplane", "vehicle"},
                                             {"airport", "location"}}));
  EXPECT_EQ(d.constants, (std::vector<TypedName>{{"hub", "airport"}}));
  const auto* fly = find_action(d, "fly-to-hub");
  ASSERT_NE(fly, nullptr);
  EXPECT_EQ(fly->add, (std::vector<Atom>{atom("at", {"?a", "hub"})}));
  const auto* drive = find_action(d, "drive");
  ASSERT_NE(drive, nullptr);
  EXPECT_EQ(drive->parameters,
            (std::vector<TypedName>{
                {"?t", "truck"}, {"?from", "location"}, {"?to", "location"}, {"?c", "city"}}));
  const Problem p = parse_problem_file(problem_path("logistics"), d);
  EXPECT_EQ(p.objects.size(), 10u);
  EXPECT_EQ(p.goal, Condition::make_atom(atom("at", {"parcel", "house2"})));
}

TEST(ParserSamples, KitchenConditions) {
  const Domain d = parse_domain_file(domain_path("kitchen"));
  const auto* chop = find_action(d, "chop");
  ASSERT_NE(chop, nullptr);
  EXPECT_EQ(chop->comment, "Chopping needs a knife in hand that is sharp or at least clean.");
  ASSERT_EQ(chop->precondition.kind, Kind::And);
  const Condition& ex = chop->precondition.children.at(2);
  EXPECT_EQ(ex, Condition::make_exists(
                    {{"?k", "knife"}},
                    Condition::make_and(
                        {Condition::make_atom(atom("holding", {"?k"})),
                         Condition::make_or({Condition::make_atom(atom("sharp", {"?k"})),
                                             Condition::make_atom(atom("clean", {"?k"}))})})));
  // imply is read as (or (not premise) conclusion)
  const auto* season = find_action(d, "season");
  ASSERT_NE(season, nullptr);
  EXPECT_EQ(
      season->precondition.children.at(2),
      Condition::make_or({Condition::make_not(Condition::make_atom(atom("chopped", {"?f"}))),
                          Condition::make_not(Condition::make_atom(atom("seasoned", {"?f"})))}));
  // a constant in a precondition
  const auto* wash = find_action(d, "wash");
  ASSERT_NE(wash, nullptr);
  EXPECT_EQ(wash->precondition.children.at(0), Condition::make_atom(atom("at", {"?t", "sink"})));
  EXPECT_EQ(wash->add, (std::vector<Atom>{atom("clean", {"?t"})}));
  EXPECT_TRUE(wash->del.empty());

  const Problem p = parse_problem_file(problem_path("kitchen"), d);
  ASSERT_EQ(p.goal.kind, Kind::And);
  EXPECT_EQ(p.goal.children.at(4),
            Condition::make_exists({{"?p", "place"}},
                                   Condition::make_atom(atom("at", {"knife1", "?p"}))));
}

TEST(ParserSamples, ProblemsParseWithoutTheirDomain) {
  for (const Sample& s : kSamples) {
    const Domain d = parse_domain_file(domain_path(s.name));
    EXPECT_EQ(parse_problem_file(problem_path(s.name)), parse_problem_file(problem_path(s.name), d))
        << s.name;
  }
}

// ---- round trip -----------------------------------------------------------------

TEST(ParserRoundTrip, WrittenSamplesReparseToEqualModels) {
  for (const Sample& s : kSamples) {
    SCOPED_TRACE(s.name);
    const Domain d = parse_domain_file(domain_path(s.name));
    const Problem p = parse_problem_file(problem_path(s.name), d);
    const std::string dtext = foon::pddl::write_domain(d);
    const std::string ptext = foon::pddl::write_problem(p);
    const Domain d2 = parse_domain(dtext, "written-domain.pddl");
    const Problem p2 = parse_problem(ptext, d2, "written-problem.pddl");
    EXPECT_EQ(d2, d) << dtext;
    EXPECT_EQ(p2, p) << ptext;
    // comments survive too (they are not part of operator==)
    for (std::size_t i = 0; i < d.actions.size(); ++i) {
      EXPECT_EQ(d2.actions[i].comment, d.actions[i].comment);
    }
    for (std::size_t i = 0; i < d.predicates.size(); ++i) {
      EXPECT_EQ(d2.predicates[i].comment, d.predicates[i].comment);
    }
    // a second round is a fixed point, byte for byte
    EXPECT_EQ(foon::pddl::write_domain(d2), dtext);
    EXPECT_EQ(foon::pddl::write_problem(p2), ptext);
  }
}

TEST(ParserRoundTrip, WriterNormalizesRequirements) {
  // The writer lists :strips first and adds requirements the model uses but does
  // not declare; everything else round-trips unchanged.
  const std::string text =
      "(define (domain r) (:requirements :typing) (:types t) (:predicates (p ?x - t))"
      " (:action a :parameters (?x - t) :precondition (or (p ?x) (not (p ?x))) :effect (p ?x)))";
  const Domain d = parse_domain(text);
  Domain d2 = parse_domain(foon::pddl::write_domain(d));
  for (const auto& r : d.requirements) {
    EXPECT_NE(std::find(d2.requirements.begin(), d2.requirements.end(), r), d2.requirements.end());
  }
  EXPECT_EQ(d2.requirements.front(), "strips");
  d2.requirements = d.requirements;
  EXPECT_EQ(d2, d);
}

TEST(ParserRoundTrip, FastDownwardAcceptsWrittenSamples) {
  for (const Sample& s : kSamples) {
    SCOPED_TRACE(s.name);
    const Domain d = parse_domain_file(domain_path(s.name));
    const Problem p = parse_problem_file(problem_path(s.name), d);
    foon::FastDownwardOptions options;
    options.backend = foon::FastDownwardOptions::Backend::Pddl;  // Fast Downward's own translator
    options.search = s.search;
    options.timeout_s = 120;
    options.validate_plans = true;
    foon::FastDownwardPlanner planner(options);
    const foon::PlanResult r = planner.solve(d, p);
    ASSERT_EQ(r.status, foon::PlanStatus::Solved)
        << foon::to_string(r.status) << ": " << r.message << "\n"
        << r.log;
    EXPECT_FALSE(r.steps.empty());
  }
}

// ---- bad files --------------------------------------------------------------------

struct Expectation {
  std::size_t line = 0;
  std::size_t column = 0;
  std::string message;
  std::string domain;  ///< for problem files
};

Expectation expectation_of(const fs::path& file) {
  std::istringstream in(read_text(file));
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  Expectation e;
  const std::string tag = "; expect: ";
  EXPECT_EQ(first.rfind(tag, 0), 0u) << file << " has no '; expect:' first line";
  std::istringstream rest(first.substr(tag.size()));
  char colon = 0;
  rest >> e.line >> colon >> e.column >> colon;
  rest.get();  // the space after "L:C:"
  std::getline(rest, e.message);
  const std::string dtag = "; domain: ";
  if (second.rfind(dtag, 0) == 0) e.domain = second.substr(dtag.size());
  return e;
}

TEST(ParserErrors, EveryBadFileFailsAtTheExpectedPlaceWithTheExpectedMessage) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kDataDir / "bad")) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 40u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const Expectation ex = expectation_of(file);
    const bool is_problem = file.filename().string().rfind("problem_", 0) == 0;
    const ParseError e = parse_error_of([&] {
      if (is_problem) {
        ASSERT_FALSE(ex.domain.empty());
        const Domain d = parse_domain_file(kDataDir / ex.domain);
        parse_problem_file(file, d);
      } else {
        parse_domain_file(file);
      }
    });
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), ex.line);
    EXPECT_EQ(e.column(), ex.column);
    EXPECT_EQ(e.message(), ex.message);
    EXPECT_EQ(std::string(e.what()), file.string() + ":" + std::to_string(ex.line) + ":" +
                                         std::to_string(ex.column) + ": " + ex.message);
  }
}

TEST(ParserErrors, MessagesNameTheSourceLineAndColumn) {
  const ParseError e = parse_error_of([] {
    parse_domain(
        "(define (domain d)\n  (:predicates (p))\n  (:action a :precondition (p) :effect (q)))",
        "domain.pddl");
  });
  EXPECT_STREQ(e.what(), "domain.pddl:3:41: undefined predicate 'q' in action 'a'");
}

TEST(ParserErrors, SyntaxErrorsSayWhatWasExpected) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"",
       "1:1: expected '(' to start the domain '(define (domain NAME) ...)' but found end of file"},
      {"   \n ; only a comment\n",
       "3:1: expected '(' to start the domain '(define (domain NAME) ...)' but found end of file"},
      {"(", "1:2: expected 'define' but found end of file"},
      {")", "1:1: expected '(' to start the domain '(define (domain NAME) ...)' but found ')'"},
      {"(define (domain))", "1:16: expected the domain name but found ')'"},
      {"(define (domain d) (:predicates (p) (:action a)))",
       "1:38: expected a predicate name but found ':action'"},
      {"(define (domain d) (:predicates (p)) (:action a :effect (and (p)",
       "1:65: expected '(' to start an effect or ')' to close '(and' but found end of file"},
      {"(define (domain d) (:predicates (p)) (:action a :precondition (and (p) :effect (p)))",
       "1:72: expected '(' to start a condition or ')' to close '(and' but found ':effect'"},
      {"(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x - ) :effect (p ?x)))",
       "1:70: expected a type name after '-' but found ')'"},
      {"(define (domain d) (:predicates (p ?x)) (:action a :parameters (x) :effect (p x)))",
       "1:65: expected a variable but found 'x' (variables start with '?')"},
      {"(define (domain d) (:predicates (p)) (:action a :effect (p)) (:action b :effect (p))) x",
       "1:87: unexpected 'x' after the end of the domain definition"},
      {"(define (domain d) (:types t) (:types u))", "1:32: second ':types' section"},
      {"(define (domain d) (:predicates (p)) (:action a :effect (p) :parameters ()))",
       "1:61: ':parameters' is out of place in action 'a' (the order is :parameters, "
       ":precondition, :effect, each at most once)"},
      {"(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x ?x) :effect (p ?x)))",
       "1:68: duplicate variable '?x' in action 'a'"},
      {"(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :precondition "
       "(exists () (p ?x)) :effect (p ?x)))",
       "1:92: 'exists' needs at least one variable"},
      {"(define (domain d) (:predicates (p)) (:action a :effect (not (and (p)))))",
       "1:63: only an atom can be negated in an effect, found 'and'"},
      {"(define (domain d) (:predicates (p)) (:action a :effect (or (p))))",
       "1:58: 'or' is not allowed in an effect (effects are atoms and (not atom), possibly in "
       "'and')"},
      {"(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :precondition "
       "(p (f ?x)) :effect (p ?x)))",
       "1:86: function terms are not supported (no :fluents): expected a term or ')' to close '(p' "
       "but found '('"},
      {"(define (domain d) (:requirements strips))",
       "1:35: expected a requirement such as ':strips' but found 'strips'"},
      {"(define (domain d) (:predicates (and ?x)))",
       "1:34: 'and' is reserved and cannot name a predicate"},
      {"(define (domain d) (:constraints (p)))",
       "1:21: constraints (':constraints') are not supported"},
      {"(define (domain d) (:foo))",
       "1:21: expected a domain section (:requirements, :types, :constants, :predicates, :action) "
       "but found ':foo'"},
      {"(define (problem p))",
       "1:10: expected 'domain' but found 'problem' (this is a problem file)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const ParseError e = parse_error_of([&] { parse_domain(c.text, "d.pddl"); });
    EXPECT_EQ(std::string(e.what()), std::string("d.pddl:") + c.message);
  }
}

TEST(ParserErrors, MissingFileIsIoError) {
  EXPECT_THROW(parse_domain_file(kDataDir / "no-such-file.pddl"), foon::IoError);
  EXPECT_THROW(parse_problem_file(kDataDir / "no-such-file.pddl"), foon::IoError);
}

TEST(ParserErrors, ProblemWithoutDomainStillChecksWhatItCan) {
  const ParseError e = parse_error_of([] {
    parse_problem("(define (problem p) (:domain d) (:objects a a) (:init) (:goal (p a)))",
                  "p.pddl");
  });
  EXPECT_STREQ(e.what(), "p.pddl:1:45: object 'a' is declared twice");
  const ParseError e2 = parse_error_of(
      [] { parse_problem("(define (problem p) (:domain d) (:init) (:goal (p ?x)))", "p.pddl"); });
  EXPECT_STREQ(e2.what(), "p.pddl:1:51: undefined variable '?x' in :goal");
  // Names, predicates and types are not checked without the domain.
  const Problem p = parse_problem(
      "(define (problem p) (:domain d) (:objects a - t) (:init (q a b)) (:goal (r c)))");
  EXPECT_EQ(p.init, (std::vector<Atom>{atom("q", {"a", "b"})}));
}

// ---- details of the accepted language ---------------------------------------------

TEST(ParserLanguage, EmptyAndMissingPreconditionsAreTrue) {
  const Domain d = parse_domain(
      "(define (domain d) (:predicates (p))\n"
      " (:action a :parameters () :precondition () :effect (p))\n"
      " (:action b :precondition (and) :effect (and))\n"
      " (:action c :effect ())\n"
      " (:action e))");
  ASSERT_EQ(d.actions.size(), 4u);
  for (const auto& a : d.actions) {
    EXPECT_EQ(a.precondition.kind, Kind::True) << a.name;
    EXPECT_TRUE(a.parameters.empty());
  }
  EXPECT_EQ(d.actions[0].add.size(), 1u);
  EXPECT_TRUE(d.actions[1].add.empty());
  EXPECT_TRUE(d.actions[3].del.empty());
}

TEST(ParserLanguage, NestedAndInEffectsIsFlattened) {
  const Domain d = parse_domain(
      "(define (domain d) (:predicates (p) (q) (r))"
      " (:action a :effect (and (p) (and (not (q)) (and (r))))))");
  EXPECT_EQ(d.actions[0].add, (std::vector<Atom>{atom("p"), atom("r")}));
  EXPECT_EQ(d.actions[0].del, (std::vector<Atom>{atom("q")}));
}

TEST(ParserLanguage, TypesMayBeUsedBeforeTheirSection) {
  const Domain d = parse_domain(
      "(define (domain d) (:predicates (p ?x - t)) (:constants k - t) (:types t - u u)"
      " (:action a :parameters (?x - t) :precondition (p k) :effect (p ?x)))");
  EXPECT_EQ(d.types, (std::vector<TypedName>{{"t", "u"}, {"u", ""}}));
  EXPECT_EQ(d.constants, (std::vector<TypedName>{{"k", "t"}}));
}

TEST(ParserLanguage, ObjectTypeIsTheEmptyType) {
  const Domain d = parse_domain(
      "(define (domain d) (:types object a - object) (:constants c - object)"
      " (:predicates (p ?x - object)))");
  EXPECT_EQ(d.types, (std::vector<TypedName>{{"a", ""}}));
  EXPECT_EQ(d.constants, (std::vector<TypedName>{{"c", ""}}));
  EXPECT_EQ(d.predicates[0].parameters, (std::vector<TypedName>{{"?x", ""}}));
}

TEST(ParserLanguage, ExistsVariablesMayShadowParameters) {
  const Domain d = parse_domain(
      "(define (domain d) (:predicates (p ?x))"
      " (:action a :parameters (?x) :precondition (exists (?x) (p ?x)) :effect (p ?x)))");
  EXPECT_EQ(d.actions[0].precondition.kind, Kind::Exists);
}

TEST(ParserLanguage, NegatedInitAtomsAreDropped) {
  const Domain d = parse_domain("(define (domain d) (:predicates (p ?x) (q)))");
  const Problem p = parse_problem(
      "(define (problem p) (:domain d) (:requirements :strips) (:objects a) (:init (q) (not (p a)))"
      " (:goal (and)))",
      d);
  EXPECT_EQ(p.init, (std::vector<Atom>{atom("q")}));
  EXPECT_EQ(p.goal.kind, Kind::True);
}

TEST(ParserLanguage, ProblemsMayUseDomainConstants) {
  const Domain d = parse_domain_file(domain_path("logistics"));
  const Problem p = parse_problem(
      "(define (problem p) (:domain logistics-hub) (:objects x - airplane)"
      " (:init (at x hub)) (:goal (not (at x hub))))",
      d);
  EXPECT_EQ(p.init, (std::vector<Atom>{atom("at", {"x", "hub"})}));
}

// ---- robustness ---------------------------------------------------------------------

TEST(ParserRobustness, EveryPrefixOfASampleFailsCleanly) {
  for (const char* sample : {"kitchen", "logistics"}) {
    const std::string text = read_text(domain_path(sample));
    std::size_t failures = 0;
    for (std::size_t n = 0; n < text.size(); ++n) {
      try {
        parse_domain(text.substr(0, n), "prefix.pddl");
      } catch (const ParseError& e) {
        ++failures;
        EXPECT_GT(e.line(), 0u);
      }
    }
    // Every prefix that ends before the final ')' is incomplete.
    EXPECT_EQ(failures, text.find_last_of(')') + 1);
    const std::string ptext = read_text(problem_path(sample));
    const Domain d = parse_domain(text);
    for (std::size_t n = 0; n < ptext.size(); ++n) {
      try {
        parse_problem(ptext.substr(0, n), d, "prefix.pddl");
      } catch (const ParseError&) {
      }
    }
  }
}

TEST(ParserRobustness, RandomBytesAndTokenSoupNeverCrash) {
  std::mt19937 rng(12345);
  const std::vector<std::string> vocab = {"(",
                                          ")",
                                          "(",
                                          ")",
                                          "define",
                                          "domain",
                                          "problem",
                                          ":requirements",
                                          ":strips",
                                          ":types",
                                          ":constants",
                                          ":predicates",
                                          ":action",
                                          ":parameters",
                                          ":precondition",
                                          ":effect",
                                          "and",
                                          "or",
                                          "not",
                                          "exists",
                                          "forall",
                                          "imply",
                                          "when",
                                          "=",
                                          "-",
                                          "?x",
                                          "?y",
                                          "a",
                                          "b",
                                          "t",
                                          ":domain",
                                          ":objects",
                                          ":init",
                                          ":goal",
                                          "either",
                                          "object",
                                          ";c\n",
                                          "\n",
                                          "\0",
                                          "1"};
  for (int round = 0; round < 3000; ++round) {
    std::string text;
    const int len = static_cast<int>(rng() % 120);
    if (round % 3 == 0) {
      for (int i = 0; i < len; ++i) text += static_cast<char>(rng() % 256);
    } else {
      text = round % 2 ? "(define (domain d) " : "(define (problem p) (:domain d) ";
      for (int i = 0; i < len; ++i) text += vocab[rng() % vocab.size()] + " ";
    }
    try {
      parse_domain(text);
    } catch (const ParseError&) {
    }
    try {
      parse_problem(text);
    } catch (const ParseError&) {
    }
  }
}

TEST(ParserRobustness, DeepNestingIsRejected) {
  std::string deep = "(define (domain d) (:predicates (p)) (:action a :precondition ";
  for (int i = 0; i < 100000; ++i) deep += "(not ";
  const ParseError e = parse_error_of([&] { parse_domain(deep); });
  EXPECT_NE(e.message().find("nesting deeper than"), std::string::npos) << e.what();

  std::string parens(100000, '(');
  EXPECT_THROW(parse_domain(parens), ParseError);
  EXPECT_THROW(parse_problem(parens), ParseError);

  // Nesting within the limit is fine.
  std::string ok = "(define (domain d) (:predicates (p)) (:action a :precondition ";
  for (int i = 0; i < 150; ++i) ok += "(not ";
  ok += "(p)" + std::string(150, ')') + " :effect (p)))";
  EXPECT_NO_THROW(parse_domain(ok));
}

TEST(ParserRobustness, NulByteInTheMiddleOfText) {
  std::string text = "(define (domain d) (:predicates (p)))";
  text.insert(10, 1, '\0');
  const ParseError e = parse_error_of([&] { parse_domain(text, "nul.pddl"); });
  EXPECT_EQ(e.line(), 1u);
  EXPECT_EQ(e.column(), 11u);
  // A NUL byte inside a comment is harmless.
  std::string commented = "; x comment\n(define (domain d))";
  commented[2] = '\0';
  EXPECT_NO_THROW(parse_domain(commented));
}

// ---- size (its parse time is measured in bench/pddl_backends_bench.cpp) ----------------

TEST(ParserScale, HundredActionDomain) {
  std::string text =
      "(define (domain big) (:requirements :strips :typing :negative-preconditions)\n"
      " (:types block place - object table - place)\n (:predicates";
  for (int i = 0; i < 20; ++i) text += " (p" + std::to_string(i) + " ?x - block ?y - place)";
  text += ")\n";
  for (int i = 0; i < 100; ++i) {
    const std::string a = std::to_string(i % 20), b = std::to_string((i + 7) % 20);
    text += " (:action act" + std::to_string(i) +
            " :parameters (?x - block ?y - place ?z - table)\n"
            "  :precondition (and (p" +
            a + " ?x ?y) (not (p" + b + " ?x ?z)) (p" + b + " ?x ?y))\n  :effect (and (p" + b +
            " ?x ?z) (not (p" + a + " ?x ?y))))\n";
  }
  text += ")";
  const Domain d = parse_domain(text);
  ASSERT_EQ(d.actions.size(), 100u);
  EXPECT_EQ(d.predicates.size(), 20u);
  EXPECT_EQ(d.actions[42].name, "act42");
  ASSERT_EQ(d.actions[42].parameters.size(), 3u);
  EXPECT_EQ(d.actions[42].parameters[2], (foon::pddl::TypedName{"?z", "table"}));
  ASSERT_EQ(d.actions[42].precondition.children.size(), 3u);
  EXPECT_EQ(d.actions[42].precondition.children[1].kind, foon::pddl::Condition::Kind::Not);
  EXPECT_EQ(d.actions[42].add, (std::vector<Atom>{atom("p9", {"?x", "?z"})}));
  EXPECT_EQ(d.actions[42].del, (std::vector<Atom>{atom("p2", {"?x", "?y"})}));
}

}  // namespace
