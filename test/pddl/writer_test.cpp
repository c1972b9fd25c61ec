// Tests of the PDDL writer: golden texts, and a typed domain with constants,
// negative preconditions, disjunction, existentials and equality solved by the
// real Fast Downward.
#include "foon/pddl/writer.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "foon/error.hpp"
#include "foon/pddl/model.hpp"
#include "foon/planning/fast_downward_planner.hpp"

namespace {

namespace fs = std::filesystem;
using foon::pddl::Action;
using foon::pddl::Atom;
using foon::pddl::Condition;
using foon::pddl::Domain;
using foon::pddl::PredicateSchema;
using foon::pddl::Problem;
using foon::pddl::TypedName;

Condition atom(const std::string& predicate, std::vector<std::string> args = {}) {
  return Condition::make_atom(Atom{predicate, std::move(args)});
}

/// A small kitchen: food is picked from containers and put into clean (or
/// already used) containers other than the table; a bowl with food can be mixed.
Domain kitchen_domain() {
  Domain d;
  d.name = "kitchen";
  d.requirements = {"typing"};
  d.types = {{"container", ""}, {"food", ""}, {"bowl", "container"}, {"cup", "container"}};
  d.constants = {{"table", "container"}, {"air", ""}};
  d.predicates = {
      {"at", {{"?f", "food"}, {"?c", "container"}}, "food ?f is in or on ?c"},
      {"clean", {{"?c", "container"}}, ""},
      {"handempty", {}, "the hand\nholds nothing"},
      {"holding", {{"?f", "food"}}, ""},
      {"mixed", {{"?c", "container"}}, ""},
  };

  Action pick;
  pick.name = "pick";
  pick.parameters = {{"?f", "food"}, {"?c", "container"}};
  pick.precondition = Condition::make_and({atom("at", {"?f", "?c"}), atom("handempty")});
  pick.add = {{"holding", {"?f"}}};
  pick.del = {{"at", {"?f", "?c"}}, {"handempty", {}}};

  Action put;
  put.name = "put";
  put.comment = "into a clean container, or one that already holds food";
  put.parameters = {{"?f", "food"}, {"?c", "container"}};
  put.precondition = Condition::make_and(
      {atom("holding", {"?f"}), Condition::make_not(Condition::make_equals("?c", "table")),
       Condition::make_or({atom("clean", {"?c"}),
                           Condition::make_exists({{"?g", "food"}}, atom("at", {"?g", "?c"}))})});
  put.add = {{"at", {"?f", "?c"}}, {"handempty", {}}};
  put.del = {{"holding", {"?f"}}};

  Action mix;
  mix.name = "mix";
  mix.parameters = {{"?c", "bowl"}};
  mix.precondition =
      Condition::make_and({Condition::make_exists({{"?f", "food"}}, atom("at", {"?f", "?c"})),
                           Condition::make_not(atom("mixed", {"?c"})), atom("handempty")});
  mix.add = {{"mixed", {"?c"}}};

  Action wait;
  wait.name = "wait";
  wait.comment = "does nothing\n\nat all";

  d.actions = {pick, put, mix, wait};
  return d;
}

Problem kitchen_problem() {
  Problem p;
  p.name = "batter";
  p.domain_name = "kitchen";
  p.objects = {{"egg", "food"}, {"flour", "food"}, {"b1", "bowl"}, {"c1", "cup"}};
  p.init = {
      {"at", {"egg", "table"}}, {"at", {"flour", "table"}}, {"handempty", {}}, {"clean", {"b1"}}};
  p.goal = Condition::make_and(
      {atom("at", {"egg", "b1"}), atom("at", {"flour", "b1"}), atom("mixed", {"b1"})});
  return p;
}

constexpr const char* kKitchenDomain = R"((define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions :existential-preconditions :equality)
  (:types
    container food - object
    bowl cup - container
  )
  (:constants
    table - container
    air - object
  )
  (:predicates
    (at ?f - food ?c - container)  ; food ?f is in or on ?c
    (clean ?c - container)
    (handempty)  ; the hand holds nothing
    (holding ?f - food)
    (mixed ?c - container)
  )
  (:action pick
    :parameters (?f - food ?c - container)
    :precondition (and
      (at ?f ?c)
      (handempty)
    )
    :effect (and
      (holding ?f)
      (not (at ?f ?c))
      (not (handempty))
    )
  )
  ; into a clean container, or one that already holds food
  (:action put
    :parameters (?f - food ?c - container)
    :precondition (and
      (holding ?f)
      (not (= ?c table))
      (or (clean ?c) (exists (?g - food) (at ?g ?c)))
    )
    :effect (and
      (at ?f ?c)
      (handempty)
      (not (holding ?f))
    )
  )
  (:action mix
    :parameters (?c - bowl)
    :precondition (and
      (exists (?f - food) (at ?f ?c))
      (not (mixed ?c))
      (handempty)
    )
    :effect (and
      (mixed ?c)
    )
  )
  ; does nothing
  ;
  ; at all
  (:action wait
    :parameters ()
    :precondition (and)
    :effect (and)
  )
)
)";

