// Tests of the macro-level FOON -> PDDL translation (MacroTranslator).
#include "foon/planning/macro_translator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/pddl/writer.hpp"

namespace {

namespace fs = std::filesystem;
using foon::MacroTranslator;
using foon::pddl::Atom;

using AtomSet = std::set<Atom>;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path data_file(const std::string& name) {
  return fs::path(FOON_TEST_DATA_DIR) / "planning" / name;
}

Atom atom(const std::string& predicate, std::vector<std::string> args) {
  return Atom{predicate, std::move(args)};
}

// The atoms of a conjunction of atoms (what the translator writes).
AtomSet condition_atoms(const foon::pddl::Condition& condition) {
  AtomSet out;
  if (condition.kind == foon::pddl::Condition::Kind::Atom) {
    out.insert(condition.atom);
  } else {
    EXPECT_TRUE(condition.kind == foon::pddl::Condition::Kind::And ||
                condition.kind == foon::pddl::Condition::Kind::True)
        << "unexpected condition " << foon::pddl::write_condition(condition);
    for (const auto& child : condition.children) {
      EXPECT_EQ(child.kind, foon::pddl::Condition::Kind::Atom);
      out.insert(child.atom);
    }
  }
  return out;
}

AtomSet as_set(const std::vector<Atom>& atoms) { return {atoms.begin(), atoms.end()}; }

std::string show(const AtomSet& atoms) {
  std::string out;
  for (const auto& a : atoms) out += foon::pddl::write_atom(a) + " ";
  return out;
}

const foon::pddl::Action& action_named(const foon::MacroTranslation& t, const std::string& name) {
  for (const auto& action : t.domain.actions)
    if (action.name == name) return action;
  ADD_FAILURE() << "no action " << name;
  static const foon::pddl::Action none;
  return none;
}

bool has_constant(const foon::pddl::Domain& domain, const std::string& name) {
  return std::any_of(domain.constants.begin(), domain.constants.end(),
                     [&](const foon::pddl::TypedName& c) { return c.name == name; });
}

foon::MacroTranslation translate(const std::string& foon_text,
                                 foon::MacroTranslatorOptions options = {}) {
  return MacroTranslator(std::move(options)).translate(foon::read_foon_string(foon_text, "test"));
}

// ---- sanitize ------------------------------------------------------------------

TEST(MacroTranslatorSanitize, KeepsValidNamesAndReplacesTheRest) {
  EXPECT_EQ(MacroTranslator::sanitize("whole"), "whole");
  EXPECT_EQ(MacroTranslator::sanitize("half-peeled"), "half-peeled");
  EXPECT_EQ(MacroTranslator::sanitize("drinking glass"), "drinking_glass");
  EXPECT_EQ(MacroTranslator::sanitize("off (ready)"), "off_ready");
  EXPECT_EQ(MacroTranslator::sanitize("  Worcestershire   Sauce "), "worcestershire_sauce");
  EXPECT_EQ(MacroTranslator::sanitize("pour*"), "pour");
  EXPECT_EQ(MacroTranslator::sanitize("cr\xc3\xa8"
                                      "me fra\xc3\xae"
                                      "che"),
            "cr_me_fra_che");
  EXPECT_EQ(MacroTranslator::sanitize("salt&pepper"), "salt_pepper");
}

TEST(MacroTranslatorSanitize, PrefixesNamesNotStartingWithALetter) {
  EXPECT_EQ(MacroTranslator::sanitize("7up"), "o_7up");
  EXPECT_EQ(MacroTranslator::sanitize("-x"), "o_-x");
  EXPECT_EQ(MacroTranslator::sanitize("(2) eggs"), "o_2_eggs");
  EXPECT_EQ(MacroTranslator::sanitize(""), "unnamed");
  EXPECT_EQ(MacroTranslator::sanitize("***"), "unnamed");
}

TEST(MacroTranslatorSanitize, SuffixesPddlKeywords) {
  for (const std::string word : {"and", "or", "not", "either", "object", "forall", "exists", "when",
                                 "define", "domain", "problem", "imply"}) {
    const std::string name = MacroTranslator::sanitize(word);
    EXPECT_NE(name, word);
    EXPECT_EQ(name.rfind(word, 0), 0u) << name;
  }
  EXPECT_EQ(MacroTranslator::sanitize("And"), MacroTranslator::sanitize("and"));
  EXPECT_EQ(MacroTranslator::sanitize("android"), "android");
}

// ---- predicates of one node ----------------------------------------------------

TEST(MacroTranslatorPredicates, UnaryStatesAreSanitized) {
  foon::ObjectNode node;
  node.type = "potato";
  node.states = {{"141", "whole", std::nullopt, std::nullopt},
                 {"91", "half-peeled", std::nullopt, std::nullopt},
                 {"79", "off (ready)", std::nullopt, std::nullopt}};
  const AtomSet expected = {atom("is-whole", {"potato"}), atom("is-half-peeled", {"potato"}),
                            atom("is-off_ready", {"potato"}), atom("on", {"table", "potato"}),
                            atom("under", {"potato", "table"})};
  EXPECT_EQ(as_set(MacroTranslator::node_predicates(node)), expected);
}

TEST(MacroTranslatorPredicates, InOnUnderContainsEmpty) {
  foon::ObjectNode vodka;
  vodka.type = "vodka";
  vodka.states = {{"65", "in", std::string("bottle"), std::nullopt}};
  EXPECT_EQ(as_set(MacroTranslator::node_predicates(vodka)),
            (AtomSet{atom("in", {"bottle", "vodka"}), atom("under", {"vodka", "bottle"})}));

  foon::ObjectNode glass;
  glass.type = "glass";
  glass.states = {{"23", "contains", std::nullopt, std::vector<std::string>{"ice", "vodka"}}};
  EXPECT_EQ(as_set(MacroTranslator::node_predicates(glass)),
            (AtomSet{atom("in", {"glass", "ice"}), atom("under", {"ice", "glass"}),
                     atom("in", {"glass", "vodka"}), atom("under", {"vodka", "glass"}),
                     atom("on", {"table", "glass"}), atom("under", {"glass", "table"})}));

  foon::ObjectNode tray;  // `contains [x]` is `contains {x}`
  tray.type = "tray";
  tray.states = {{"23", "contains", std::string("parchment paper"), std::nullopt},
                 {"81", "on", std::string("stove"), std::nullopt}};
  EXPECT_EQ(
      as_set(MacroTranslator::node_predicates(tray)),
      (AtomSet{atom("in", {"tray", "parchment_paper"}), atom("under", {"parchment_paper", "tray"}),
               atom("on", {"stove", "tray"}), atom("under", {"tray", "stove"})}));

  foon::ObjectNode bowl;
  bowl.type = "bowl";
  bowl.states = {{"41", "empty", std::nullopt, std::nullopt}};
  EXPECT_EQ(as_set(MacroTranslator::node_predicates(bowl)),
            (AtomSet{atom("in", {"bowl", "air"}), atom("on", {"table", "bowl"}),
                     atom("under", {"bowl", "table"})}));

  foon::ObjectNode cup;
  cup.type = "measuring cup";
  cup.states = {{"135", "under", std::string("faucet"), std::nullopt}};
  EXPECT_EQ(as_set(MacroTranslator::node_predicates(cup)),
            (AtomSet{atom("under", {"measuring_cup", "faucet"}),
                     atom("on", {"faucet", "measuring_cup"})}));
}

TEST(MacroTranslatorPredicates, OnTableOnlyWithoutPlacement) {
  foon::ObjectNode faucet;  // `on` without a relative object is a unary state
  faucet.type = "faucet";
  faucet.states = {{"81", "on", std::nullopt, std::nullopt}};
  EXPECT_EQ(as_set(MacroTranslator::node_predicates(faucet)),
            (AtomSet{atom("is-on", {"faucet"}), atom("on", {"table", "faucet"}),
                     atom("under", {"faucet", "table"})}));

  foon::ObjectNode onion;
  onion.type = "onion";
  onion.states = {{"14", "chopped", std::nullopt, std::nullopt},
                  {"81", "on", std::string("cutting board"), std::nullopt}};
  EXPECT_EQ(as_set(MacroTranslator::node_predicates(onion)),
            (AtomSet{atom("is-chopped", {"onion"}), atom("on", {"cutting_board", "onion"}),
                     atom("under", {"onion", "cutting_board"})}));

  foon::ObjectNode table;
  table.type = "table";
  table.states = {{"16", "clean", std::nullopt, std::nullopt}};
  EXPECT_EQ(as_set(MacroTranslator::node_predicates(table)),
            (AtomSet{atom("is-clean", {"table"})}));

  foon::ObjectNode knife;  // no states at all
  knife.type = "knife";
  EXPECT_EQ(as_set(MacroTranslator::node_predicates(knife)),
            (AtomSet{atom("on", {"table", "knife"}), atom("under", {"knife", "table"})}));
}

// ---- the operator of Fig. 3 ------------------------------------------------------

TEST(MacroTranslatorGolden, PourVodkaIntoDrinkingGlassMatchesThePaper) {
  const auto graph = foon::read_foon_file(data_file("pour_vodka.txt"));
  const auto t = MacroTranslator().translate(graph);
  ASSERT_EQ(t.domain.actions.size(), 1u);
  ASSERT_EQ(t.operator_units, std::vector<std::size_t>{0});
  const auto& op = t.domain.actions[0];
  EXPECT_EQ(op.name, "pour_vodka_0");
  EXPECT_TRUE(op.parameters.empty());

  const AtomSet pre = {atom("in", {"drinking_glass", "air"}),
                       atom("on", {"table", "drinking_glass"}),
                       atom("under", {"drinking_glass", "table"}), atom("in", {"bottle", "vodka"}),
                       atom("under", {"vodka", "bottle"})};
  const AtomSet add = {
      atom("in", {"drinking_glass", "vodka"}), atom("under", {"vodka", "drinking_glass"}),
      atom("on", {"table", "drinking_glass"}), atom("under", {"drinking_glass", "table"})};
  const AtomSet del = {atom("in", {"drinking_glass", "air"}), atom("in", {"bottle", "vodka"}),
                       atom("under", {"vodka", "bottle"})};
  EXPECT_EQ(condition_atoms(op.precondition), pre) << show(condition_atoms(op.precondition));
  EXPECT_EQ(as_set(op.add), add) << show(as_set(op.add));
  EXPECT_EQ(as_set(op.del), del) << show(as_set(op.del));
  EXPECT_EQ(op.add.size(), add.size());
  EXPECT_EQ(op.del.size(), del.size());

  const std::string domain_text = foon::pddl::write_domain(t.domain);
  const std::string expected = read_text(data_file("pour_vodka_operator.pddl"));
  ASSERT_FALSE(expected.empty());
  EXPECT_NE(domain_text.find(expected), std::string::npos) << "expected operator:\n"
                                                           << expected << "domain written:\n"
                                                           << domain_text;

  // Start nodes: the empty glass on the table and the vodka in its bottle; the
  // goal (no '!' marks) is the outputs of the last unit.
  EXPECT_EQ(as_set(t.problem.init), pre);
  EXPECT_EQ(condition_atoms(t.problem.goal), add);
  EXPECT_TRUE(std::is_sorted(t.problem.init.begin(), t.problem.init.end()));
}

// ---- domain declarations -------------------------------------------------------------

constexpr const char* kSaladUnit =
    "O143\tcutting board\t0\n"
    "S16\tclean\n"
    "O448\ttomato\t1\n"
    "S141\twhole\n"
    "S65\tin\t[paper bag]\n"
    "M50\tpick-and-place\tAssumed\tAssumed\n"
    "O143\tcutting board\t0\n"
    "S23\tcontains\t{tomato}\n"
    "O448\ttomato\t1\n"
    "S141\twhole\n"
    "S81\ton\t[cutting board]\n"
    "//\n"
    "O448\ttomato\t0\n"
    "S141\twhole\n"
    "S81\ton\t[cutting board]\n"
    "O240\tknife\t1\n"
    "S16\tclean\n"
    "M26\tdice\tAssumed\tAssumed\n"
    "O448\ttomato\t0\n"
    "S37\tdiced\n"
    "S81\ton\t[cutting board]\n"
    "S142\twith\t[salt pepper mixture]\n"
    "//\n";

TEST(MacroTranslatorDomain, ConstantsIncludeEveryName) {
  const auto t = translate(kSaladUnit);
  for (const std::string name :
       {"cutting_board", "tomato", "knife", "paper_bag", "salt_pepper_mixture", "table", "air"})
    EXPECT_TRUE(has_constant(t.domain, name)) << name;
  for (const auto& c : t.domain.constants) EXPECT_EQ(c.type, "");
  std::vector<std::string> names;
  for (const auto& c : t.domain.constants) names.push_back(c.name);
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end()) << "duplicate constant";
  EXPECT_TRUE(t.problem.objects.empty());
}

