// Tests of the scene writer (read back into an equal Scene), of robots named
// by package in scene files, and of `foon scene` end to end.
#include "foon/scene/scene_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/scene/scene_loader.hpp"
#include "foon/scene/scene_maker.hpp"
#include "support/run_program.hpp"
#include "support/scratch_directory_test.hpp"

namespace {

namespace fs = std::filesystem;
using namespace foon::sim;

/// Every field the file holds (not the source lines and file).
void expect_equal(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.table.size_m, b.table.size_m);
  EXPECT_EQ(a.table.height_m, b.table.height_m);
  EXPECT_EQ(a.table.thickness_m, b.table.thickness_m);
  EXPECT_EQ(a.table.x_m, b.table.x_m);
  EXPECT_EQ(a.table.y_m, b.table.y_m);
  EXPECT_EQ(a.table.yaw_rad, b.table.yaw_rad);
  EXPECT_EQ(a.table.grid.margin_m, b.table.grid.margin_m);
  EXPECT_EQ(a.table.grid.gap_m, b.table.grid.gap_m);
  EXPECT_EQ(a.table.grid.cell_size_m, b.table.grid.cell_size_m);
  ASSERT_EQ(a.table.grid.rows.size(), b.table.grid.rows.size());
  for (std::size_t r = 0; r < a.table.grid.rows.size(); ++r) {
    EXPECT_EQ(a.table.grid.rows[r].depth_m, b.table.grid.rows[r].depth_m);
    EXPECT_EQ(a.table.grid.rows[r].cells, b.table.grid.rows[r].cells);
  }
  ASSERT_EQ(a.cells.size(), b.cells.size());
  for (std::size_t i = 0; i < a.cells.size(); ++i) {
    EXPECT_EQ(a.cells[i].name, b.cells[i].name);
    EXPECT_EQ(a.cells[i].centre_table_m, b.cells[i].centre_table_m);
  }
  EXPECT_EQ(a.robot.urdf, b.robot.urdf);
  EXPECT_EQ(a.robot.x_m, b.robot.x_m);
  EXPECT_EQ(a.robot.y_m, b.robot.y_m);
  EXPECT_EQ(a.robot.z_m, b.robot.z_m);
  EXPECT_EQ(a.robot.yaw_rad, b.robot.yaw_rad);
  EXPECT_EQ(a.robot.reach_m, b.robot.reach_m);
  EXPECT_EQ(a.robot.min_reach_m, b.robot.min_reach_m);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const SceneObject& x = a.objects[i];
    const SceneObject& y = b.objects[i];
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.foon_name, y.foon_name);
    EXPECT_EQ(x.category, y.category);
    EXPECT_EQ(x.shape.kind, y.shape.kind);
    EXPECT_EQ(x.shape.box_size_m, y.shape.box_size_m);
    EXPECT_EQ(x.shape.radius_m, y.shape.radius_m);
    EXPECT_EQ(x.shape.length_m, y.shape.length_m);
    EXPECT_EQ(x.shape.axis, y.shape.axis);
    EXPECT_EQ(x.mass_kg, y.mass_kg);
    EXPECT_EQ(x.friction, y.friction);
    ASSERT_EQ(x.container.has_value(), y.container.has_value());
    if (x.container) {
      EXPECT_EQ(x.container->wall_thickness_m, y.container->wall_thickness_m);
      EXPECT_EQ(x.container->bottom_thickness_m, y.container->bottom_thickness_m);
      EXPECT_EQ(x.container->opening_m, y.container->opening_m);
    }
    EXPECT_EQ(x.contents, y.contents);
    EXPECT_EQ(x.cell, y.cell);
    EXPECT_EQ(x.on_object, y.on_object);
    EXPECT_EQ(x.yaw_rad, y.yaw_rad);
    EXPECT_EQ(x.posture, y.posture);
  }
  const Randomization& p = a.randomization;
  const Randomization& q = b.randomization;
  EXPECT_EQ(p.shuffle, q.shuffle);
  EXPECT_EQ(p.yaw_min_rad, q.yaw_min_rad);
  EXPECT_EQ(p.yaw_max_rad, q.yaw_max_rad);
  EXPECT_EQ(p.tip_objects, q.tip_objects);
  EXPECT_EQ(p.tip_probability, q.tip_probability);
  EXPECT_EQ(p.obstacles, q.obstacles);
  EXPECT_EQ(p.stack_targets, q.stack_targets);
  EXPECT_EQ(p.stack_probability, q.stack_probability);
  EXPECT_EQ(p.between_probability, q.between_probability);
}

