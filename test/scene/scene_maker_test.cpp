// Tests of make_scene(): the recipes' start objects become items and
// contents, instance suffixes and stacking, appliances left out, the grid
// within the robot's reach, the seed's effect, and more objects than cells.
#include "foon/scene/scene_maker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "foon/graph/foon_reader.hpp"
#include "foon/planning/instance_map.hpp"
#include "foon/scene/symbolic_scene.hpp"

namespace {

namespace fs = std::filesystem;
using namespace foon::sim;

const ObjectCatalogue& catalogue() {
  static const ObjectCatalogue c =
      load_object_catalogue_file((fs::path(FOON_SOURCE_DIR) / "data/objects.yaml").string());
  return c;
}

foon::FoonGraph recipe(const std::string& name) {
  return foon::read_foon_file(fs::path(FOON_SOURCE_DIR) / "data/recipes" / (name + ".txt"));
}

std::map<std::string, std::vector<std::string>> contents_by_name(const Scene& s) {
  std::map<std::string, std::vector<std::string>> out;
  for (const SceneObject& o : s.objects) out[o.name] = o.contents;
  return out;
}

TEST(SceneMaker, GreekSaladHasThePapersObjects) {
  const MadeScene made = make_scene(recipe("greek_salad"), catalogue());
  const std::map<std::string, std::vector<std::string>> expected = {
      {"cutting_board", {}},
      {"tomato", {}},
      {"cucumber", {}},
      {"knife", {}},
      {"mixing_bowl", {}},
      {"spoon", {}},
      {"bowl_black_olive", {"black olive"}},
      {"bowl_feta_cheese", {"feta cheese"}},
      {"salt_shaker_salt", {"salt"}},
      {"pepper_shaker_black_pepper", {"black pepper"}},
      {"bottle_olive_oil", {"olive oil"}}};
  EXPECT_EQ(contents_by_name(made.scene), expected);
  EXPECT_TRUE(made.left_out.empty());
  EXPECT_NO_THROW(validate_scene(made.scene));
  EXPECT_EQ(made.robot_package, "iiwa7");
}

TEST(SceneMaker, BloodyMarysCupsAreToldApartByTheirContents) {
  const MadeScene made = make_scene(recipe("bloody_mary"), catalogue());
  const SymbolicScene symbolic = symbolic_scene(made.scene);
  const foon::InstanceMap instances(symbolic.world);
  EXPECT_EQ(instances.candidates("cup").size(), 3u);
  EXPECT_EQ(instances.resolve("cup", std::string("ice")), "cup_ice");
  EXPECT_EQ(instances.resolve("cup", std::string("lemon_juice")), "cup_lemon_juice");
  EXPECT_EQ(instances.resolve("bottle"), "bottle_vodka");
  EXPECT_EQ(instances.resolve("drinking_glass"), "drinking_glass");
  EXPECT_TRUE(instances.holds("can", "tomato_juice"));
}

TEST(SceneMaker, EveryCellCentreIsWithinTheRobotsReach) {
  for (const char* name : {"greek_salad", "bloody_mary"}) {
    const MadeScene made = make_scene(recipe(name), catalogue());
    const Scene& s = made.scene;
    for (const Cell& c : s.cells) {
      const Eigen::Vector3d centre =
          T_world_table(s.table) * Eigen::Vector3d(c.centre_table_m.x(), c.centre_table_m.y(), 0);
      const double d = std::hypot(centre.x() - s.robot.x_m, centre.y() - s.robot.y_m);
      EXPECT_GE(d, s.robot.min_reach_m) << name << " " << c.name;
      EXPECT_LE(d, s.robot.reach_m) << name << " " << c.name;
    }
  }
}

TEST(SceneMaker, TheSeedVariesTheCellsAndTheSameSeedGivesTheSameScene) {
  SceneMakerOptions a;
  a.seed = 1;
  SceneMakerOptions b;
  b.seed = 2;
  const foon::FoonGraph g = recipe("greek_salad");
  const auto cells = [](const Scene& s) {
    std::map<std::string, std::string> out;
    for (const SceneObject& o : s.objects) out[o.name] = o.cell;
    return out;
  };
  EXPECT_EQ(cells(make_scene(g, catalogue(), a).scene), cells(make_scene(g, catalogue(), a).scene));
  bool differs = false;
  for (std::uint64_t seed = 2; seed < 6 && !differs; ++seed) {
    b.seed = seed;
    differs =
        cells(make_scene(g, catalogue(), a).scene) != cells(make_scene(g, catalogue(), b).scene);
  }
  EXPECT_TRUE(differs);
}

const char* kSuffixedRecipe =
    "O1\tbowl\t0\nS1\tempty\nO2\tbowl#2\t0\nS1\tempty\nO3\tstove\t0\nS2\toff\n"
    "O4\ttomato\t1\nS3\twhole\nS4\ton\t[cutting board]\nO5\tcutting board\t0\nS5\tclean\n"
    "O6\tsugar\t1\nS6\tgranulated\n"
    "M1\tmix\tAssumed\tAssumed\nO1\tbowl\t0\nS7\tcontains\t{tomato,sugar}\n//\n";

TEST(SceneMaker, InstanceSuffixesStackingAppliancesAndIngredientsOnTheirOwn) {
  const MadeScene made = make_scene(foon::read_foon_string(kSuffixedRecipe), catalogue());
  const Scene& s = made.scene;
  const SceneObject* second = s.find_object("bowl_2");
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(second->type, "bowl");
  EXPECT_EQ(second->foon_name.value_or(""), "bowl#2");
  ASSERT_NE(s.find_object("bowl"), nullptr);
  EXPECT_FALSE(s.find_object("bowl")->foon_name);
  EXPECT_EQ(s.find_object("stove"), nullptr);
  ASSERT_NE(s.find_object("tomato"), nullptr);
  EXPECT_EQ(s.find_object("tomato")->on_object, "cutting_board");
  // Sugar, an ingredient in no container, starts in a bowl of its own.
  ASSERT_NE(s.find_object("bowl_sugar"), nullptr);
  EXPECT_EQ(s.find_object("bowl_sugar")->contents, std::vector<std::string>{"sugar"});
  std::map<std::string, std::string> uses;
  for (const MadeType& t : made.types) uses[t.type] = to_string(t.use);
  EXPECT_EQ(uses["stove"], "left out (appliance)");
  EXPECT_EQ(uses["sugar"], "contents");
  const foon::InstanceMap instances(symbolic_scene(s).world);
  EXPECT_EQ(instances.resolve("bowl_2"), "bowl_2");
}

TEST(SceneMaker, TheCallerMayNameTheStartNodes) {
  const foon::FoonGraph g = foon::read_foon_string(kSuffixedRecipe);
  SceneMakerOptions options;
  options.start_nodes = std::vector<foon::NodeIndex>{0};
  const MadeScene made = make_scene(g, catalogue(), options);
  ASSERT_EQ(made.scene.objects.size(), 1u);
  EXPECT_EQ(made.scene.objects[0].name, "bowl");
  options.start_nodes = std::vector<foon::NodeIndex>{99};
  EXPECT_THROW(make_scene(g, catalogue(), options), foon::InputError);
}

TEST(SceneMaker, MoreObjectsThanCellsWithinReachAreLeftOutAndTheSceneStaysValid) {
  std::string text;
  for (int k = 0; k < 40; ++k) text += "O1\tcup#" + std::to_string(k) + "\t0\nS1\tempty\n";
  text += "M1\tlook\tAssumed\tAssumed\nO1\tcup#0\t0\nS2\tseen\n//\n";
  const MadeScene made = make_scene(foon::read_foon_string(text), catalogue());
  EXPECT_FALSE(made.left_out.empty());
  EXPECT_GT(made.scene.objects.size(), 15u);
  EXPECT_EQ(made.scene.objects.size() + made.left_out.size(), 40u);
  EXPECT_GE(made.scene.table.grid.rows.size(), 2u);
  EXPECT_NO_THROW(validate_scene(made.scene));
  // The one cup a unit uses keeps its cell, whatever the seed.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SceneMakerOptions options;
    options.seed = seed;
    const MadeScene again = make_scene(foon::read_foon_string(text), catalogue(), options);
    EXPECT_NE(again.scene.find_object("cup_0"), nullptr) << seed;
  }
}

}  // namespace

