// The randomization's layout variations (mirror, base_offset, base_yaw,
// extra_obstacles): how the loader reads and rejects them, how the writer
// writes them back, what randomized() makes of them over many seeds, what
// add_layout_variations() (foon_exec --layout-variations) turns on.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "foon/error.hpp"
#include "foon/scene/scene.hpp"
#include "foon/scene/scene_loader.hpp"
#include "foon/scene/scene_writer.hpp"
#include "foon/scene/symbolic_scene.hpp"
#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;
using namespace foon::sim;

const fs::path kRoot = FOON_SOURCE_DIR;

std::string scene_text(const std::string& name) {
  return foon::test::slurp(kRoot / "data/scenes" / (name + ".yaml"));
}

/// The bundled scene with `lines` added at the end of its randomization block
/// (the last block of both files), named as the bundled file so that its robot
/// is found.
Scene load_with(const std::string& name, const std::string& lines) {
  return load_scene_string(scene_text(name) + lines,
                           (kRoot / "data/scenes" / (name + ".yaml")).string());
}

/// The line where `lines` starts when added to the bundled scene.
std::size_t first_added_line(const std::string& name) {
  const std::string text = scene_text(name);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
}

std::vector<SceneProblem> problems_with(const std::string& name, const std::string& lines) {
  try {
    load_with(name, lines);
  } catch (const SceneError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "the scene loaded with:\n" << lines;
  return {};
}

std::string dump(const std::vector<SceneProblem>& problems) {
  std::string out;
  for (const auto& p : problems)
    out += std::to_string(p.line) + ":" + std::to_string(p.column) + ": " + p.message + "\n";
  return out;
}

/// A problem on `line` whose message contains `text`.
void expect_problem(const std::string& lines, std::size_t line, const std::string& text) {
  const auto problems = problems_with("bloody_mary", lines);
  bool found = false;
  for (const auto& p : problems)
    found = found || (p.line == line && p.message.find(text) != std::string::npos);
  EXPECT_TRUE(found) << "expected at line " << line << ": " << text << "\ngot:\n" << dump(problems);
}

/// The scene with only the given randomization (the rest of its block off).
Scene with_only(Scene scene, const Randomization& r) {
  scene.randomization = r;
  return scene;
}

std::string layout(const Scene& s) {
  std::ostringstream out;
  out.precision(17);
  out << "base " << s.robot.x_m << " " << s.robot.y_m << " " << s.robot.yaw_rad << "; ";
  for (const GridSpec::Row& row : s.table.grid.rows)
    for (SizeCategory c : row.cells) out << to_string(c) << " ";
  for (const auto& o : s.objects)
    out << o.name << "@" << (o.cell.empty() ? "on:" + o.on_object : o.cell) << "/" << o.yaw_rad
        << (o.posture == Posture::Tipped ? "/tipped" : "") << " ";
  return out.str();
}

// ---- reading -----------------------------------------------------------------

TEST(LayoutVariationKeys, AreRead) {
  const Scene s = load_with("bloody_mary",
                            "  mirror: {probability: 0.25}\n"
                            "  base_offset: [0.10, 0.05]\n"
                            "  base_yaw: [-0.2, 0.1]\n"
                            "  extra_obstacles: {count: [1, 3], size: [0.07, 0.06, 0.05], "
                            "mass: 0.12, friction: 0.7, category: small}\n");
  const Randomization& r = s.randomization;
  EXPECT_EQ(r.mirror_probability, 0.25);
  EXPECT_EQ(r.base_offset_max_m, Eigen::Vector2d(0.10, 0.05));
  EXPECT_EQ(r.base_yaw_min_rad, -0.2);
  EXPECT_EQ(r.base_yaw_max_rad, 0.1);
  EXPECT_EQ(r.extra_obstacles.count_min, 1);
  EXPECT_EQ(r.extra_obstacles.count_max, 3);
  EXPECT_EQ(r.extra_obstacles.size_m, Eigen::Vector3d(0.07, 0.06, 0.05));
  EXPECT_EQ(r.extra_obstacles.mass_kg, 0.12);
  EXPECT_EQ(r.extra_obstacles.friction, 0.7);
  EXPECT_EQ(r.extra_obstacles.category, SizeCategory::Small);
  EXPECT_EQ(r.extra_obstacles.source_line, first_added_line("bloody_mary") + 3);
}

TEST(LayoutVariationKeys, AreOffWhenNotGiven) {
  const Randomization r = load_scene_string(scene_text("greek_salad"),
                                            (kRoot / "data/scenes/greek_salad.yaml").string())
                              .randomization;
  EXPECT_EQ(r.mirror_probability, 0.0);
  EXPECT_TRUE(r.base_offset_max_m.isZero());
  EXPECT_EQ(r.base_yaw_min_rad, 0.0);
  EXPECT_EQ(r.base_yaw_max_rad, 0.0);
  EXPECT_EQ(r.extra_obstacles.count_max, 0);
}

TEST(LayoutVariationKeys, BadMirrorIsReportedAtItsLine) {
  const std::size_t line = first_added_line("bloody_mary");
  expect_problem("  mirror: {probability: 1.5}\n", line,
                 "randomization.mirror.probability: must be in [0, 1]");
  expect_problem("  mirror: true\n", line, "randomization.mirror: expected a mapping");
  expect_problem("  mirror: {p: 0.5}\n", line, "unknown key 'p'");
}

TEST(LayoutVariationKeys, BadBaseOffsetIsReportedAtItsLine) {
  const std::size_t line = first_added_line("bloody_mary");
  expect_problem("  base_offset: [-0.1, 0.1]\n", line,
                 "randomization.base_offset: each must be in [0, 1]");
  expect_problem("  base_offset: [2.0, 0.1]\n", line,
                 "randomization.base_offset: each must be in [0, 1]");
  expect_problem("  base_offset: [0.1]\n", line,
                 "randomization.base_offset: expected a list of 2 numbers");
  expect_problem("  base_offset: [0.1, wide]\n", line,
                 "randomization.base_offset: expected a number");
}

TEST(LayoutVariationKeys, BadBaseYawIsReportedAtItsLine) {
  const std::size_t line = first_added_line("bloody_mary");
  expect_problem("  base_yaw: [0.2, -0.2]\n", line,
                 "randomization.base_yaw: min is greater than max");
  expect_problem("  base_yaw: [-4.0, 0.0]\n", line, "within [-pi, pi]");
  expect_problem("  base_yaw: 0.1\n", line, "randomization.base_yaw: expected a list of 2 numbers");
}

TEST(LayoutVariationKeys, BadExtraObstaclesAreReportedAtTheirLine) {
  const std::size_t line = first_added_line("bloody_mary");
  const std::string box = "size: [0.07, 0.07, 0.05], mass: 0.12";
  expect_problem("  extra_obstacles: {count: [2, 1], " + box + "}\n", line,
                 "count: expected whole numbers min, max with 0 <= min <= max <= 10");
  expect_problem("  extra_obstacles: {count: [0.5, 1], " + box + "}\n", line, "whole numbers");
  expect_problem("  extra_obstacles: {count: [1, 11], " + box + "}\n", line, "<= 10");
  expect_problem("  extra_obstacles: {count: [1, 2], mass: 0.12}\n", line, "missing key 'size'");
  expect_problem("  extra_obstacles: {count: [1, 2], size: [0.07, 0.07], mass: 0.12}\n", line,
                 "expected a list of 3 numbers");
  expect_problem("  extra_obstacles: {count: [1, 2], size: [0.07, 0.07, 0.05], mass: -1}\n", line,
                 "mass: must be > 0 (kg)");
  expect_problem("  extra_obstacles: {count: [1, 2], " + box + ", colour: red}\n", line,
                 "unknown key 'colour'");
  expect_problem("  extra_obstacles: {count: [1, 2], " + box + ", category: huge}\n", line,
                 "expected small, long or wide");
  expect_problem("  extra_obstacles: {count: [1, 2], size: [0.2, 0.2, 0.05], mass: 0.1}\n", line,
                 "a 0.2 x 0.2 m box fits no small cell of the grid");
  expect_problem("  extra_obstacles: [1, 2]\n", line, "expected a mapping");
}

TEST(LayoutVariationKeys, OneStructuralMistakeIsReportedOnce) {
  const auto problems = problems_with(
      "bloody_mary", "  extra_obstacles: {count: [1, 2], size: [0.07, 0.07, 0.05]}\n");
  ASSERT_EQ(problems.size(), 1u) << dump(problems);
  EXPECT_NE(problems[0].message.find("missing key 'mass'"), std::string::npos);
}

TEST(LayoutVariationKeys, BadFileNamesFileAndLine) {
  const fs::path dir = fs::temp_directory_path() / ("layout_keys_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "bad.yaml";
  // The robot is looked for from the scene's folder up, then in the data folders.
  std::ofstream(file) << scene_text("bloody_mary") << "  base_yaw: [1, 0]\n";
  SceneLoadOptions options;
  options.data_folders = {kRoot.string()};
  try {
    load_scene_file(file.string(), options);
    ADD_FAILURE() << "loaded";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":" +
                                         std::to_string(first_added_line("bloody_mary"))),
              std::string::npos)
        << e.what();
  }
#ifdef FOON_EXEC_PATH
  const foon::test::RunResult run = foon::test::run_program(
      FOON_EXEC_PATH, "--recipe bloody_mary --symbolic --scene '" + file.string() + "'", dir);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("bad.yaml:" + std::to_string(first_added_line("bloody_mary"))),
            std::string::npos)
      << run.err;