TEST(MacroTranslatorDomain, PredicatesAndRequirements) {
  const auto t = translate(kSaladUnit);
  EXPECT_EQ(t.domain.requirements, std::vector<std::string>{"strips"});
  std::set<std::string> unary;
  for (const auto& p : t.domain.predicates) {
    if (p.name == "in" || p.name == "on" || p.name == "under") {
      EXPECT_EQ(p.parameters.size(), 2u) << p.name;
    } else {
      EXPECT_EQ(p.name.rfind("is-", 0), 0u) << p.name;
      EXPECT_EQ(p.parameters.size(), 1u) << p.name;
      unary.insert(p.name);
    }
  }
  EXPECT_EQ(t.domain.predicates.size(), 3u + unary.size());
  EXPECT_EQ(unary, (std::set<std::string>{"is-clean", "is-whole", "is-diced", "is-with"}));
  // Every atom the translator writes uses a declared predicate and constants.
  std::set<std::string> predicates;
  for (const auto& p : t.domain.predicates) predicates.insert(p.name);
  auto check = [&](const Atom& a) {
    EXPECT_TRUE(predicates.count(a.predicate)) << a.predicate;
    for (const auto& arg : a.args) EXPECT_TRUE(has_constant(t.domain, arg)) << arg;
  };
  for (const auto& op : t.domain.actions) {
    for (const auto& a : condition_atoms(op.precondition)) check(a);
    for (const auto& a : op.add) check(a);
    for (const auto& a : op.del) check(a);
  }
  for (const auto& a : t.problem.init) check(a);
  for (const auto& a : condition_atoms(t.problem.goal)) check(a);
  const std::string text = foon::pddl::write_domain(t.domain);
  EXPECT_EQ(text.find("negative-preconditions"), std::string::npos);
}

