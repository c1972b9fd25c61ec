// Tests of the scene files and their loader: the two recipe scenes' contents,
// the cell grid, every class of error (reported together, with lines), and
// randomization (deterministic per seed, valid, doing what its block says).
#include "foon/scene/scene_loader.hpp"

#include <gtest/gtest.h>

#include <pthread.h>
#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "foon/error.hpp"
#include "foon/scene/scene.hpp"
#include "foon/scene/symbolic_scene.hpp"
#include "sim_test_scenes.hpp"

namespace {

namespace fs = std::filesystem;
using namespace foon::sim;

const std::string kBloodyMary =
    (fs::path(FOON_SOURCE_DIR) / "data/scenes/bloody_mary.yaml").string();
const std::string kGreekSalad =
    (fs::path(FOON_SOURCE_DIR) / "data/scenes/greek_salad.yaml").string();

/// The problems of a scene text that must not load.
std::vector<SceneProblem> problems_of(const std::string& yaml) {
  try {
    load_scene_string(yaml, "test.yaml");
  } catch (const SceneError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "the scene loaded";
  return {};
}

/// Whether some problem is on `line` and its message contains `text`.
bool has_problem(const std::vector<SceneProblem>& problems, std::size_t line,
                 const std::string& text) {
  for (const auto& p : problems)
    if (p.line == line && p.message.find(text) != std::string::npos) return true;
  return false;
}

std::string dump(const std::vector<SceneProblem>& problems) {
  std::string out;
  for (const auto& p : problems)
    out += std::to_string(p.line) + ":" + std::to_string(p.column) + ": " + p.message + "\n";
  return out;
}

TEST(SceneLoader, BloodyMaryHasThePapersObjects) {
  const Scene s = load_scene_file(kBloodyMary);
  EXPECT_EQ(s.name, "bloody_mary");
  EXPECT_EQ(s.source_file, kBloodyMary);
  const std::map<std::string, std::string> expected_types = {
      {"bottle_vodka", "bottle"},
      {"cup_worcestershire_sauce", "cup"},
      {"shaker_black_pepper", "pepper shaker"},
      {"cup_lemon_juice", "cup"},
      {"drinking_glass", "drinking glass"},
      {"celery", "celery"},
      {"knife", "knife"},
      {"spoon", "spoon"},
      {"shaker_salt", "salt shaker"},
      {"can_tomato_juice", "can"},
      {"cup_ice", "cup"},
      {"obstacle_box_1", "box"},
      {"obstacle_box_2", "box"}};
  ASSERT_EQ(s.objects.size(), expected_types.size());
  for (const auto& [name, type] : expected_types) {
    const SceneObject* o = s.find_object(name);
    ASSERT_NE(o, nullptr) << name;
    EXPECT_EQ(o->type, type) << name;
  }
  const SceneObject& vodka = *s.find_object("bottle_vodka");
  EXPECT_EQ(vodka.category, SizeCategory::Small);
  EXPECT_EQ(vodka.shape.kind, Shape::Kind::Cylinder);
  EXPECT_DOUBLE_EQ(vodka.shape.radius_m, 0.035);
  EXPECT_DOUBLE_EQ(vodka.shape.length_m, 0.28);
  EXPECT_DOUBLE_EQ(vodka.mass_kg, 1.2);
  ASSERT_TRUE(vodka.container.has_value());
  EXPECT_DOUBLE_EQ(vodka.container->opening_m.x(), 0.020);
  EXPECT_EQ(vodka.contents, std::vector<std::string>{"vodka"});
  EXPECT_EQ(vodka.cell, "cell_1_2");
  EXPECT_EQ(s.find_object("cup_worcestershire_sauce")->contents,
            std::vector<std::string>{"worcestershire sauce"});
  // An open cup's opening is its inside.
  const SceneObject& glass = *s.find_object("drinking_glass");
  EXPECT_NEAR(glass.container->opening_m.x(), 2 * 0.037 - 2 * 0.003, 1e-12);
  EXPECT_TRUE(glass.contents.empty());
  EXPECT_EQ(s.find_object("knife")->category, SizeCategory::Long);
  EXPECT_FALSE(s.find_object("knife")->container.has_value());
  EXPECT_EQ(s.robot.urdf, "robots/iiwa7/iiwa7.urdf");
  EXPECT_DOUBLE_EQ(s.robot.reach_m, 0.75);
  EXPECT_DOUBLE_EQ(s.robot.min_reach_m, 0.42);
  EXPECT_EQ(s.randomization.obstacles,
            (std::vector<std::string>{"obstacle_box_1", "obstacle_box_2"}));
  EXPECT_TRUE(s.randomization.shuffle);
}

TEST(SceneLoader, GreekSaladHasThePapersObjects) {
  const Scene s = load_scene_file(kGreekSalad);
  const std::set<std::string> expected = {
      "bottle_olive_oil",    "cutting_board",     "mixing_bowl",   "cucumber", "tomato",
      "bowl_feta_cheese",    "bowl_black_olives", "knife",         "spoon",    "shaker_salt",
      "shaker_black_pepper", "obstacle_box_1",    "obstacle_box_2"};
  std::set<std::string> names;
  for (const auto& o : s.objects) names.insert(o.name);
  EXPECT_EQ(names, expected);
  EXPECT_EQ(s.find_object("cutting_board")->category, SizeCategory::Wide);
  EXPECT_EQ(s.find_object("mixing_bowl")->category, SizeCategory::Wide);
  const SceneObject& cucumber = *s.find_object("cucumber");
  EXPECT_EQ(cucumber.shape.axis, Shape::Axis::X);
  EXPECT_EQ(cucumber.category, SizeCategory::Long);
  EXPECT_EQ(s.find_object("bowl_black_olives")->contents, std::vector<std::string>{"black olive"});
  EXPECT_EQ(s.find_object("bowl_feta_cheese")->contents, std::vector<std::string>{"feta cheese"});
}

TEST(SceneLoader, CellsFollowTheGrid) {
  const Scene s = load_scene_file(kGreekSalad);
  ASSERT_EQ(s.cells.size(), 9u + 4u);
  std::map<SizeCategory, int> count;
  for (const Cell& c : s.cells) {
    ++count[c.category];
    EXPECT_EQ(c.name, "cell_" + std::to_string(c.row) + "_" + std::to_string(c.col));
  }
  EXPECT_EQ(count[SizeCategory::Small], 8);
  EXPECT_EQ(count[SizeCategory::Long], 3);
  EXPECT_EQ(count[SizeCategory::Wide], 2);
  // Row 0 is 0.12 deep: its long cell lies along the row. Row 1 is 0.25 deep:
  // its long cells lie across it.
  const Cell& long_row0 = *s.find_cell("cell_0_4");
  EXPECT_EQ(long_row0.category, SizeCategory::Long);
  EXPECT_TRUE(long_row0.rotated);
  EXPECT_NEAR(long_row0.size_m.x(), 0.12, 1e-12);
  EXPECT_NEAR(long_row0.size_m.y(), 0.25, 1e-12);
  const Cell& long_row1 = *s.find_cell("cell_1_0");
  EXPECT_FALSE(long_row1.rotated);
  EXPECT_NEAR(long_row1.size_m.x(), 0.25, 1e-12);
  // Row 0 starts `margin` from the table's -x edge; the rows are centred in y.
  const Cell& first = *s.find_cell("cell_0_0");
  EXPECT_NEAR(first.centre_table_m.x(), -0.42 / 2 + 0.02 + 0.12 / 2, 1e-12);
  const Cell& last = *s.find_cell("cell_0_8");
  EXPECT_NEAR(first.centre_table_m.y(), -last.centre_table_m.y(), 1e-12);
  EXPECT_NEAR(s.find_cell("cell_1_0")->centre_table_m.x(),
              -0.42 / 2 + 0.02 + 0.12 + 0.01 + 0.25 / 2, 1e-12);
  // Cells do not overlap and are on the table.
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    const Cell& a = s.cells[i];
    EXPECT_LE(std::abs(a.centre_table_m.y()) + a.size_m.y() / 2, 1.35 / 2);
    for (std::size_t j = i + 1; j < s.cells.size(); ++j) {
      const Cell& b = s.cells[j];
      const bool apart = std::abs(a.centre_table_m.x() - b.centre_table_m.x()) >=
                             (a.size_m.x() + b.size_m.x()) / 2 - 1e-9 ||
                         std::abs(a.centre_table_m.y() - b.centre_table_m.y()) >=
                             (a.size_m.y() + b.size_m.y()) / 2 - 1e-9;
      EXPECT_TRUE(apart) << a.name << " overlaps " << b.name;
    }
  }
}

TEST(SceneLoader, EveryCellIsWithinTheArmsReach) {
  for (const auto& file : {kBloodyMary, kGreekSalad}) {
    const Scene s = load_scene_file(file);
    const Eigen::Isometry3d T_world_base = T_world_robot_base(s.robot);
    for (const Cell& c : s.cells) {
      const Eigen::Vector3d centre = T_world_cell(s, c.name).translation();
      const double d = (centre - T_world_base.translation()).head<2>().norm();
      // Grasps happen over cell centres; with the tool down near the table the
      // iiwa reaches 0.40-0.80 m (checked with its IK in test/sim).
      EXPECT_LT(d, 0.75 + 1e-9) << file << " " << c.name;
      EXPECT_GT(d, 0.42 - 1e-9) << file << " " << c.name;
      EXPECT_NEAR(centre.z(), T_world_base.translation().z(), 1e-12)
          << "the base is flush with the table top";
    }
  }
}

TEST(SceneLoader, ObjectsStartOnTheirCells) {
  const Scene s = load_scene_file(kBloodyMary);
  const Eigen::Isometry3d T = initial_T_world_object(s, "bottle_vodka", 0.0);
  const Eigen::Isometry3d T_cell = T_world_cell(s, "cell_1_2");
  EXPECT_NEAR((T.translation() - T_cell.translation()).head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(T.translation().z(), 0.75 + 0.14, 1e-12);
  // The knife follows its long cell, which lies along the table's y.
  const Eigen::Isometry3d T_knife = initial_T_world_object(s, "knife", 0.0);
  EXPECT_NEAR(std::abs(T_knife.linear().col(0).y()), 1.0, 1e-12);
}

TEST(SceneLoader, StackedObjectsStartOnTheirSupport) {
  const Scene s = load_scene_string(test_scene_yaml(R"(
  - {name: board, type: cutting board, category: wide, shape: box, size: [0.25, 0.18, 0.02], mass: 0.6, cell: cell_1_0}
  - {name: box_a, type: box, category: small, shape: box, size: [0.07, 0.07, 0.05], mass: 0.1, on: board}
  - {name: box_b, type: box, category: small, shape: box, size: [0.06, 0.06, 0.04], mass: 0.1, on: box_a, yaw: 0.3}
)"));
  const Eigen::Isometry3d board = initial_T_world_object(s, "board", 0.0);
  const Eigen::Isometry3d b = initial_T_world_object(s, "box_b", 0.0);
  EXPECT_NEAR(b.translation().z(), 0.75 + 0.02 + 0.05 + 0.02, 1e-12);
  EXPECT_NEAR((b.translation() - board.translation()).head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::atan2(b.linear()(1, 0), b.linear()(0, 0)), 0.3, 1e-12);
}

TEST(SceneLoader, FoonNameOverride) {
  const Scene s = load_scene_string(test_scene_yaml(R"(
  - {name: bowl_a, type: bowl, foon_name: mixing bowl, category: small, shape: cylinder, radius: 0.06, length: 0.05, mass: 0.2, container: {wall: 0.003, bottom: 0.005}, cell: cell_0_0}
  - {name: bowl_b, type: bowl, category: small, shape: cylinder, radius: 0.06, length: 0.05, mass: 0.2, container: {wall: 0.003, bottom: 0.005}, cell: cell_0_1}
)"));
  EXPECT_EQ(s.find_object("bowl_a")->foon_name, std::optional<std::string>("mixing bowl"));
  EXPECT_FALSE(s.find_object("bowl_b")->foon_name.has_value());
}

TEST(SceneLoader, TheRobotTheScenesMountExists) {
  for (const auto& file : {kBloodyMary, kGreekSalad}) {
    const Scene s = load_scene_file(file);
    const std::string urdf = resolve_data_path(s, s.robot.urdf);
    EXPECT_TRUE(fs::equivalent(urdf, fs::path(FOON_SOURCE_DIR) / "robots/iiwa7/iiwa7.urdf"))
        << urdf;
  }
}

TEST(SceneLoader, ResolvesDataPathsFromTheSceneDirectoryUpwards) {
  const Scene s = load_scene_file(kBloodyMary);
  const std::string recipe = resolve_data_path(s, "data/recipes/bloody_mary.txt");
  EXPECT_TRUE(fs::equivalent(recipe, fs::path(FOON_SOURCE_DIR) / "data/recipes/bloody_mary.txt"));
  try {
    resolve_data_path(s, "robots/no_such_robot.urdf");
    FAIL() << "no error";
  } catch (const foon::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_robot.urdf"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find((fs::path(FOON_SOURCE_DIR) / "data/scenes").string()),
              std::string::npos)
        << e.what();
  }
}

// ---- errors --------------------------------------------------------------------

TEST(SceneLoaderErrors, MissingFileIsAnIoError) {
  EXPECT_THROW(load_scene_file("/nonexistent/scene.yaml"), foon::IoError);
}

TEST(SceneLoaderErrors, YamlSyntaxErrorHasItsPosition) {
  const auto p = problems_of("scene: x\ntable: [1, 2\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_GT(p[0].line, 1u);
  EXPECT_NE(p[0].message.find("YAML syntax"), std::string::npos);
}

TEST(SceneLoaderErrors, AllProblemsAtOnceWithLines) {
  // Line numbers: line 1 is the first line of the text.
  const std::string yaml = test_scene_yaml(R"(
  - name: glass
    type: drinking glass
    category: small
    shape: cylinder
    radius: 0.037
    length: 0.14
    mass: 0.3
    colour: red
    cell: cell_0_0
  - name: glass
    type: cup
    category: small
    shape: cylinder
    radius: 0.03
    length: 0.08
    mass: 0.1
    cell: cell_0_1
  - name: knife
    type: knife
    category: long
    shape: box
    size: [0.23, 0.025, 0.015]
    mass: heavy
    cell: cell_0_2
  - name: board
    type: cutting board
    category: wide
    shape: box
    size: [0.25, 0.18, 0.02]
    mass: 0.6
    cell: cell_9_9
  - name: cup_a
    type: cup
    category: small
    shape: cylinder
    radius: 0.03
    length: 0.08
    mass: 0.1
    on: cup_b
  - name: cup_b
    type: cup
    category: small
    shape: cylinder
    radius: 0.03
    length: 0.08
    mass: 0.1
    on: cup_a
  - name: spoon
    type: spoon
    category: long
    shape: box
    size: [0.18, 0.035, 0.012]
    mass: 0.04
    cell: cell_0_3
  - name: cup_c
    type: cup
    category: small
    shape: cylinder
    radius: -0.03
    length: 0.08
    mass: 0.1
    cell: cell_0_4
)");
  const std::size_t first = test_scene_first_object_line();
  const auto p = problems_of(yaml);
  EXPECT_TRUE(has_problem(p, first + 7, "unknown key 'colour'")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 9, "duplicate object name")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 58, "radius: must be > 0")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 22, "mass: expected a number")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 24, "unknown cell 'cell_9_9'")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 31, "stacking cycle")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 47, "is long but cell_0_3 is a small cell")) << dump(p);
  // One error, every problem in its text with FILE:LINE:COLUMN.
  try {
    load_scene_string(yaml, "test.yaml");
    FAIL();
  } catch (const foon::ParseError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), "test.yaml");
    EXPECT_NE(what.find("test.yaml:" + std::to_string(first + 7) + ":"), std::string::npos) << what;
    EXPECT_NE(what.find("test.yaml:" + std::to_string(first + 47) + ":"), std::string::npos)
        << what;
    EXPECT_GE(std::count(what.begin(), what.end(), '\n'), 6) << what;
  }
}