namespace {

// A tomato dropped into a bowl: the catalogue's bowl is small, but the micro
// domain puts food items into wide containers only, so the bowl is made wide.
TEST(SceneMaker, AContainerAFoodItemIsPutIntoIsWide) {
  const foon::FoonGraph graph = foon::read_foon_string(
      "O1\tbowl\t0\nS1\tempty\nO2\ttomato\t1\nS2\twhole\nM1\tpick-and-drop\tAssumed\tAssumed\n"
      "O1\tbowl\t0\nS3\tcontains\t{tomato}\nO2\ttomato\t0\nS2\twhole\nS4\tin\t[bowl]\n//\n");
  ASSERT_NE(catalogue().classify("bowl").model->category, SizeCategory::Wide);
  const MadeScene made = make_scene(graph, catalogue());
  bool found = false;
  for (const SceneObject& o : made.scene.objects)
    if (o.type == "bowl") {
      found = true;
      EXPECT_EQ(o.category, SizeCategory::Wide);
      ASSERT_TRUE(o.container);
    }
  EXPECT_TRUE(found);
  // An ingredient poured into a bowl leaves the bowl as the catalogue has it.
  const foon::FoonGraph poured = foon::read_foon_string(
      "O1\tbowl\t0\nS1\tempty\nO2\tcup\t1\nS3\tcontains\t{water}\nO3\twater\t0\nS4\tin\t[cup]\n"
      "M1\tpour\tAssumed\tAssumed\n"
      "O1\tbowl\t0\nS3\tcontains\t{water}\nO3\twater\t0\nS4\tin\t[bowl]\nO2\tcup\t1\nS1\tempty\n//"
      "\n");
  for (const SceneObject& o : make_scene(poured, catalogue()).scene.objects)
    if (o.type == "bowl") {
      EXPECT_EQ(o.category, catalogue().classify("bowl").model->category);
    }
}

}  // namespace