TEST(MacroTranslatorDomain, OperatorNamesUseMotionFocalObjectAndIndex) {
  const auto t = translate(kSaladUnit);
  ASSERT_EQ(t.domain.actions.size(), 2u);
  EXPECT_EQ(t.domain.actions[0].name, "pick-and-place_tomato_0");
  EXPECT_EQ(t.domain.actions[1].name, "dice_knife_1");  // the knife is the one in motion
  EXPECT_EQ(t.operator_units, (std::vector<std::size_t>{0, 1}));
  for (const auto& op : t.domain.actions) EXPECT_TRUE(op.parameters.empty());

  // No input in motion: the first input is the focal object.
  const auto u = translate(
      "O46\tbowl\t0\nS41\tempty\nO376\tsalt\t0\nS65\tin\t[shaker]\nM83\tsprinkle*\t1:00\t1:05\n"
      "O46\tbowl\t0\nS23\tcontains\t{salt}\n//\n");
  ASSERT_EQ(u.domain.actions.size(), 1u);
  EXPECT_EQ(u.domain.actions[0].name, "sprinkle_bowl_0");
}

TEST(MacroTranslatorDomain, NamesThatSanitizeAlikeStayDistinctAndDeterministic) {
  const std::string text =
      "O1\tdrinking glass\t0\nS41\tempty\nO2\tdrinking_glass\t1\nS65\tin\t[Drinking Glass]\n"
      "M54\tpour\tAssumed\tAssumed\n"
      "O1\tdrinking glass\t0\nS23\tcontains\t{drinking_glass}\n//\n";
  const auto a = translate(text);
  const auto b = translate(text);
  EXPECT_EQ(a.domain, b.domain);
  EXPECT_EQ(a.problem, b.problem);
  std::set<std::string> glasses;
  for (const auto& c : a.domain.constants)
    if (c.name.rfind("drinking_glass", 0) == 0) glasses.insert(c.name);
  // Three different FOON names, three different constants; the one already valid keeps its name.
  EXPECT_EQ(glasses,
            (std::set<std::string>{"drinking_glass", "drinking_glass_2", "drinking_glass_3"}));
  // Sorted order decides the rest: "Drinking Glass" < "drinking glass".
  const auto& op = a.domain.actions.at(0);
  const AtomSet pre = condition_atoms(op.precondition);
  EXPECT_EQ(pre, (AtomSet{atom("in", {"drinking_glass_3", "air"}),
                          atom("on", {"table", "drinking_glass_3"}),
                          atom("under", {"drinking_glass_3", "table"}),
                          atom("in", {"drinking_glass_2", "drinking_glass"}),
                          atom("under", {"drinking_glass", "drinking_glass_2"})}))
      << show(pre);
  EXPECT_EQ(as_set(op.add).count(atom("in", {"drinking_glass_3", "drinking_glass"})), 1u);

  // Two state names that sanitize alike get two predicates.
  const auto s = translate(
      "O1\tpotato\t0\nS1\thalf peeled\nS2\thalf_peeled\nM1\tpeel\tAssumed\tAssumed\n"
      "O1\tpotato\t0\nS3\tpeeled\n//\n");
  std::set<std::string> unary;
  for (const auto& p : s.domain.predicates)
    if (p.name.rfind("is-half", 0) == 0) unary.insert(p.name);
  EXPECT_EQ(unary, (std::set<std::string>{"is-half_peeled", "is-half_peeled_2"}));
}