TEST(SceneLoaderErrors, WrongTypesAndMissingKeys) {
  const auto p = problems_of(R"(scene: x
table:
  size: 0.6
  height: high
  thickness: 0.04
  grid:
    cell_sizes: {small: [0.15, 0.15], huge: [1, 1]}
    rows:
      - {depth: 0.15, cells: [small, tiny]}
robot:
  base: {x: -0.4, y: 0, z: 0.75}
  reach: 0.8
objects: {}
extra: 1
)");
  EXPECT_TRUE(has_problem(p, 3, "table.size: expected a list of 2 numbers")) << dump(p);
  EXPECT_TRUE(has_problem(p, 4, "table.height: expected a number")) << dump(p);
  EXPECT_TRUE(has_problem(p, 7, "unknown key 'huge'")) << dump(p);
  EXPECT_TRUE(has_problem(p, 9, "expected small, long or wide, got 'tiny'")) << dump(p);
  EXPECT_TRUE(has_problem(p, 11, "robot: missing key 'urdf'")) << dump(p);
  EXPECT_TRUE(has_problem(p, 13, "objects: expected a list")) << dump(p);
  EXPECT_TRUE(has_problem(p, 14, "unknown key 'extra'")) << dump(p);
}

TEST(SceneLoaderErrors, MeaningProblems) {
  const std::string yaml = test_scene_yaml(R"(
  - {name: cup, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.1, cell: cell_0_0, contents: [tea]}
  - {name: mug, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.1, cell: cell_0_0}
  - {name: tray, type: tray, category: small, shape: box, size: [0.2, 0.1, 0.02], mass: 0.1, cell: cell_0_1}
  - {name: air, type: thing, category: small, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, cell: cell_0_2}
  - {name: pot, type: pot, category: small, shape: cylinder, radius: 0.03, length: 0.05, mass: 0.1, container: {wall: 0.02, bottom: 0.06}, cell: cell_0_3}
  - {name: lid, type: lid, category: small, shape: box, size: [0.05, 0.05, 0.01], mass: 0.1, cell: cell_0_4, on: cup}
)",
                                           R"(randomization:
  tip: {objects: [ghost], probability: 1.5}
)");
  const std::size_t first = test_scene_first_object_line();
  const auto p = problems_of(yaml);
  EXPECT_TRUE(has_problem(p, first, "has contents but no `container` entry")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 1, "cell_0_0 is already taken by 'cup'")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 2, "does not fit cell_0_1")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 3, "the name is reserved")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 4, "leaves no inside")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 5, "has both a cell and an object")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 7, "probability: must be in [0, 1]")) << dump(p);
}