#endif
  fs::remove_all(dir);
}

// ---- writing -----------------------------------------------------------------

TEST(LayoutVariationKeys, RoundTripThroughTheWriter) {
  const Scene s = load_with("greek_salad",
                            "  mirror: {probability: 0.5}\n"
                            "  base_offset: [0.1, 0.08]\n"
                            "  base_yaw: [-0.1745, 0.1745]\n"
                            "  extra_obstacles: {count: [0, 2], size: [0.07, 0.07, 0.05], "
                            "mass: 0.12, friction: 0.6, category: small}\n");
  const std::string text = write_scene_string(s);
  const Scene back = load_scene_string(text, s.source_file);
  const Randomization& a = s.randomization;
  const Randomization& b = back.randomization;
  EXPECT_EQ(b.mirror_probability, a.mirror_probability);
  EXPECT_EQ(b.base_offset_max_m, a.base_offset_max_m);
  EXPECT_EQ(b.base_yaw_min_rad, a.base_yaw_min_rad);
  EXPECT_EQ(b.base_yaw_max_rad, a.base_yaw_max_rad);
  EXPECT_EQ(b.extra_obstacles.count_min, 0);
  EXPECT_EQ(b.extra_obstacles.count_max, 2);
  EXPECT_EQ(b.extra_obstacles.size_m, a.extra_obstacles.size_m);
  EXPECT_EQ(b.extra_obstacles.mass_kg, a.extra_obstacles.mass_kg);
  EXPECT_EQ(b.extra_obstacles.friction, a.extra_obstacles.friction);
  EXPECT_EQ(write_scene_string(back), text);
  // A randomized scene (mirrored, moved, with its extra obstacles) round-trips too.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Scene drawn = randomized(s, seed);
    const std::string drawn_text = write_scene_string(drawn);
    const Scene reread = load_scene_string(drawn_text, s.source_file);
    EXPECT_EQ(layout(reread), layout(drawn)) << seed;
    EXPECT_EQ(write_scene_string(reread), drawn_text) << seed;
  }
}

