// The checks of fuzz/scene_loader_fuzz.cpp, shared with the regression test of
// the inputs the fuzzer found (test/scene/scene_fuzz_regression_test.cpp).
//
// check_scene_input(text), for any bytes:
// * load_scene_string throws nothing but foon::sim::SceneError, whose every
//   problem has a message and a line of the text (or none, 0);
// * a scene it loads has no scene_problems() and its cells are
//   compute_cells(table);
// * every object of it has a finite initial pose (initial_T_world_object);
// * randomized(scene, seed) for a few seeds throws nothing (it promises a
//   valid scene), is valid, keeps the objects and is the same for the same seed.
// A failed check throws CheckFailure (the fuzzer lets it escape: a crash).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

#include "check_failure.hpp"
#include "foon/error.hpp"
#include "foon/scene/scene.hpp"
#include "foon/scene/scene_error.hpp"
#include "foon/scene/scene_loader.hpp"

namespace foon::fuzz {

/// How far a scene input got.
struct SceneCheckReport {
  bool loaded = false;
  bool randomized = false;
};

namespace scene_detail {

[[noreturn]] inline void fail(const char* what, const std::string& detail) {
  throw CheckFailure(std::string(what) + "\n" + detail);
}

/// Where each object stands, for comparing layouts.
inline std::string layout(const sim::Scene& s) {
  std::string out;
  for (const sim::SceneObject& o : s.objects) {
    out += o.name + " cell=" + o.cell + " on=" + o.on_object + " yaw=" + std::to_string(o.yaw_rad) +
           (o.posture == sim::Posture::Tipped ? " tipped\n" : " upright\n");
  }
  return out;
}

inline void check_poses(const sim::Scene& s, const std::string& what) {
  for (const sim::SceneObject& o : s.objects) {
    Eigen::Isometry3d T;
    try {
      T = sim::initial_T_world_object(s, o.name);
    } catch (const Error& e) {
      fail("no initial pose for an object of a valid scene",
           what + ": " + o.name + ": " + e.what());
    }
    if (!T.matrix().allFinite()) fail("an initial pose that is not finite", what + ": " + o.name);
  }
}

inline void check_valid(const sim::Scene& s, const std::string& what) {
  const auto problems = sim::scene_problems(s);
  if (!problems.empty()) fail("a scene with problems", what + ": " + problems.front().message);
  const std::vector<sim::Cell> cells = sim::compute_cells(s.table);
  if (cells.size() != s.cells.size()) fail("the scene's cells are not compute_cells(table)", what);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].name != s.cells[i].name || cells[i].centre_table_m != s.cells[i].centre_table_m) {
      fail("the scene's cells are not compute_cells(table)", what + ": " + cells[i].name);
    }
  }
  check_poses(s, what);
}

}  // namespace scene_detail

/// `seeds`: how many randomizations (seeds 0, 1, ...) are checked.
inline SceneCheckReport check_scene_input(std::string_view text, std::uint64_t seeds = 3) {
  using namespace scene_detail;
  const std::string source = "fuzz.yaml";
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  SceneCheckReport report;
  sim::Scene scene;
  try {
    scene = sim::load_scene_string(std::string(text), source);
  } catch (const sim::SceneError& e) {
    if (e.file() != source) fail("a SceneError names another file", e.what());
    if (e.problems().empty()) fail("a SceneError without problems", e.what());
    for (const sim::SceneProblem& p : e.problems()) {
      if (p.message.empty()) fail("a scene problem without a message", e.what());
      if (p.line > lines + 1) fail("a scene problem on a line after the end of the text", e.what());
    }
    return report;
  }
  report.loaded = true;
  if (scene.source_file != source)
    fail("Scene::source_file is not the name given", scene.source_file);
  check_valid(scene, "loaded scene");

  for (std::uint64_t seed = 0; seed < seeds; ++seed) {
    const std::string what = "randomized(scene, " + std::to_string(seed) + ")";
    sim::Scene a;
    try {
      a = sim::randomized(scene, seed);
    } catch (const Error& e) {
      fail("randomized() throws for a valid scene", what + ": " + e.what());
    }
    if (a.objects.size() != scene.objects.size()) fail("randomized() changes the objects", what);
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      if (a.objects[i].name != scene.objects[i].name)
        fail("randomized() changes the objects", what);
    }
    check_valid(a, what);
    if (layout(sim::randomized(scene, seed)) != layout(a)) {
      fail("randomized() differs between two calls with one seed", what + "\n" + layout(a));
    }
  }
  report.randomized = seeds > 0;
  return report;
}

}  // namespace foon::fuzz