TEST(MacroTranslatorDomain, KeywordNamesBecomeValidConstants) {
  const auto t = translate(
      "O1\tobject\t1\nS65\tin\t[and]\nO2\tbowl\t0\nS41\tempty\nM54\tpour\tAssumed\tAssumed\n"
      "O2\tbowl\t0\nS23\tcontains\t{object}\n//\n");
  EXPECT_FALSE(has_constant(t.domain, "object"));
  EXPECT_FALSE(has_constant(t.domain, "and"));
  EXPECT_TRUE(has_constant(t.domain, MacroTranslator::sanitize("object")));
  EXPECT_TRUE(has_constant(t.domain, MacroTranslator::sanitize("and")));
  EXPECT_EQ(t.domain.actions.at(0).name, "pour_" + MacroTranslator::sanitize("object") + "_0");
}

// ---- effects -------------------------------------------------------------------------

TEST(MacroTranslatorEffects, ToolNotAmongOutputsIsUnchanged) {
  const auto t = translate(kSaladUnit);
  const auto& dice = action_named(t, "dice_knife_1");
  const AtomSet pre = condition_atoms(dice.precondition);
  EXPECT_EQ(pre.count(atom("is-clean", {"knife"})), 1u);
  EXPECT_EQ(pre.count(atom("on", {"table", "knife"})), 1u);
  auto mentions_knife = [](const Atom& a) {
    return std::find(a.args.begin(), a.args.end(), "knife") != a.args.end();
  };
  for (const auto& a : dice.del) EXPECT_FALSE(mentions_knife(a)) << foon::pddl::write_atom(a);
  for (const auto& a : dice.add) EXPECT_FALSE(mentions_knife(a)) << foon::pddl::write_atom(a);
}