TEST(SceneLoaderErrors, GridBeyondTheTableOrTheReach) {
  const auto p = problems_of(R"(scene: x
table:
  size: [0.4, 0.5]
  height: 0.75
  thickness: 0.04
  grid:
    margin: 0.02
    gap: 0.01
    cell_sizes: {small: [0.15, 0.15]}
    rows:
      - {depth: 0.15, cells: [small, small, small, small]}
      - {depth: 0.15, cells: [small]}
      - {depth: 0.15, cells: [small]}
robot:
  urdf: robots/iiwa7/iiwa7.urdf
  base: {x: -0.9, y: 0, z: 0.75}
  reach: 0.8
objects: []
)");
  EXPECT_TRUE(has_problem(p, 11, "row 0 is wider than the table")) << dump(p);
  EXPECT_TRUE(has_problem(p, 6, "the rows need")) << dump(p);
  EXPECT_TRUE(has_problem(p, 14, "beyond its reach of 0.8 m")) << dump(p);
}

TEST(SceneLoaderErrors, CellsInsideTheMinimumReach) {
  const auto p = problems_of(R"(scene: x
table:
  size: [0.4, 0.8]
  height: 0.75
  thickness: 0.04
  grid:
    margin: 0.02
    gap: 0.01
    cell_sizes: {small: [0.15, 0.15]}
    rows:
      - {depth: 0.15, cells: [small, small]}
      - {depth: 0.15, cells: [small]}
robot:
  urdf: robots/iiwa7/iiwa7.urdf
  base: {x: -0.4, y: 0, z: 0.75}
  reach: 0.8
  min_reach: 0.4
objects: []
)");
  // Row 0 centres lie 0.295 m ahead of the base and 0.08 m to the side: 0.306 m.
  EXPECT_TRUE(has_problem(
      p, 13,
      "cell_0_0 has its centre 0.306 m from the robot base, nearer than its min_reach of 0.4 m"))
      << dump(p);
  EXPECT_TRUE(has_problem(p, 13, "cell_0_1 has its centre")) << dump(p);
  EXPECT_FALSE(has_problem(p, 13, "cell_1_0 has its centre")) << dump(p);
}