// ---- randomized() ----------------------------------------------------------------

TEST(LayoutVariations, BaseStaysWithinItsRangesAndEveryObjectWithinReach) {
  for (const std::string name : {"bloody_mary", "greek_salad"}) {
    const Scene base =
        load_with(name, "  base_offset: [0.10, 0.10]\n  base_yaw: [-0.1745, 0.1745]\n");
    int moved_far = 0;
    std::set<double> yaws;
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
      const Scene s = randomized(base, seed);
      ASSERT_TRUE(scene_problems(s).empty()) << name << " seed " << seed;
      const double dx = s.robot.x_m - base.robot.x_m;
      const double dy = s.robot.y_m - base.robot.y_m;
      const double dyaw = s.robot.yaw_rad - base.robot.yaw_rad;
      EXPECT_LE(std::abs(dx), 0.10) << seed;
      EXPECT_LE(std::abs(dy), 0.10) << seed;
      EXPECT_GE(dyaw, -0.1745) << seed;
      EXPECT_LE(dyaw, 0.1745) << seed;
      EXPECT_EQ(s.robot.z_m, base.robot.z_m);
      yaws.insert(dyaw);
      if (std::hypot(dx, dy) > 0.02) ++moved_far;
      for (const SceneObject& o : s.objects) {
        if (o.cell.empty()) continue;
        EXPECT_TRUE(within_reach(s, *s.find_cell(o.cell))) << name << " " << seed << " " << o.name;
      }
      EXPECT_EQ(layout(randomized(base, seed)), layout(s));
    }
    EXPECT_GT(moved_far, 30) << name << ": the base hardly moves";
    EXPECT_GT(yaws.size(), 250u) << name;
  }
}