const ObjectCatalogue& catalogue() {
  static const ObjectCatalogue c =
      load_object_catalogue_file((fs::path(FOON_SOURCE_DIR) / "data/objects.yaml").string());
  return c;
}

TEST(SceneWriter, TheRecipeScenesReadBackEqual) {
  for (const char* name : {"greek_salad", "bloody_mary"}) {
    const std::string file = (fs::path(FOON_SOURCE_DIR) / "data/scenes" / name).string() + ".yaml";
    const Scene original = load_scene_file(file);
    const Scene again = load_scene_string(write_scene_string(original), file);
    expect_equal(original, again);
  }
}

TEST(SceneWriter, MadeScenesReadBackEqual) {
  for (const char* name : {"greek_salad", "bloody_mary"}) {
    for (std::uint64_t seed : {1u, 7u}) {
      SceneMakerOptions options;
      options.seed = seed;
      const MadeScene made =
          make_scene(foon::read_foon_file(fs::path(FOON_SOURCE_DIR) / "data/recipes" /
                                          (std::string(name) + ".txt")),
                     catalogue(), options);
      expect_equal(made.scene, load_scene_string(write_scene_string(made.scene), "made.yaml"));
    }
  }
}

TEST(SceneWriter, NamesAreQuotedSoThatAnyTextReadsBack) {
  Scene s = load_scene_file((fs::path(FOON_SOURCE_DIR) / "data/scenes/greek_salad.yaml").string());
  s.objects[0].type = "board: \"cutting\" #1 {x}";
  s.objects[0].foon_name = "cutting board#2";
  expect_equal(s, load_scene_string(write_scene_string(s), s.source_file));
}

class SceneFiles : public foon::test::ScratchDirectoryTest {
 protected:
  SceneFiles() : ScratchDirectoryTest("foon_scene_files") {}

  std::string greek_salad_with_robot(const std::string& robot_line) const {
    std::string text =
        foon::test::slurp(fs::path(FOON_SOURCE_DIR) / "data/scenes/greek_salad.yaml");
    const std::string line = "urdf: robots/iiwa7/iiwa7.urdf";
    return text.replace(text.find(line), line.size(), robot_line);
  }
};

TEST_F(SceneFiles, ARobotPackageIsFoundInTheDataFolders) {
  const fs::path scene = write("scene.yaml", greek_salad_with_robot("package: iiwa7"));
  SceneLoadOptions options;
  options.data_folders = {FOON_SOURCE_DIR};
  const Scene s = load_scene_file(scene.string(), options);
  EXPECT_TRUE(fs::equivalent(s.robot.urdf, fs::path(FOON_SOURCE_DIR) / "robots/iiwa7/iiwa7.urdf"))
      << s.robot.urdf;
  EXPECT_TRUE(fs::equivalent(resolve_data_path(s, s.robot.urdf),
                             fs::path(FOON_SOURCE_DIR) / "robots/iiwa7/iiwa7.urdf"));
}

TEST_F(SceneFiles, ARobotPackageMayBeAFolderPath) {
  fs::create_directories(dir_ / "arms" / "myarm");
  write("arms/myarm/myarm.urdf", "<robot name=\"myarm\"/>\n");
  const fs::path scene = write("scene.yaml", greek_salad_with_robot("package: arms/myarm"));
  const Scene s = load_scene_file(scene.string());
  EXPECT_TRUE(fs::equivalent(s.robot.urdf, dir_ / "arms/myarm/myarm.urdf"));
}

