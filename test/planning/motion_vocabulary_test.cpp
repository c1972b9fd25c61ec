// MotionVocabulary: the motions file read with FILE:LINE errors, names matched
// loosely, and the bundled file covering the bundled recipes.
#include "foon/planning/motion_vocabulary.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/pddl/parser.hpp"

namespace foon {
namespace {

const std::string kSmall =
    "# two entries\n"
    "motions:\n"
    "  - names: [pick-and-place, \"put inside\"]  # placing\n"
    "    skills: [pick-from-cell, place-small]\n"
    "    goal: placement\n"
    "\n"
    "  - names: [pour, \"pour*\", \"scoop and pour*\",\n"
    "            add*]\n"
    "    skills: [pour]\n"
    "    goal: transfer\n";

std::filesystem::path bundled_vocabulary() {
  return std::filesystem::path(FOON_SOURCE_DIR) / "data" / "vocabulary" / "motions.yaml";
}

/// The message of the ParseError `text` raises ("" when none).
std::string parse_error(const std::string& text) {
  try {
    (void)MotionVocabulary::parse(text, "m.yaml");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(MotionVocabulary, FindsExactNamesIgnoringCaseSpacesUnderscoresAndHyphens) {
  const MotionVocabulary v = MotionVocabulary::parse(kSmall, "m.yaml");
  for (const char* name : {"pick-and-place", "Pick and Place", "pick_and_place", "PICK - AND place",
                           "put inside", "put-inside", "Put_Inside"}) {
    const auto entry = v.find(name);
    ASSERT_TRUE(entry) << name;
    EXPECT_EQ(entry->goal, MicroGoalKind::Placement) << name;
    EXPECT_EQ(entry->line, 3u);
    EXPECT_EQ(entry->skills, (std::vector<std::string>{"pick-from-cell", "place-small"}));
  }
  EXPECT_EQ(v.find("Put inside")->name, "put inside");
  EXPECT_FALSE(v.find("pick"));
  EXPECT_FALSE(v.find("pick-and-placed"));
  EXPECT_FALSE(v.find(""));
}

TEST(MotionVocabulary, StarNamesArePrefixPatternsAndTheLongestWins) {
  const MotionVocabulary v = MotionVocabulary::parse(kSmall, "m.yaml");
  EXPECT_EQ(v.find("pour")->name, "pour");  // exact before any pattern
  EXPECT_EQ(v.find("pour*")->name, "pour*");
  EXPECT_EQ(v.find("pour and stir")->name, "pour*");
  EXPECT_EQ(v.find("scoop and pour*")->name, "scoop and pour*");
  EXPECT_EQ(v.find("Scoop_and_pour")->name, "scoop and pour*");
  EXPECT_EQ(v.find("add*")->name, "add*");
  EXPECT_EQ(v.find("add")->name, "add*");
  EXPECT_EQ(v.find("add*")->goal, MicroGoalKind::Transfer);
  EXPECT_EQ(v.find("add")->line, 7u);
  EXPECT_FALSE(v.find("scoop"));
}

TEST(MotionVocabulary, SupportedNamesAreTheFileNamesInOrder) {
  const MotionVocabulary v = MotionVocabulary::parse(kSmall, "m.yaml");
  EXPECT_EQ(v.supported_names(), (std::vector<std::string>{"pick-and-place", "put inside", "pour",
                                                           "pour*", "scoop and pour*", "add*"}));
}

TEST(MotionVocabulary, GoalKindsHavePrintableNames) {
  for (MicroGoalKind kind :
       {MicroGoalKind::Placement, MicroGoalKind::Transfer, MicroGoalKind::Insertion,
        MicroGoalKind::Mixing, MicroGoalKind::Cutting})
    EXPECT_EQ(micro_goal_kind_from_string(to_string(kind)), kind);
  EXPECT_FALSE(micro_goal_kind_from_string("baking"));
}

TEST(MotionVocabulary, BadFilesNameTheLine) {
  EXPECT_EQ(parse_error(""), "m.yaml: empty: expected 'motions:' and entries");
  EXPECT_EQ(parse_error("moves:\n"), "m.yaml:1:1: unknown key 'moves' (expected motions)");
  EXPECT_EQ(parse_error("motions:\n"), "m.yaml: no motion entries");
  EXPECT_EQ(parse_error("motions:\n  - names: [pour]\n    skills: [pour]\n    goal: baking\n"),
            "m.yaml:4:11: goal: unknown kind 'baking' (expected one of placement, transfer, "
            "insertion, mixing, cutting)");
  EXPECT_EQ(parse_error("motions:\n  - names: [pour]\n    skill: [pour]\n"),
            "m.yaml:3:5: unknown key 'skill' (expected names, skills, goal)");
  EXPECT_EQ(parse_error("motions:\n  - names: [pour]\n    goal: transfer\n"
                        "  - names: [stir]\n    skills: [stir]\n    goal: mixing\n"),
            "m.yaml:2:5: the entry lacks 'skills'");
  EXPECT_EQ(parse_error("motions:\n  - names: []\n    skills: [pour]\n    goal: transfer\n"),
            "m.yaml:2:12: names: the list is empty");
  EXPECT_EQ(parse_error("motions:\n  - names: pour\n    skills: [pour]\n    goal: transfer\n"),
            "m.yaml:2:12: names: expected a list [a, b, ...]");
  EXPECT_EQ(parse_error("motions:\n  - names: [pour]\n    skills: [pour]\n    goal: transfer\n"
                        "  - names: [Pour]\n    skills: [pour]\n    goal: transfer\n"),
            "m.yaml:5:12: names: 'Pour' is already given on line 2");
  EXPECT_EQ(parse_error("motions:\n  names: [pour]\n"),
            "m.yaml:2:3: motions: expected a list of entries '- names: [...]'");
  // YAML syntax errors come from yaml-cpp, with their place.
  // (an unterminated quote runs to the end of the text)
  EXPECT_EQ(parse_error("motions:\n  - names: [\"pour]\n").rfind("m.yaml:3:", 0), 0u);
  EXPECT_EQ(parse_error("motions:\n  - names: [pour]\n    names: [stir]\n"),
            "m.yaml:3:5: 'names' is given twice in this entry");
}

TEST(MotionVocabulary, MissingFileIsAnIoError) {
  EXPECT_THROW((void)MotionVocabulary::load("/no/such/motions.yaml"), IoError);
}

TEST(MotionVocabulary, SkillsTheMicroDomainLacksNameTheEntry) {
  const pddl::Domain domain =
      pddl::parse_domain_file(std::string(FOON_SOURCE_DIR) + "/pddl/micro_domain.pddl");
  const MotionVocabulary v = MotionVocabulary::parse(
      "motions:\n  - names: [pour]\n    skills: [pour]\n    goal: transfer\n"
      "  - names: [bake]\n    skills: [bake-in-oven]\n    goal: mixing\n",
      "m.yaml");
  try {
    v.check_skills(domain);
    FAIL() << "bake-in-oven is not a micro action";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "m.yaml:5: skill 'bake-in-oven' is not an action of the micro domain 'foon-micro'");
  }
}

TEST(MotionVocabulary, BundledFileNamesOnlyMicroSkills) {
  const pddl::Domain domain =
      pddl::parse_domain_file(std::string(FOON_SOURCE_DIR) + "/pddl/micro_domain.pddl");
  EXPECT_NO_THROW(MotionVocabulary::load(bundled_vocabulary()).check_skills(domain));
}

TEST(MotionVocabulary, BundledFileCoversTheBundledRecipesAndTheDatasetSpellings) {
  const MotionVocabulary v = MotionVocabulary::load(bundled_vocabulary());
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(FOON_SOURCE_DIR) / "data" / "recipes")) {
    if (entry.path().extension() != ".txt") continue;
    const FoonGraph recipe = read_foon_file(entry.path());
    for (const FunctionalUnit& unit : recipe.units())
      EXPECT_TRUE(v.find(unit.motion.type)) << entry.path() << ": " << unit.motion.type;
  }
  // Spellings the public FOON dataset writes.
  const std::pair<const char*, MicroGoalKind> spellings[] = {
      {"pick-and-place", MicroGoalKind::Placement},
      {"pick-and-drop", MicroGoalKind::Placement},
      {"place", MicroGoalKind::Placement},
      {"put inside", MicroGoalKind::Placement},
      {"insert", MicroGoalKind::Insertion},
      {"pour", MicroGoalKind::Transfer},
      {"pour*", MicroGoalKind::Transfer},
      {"add*", MicroGoalKind::Transfer},
      {"scoop and pour", MicroGoalKind::Transfer},
      {"sprinkle", MicroGoalKind::Transfer},
      {"mix", MicroGoalKind::Mixing},
      {"mix*", MicroGoalKind::Mixing},
      {"stir", MicroGoalKind::Mixing},
      {"slice", MicroGoalKind::Cutting},
      {"dice", MicroGoalKind::Cutting},
      {"chop", MicroGoalKind::Cutting},
      {"cut", MicroGoalKind::Cutting}};
  for (const auto& [name, kind] : spellings) {
    const auto entry = v.find(name);
    ASSERT_TRUE(entry) << name;
    EXPECT_EQ(entry->goal, kind) << name;
  }
  for (const char* unsupported : {"cook", "bake", "turn on", "peel", "cut open"})
    EXPECT_FALSE(v.find(unsupported)) << unsupported;
}

}  // namespace
}  // namespace foon