TEST(SceneLoaderErrors, CodeBuiltScenesAreValidatedToo) {
  Scene s = load_scene_string(test_scene_yaml(R"(
  - {name: cup, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.1, cell: cell_0_0}
)"));
  s.source_file.clear();
  s.objects[0].cell = "cell_1_0";  // a wide cell
  s.objects[0].source_line = 0;
  try {
    validate_scene(s);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "<scene test>: object 'cup': is small but cell_1_0 is a wide cell"),
              std::string::npos)
        << e.what();
  }
}

TEST(SceneLoaderErrors, ASecondYamlDocumentIsAnError) {
  // A scene is one document: what follows a second `---` would otherwise be
  // dropped without a word.
  const std::string one = test_scene_yaml(R"(
  - {name: cup, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.1, cell: cell_0_0}
)");
  const std::size_t marker_line = test_scene_first_object_line() + 1;
  const auto p = problems_of(one + "---\nscene: other\n");
  EXPECT_TRUE(has_problem(p, marker_line, "a second YAML document starts here")) << dump(p);
  // Also an empty second document, and one after an end marker `...`.
  EXPECT_TRUE(has_problem(problems_of(one + "---\n"), marker_line, "second YAML document"));
  EXPECT_TRUE(has_problem(problems_of(one + "...\n---\nscene: other\n"), marker_line + 1,
                          "second YAML document"));
  // An explicit start of the one document and an end marker are fine.
  EXPECT_NO_THROW(load_scene_string("---\n" + one + "...\n", "test.yaml"));
  try {
    load_scene_string(one + "---\nscene: other\n", "two.yaml");
    FAIL() << "the scene loaded";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "two.yaml");
    EXPECT_EQ(e.line(), marker_line);
    EXPECT_EQ(e.column(), 1u);
  }
}