constexpr const char* kKitchenProblem = R"((define (problem batter)
  (:domain kitchen)
  (:objects
    egg flour - food
    b1 - bowl
    c1 - cup
  )
  (:init
    (at egg table)
    (at flour table)
    (handempty)
    (clean b1)
  )
  (:goal (and
    (at egg b1)
    (at flour b1)
    (mixed b1)
  ))
)
)";

TEST(PddlWriter, TypedDomainGolden) {
  EXPECT_EQ(foon::pddl::write_domain(kitchen_domain()), kKitchenDomain);
}

TEST(PddlWriter, ProblemGolden) {
  EXPECT_EQ(foon::pddl::write_problem(kitchen_problem()), kKitchenProblem);
}

TEST(PddlWriter, IsDeterministic) {
  EXPECT_EQ(foon::pddl::write_domain(kitchen_domain()), foon::pddl::write_domain(kitchen_domain()));
  EXPECT_EQ(foon::pddl::write_problem(kitchen_problem()),
            foon::pddl::write_problem(kitchen_problem()));
}

TEST(PddlWriter, UntypedDomainHasNoTypesSection) {
  Domain d;
  d.name = "blocks";
  d.constants = {{"table", ""}};
  d.predicates = {{"on", {{"?x", ""}, {"?y", ""}}, ""}, {"clear", {{"?x", ""}}, ""}};
  Action a;
  a.name = "stack";
  a.parameters = {{"?x", ""}, {"?y", ""}};
  a.precondition = Condition::make_and({atom("clear", {"?x"}), atom("clear", {"?y"})});
  a.add = {{"on", {"?x", "?y"}}};
  a.del = {{"clear", {"?y"}}};
  d.actions = {a};
  EXPECT_EQ(foon::pddl::write_domain(d),
            "(define (domain blocks)\n"
            "  (:requirements :strips)\n"
            "  (:constants\n"
            "    table\n"
            "  )\n"
            "  (:predicates\n"
            "    (on ?x ?y)\n"
            "    (clear ?x)\n"
            "  )\n"
            "  (:action stack\n"
            "    :parameters (?x ?y)\n"
            "    :precondition (and\n"
            "      (clear ?x)\n"
            "      (clear ?y)\n"
            "    )\n"
            "    :effect (and\n"
            "      (on ?x ?y)\n"
            "      (not (clear ?y))\n"
            "    )\n"
            "  )\n"
            ")\n");

  Problem p;
  p.name = "b";
  p.domain_name = "blocks";
  p.objects = {{"a", ""}, {"b", ""}};
  p.goal = atom("on", {"a", "b"});
  EXPECT_EQ(foon::pddl::write_problem(p),
            "(define (problem b)\n"
            "  (:domain blocks)\n"
            "  (:objects\n"
            "    a b\n"
            "  )\n"
            "  (:init)\n"
            "  (:goal (on a b))\n"
            ")\n");
}