TEST(MacroTranslatorEffects, DroppedStatesAreDeletedAndKeptStatesAreNot) {
  const auto t = translate(kSaladUnit);
  const auto& dice = action_named(t, "dice_knife_1");
  EXPECT_EQ(as_set(dice.del), (AtomSet{atom("is-whole", {"tomato"})}));
  EXPECT_EQ(as_set(dice.add), (AtomSet{atom("is-diced", {"tomato"}), atom("is-with", {"tomato"}),
                                       atom("on", {"cutting_board", "tomato"}),
                                       atom("under", {"tomato", "cutting_board"})}));

  const auto& place = action_named(t, "pick-and-place_tomato_0");
  EXPECT_EQ(as_set(place.del),
            (AtomSet{atom("is-clean", {"cutting_board"}), atom("in", {"paper_bag", "tomato"}),
                     atom("under", {"tomato", "paper_bag"})}));
}

TEST(MacroTranslatorEffects, NothingAddedIsDeleted) {
  // The shaker still holds salt after sprinkling: the salt's move out of the
  // shaker must not delete (in shaker salt), which the shaker's output adds.
  const auto t = translate(
      "O46\tpan\t0\nS41\tempty\nO376\tsalt\t1\nS65\tin\t[shaker]\nO396\tshaker\t1\nS23\tcontains\t{"
      "salt}\n"
      "M83\tsprinkle\tAssumed\tAssumed\n"
      "O46\tpan\t0\nS23\tcontains\t{salt}\nO376\tsalt\t1\nS65\tin\t[pan]\n"
      "O396\tshaker\t1\nS23\tcontains\t{salt}\n//\n");
  const auto& op = t.domain.actions.at(0);
  EXPECT_EQ(op.name, "sprinkle_salt_0");
  const AtomSet add = as_set(op.add);
  for (const auto& a : op.del) EXPECT_EQ(add.count(a), 0u) << foon::pddl::write_atom(a);
  EXPECT_EQ(add.count(atom("in", {"shaker", "salt"})), 1u);
  EXPECT_EQ(as_set(op.del), (AtomSet{atom("in", {"pan", "air"})}));
}