TEST(LayoutVariations, BaseYawAloneLeavesTheObjectsAsTheyWere) {
  // The variations draw from their own stream: the rest of the block draws as before.
  const Scene plain = load_with("bloody_mary", "");
  const Scene turned = load_with("bloody_mary", "  base_yaw: [-0.1745, 0.1745]\n");
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Scene a = randomized(plain, seed);
    Scene b = randomized(turned, seed);
    EXPECT_NE(a.robot.yaw_rad, b.robot.yaw_rad);
    b.robot.yaw_rad = a.robot.yaw_rad;
    EXPECT_EQ(layout(a), layout(b)) << seed;
  }
}

TEST(LayoutVariations, AnOffsetThatLeavesNoCellWithinReachIsShrunk) {
  // The robot's reach barely covers the grid: only small offsets keep it.
  Scene base = load_with("bloody_mary", "  base_offset: [0.5, 0.5]\n");
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const Scene s = randomized(base, seed);
    EXPECT_TRUE(scene_problems(s).empty()) << seed;
    EXPECT_LE(std::abs(s.robot.x_m - base.robot.x_m), 0.5);
  }
}

TEST(LayoutVariations, MirrorMirrorsTheTable) {
  Randomization r;
  r.mirror_probability = 1.0;
  for (const std::string name : {"bloody_mary", "greek_salad"}) {
    const Scene base = with_only(load_with(name, ""), r);
    const Scene s = randomized(base, 3);
    ASSERT_TRUE(scene_problems(s).empty());
    for (std::size_t row = 0; row < base.table.grid.rows.size(); ++row) {
      std::vector<SizeCategory> reversed = base.table.grid.rows[row].cells;
      std::reverse(reversed.begin(), reversed.end());
      EXPECT_EQ(s.table.grid.rows[row].cells, reversed) << name << " row " << row;
    }
    for (const SceneObject& o : base.objects) {
      const SceneObject& m = *s.find_object(o.name);
      const Eigen::Isometry3d before = initial_T_world_object(base, o.name);
      const Eigen::Isometry3d after = initial_T_world_object(s, o.name);
      // Mirrored about the table's x axis (the table is at the origin, yaw 0).
      EXPECT_NEAR(after.translation().x(), before.translation().x(), 1e-9) << o.name;
      EXPECT_NEAR(after.translation().y(), -before.translation().y(), 1e-9) << o.name;
      EXPECT_NEAR(after.translation().z(), before.translation().z(), 1e-9) << o.name;
      // The object's axes mirrored: a reflection y -> -y of the rotation.
      const Eigen::Matrix3d F = Eigen::Vector3d(1, -1, 1).asDiagonal();
      const Eigen::Matrix3d expected = F * before.linear() * F;
      // Boxes and cylinders are symmetric about their own x-z plane: compare
      // the axes a reflection keeps telling apart (object x and z).
      EXPECT_TRUE(after.linear().col(0).isApprox(expected.col(0), 1e-9)) << o.name;
      EXPECT_TRUE(after.linear().col(2).isApprox(expected.col(2), 1e-9)) << o.name;
      if (!o.cell.empty()) {
        const Cell& cell = *base.find_cell(o.cell);
        const std::size_t n = base.table.grid.rows[static_cast<std::size_t>(cell.row)].cells.size();
        EXPECT_EQ(m.cell, "cell_" + std::to_string(cell.row) + "_" +
                              std::to_string(static_cast<int>(n) - 1 - cell.col));
      }
    }
    EXPECT_NEAR(s.robot.y_m, -base.robot.y_m, 1e-12);
    EXPECT_NEAR(s.robot.yaw_rad, -base.robot.yaw_rad, 1e-12);
  }
}