TEST(PddlWriter, EmptySectionsAndRequirementsWithoutDuplicates) {
  Domain d;
  d.name = "empty";
  d.requirements = {"strips", ":typing", "typing", "adl"};
  EXPECT_EQ(foon::pddl::write_domain(d),
            "(define (domain empty)\n"
            "  (:requirements :strips :typing :adl)\n"
            "  (:predicates)\n"
            ")\n");
  Problem p;
  p.name = "p";
  p.domain_name = "empty";
  EXPECT_EQ(foon::pddl::write_problem(p),
            "(define (problem p)\n"
            "  (:domain empty)\n"
            "  (:objects)\n"
            "  (:init)\n"
            "  (:goal (and))\n"
            ")\n");
}

TEST(PddlWriter, ConditionsAndAtoms) {
  using foon::pddl::write_atom;
  using foon::pddl::write_condition;
  EXPECT_EQ(write_atom(Atom{"handempty", {}}), "(handempty)");
  EXPECT_EQ(write_atom(Atom{"on", {"a", "?b"}}), "(on a ?b)");
  EXPECT_EQ(write_condition(Condition::make_true()), "(and)");
  EXPECT_EQ(write_condition(Condition::make_and({})), "(and)");
  EXPECT_EQ(write_condition(atom("p", {"x"})), "(p x)");
  EXPECT_EQ(write_condition(Condition::make_equals("?a", "b")), "(= ?a b)");
  EXPECT_EQ(write_condition(Condition::make_not(Condition::make_equals("?a", "b"))),
            "(not (= ?a b))");
  EXPECT_EQ(write_condition(Condition::make_or({atom("p"), Condition::make_not(atom("q"))})),
            "(or (p) (not (q)))");
  EXPECT_EQ(
      write_condition(Condition::make_and({atom("p"), Condition::make_or({atom("q"), atom("r")})})),
      "(and (p) (or (q) (r)))");
  EXPECT_EQ(write_condition(
                Condition::make_exists({{"?x", "loc"}, {"?y", "loc"}}, atom("c", {"?x", "?y"}))),
            "(exists (?x ?y - loc) (c ?x ?y))");
  // An untyped variable before a typed one must not take the later type.
  EXPECT_EQ(
      write_condition(Condition::make_exists({{"?x", ""}, {"?y", "loc"}}, atom("c", {"?x", "?y"}))),
      "(exists (?x - object ?y - loc) (c ?x ?y))");
  EXPECT_EQ(write_condition(Condition::make_exists({{"?x", ""}}, atom("p", {"?x"}))),
            "(exists (?x) (p ?x))");
}

TEST(PddlWriter, ParametersKeepTheirOrder) {
  Domain d;
  d.name = "order";
  d.types = {{"a", ""}, {"b", ""}};
  d.predicates = {{"p", {{"?x", "a"}, {"?y", "b"}, {"?z", "a"}}, ""}};
  const std::string text = foon::pddl::write_domain(d);
  EXPECT_NE(text.find("    (p ?x - a ?y - b ?z - a)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  (:types\n    a b - object\n  )\n"), std::string::npos) << text;
}

TEST(PddlWriter, ObjectTypeIsNotRedeclared) {
  Domain d;
  d.name = "t";
  d.types = {{"object", ""}, {"thing", "object"}};
  const std::string text = foon::pddl::write_domain(d);
  EXPECT_NE(text.find("  (:types\n    thing - object\n  )\n"), std::string::npos) << text;
}

// ---- accepted and solved by Fast Downward ------------------------------------------

