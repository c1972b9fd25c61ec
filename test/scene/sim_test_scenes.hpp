// Small scenes for the sim tests, written in code: one table with a row of
// five small cells (row 0) and a row of wide, long, wide cells (row 1).
#pragma once

#include <cstddef>
#include <string>

#include "foon/scene/scene.hpp"
#include "foon/scene/scene_loader.hpp"

namespace foon::sim {

/// The scene's text up to and including "objects:" (no newline after it).
inline std::string test_scene_header() {
  return "scene: test\n"
         "table:\n"
         "  size: [0.6, 0.9]\n"
         "  height: 0.75\n"
         "  thickness: 0.04\n"
         "  grid:\n"
         "    margin: 0.02\n"
         "    gap: 0.01\n"
         "    cell_sizes: {small: [0.15, 0.15], long: [0.31, 0.15], wide: [0.31, 0.31]}\n"
         "    rows:\n"
         "      - {depth: 0.15, cells: [small, small, small, small, small]}\n"
         "      - {depth: 0.31, cells: [wide, long, wide]}\n"
         "robot:\n"
         "  urdf: robots/iiwa7/iiwa7.urdf\n"
         "  base: {x: -0.42, y: 0.0, z: 0.75}\n"
         "  reach: 0.8\n"
         "objects:";
}

/// The line of the first object when `objects` starts with a newline.
inline std::size_t test_scene_first_object_line() { return 18; }

/// A whole scene: the header, `objects` (YAML list items, starting with a
/// newline; or " []"), then `extra` top-level text.
inline std::string test_scene_yaml(const std::string& objects, const std::string& extra = "") {
  return test_scene_header() + objects + (objects.empty() || objects.back() == '\n' ? "" : "\n") +
         extra;
}

inline Scene test_scene(const std::string& objects, const std::string& extra = "") {
  return load_scene_string(test_scene_yaml(objects, extra), "test_scene.yaml");
}

}  // namespace foon::sim