TEST(SceneLoaderErrors, ControlCharactersInInputAreEscapedInMessages) {
  // YAML double quotes make a carriage return, a tab and an escape character
  // part of a name; the messages show them as \r, \t, \x1b.
  const std::string yaml = test_scene_yaml(R"(
  - {name: "cu\rp", type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.1, cell: cell_0_0, colour: "re\td"}
  - {name: mug, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.1, cell: "cell_0\e[2J"}
  - {name: jug, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: "\r", cell: cell_0_2}
)");
  const std::size_t first = test_scene_first_object_line();
  const auto p = problems_of(yaml);
  EXPECT_TRUE(has_problem(p, first, "object 'cu\\rp': unknown key 'colour'")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 1, "unknown cell 'cell_0\\x1b[2J'")) << dump(p);
  EXPECT_TRUE(has_problem(p, first + 2, "mass: expected a number (kg), got '\\r'")) << dump(p);
  try {
    load_scene_string(yaml, "test.yaml");
    FAIL() << "the scene loaded";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    for (char c : what)
      EXPECT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20)
          << "raw control byte " << int(c) << " in " << what;
    for (const SceneProblem& problem : e.problems())
      EXPECT_EQ(problem.message.find_first_of("\r\n\t\x1b"), std::string::npos) << problem.message;
  }
}