TEST(MacroTranslatorEffects, DuplicateTypesAreMatchedInOrder) {
  // Two bowls in, one bowl out: the first input bowl becomes the output bowl,
  // the second (empty) bowl is unchanged.
  const auto t = translate(
      "O46\tbowl\t0\nS23\tcontains\t{flour}\nO46\tbowl\t0\nS41\tempty\nO416\tsugar\t1\nS65\tin\t["
      "cup]\n"
      "M46\tmix*\tAssumed\tAssumed\n"
      "O46\tbowl\t0\nS23\tcontains\t{flour,sugar}\nO416\tsugar\t1\nS65\tin\t[bowl]\n//\n");
  const auto& op = t.domain.actions.at(0);
  EXPECT_EQ(as_set(op.del),
            (AtomSet{atom("in", {"cup", "sugar"}), atom("under", {"sugar", "cup"})}));
  EXPECT_EQ(condition_atoms(op.precondition).count(atom("in", {"bowl", "air"})), 1u);
}

// ---- problem -----------------------------------------------------------------------------

TEST(MacroTranslatorProblem, InitFromStartNodesSortedAndDeduplicated) {
  const auto t = translate(kSaladUnit);
  EXPECT_TRUE(std::is_sorted(t.problem.init.begin(), t.problem.init.end()));
  EXPECT_EQ(std::adjacent_find(t.problem.init.begin(), t.problem.init.end()), t.problem.init.end());
  const AtomSet init = as_set(t.problem.init);
  const AtomSet expected = {atom("is-clean", {"cutting_board"}),
                            atom("on", {"table", "cutting_board"}),
                            atom("under", {"cutting_board", "table"}),
                            atom("is-whole", {"tomato"}),
                            atom("in", {"paper_bag", "tomato"}),
                            atom("under", {"tomato", "paper_bag"}),
                            atom("is-clean", {"knife"}),
                            atom("on", {"table", "knife"}),
                            atom("under", {"knife", "table"})};
  EXPECT_EQ(init, expected) << show(init);
}

constexpr const char* kTwoUnits =
    "O1\tbowl\t0\nS41\tempty\nO2\tflour\t1\nS65\tin\t[bag]\nM54\tpour\tAssumed\tAssumed\n"
    "O1\tbowl\t0\nS23\tcontains\t{flour}\nO2\tflour\t1\nS65\tin\t[bowl]\n//\n"
    "O1\tbowl\t0\nS23\tcontains\t{flour}\nO3\twater\t1\nS65\tin\t[cup]"
    "\nM54\tpour\tAssumed\tAssumed\n"
    "O1\tbowl\t0\nS23\tcontains\t{flour,water}\nO3\twater\t1\nS65\tin\t[bowl]\n//\n";

TEST(MacroTranslatorProblem, GoalDefaultsToOutputsOfLastUnit) {
  const auto t = translate(kTwoUnits);
  EXPECT_EQ(condition_atoms(t.problem.goal),
            (AtomSet{atom("in", {"bowl", "flour"}), atom("under", {"flour", "bowl"}),
                     atom("in", {"bowl", "water"}), atom("under", {"water", "bowl"}),
                     atom("on", {"table", "bowl"}), atom("under", {"bowl", "table"})}));
  EXPECT_EQ(t.problem.domain_name, t.domain.name);
  EXPECT_EQ(t.domain.name, "foon-macro");
  EXPECT_EQ(t.problem.name, "foon-macro-problem");
}