TEST(LayoutVariations, MirrorHappensWithItsProbability) {
  // The Greek salad grid reads the same reversed: a mirrored draw shows in
  // the objects (the cutting board from cell_1_2 to cell_1_1).
  Randomization only_mirror;
  only_mirror.mirror_probability = 0.5;
  const Scene base = with_only(load_with("greek_salad", ""), only_mirror);
  int mirrored = 0;
  const int n = 200;
  for (std::uint64_t seed = 0; seed < n; ++seed) {
    const Scene s = randomized(base, seed);
    ASSERT_TRUE(scene_problems(s).empty()) << seed;
    if (s.find_object("cutting_board")->cell != base.find_object("cutting_board")->cell) {
      EXPECT_EQ(s.find_object("cutting_board")->cell, "cell_1_1");
      ++mirrored;
    }
  }
  EXPECT_GT(mirrored, 70);
  EXPECT_LT(mirrored, 130);
}

TEST(LayoutVariations, ExtraObstaclesStandOnFreeCellsAsClutter) {
  for (const std::string name : {"bloody_mary", "greek_salad"}) {
    const Scene base = load_with(name,
                                 "  extra_obstacles: {count: [1, 2], size: [0.07, 0.07, 0.05], "
                                 "mass: 0.12, friction: 0.6}\n");
    std::map<int, int> counts;
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
      const Scene s = randomized(base, seed);
      ASSERT_TRUE(scene_problems(s).empty()) << name << " seed " << seed;
      EXPECT_EQ(layout(randomized(base, seed)), layout(s));
      int extra = 0;
      for (const SceneObject& o : s.objects) {
        if (base.find_object(o.name) != nullptr) continue;
        ++extra;
        EXPECT_EQ(o.name.rfind("extra_obstacle_", 0), 0u) << o.name;
        EXPECT_EQ(o.type, "box");
        ASSERT_FALSE(o.cell.empty());
        const Cell& cell = *s.find_cell(o.cell);
        EXPECT_EQ(cell.category, SizeCategory::Small);
        EXPECT_TRUE(within_reach(s, cell));
        // Alone on its cell, its footprint clear of every other object's
        // (the boxes around the shapes as placed, along world x and y).
        const auto footprint = [&](const std::string& object) {
          const Eigen::Isometry3d T = initial_T_world_object(s, object);
          const Eigen::Vector3d centre = T.translation();
          const Eigen::Vector3d half =
              T.linear().cwiseAbs() * (s.find_object(object)->shape.extents_m() / 2.0);
          return std::make_pair(centre, half);
        };
        const auto [p, half_p] = footprint(o.name);
        for (const SceneObject& other : s.objects) {
          if (other.name == o.name || other.cell.empty()) continue;  // stacked: on its support
          EXPECT_NE(other.cell, o.cell);
          const auto [q, half_q] = footprint(other.name);
          const Eigen::Vector3d apart = (p - q).cwiseAbs() - half_p - half_q;
          EXPECT_TRUE(apart.x() > 0.0 || apart.y() > 0.0) << o.name << " and " << other.name;
        }
        const auto& obstacles = s.randomization.obstacles;
        EXPECT_NE(std::find(obstacles.begin(), obstacles.end(), o.name), obstacles.end());
        const SymbolicScene symbolic = symbolic_scene(s);
        const foon::MicroItem* item = symbolic.world.find_item(o.name);
        ASSERT_NE(item, nullptr);
        EXPECT_FALSE(item->food) << "an extra obstacle is clutter, not an ingredient";
        EXPECT_FALSE(item->container);
      }
      ++counts[extra];
      // The robot keeps a free small cell within reach to work with.
      std::set<std::string> taken;
      for (const SceneObject& o : s.objects)
        if (!o.cell.empty()) taken.insert(o.cell);
      std::size_t free_small = 0;
      for (const Cell& c : s.cells)
        free_small +=
            c.category == SizeCategory::Small && !taken.count(c.name) && within_reach(s, c);
      if (extra > 0) {
        EXPECT_GE(free_small, kExtraObstacleFreeCellsKept) << name << " seed " << seed;
      }
    }
    // Bloody Mary's grid has one free small cell (two when an obstacle is
    // stacked); the Greek salad's none (one when an obstacle is stacked): a
    // box only where another small cell stays free.
    EXPECT_EQ(counts[1] + counts[2] + counts[0], 100) << name;
    if (name == "bloody_mary") {
      EXPECT_GT(counts[1], 0);
      EXPECT_GT(counts[0], 0);
    } else {
      EXPECT_EQ(counts[0], 100);
    }
  }
}