TEST_F(SceneFiles, AMissingRobotPackageIsBadInputAtItsLine) {
  const std::string text = greek_salad_with_robot("package: no_such_robot");
  const fs::path scene = write("scene.yaml", text);
  SceneLoadOptions options;
  options.data_folders = {FOON_SOURCE_DIR};
  try {
    load_scene_file(scene.string(), options);
    FAIL() << "loaded";
  } catch (const SceneError& e) {
    const std::size_t line = static_cast<std::size_t>(
        std::count(text.begin(), text.begin() + static_cast<long>(text.find("package:")), '\n') +
        1);
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.problems().size(), 1u) << e.what();
    EXPECT_NE(std::string(e.what()).find("no robot 'no_such_robot'"), std::string::npos)
        << e.what();
  }
}

TEST_F(SceneFiles, UrdfAndPackageTogetherAreRefused) {
  const fs::path scene = write(
      "scene.yaml", greek_salad_with_robot("urdf: robots/iiwa7/iiwa7.urdf\n  package: iiwa7"));
  EXPECT_THROW(load_scene_file(scene.string()), SceneError);
}

TEST_F(SceneFiles, AUrdfPathNotBesideTheSceneIsFoundInTheDataFolders) {
  const fs::path scene =
      write("scene.yaml", greek_salad_with_robot("urdf: robots/iiwa7/iiwa7.urdf"));
  SceneLoadOptions none;
  none.data_folders.clear();
  EXPECT_EQ(load_scene_file(scene.string(), none).robot.urdf, "robots/iiwa7/iiwa7.urdf");
  SceneLoadOptions options;
  options.data_folders = {FOON_SOURCE_DIR};
  EXPECT_TRUE(fs::equivalent(load_scene_file(scene.string(), options).robot.urdf,
                             fs::path(FOON_SOURCE_DIR) / "robots/iiwa7/iiwa7.urdf"));
}

TEST_F(SceneFiles, WriteSceneFileLeavesNoTemporaryFile) {
  const Scene s =
      load_scene_file((fs::path(FOON_SOURCE_DIR) / "data/scenes/bloody_mary.yaml").string());
  write_scene_file(s, (dir_ / "out.yaml").string());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
  EXPECT_THROW(write_scene_file(s, (dir_ / "no_folder" / "out.yaml").string()), foon::IoError);
}

TEST_F(SceneFiles, FoonSceneWritesASceneTheLoaderReads) {
  const fs::path out = dir_ / "gs.yaml";
  const auto r = foon::test::run_program(
      FOON_CLI_PATH,
      "scene '" + (fs::path(FOON_SOURCE_DIR) / "data/recipes/greek_salad.txt").string() + "' -o '" +
          out.string() + "' --seed 3",
      dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Scene s = load_scene_file(out.string());
  EXPECT_EQ(s.name, "greek_salad");
  EXPECT_EQ(s.objects.size(), 11u);
  const auto same = foon::test::run_program(
      FOON_CLI_PATH,
      "scene '" + (fs::path(FOON_SOURCE_DIR) / "data/recipes/greek_salad.txt").string() +
          "' --seed 3",
      dir_);
  ASSERT_EQ(same.exit_code, 0) << same.err;
  EXPECT_EQ(same.out, foon::test::slurp(out));
}

TEST_F(SceneFiles, FoonSceneRefusesABadRecipeNamingItsLineAndWritesNothing) {
  const fs::path recipe = write("bad.txt", "O1\tbowl\t0\nS1\n");
  const fs::path out = dir_ / "out.yaml";
  const auto r = foon::test::run_program(
      FOON_CLI_PATH, "scene '" + recipe.string() + "' -o '" + out.string() + "'", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(recipe.string() + ":2"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(SceneFiles, FoonSceneCoverageListsEachTypeAndItsMatch) {
  const fs::path recipe = write("r.txt",
                                "O1\tdragon fruit\t0\nS1\twhole\nO2\tknife\t1\n"
                                "M1\tslice\tAssumed\tAssumed\nO1\tdragon fruit\t0\n"
                                "S2\tsliced\n//\n");
  const auto r =
      foon::test::run_program(FOON_CLI_PATH, "scene '" + recipe.string() + "' --coverage", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("dragon fruit\tnone\t-\tfood\trole default\titem"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("knife\texact\tknife\tcutter\town\titem"), std::string::npos) << r.out;
}

}  // namespace
