// Tests of the kitchen reading (a FOON read as a cook reads it), the in-order
// run of a macro translation and the explanation of a FOON without a plan.
#include "foon/planning/kitchen_reading.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "foon/graph/foon_reader.hpp"
#include "foon/planning/in_order_run.hpp"
#include "foon/planning/macro_translator.hpp"
#include "foon/planning/plan_explanation.hpp"

namespace {

namespace fs = std::filesystem;
using foon::KitchenRule;
using foon::pddl::Atom;

foon::MacroTranslation translate(const foon::KitchenReading& reading) {
  foon::MacroTranslatorOptions options;
  options.start_nodes = reading.start_nodes;
  return foon::MacroTranslator(options).translate(reading.graph);
}

bool has_init(const foon::MacroTranslation& t, const Atom& atom) {
  return std::find(t.problem.init.begin(), t.problem.init.end(), atom) != t.problem.init.end();
}

std::size_t count_rule(const foon::KitchenReading& reading, KitchenRule rule) {
  return static_cast<std::size_t>(
      std::count_if(reading.applied.begin(), reading.applied.end(),
                    [rule](const foon::KitchenEvidence& e) { return e.rule == rule; }));
}

// A bowl filled with cut carrot, the carrot scooped out into a cup (the bowl
// left dirty, not empty), then the bowl needed empty for the lemon juice.
const char* const kBowlNeededEmptyAgain =
    "O1\tbowl\t0\nS1\tempty\nO2\tcarrot\t1\nS2\tgrated\nM1\tpour\tAssumed\tAssumed\n"
    "O1\tbowl\t0\nS3\tcontains\t{carrot}\nO2\tcarrot\t0\nS2\tgrated\nS4\tin\t[bowl]\n//\n"
    "O1\tbowl\t0\nS3\tcontains\t{carrot}\nO2\tcarrot\t0\nS2\tgrated\nS4\tin\t[bowl]\n"
    "O3\tcup\t1\nS1\tempty\nM2\tscoop\tAssumed\tAssumed\n"
    "O3\tcup\t1\nS3\tcontains\t{carrot}\nO2\tcarrot\t0\nS2\tgrated\nS4\tin\t[cup]\n"
    "O1\tbowl\t0\nS5\tdirty\n//\n"
    "O4\tbottle\t1\nS3\tcontains\t{lemon juice}\nO5\tlemon juice\t1\nS4\tin\t[bottle]\n"
    "O1\tbowl\t0\nS1\tempty\nM3\tpour\tAssumed\tAssumed\n"
    "O1\tbowl\t0\nS3\tcontains\t{lemon juice}\nO5\tlemon juice\t0\nS4\tin\t[bowl]\n//\n";

TEST(KitchenReading, AFileThatFollowsInOrderIsTranslatedLiterally) {
  const foon::FoonGraph graph = foon::read_foon_string(
      "O1\tbowl\t0\nS1\tempty\nO2\tcarrot\t1\nS2\tgrated\nM1\tpour\tAssumed\tAssumed\n"
      "O1\tbowl\t0\nS3\tcontains\t{carrot}\nO2\tcarrot\t0\nS2\tgrated\nS4\tin\t[bowl]\n//\n");
  const foon::KitchenReading reading = foon::read_as_cook(graph);
  EXPECT_TRUE(reading.literal);
  EXPECT_TRUE(reading.applied.empty());
  EXPECT_EQ(reading.graph, graph);
  EXPECT_EQ(reading.start_nodes, graph.start_nodes());
}

TEST(KitchenReading, ABowlNeededEmptyAfterItWasFilledIsASecondBowl) {
  const foon::FoonGraph graph = foon::read_foon_string(kBowlNeededEmptyAgain);
  ASSERT_TRUE(foon::run_in_order(foon::MacroTranslator().translate(graph)).first_blocked);
  const foon::KitchenReading reading = foon::read_as_cook(graph);
  EXPECT_FALSE(reading.literal);
  ASSERT_EQ(count_rule(reading, KitchenRule::SecondInstance), 1u);
  const foon::KitchenEvidence& e = reading.applied.front();
  EXPECT_EQ(e.unit, 2u);
  EXPECT_EQ(e.object, "bowl");
  EXPECT_EQ(e.instance, "bowl#2");
  const foon::MacroTranslation t = translate(reading);
  EXPECT_TRUE(foon::run_in_order(t).follows());
  EXPECT_TRUE(has_init(t, {"in", {"bowl_2", "air"}}));
  EXPECT_TRUE(has_init(t, {"in", {"bowl", "air"}}));
  // The juice goes into the second bowl; the first keeps its history.
  const auto& last = t.domain.actions.back();
  EXPECT_NE(std::find(last.add.begin(), last.add.end(), Atom{"in", {"bowl_2", "lemon_juice"}}),
            last.add.end());
}

TEST(KitchenReading, EachRuleCanBeTurnedOff) {
  const foon::FoonGraph graph = foon::read_foon_string(kBowlNeededEmptyAgain);
  foon::KitchenRuleOptions options;
  options.second_instance = false;
  const foon::KitchenReading reading = foon::read_as_cook(graph, options);
  EXPECT_EQ(count_rule(reading, KitchenRule::SecondInstance), 0u);
  EXPECT_TRUE(foon::run_in_order(translate(reading)).first_blocked);
  foon::KitchenRuleOptions none;
  none.second_instance = none.ignore_cleanliness = none.later_input_as_start = false;
  EXPECT_TRUE(foon::read_as_cook(graph, none).literal);
}

TEST(KitchenReading, ADirtyToolIsUsedAgainWithoutWashing) {
  const foon::FoonGraph graph = foon::read_foon_string(
      "O1\tknife\t1\nS1\tclean\nO2\ttomato\t0\nS2\twhole\nM1\tslice\tAssumed\tAssumed\n"
      "O1\tknife\t1\nS3\tdirty\nO2\ttomato\t0\nS4\tsliced\n//\n"
      "O1\tknife\t1\nS1\tclean\nO3\tonion\t0\nS2\twhole\nM1\tslice\tAssumed\tAssumed\n"
      "O1\tknife\t1\nS3\tdirty\nO3\tonion\t0\nS4\tsliced\n//\n");
  const foon::KitchenReading reading = foon::read_as_cook(graph);
  ASSERT_EQ(count_rule(reading, KitchenRule::IgnoreCleanliness), 1u);
  EXPECT_EQ(reading.applied.front().instance, "knife");
  EXPECT_EQ(count_rule(reading, KitchenRule::SecondInstance), 0u);
  EXPECT_TRUE(foon::run_in_order(translate(reading)).follows());
}

TEST(KitchenReading, AnInputOnlyALaterUnitMakesIsThereAtTheStart) {
  // The oven is turned on first and off at the end: its `off` node is made
  // by the last unit only, so literally it is no start node.
  const foon::FoonGraph graph = foon::read_foon_string(
      "O1\toven\t1\nS1\toff\nM1\tturn on\tAssumed\tAssumed\nO1\toven\t1\nS2\ton\n//\n"
      "O1\toven\t1\nS2\ton\nO2\tbread\t0\nS3\traw\nM2\tbake\tAssumed\tAssumed\n"
      "O1\toven\t1\nS2\ton\nO2\tbread\t0\nS4\tbaked\n//\n"
      "O1\toven\t1\nS2\ton\nM3\tturn off\tAssumed\tAssumed\nO1\toven\t1\nS1\toff\n//\n");
  ASSERT_TRUE(foon::run_in_order(foon::MacroTranslator().translate(graph)).first_blocked);
  const foon::KitchenReading reading = foon::read_as_cook(graph);
  ASSERT_EQ(count_rule(reading, KitchenRule::LaterInputAsStart), 1u);
  EXPECT_EQ(reading.applied.front().unit, 0u);
  const foon::MacroTranslation t = translate(reading);
  EXPECT_TRUE(has_init(t, {"is-off", {"oven"}}));
  EXPECT_TRUE(foon::run_in_order(t).follows());
}

TEST(KitchenReading, InstanceNamesGiveTheirType) {
  EXPECT_EQ(foon::instance_type("bowl#2"), "bowl");
  EXPECT_EQ(foon::instance_type("mixing bowl#12"), "mixing bowl");
  EXPECT_EQ(foon::instance_type("bowl"), "bowl");
  EXPECT_EQ(foon::instance_type("bowl#"), "bowl#");
  EXPECT_EQ(foon::instance_type("bowl#a"), "bowl#a");
  EXPECT_TRUE(foon::is_cleanliness_state("Dirty "));
  EXPECT_FALSE(foon::is_cleanliness_state("sliced"));
}

TEST(PlanExplanation, NamesTheFirstUnitWhoseInputIsNotThereAndWhatWasLeft) {
  const foon::FoonGraph graph = foon::read_foon_string(kBowlNeededEmptyAgain);
  const foon::MacroTranslation literal = foon::MacroTranslator().translate(graph);
  const foon::PlanExplanation why = foon::explain_plan_failure(graph, literal);
  ASSERT_TRUE(why.blocked_unit);
  EXPECT_EQ(*why.blocked_unit, 2u);
  ASSERT_EQ(why.inputs.size(), 1u);
  EXPECT_EQ(why.inputs[0].object, "bowl");
  EXPECT_EQ(why.inputs[0].input, 2u);
  EXPECT_EQ(why.inputs[0].missing, (std::vector<Atom>{{"in", {"bowl", "air"}}}));
  EXPECT_NE(std::find(why.inputs[0].instead.begin(), why.inputs[0].instead.end(),
                      Atom{"is-dirty", {"bowl"}}),
            why.inputs[0].instead.end());
  ASSERT_TRUE(why.inputs[0].left_by);
  EXPECT_EQ(*why.inputs[0].left_by, 1u);
  EXPECT_EQ(foon::atoms_text(why.inputs[0].missing), "(in bowl air)");
}

TEST(PlanExplanation, AGoalUndoneByALaterUnitIsNamed) {
  const foon::FoonGraph graph = foon::read_foon_string(
      "O1\tbowl\t0\nS1\tempty\nO2\tegg\t1\nS2\twhole\nM1\tcrack\tAssumed\tAssumed\n"
      "O1\tbowl\t0\t!\nS3\tcontains\t{egg}\nO2\tegg\t0\nS4\tcracked\nS5\tin\t[bowl]\n//\n"
      "O1\tbowl\t0\nS3\tcontains\t{egg}\nO2\tegg\t0\nS4\tcracked\nS5\tin\t[bowl]\n"
      "O3\tpan\t1\nS1\tempty\nM2\tpour\tAssumed\tAssumed\n"
      "O3\tpan\t1\nS3\tcontains\t{egg}\nO2\tegg\t0\nS4\tcracked\nS5\tin\t[pan]\n"
      "O1\tbowl\t0\nS1\tempty\n//\n");
  // Read as a cook (the empty bowl the last unit leaves is there at the
  // start), every unit applies; the '!' bowl of the first unit is emptied.
  const foon::KitchenReading reading = foon::read_as_cook(graph);
  const foon::PlanExplanation why = foon::explain_plan_failure(reading.graph, translate(reading));
  EXPECT_FALSE(why.blocked_unit);
  EXPECT_NE(
      std::find(why.goal_missing.begin(), why.goal_missing.end(), Atom{"in", {"bowl", "egg"}}),
      why.goal_missing.end());
}

// The public dataset (FOON_DATASET_DIR): read as a cook, at least 80 of its
// files follow in file order (each unit finds its inputs, the goal holds at
// the end), so that each has a plan.
TEST(KitchenReadingDataset, MostFilesFollowInFileOrder) {
  const char* dir = std::getenv("FOON_DATASET_DIR");
  if (!dir || !*dir) GTEST_SKIP() << "FOON_DATASET_DIR not set";
  std::size_t files = 0, follow = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".txt") continue;
    ++files;
    foon::ReadOptions options;
    options.skip_invalid_units = true;
    const foon::FoonGraph graph = foon::read_foon_file(entry.path(), options);
    if (graph.units().empty()) continue;
    if (foon::run_in_order(translate(foon::read_as_cook(graph))).follows()) ++follow;
  }
  ASSERT_GT(files, 0u);
  EXPECT_GE(follow, 80u) << follow << " of " << files << " files follow in file order";
}

}  // namespace