/// A scene whose objects stand in one stack `height` objects tall on cell_0_0.
std::string stack_scene_yaml(std::size_t height) {
  std::string objects = "\n";
  for (std::size_t i = 0; i < height; ++i) {
    objects += "  - {name: box_" + std::to_string(i) +
               ", type: box, category: small, shape: box, size: [0.05, 0.05, 0.01], mass: 0.1, ";
    objects +=
        i == 0 ? std::string("cell: cell_0_0}\n") : "on: box_" + std::to_string(i - 1) + "}\n";
  }
  return test_scene_yaml(objects);
}

/// Runs `body` on a thread with a stack of `stack_bytes` (a recursion as deep as
/// the input overflows it). Returns false when the thread could not be started.
template <typename Body>
bool run_with_stack(std::size_t stack_bytes, Body body) {
  pthread_attr_t attributes;
  if (pthread_attr_init(&attributes) != 0) return false;
  const bool sized = pthread_attr_setstacksize(&attributes, stack_bytes) == 0;
  pthread_t thread;
  const bool started = sized && pthread_create(
                                    &thread, &attributes,
                                    [](void* arg) -> void* {
                                      (*static_cast<Body*>(arg))();
                                      return nullptr;
                                    },
                                    &body) == 0;
  pthread_attr_destroy(&attributes);
  if (started) pthread_join(thread, nullptr);
  return started;
}

TEST(SceneLoader, ATallStackLoadsWithoutRecursionOrCubicWork) {
  // Checking the stacking for cycles walked each object's whole support chain
  // and searched it per step: a 20,000-object stack took minutes. It loads now
  // in linear work, on a 1 MiB stack (no recursion as deep as the stack).
  constexpr std::size_t kHeight = 20000;
  const std::string yaml = stack_scene_yaml(kHeight);
  std::size_t loaded = 0;
  double top_z = 0.0;
  std::string error;
  ASSERT_TRUE(run_with_stack(1u << 20, [&] {
    try {
      const Scene s = load_scene_string(yaml, "stack.yaml");
      loaded = s.objects.size();
      top_z =
          initial_T_world_object(s, "box_" + std::to_string(kHeight - 1), 0.0).translation().z();
    } catch (const std::exception& e) {
      error = e.what();
    }
  }));
  EXPECT_EQ(error, "");
  EXPECT_EQ(loaded, kHeight);
  EXPECT_NEAR(top_z, 0.75 + 0.01 * (kHeight - 0.5), 1e-6);
  // A cycle at the top of a tall stack is still found, once, where it closes.
  std::string cyclic = stack_scene_yaml(kHeight);
  cyclic +=
      "  - {name: lid_a, type: box, category: small, shape: box, size: [0.05, 0.05, 0.01], "
      "mass: 0.1, on: lid_b}\n"
      "  - {name: lid_b, type: box, category: small, shape: box, size: [0.05, 0.05, 0.01], "
      "mass: 0.1, on: lid_a}\n";
  const auto p = problems_of(cyclic);
  ASSERT_EQ(p.size(), 1u) << dump(p);
  EXPECT_EQ(p[0].line, test_scene_first_object_line() + kHeight);
  EXPECT_EQ(p[0].message, "object 'lid_a': stacking cycle: lid_a on lid_b on lid_a");
}