TEST(PddlWriter, KitchenIsSolvedByFastDownward) {
  foon::FastDownwardOptions options;
  options.backend =
      foon::FastDownwardOptions::Backend::Pddl;  // the written text, read by Fast Downward
  options.validate_plans = true;
  options.timeout_s = 120;
  foon::FastDownwardPlanner planner(options);
  const fs::path driver = planner.resolved_driver();
  std::error_code ec;
  ASSERT_TRUE(!driver.empty() && fs::is_regular_file(driver, ec))
      << "Fast Downward is needed by this test but was not found (resolved driver: '"
      << driver.string() << "'). Run scripts/setup.sh and reconfigure, or `pip install "
      << "up-fast-downward==1.0.0` and set FOON_FAST_DOWNWARD to its fast-downward.py.";

  const foon::PlanResult r = planner.solve(kitchen_domain(), kitchen_problem());
  ASSERT_EQ(r.status, foon::PlanStatus::Solved) << r.message << "\n" << r.log;
  // pick egg, put egg b1, pick flour, put flour b1, mix b1 (in some valid order).
  ASSERT_EQ(r.steps.size(), 5u);
  EXPECT_DOUBLE_EQ(r.cost, 5.0);
  std::multiset<std::string> steps;
  for (const auto& s : r.steps) steps.insert(s.text());
  EXPECT_EQ(steps,
            (std::multiset<std::string>{"(pick egg table)", "(put egg b1)", "(pick flour table)",
                                        "(put flour b1)", "(mix b1)"}));

  // The existential: a dirty bowl that already holds flour takes the egg.
  Problem into_used = kitchen_problem();
  into_used.init = {{"holding", {"egg"}}, {"at", {"flour", "b1"}}};
  into_used.goal = atom("at", {"egg", "b1"});
  const foon::PlanResult e = planner.solve(kitchen_domain(), into_used);
  ASSERT_EQ(e.status, foon::PlanStatus::Solved) << e.message << "\n" << e.log;
  EXPECT_EQ(e.steps, (std::vector<foon::pddl::PlanStep>{{"put", {"egg", "b1"}}}));

  // The equality: nothing may be put on the table, so only (not (= ?c table))
  // makes this unsolvable (the table holds flour, which satisfies the exists).
  Problem onto_table = kitchen_problem();
  onto_table.init = {{"holding", {"egg"}}, {"at", {"flour", "table"}}};
  onto_table.goal = Condition::make_and({atom("at", {"egg", "table"}), atom("handempty")});
  const foon::PlanResult u = planner.solve(kitchen_domain(), onto_table);
  EXPECT_EQ(u.status, foon::PlanStatus::Unsolvable) << u.message << "\n" << u.log;
}

// ---- write_text_file_atomically ---------------------------------------------------

fs::path scratch_dir(const std::string& tag) {
  const char* env = std::getenv("FOON_TEST_TMP");
  fs::path root = (env != nullptr && *env != '\0') ? fs::path(env) : fs::temp_directory_path();
  fs::create_directories(root);
  std::string tmpl = (root / ("pddl-writer-" + tag + "-XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (::mkdtemp(buf.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return buf.data();
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  return out;
}

TEST(PddlWriteFile, WritesAndReplacesAtomically) {
  const fs::path dir = scratch_dir("ok");
  const fs::path file = dir / "domain.pddl";
  foon::pddl::write_text_file_atomically(file, "first\n");
  EXPECT_EQ(read_text(file), "first\n");
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  foon::pddl::write_text_file_atomically(file, "second, longer\n");
  EXPECT_EQ(read_text(file), "second, longer\n");
  // The mode of the replaced file is kept.
  EXPECT_EQ(fs::status(file).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"domain.pddl"});  // no temporary left
  fs::remove_all(dir);
}

TEST(PddlWriteFile, NewFileGetsTheUsualMode) {
  const fs::path dir = scratch_dir("mode");
  const mode_t old = ::umask(022);
  foon::pddl::write_text_file_atomically(dir / "a.pddl", "x");
  ::umask(old);
  EXPECT_EQ(fs::status(dir / "a.pddl").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                fs::perms::others_read);
  fs::remove_all(dir);
}

TEST(PddlWriteFile, MissingDirectoryThrowsIoError) {
  const fs::path dir = scratch_dir("missing");
  const fs::path file = dir / "no" / "such" / "dir" / "domain.pddl";
  try {
    foon::pddl::write_text_file_atomically(file, "text");
    FAIL() << "no exception";
  } catch (const foon::IoError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
  fs::remove_all(dir);
}

TEST(PddlWriteFile, FailedRenameLeavesNoPartialFile) {
  const fs::path dir = scratch_dir("rename");
  const fs::path target = dir / "occupied";
  fs::create_directories(target / "child");  // a non-empty directory cannot be replaced
  EXPECT_THROW(foon::pddl::write_text_file_atomically(target, "text"), foon::IoError);
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"occupied"});
  EXPECT_TRUE(fs::is_directory(target));
  fs::remove_all(dir);
}

}  // namespace