TEST(LayoutVariations, FreeCellsOutOfReachAreNoPlaceForAnything) {
  Scene s = load_with("bloody_mary", "");
  // The base far to +y: the cells at the -y end fall out of reach; the
  // objects on one of them are taken off the table (and the randomization
  // naming them with them), so that it is free.
  s.robot.y_m = 0.12;
  s.randomization = Randomization{};
  std::vector<std::string> out_of_reach;
  for (const Cell& c : s.cells)
    if (!within_reach(s, c)) out_of_reach.push_back(c.name);
  ASSERT_GE(out_of_reach.size(), 2u);
  const std::string freed = out_of_reach.front();
  s.objects.erase(std::remove_if(s.objects.begin(), s.objects.end(),
                                 [&](const SceneObject& o) { return o.cell == freed; }),
                  s.objects.end());
  std::set<std::string> occupied;
  for (const SceneObject& o : s.objects) occupied.insert(o.cell);
  ASSERT_EQ(occupied.count(freed), 0u);
  const auto reported = [](const std::vector<SceneProblem>& problems, const std::string& cell) {
    return std::any_of(problems.begin(), problems.end(), [&](const SceneProblem& p) {
      return p.message.find("robot: " + cell + " has its centre") != std::string::npos;
    });
  };
  // A scene whose base stays where it is written must reach every cell, free or not.
  const auto strict = scene_problems(s);
  for (const std::string& cell : out_of_reach)
    EXPECT_TRUE(reported(strict, cell)) << cell << "\n" << dump(strict);
  // One whose randomization moves the base may leave free cells out of reach.
  s.randomization.base_offset_max_m = Eigen::Vector2d(0.1, 0.1);
  const auto problems = scene_problems(s);
  for (const std::string& cell : out_of_reach)
    EXPECT_EQ(reported(problems, cell), occupied.count(cell) != 0) << cell << "\n"
                                                                   << dump(problems);
  const SymbolicScene symbolic = symbolic_scene(s);
  for (const std::string& cell : out_of_reach) {
    const bool listed = std::any_of(symbolic.world.cells.begin(), symbolic.world.cells.end(),
                                    [&](const foon::MicroCell& c) { return c.name == cell; });
    EXPECT_EQ(listed, occupied.count(cell) != 0) << cell;
    EXPECT_FALSE(symbolic.initial_state.count({"on", {cell, "air"}})) << cell;
  }
}

// ---- foon_exec --layout-variations ----------------------------------------------

TEST(LayoutVariationsSwitch, TurnsOnTheDocumentedDefaults) {
  Randomization r;
  add_layout_variations(r);
  EXPECT_EQ(r.base_offset_max_m, Eigen::Vector2d(0.10, 0.10));
  EXPECT_NEAR(r.base_yaw_max_rad, 10.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(r.base_yaw_min_rad, -10.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(r.mirror_probability, 0.5);
  EXPECT_EQ(r.extra_obstacles.count_min, 1);
  EXPECT_EQ(r.extra_obstacles.count_max, 2);
  // What the scene sets itself stays.
  Randomization own;
  own.mirror_probability = 0.1;
  own.base_offset_max_m = Eigen::Vector2d(0.02, 0.0);
  add_layout_variations(own);
  EXPECT_EQ(own.mirror_probability, 0.1);
  EXPECT_EQ(own.base_offset_max_m, Eigen::Vector2d(0.02, 0.0));
  EXPECT_EQ(own.extra_obstacles.count_max, 2);
}

TEST(LayoutVariationsSwitch, ChangesEveryBundledScenesLayoutAndKeepsItValid) {
  for (const std::string name : {"bloody_mary", "greek_salad"}) {
    const Scene plain = load_with(name, "");
    Scene varied = plain;
    add_layout_variations(varied.randomization);
    int differs = 0;
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
      const Scene a = randomized(plain, seed);
      const Scene b = randomized(varied, seed);
      ASSERT_TRUE(scene_problems(b).empty()) << name << " " << seed;
      differs += layout(a) != layout(b);
    }
    EXPECT_EQ(differs, 50) << name;
  }
}

}  // namespace