// ---- randomization -------------------------------------------------------------

std::string layout(const Scene& s) {
  std::string out;
  for (const auto& o : s.objects)
    out += o.name + "@" + (o.cell.empty() ? "on:" + o.on_object : o.cell) + "/" +
           std::to_string(o.yaw_rad) + (o.posture == Posture::Tipped ? "/tipped" : "") + " ";
  return out;
}

TEST(SceneRandomization, DeterministicPerSeed) {
  const Scene base = load_scene_file(kBloodyMary);
  EXPECT_EQ(layout(randomized(base, 42)), layout(randomized(base, 42)));
  std::set<std::string> layouts;
  for (std::uint64_t seed = 0; seed < 20; ++seed) layouts.insert(layout(randomized(base, seed)));
  EXPECT_EQ(layouts.size(), 20u);
  EXPECT_NE(layout(randomized(base, 1)), layout(base));
}

TEST(SceneRandomization, NoBlockChangesNothing) {
  const Scene s = load_scene_string(test_scene_yaml(R"(
  - {name: cup, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.1, cell: cell_0_0}
)"));
  EXPECT_EQ(layout(randomized(s, 7)), layout(s));
}

TEST(SceneRandomization, DoesWhatTheBlockSays) {
  for (const auto& file : {kBloodyMary, kGreekSalad}) {
    const Scene base = load_scene_file(file);
    const Randomization& r = base.randomization;
    int tipped = 0, stacked = 0, between = 0, moved = 0;
    const int n = 200;
    for (int seed = 0; seed < n; ++seed) {
      const Scene s = randomized(base, static_cast<std::uint64_t>(seed));
      EXPECT_TRUE(scene_problems(s).empty()) << file << " seed " << seed;
      for (const SceneObject& o : s.objects) {
        const SceneObject& b = *base.find_object(o.name);
        EXPECT_EQ(o.category, b.category);
        if (!o.cell.empty()) {
          EXPECT_EQ(s.find_cell(o.cell)->category, o.category);
        }
        if (o.cell != b.cell) ++moved;
        if (o.posture == Posture::Tipped) {
          ++tipped;
          EXPECT_NE(std::find(r.tip_objects.begin(), r.tip_objects.end(), o.name),
                    r.tip_objects.end());
        }
        EXPECT_LE(std::abs(o.yaw_rad - b.yaw_rad),
                  std::max(std::abs(r.yaw_min_rad), std::abs(r.yaw_max_rad)) + 1e-12);
      }
      const SceneObject& first = *s.find_object(r.obstacles[0]);
      if (!first.on_object.empty()) {
        ++stacked;
        EXPECT_NE(std::find(r.stack_targets.begin(), r.stack_targets.end(), first.on_object),
                  r.stack_targets.end());
        EXPECT_EQ(s.find_object(first.on_object)->posture, Posture::Upright);
      }
      // An obstacle between the robot and some other object.
      const Eigen::Vector2d base_xy(s.robot.x_m, s.robot.y_m);
      for (const std::string& name : r.obstacles) {
        const SceneObject& obstacle = *s.find_object(name);
        if (obstacle.cell.empty()) continue;
        const Eigen::Vector2d c = T_world_cell(s, obstacle.cell).translation().head<2>();
        for (const SceneObject& t : s.objects) {
          if (t.cell.empty() ||
              std::find(r.obstacles.begin(), r.obstacles.end(), t.name) != r.obstacles.end())
            continue;
          const Eigen::Vector2d g = T_world_cell(s, t.cell).translation().head<2>();
          const Eigen::Vector2d d = g - base_xy;
          const double along = (c - base_xy).dot(d) / d.squaredNorm();
          const double lateral =
              std::abs((c - base_xy).x() * d.y() - (c - base_xy).y() * d.x()) / d.norm();
          if (along > 0 && along < 1 && lateral < 0.05) {
            ++between;
            break;
          }
        }
      }
    }
    // The probabilities are 0.2-0.4: each effect shows up, and not always.
    EXPECT_GT(tipped, n / 20) << file;
    EXPECT_LT(tipped, n * (static_cast<int>(r.tip_objects.size()))) << file;
    EXPECT_GT(stacked, n / 5) << file;
    EXPECT_LT(stacked, n * 3 / 5) << file;
    EXPECT_GT(between, n / 5) << file;
    EXPECT_GT(moved, n) << file;
  }
}

}  // namespace

