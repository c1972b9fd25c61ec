// Tests of the object catalogue: data/objects.yaml loads, classify() reports
// exact entries, class rules (the longest wins), role defaults, instance
// suffixes and types no entry matches; bad files are refused with their lines.
#include "foon/scene/object_catalogue.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "foon/graph/foon_reader.hpp"

namespace {

namespace fs = std::filesystem;
using namespace foon::sim;

const std::string kCatalogue = (fs::path(FOON_SOURCE_DIR) / "data/objects.yaml").string();

const ObjectCatalogue& catalogue() {
  static const ObjectCatalogue c = load_object_catalogue_file(kCatalogue);
  return c;
}

std::vector<SceneProblem> problems_of(const std::string& yaml) {
  try {
    load_object_catalogue_string(yaml, "cat.yaml");
  } catch (const CatalogueError& e) {
    EXPECT_EQ(e.file(), "cat.yaml");
    return e.problems();
  }
  ADD_FAILURE() << "the catalogue loaded";
  return {};
}

bool has_problem(const std::vector<SceneProblem>& problems, std::size_t line,
                 const std::string& text) {
  for (const auto& p : problems)
    if (p.line == line && p.message.find(text) != std::string::npos) return true;
  return false;
}

const std::string kHeader =
    "cell_sizes: {small: [0.12, 0.12], long: [0.25, 0.12], wide: [0.25, 0.25]}\n"
    "defaults:\n"
    "  food: {category: small, shape: cylinder, radius: 0.03, length: 0.05, mass: 0.1}\n"
    "objects:\n";

TEST(ObjectCatalogue, ExactEntriesWinOverClassRules) {
  const Classification c = catalogue().classify("mixing bowl");
  EXPECT_EQ(c.match, CatalogueMatch::Exact);
  ASSERT_NE(c.entry, nullptr);
  EXPECT_EQ(c.entry->type, "mixing bowl");
  EXPECT_EQ(c.role, ObjectRole::Container);
  ASSERT_TRUE(c.model);
  EXPECT_EQ(c.model->category, SizeCategory::Wide);
  EXPECT_TRUE(c.model->container);
}

TEST(ObjectCatalogue, ClassRulesMatchTheEndOfATypeAndTheLongestWins) {
  const Classification salad = catalogue().classify("salad bowl");
  EXPECT_EQ(salad.match, CatalogueMatch::ClassRule);
  ASSERT_NE(salad.entry, nullptr);
  EXPECT_EQ(salad.entry->type, "* bowl");
  const ObjectCatalogue c = load_object_catalogue_string(
      kHeader +
      "  - {type: '* cup', role: container, category: small, shape: cylinder, radius: 0.03, "
      "length: 0.05, mass: 0.1, container: {wall: 0.002, bottom: 0.003}}\n"
      "  - {type: '* tea cup', role: stirrer}\n"
      "  - {type: 'cup *', role: utensil}\n");
  EXPECT_EQ(c.classify("green tea cup").entry->type, "* tea cup");
  EXPECT_EQ(c.classify("paper cup").entry->type, "* cup");
  EXPECT_EQ(c.classify("cup holder").entry->type, "cup *");
  EXPECT_EQ(c.classify("cup").match, CatalogueMatch::None);  // a rule needs more than its text
}

TEST(ObjectCatalogue, AnEntryWithoutAShapeTakesItsRolesDefault) {
  const Classification c = catalogue().classify("salt shaker");
  EXPECT_EQ(c.role, ObjectRole::Shaker);
  EXPECT_TRUE(c.model_from_role_default);
  ASSERT_TRUE(c.model);
  EXPECT_TRUE(c.model->container);
  const Classification knife = catalogue().classify("knife");
  EXPECT_FALSE(knife.model_from_role_default);
}

TEST(ObjectCatalogue, TheInstanceSuffixIsNotPartOfTheType) {
  EXPECT_EQ(strip_instance_suffix("bowl#2"), "bowl");
  EXPECT_EQ(strip_instance_suffix("bowl"), "bowl");
  const Classification c = catalogue().classify("bowl#2");
  EXPECT_EQ(c.type, "bowl");
  EXPECT_EQ(c.match, CatalogueMatch::Exact);
}

TEST(ObjectCatalogue, UnknownTypesTakeTheFallbackRoleAndItsDefault) {
  const Classification c = catalogue().classify("dragon fruit");
  EXPECT_EQ(c.match, CatalogueMatch::None);
  EXPECT_EQ(c.entry, nullptr);
  EXPECT_EQ(c.role, catalogue().fallback_role());
  EXPECT_TRUE(c.model_from_role_default);
  ASSERT_TRUE(c.model);
}

TEST(ObjectCatalogue, IngredientsAndAppliancesHaveNoModel) {
  const Classification salt = catalogue().classify("salt");
  EXPECT_EQ(salt.role, ObjectRole::Ingredient);
  EXPECT_FALSE(salt.model);
  EXPECT_EQ(salt.held_in.value_or(""), "salt shaker");
  EXPECT_EQ(catalogue().classify("stove").role, ObjectRole::Appliance);
  EXPECT_FALSE(catalogue().classify("stove").model);
}

TEST(ObjectCatalogue, CoversTheStartObjectsOfTheRecipes) {
  for (const char* recipe : {"greek_salad", "bloody_mary"}) {
    const foon::FoonGraph g = foon::read_foon_file(fs::path(FOON_SOURCE_DIR) / "data/recipes" /
                                                   (std::string(recipe) + ".txt"));
    for (const foon::NodeIndex i : g.start_nodes()) {
      const foon::ObjectNode& node = g.object(i);
      EXPECT_NE(catalogue().classify(node.type).match, CatalogueMatch::None) << node.type;
      for (const foon::ObjectState& s : node.states) {
        if (s.relative_object) {
          EXPECT_NE(catalogue().classify(*s.relative_object).match, CatalogueMatch::None)
              << *s.relative_object;
        }
      }
    }
  }
}

TEST(ObjectCatalogue, CoversTheContainersAndUtensilsTheDatasetNamesMostOften) {
  // The twenty types the FOON dataset most often puts things in or on.
  for (const char* type :
       {"bowl",           "stove",         "cutting board", "pan",         "pot",   "plate",
        "baking tray",    "measuring cup", "oven",          "spoon",       "grill", "salad bowl",
        "container",      "bottle",        "packet",        "blender jar", "jar",   "strainer",
        "drinking glass", "shaker"})
    EXPECT_NE(catalogue().classify(type).match, CatalogueMatch::None) << type;
}

TEST(ObjectCatalogue, ProblemsAreReportedTogetherWithTheirLines) {
  const auto problems = problems_of(
      kHeader +
      "  - {type: tub, role: bucket}\n"  // line 5
      "  - {type: plank, role: board, category: small, shape: box, size: [0.3, 0.1, 0.01], "
      "mass: 0.2}\n"                                      // line 6
      "  - {type: salt, role: ingredient, shape: box}\n"  // line 7
      "  - {type: cup, role: container, colour: red}\n"   // line 8
      "  - {type: cup, role: container}\n");              // line 9
  EXPECT_TRUE(has_problem(problems, 5, "role: expected container")) << problems.size();
  EXPECT_TRUE(has_problem(problems, 6, "does not fit"));
  EXPECT_TRUE(has_problem(problems, 7, "has no physical model"));
  EXPECT_TRUE(has_problem(problems, 8, "unknown key 'colour'"));
  EXPECT_TRUE(has_problem(problems, 9, "type given twice"));
}

TEST(ObjectCatalogue, ErrorsNameTheFileLineAndColumn) {
  try {
    load_object_catalogue_string(kHeader + "  - {type: tub, role: bucket}\n", "cat.yaml");
    FAIL() << "loaded";
  } catch (const foon::ParseError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cat.yaml:5:", 0), 0u) << e.what();
  }
  EXPECT_THROW(load_object_catalogue_string("objects: [", "cat.yaml"), CatalogueError);
  EXPECT_THROW(load_object_catalogue_file("/nonexistent/objects.yaml"), foon::IoError);
}

}  // namespace