TEST(MacroTranslatorProblem, GoalPrecedenceOptionsThenMarksThenLastUnit) {
  // Mark the bowl of flour (output of the first unit) with '!'.
  std::string marked = kTwoUnits;
  const std::string first_output = "M54\tpour\tAssumed\tAssumed\nO1\tbowl\t0\n";
  const auto at = marked.find(first_output);
  ASSERT_NE(at, std::string::npos);
  marked.insert(at + first_output.size() - 1, "\t!");
  const auto by_mark = translate(marked);
  EXPECT_EQ(condition_atoms(by_mark.problem.goal),
            (AtomSet{atom("in", {"bowl", "flour"}), atom("under", {"flour", "bowl"}),
                     atom("on", {"table", "bowl"}), atom("under", {"bowl", "table"})}));

  // A goal in the options wins over the mark: the water in the bowl.
  foon::MacroTranslatorOptions options;
  options.goal = foon::ObjectGoal{"water", {"in"}};
  const auto by_option = translate(marked, options);
  EXPECT_EQ(condition_atoms(by_option.problem.goal),
            (AtomSet{atom("in", {"bowl", "water"}), atom("under", {"water", "bowl"})}));

  // A goal matching several nodes picks the one made by the latest unit.
  options.goal = foon::ObjectGoal{"bowl", {}};
  const auto latest = translate(kTwoUnits, options);
  EXPECT_EQ(condition_atoms(latest.problem.goal),
            (AtomSet{atom("in", {"bowl", "flour"}), atom("under", {"flour", "bowl"}),
                     atom("in", {"bowl", "water"}), atom("under", {"water", "bowl"}),
                     atom("on", {"table", "bowl"}), atom("under", {"bowl", "table"})}));
  // The start node (flour in its bag) also matches; the node a unit makes is preferred.
  options.goal = foon::ObjectGoal{"flour", {}};
  const auto flour = translate(kTwoUnits, options);
  EXPECT_EQ(condition_atoms(flour.problem.goal),
            (AtomSet{atom("in", {"bowl", "flour"}), atom("under", {"flour", "bowl"})}));
  // Only a start node matches: its predicates are the goal.
  options.goal = foon::ObjectGoal{"water", {}};
  const auto water = translate(
      "O1\tbowl\t0\nS41\tempty\nO3\twater\t1\nS65\tin\t[cup]\nM54\tpour\tAssumed\tAssumed\n"
      "O1\tbowl\t0\nS23\tcontains\t{water}\n//\n",
      options);
  EXPECT_EQ(condition_atoms(water.problem.goal),
            (AtomSet{atom("in", {"cup", "water"}), atom("under", {"water", "cup"})}));
}

TEST(MacroTranslatorProblem, LastUnitWithoutOutputsFallsBackToAnEarlierUnit) {
  foon::FoonGraph graph = foon::read_foon_string(kTwoUnits, "test");
  foon::FunctionalUnit wipe;
  wipe.inputs.push_back({graph.units().back().outputs.front().node, false, ""});
  wipe.motion.type = "wipe";
  graph.add_unit(wipe);
  const auto t = MacroTranslator().translate(graph);
  ASSERT_EQ(t.domain.actions.size(), 3u);
  EXPECT_EQ(t.domain.actions[2].name, "wipe_bowl_2");
  EXPECT_TRUE(t.domain.actions[2].add.empty());
  EXPECT_TRUE(t.domain.actions[2].del.empty());
  EXPECT_EQ(condition_atoms(t.problem.goal), condition_atoms(translate(kTwoUnits).problem.goal));
}

TEST(MacroTranslatorProblem, UnknownGoalIsAnInputErrorListingTypes) {
  foon::MacroTranslatorOptions options;
  options.goal = foon::ObjectGoal{"pancake", {}};
  try {
    translate(kTwoUnits, options);
    FAIL() << "expected foon::InputError";
  } catch (const foon::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pancake"), std::string::npos) << what;
    EXPECT_NE(what.find("bowl"), std::string::npos) << what;
    EXPECT_NE(what.find("flour"), std::string::npos) << what;
    EXPECT_NE(what.find("water"), std::string::npos) << what;
  }
  // A known type with a state it never has does not match either.
  options.goal = foon::ObjectGoal{"bowl", {"chopped"}};
  EXPECT_THROW(translate(kTwoUnits, options), foon::InputError);
}

TEST(MacroTranslatorProblem, EmptyGraphIsAnInputError) {
  EXPECT_THROW(MacroTranslator().translate(foon::FoonGraph{}), foon::InputError);
  EXPECT_THROW(translate("# Source:\tnothing here\n"), foon::InputError);
}

TEST(MacroTranslatorProblem, OptionsNameDomainAndProblem) {
  foon::MacroTranslatorOptions options;
  options.domain_name = "bloody-mary";
  options.problem_name = "make-bloody-mary";
  const auto t = translate(kTwoUnits, options);
  EXPECT_EQ(t.domain.name, "bloody-mary");
  EXPECT_EQ(t.problem.name, "make-bloody-mary");
  EXPECT_EQ(t.problem.domain_name, "bloody-mary");
}

}  // namespace