namespace {

// A scene object may say what it is for: its micro roles then come from its
// role, not from its type name (a whisk stirs, a cleaver cuts, a plate holds
// food as a board does).
TEST(SceneLoader, AnObjectsRoleGivesItsMicroRoles) {
  const foon::sim::Scene s = foon::sim::test_scene(R"(
  - {name: whisk, type: whisk, category: small, shape: box, size: [0.1, 0.03, 0.02], mass: 0.05, cell: cell_0_0, role: stirrer}
  - {name: cleaver, type: cleaver, category: small, shape: box, size: [0.1, 0.03, 0.02], mass: 0.1, cell: cell_0_1, role: cutter}
  - {name: whisk_plain, type: whisk, category: small, shape: box, size: [0.1, 0.03, 0.02], mass: 0.05, cell: cell_0_2}
)");
  EXPECT_EQ(s.find_object("whisk")->role, foon::sim::ObjectRole::Stirrer);
  EXPECT_FALSE(s.find_object("whisk_plain")->role);
  const foon::sim::SymbolicScene symbolic = foon::sim::symbolic_scene(s);
  const foon::MicroItem* whisk = symbolic.world.find_item("whisk");
  ASSERT_TRUE(whisk);
  EXPECT_TRUE(whisk->stirrer);
  EXPECT_FALSE(whisk->food);
  EXPECT_TRUE(symbolic.world.find_item("cleaver")->cutter);
  // Without a role, a type the name rules do not know is food, as before.
  EXPECT_FALSE(symbolic.world.find_item("whisk_plain")->stirrer);
  EXPECT_TRUE(symbolic.world.find_item("whisk_plain")->food);
}

TEST(SceneLoader, AnUnknownRoleIsBadInputNamingItsLine) {
  try {
    (void)foon::sim::test_scene(R"(
  - {name: whisk, type: whisk, category: small, shape: box, size: [0.1, 0.03, 0.02], mass: 0.05, cell: cell_0_0, role: beater}
)");
    FAIL() << "role: beater is no role";
  } catch (const foon::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("role: expected container, shaker"), std::string::npos)
        << e.what();
    EXPECT_GT(e.line(), 0u);
  }
}

}  // namespace

namespace {

// `robot: iiwa7` alone, in a scene written outside the repository: the
// bundled robot, found in the data folders, stands where the robot
// description's workspace puts row 0 (just beyond its inner reach), and every
// cell is within its reach.
TEST(SceneLoader, ARobotNamedByPackageAloneIsMountedByDefault) {
  std::string text = foon::sim::test_scene_yaml(R"(
  - {name: cup, type: cup, category: small, shape: cylinder, radius: 0.04, length: 0.09, mass: 0.2, container: {wall: 0.003, bottom: 0.005}, cell: cell_0_2}
)");
  const std::string mount =
      "robot:\n  urdf: robots/iiwa7/iiwa7.urdf\n  base: {x: -0.42, y: 0.0, z: 0.75}\n"
      "  reach: 0.8\n";
  ASSERT_NE(text.find(mount), std::string::npos);
  text.replace(text.find(mount), mount.size(), "robot: iiwa7\n");
  const fs::path dir =
      fs::temp_directory_path() / ("foon_scene_package_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "kitchen.yaml";
  std::ofstream(file) << text;
  const foon::sim::Scene s = foon::sim::load_scene_file(file.string());
  fs::remove_all(dir);
  // The bundled robot of a data folder (the source tree, or an install's
  // share/foon under colcon).
  const fs::path urdf = foon::sim::resolve_data_path(s, s.robot.urdf);
  EXPECT_TRUE(fs::is_regular_file(urdf)) << urdf;
  EXPECT_EQ(urdf.filename(), "iiwa7.urdf");
  EXPECT_EQ(urdf.parent_path().filename(), "iiwa7");
  EXPECT_DOUBLE_EQ(s.robot.reach_m, 0.75);
  EXPECT_DOUBLE_EQ(s.robot.min_reach_m, 0.42);
  EXPECT_DOUBLE_EQ(s.robot.z_m, 0.75);
  EXPECT_DOUBLE_EQ(s.robot.y_m, 0.0);
  const foon::sim::Cell* cell = nullptr;
  for (const foon::sim::Cell& c : s.cells)
    if (c.name == "cell_0_2") cell = &c;
  ASSERT_TRUE(cell);
  // cell_0_2 is row 0's middle cell: straight ahead of the base.
  EXPECT_NEAR(s.table.x_m + cell->centre_table_m.x() - s.robot.x_m, 0.42 + 0.01, 1e-9);
}

}  // namespace
