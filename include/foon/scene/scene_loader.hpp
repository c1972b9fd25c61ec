// Reading scene files (YAML, data/scenes/*.yaml) into foon::sim::Scene.
//
// The format (every length in metres, angles in radians, masses in kg):
//
//   scene: bloody_mary                  # name (required)
//   table:
//     size: [0.51, 1.50]                # top extents along table x (depth), y (width)
//     height: 0.75                      # top surface above the floor
//     thickness: 0.04                   # of the top slab
//     pose: {x: 0.0, y: 0.0, yaw: 0.0}  # table centre in the world (optional, default 0)
//     grid:
//       margin: 0.02                    # first row's distance from the table's -x edge
//       gap: 0.01                       # between rows and between cells of a row
//       cell_sizes:                     # [length, breadth] per category used
//         small: [0.15, 0.15]
//         long: [0.31, 0.15]
//         wide: [0.31, 0.31]
//       rows:                           # from the robot's edge outwards
//         - {depth: 0.15, cells: [small, long, small]}
//   robot:
//     urdf: robots/iiwa7/iiwa7.urdf     # relative to the data root (resolve_data_path)
//     # or, instead of urdf: `package: iiwa7`, the robot folder robots/iiwa7/ holding
//     # iiwa7.urdf, looked for from the scene's folder upwards, then in the data
//     # folders of SceneLoadOptions (a source tree, an install's share/foon); or
//     # `package: path/to/folder` (relative to the scene's folder) holding <folder>.urdf;
//     # or `robot: iiwa7` alone: that package, mounted by default_robot_mount
//     # (scene.hpp) with the reach of its robot description (robots/iiwa7/robot.yaml)
//     base: {x: -0.59, y: 0.0, z: 0.75, yaw: 0.0}    # world frame
//     reach: 0.75                       # every cell centre within it (horizontally)
//     min_reach: 0.42                   # optional: every cell centre at least this far
//                                       # (with a base_offset: every occupied cell's)
//   objects:
//     - name: bottle_vodka              # PDDL name: [a-z][a-z0-9_-]*, not
//     air/hand/table/floor/cell_*
//       type: bottle                    # FOON object type
//       foon_name: bottle               # optional: the FOON object it stands for, if not `type`
//       category: small                 # small | long | wide
//       shape: cylinder                 # box (size: [x, y, z]) | cylinder (radius, length[, axis:
//       z|x]) radius: 0.04 length: 0.28                    # along the cylinder's axis mass: 1.1
//       friction: 0.5                   # optional, default 0.5
//       container: {wall: 0.004, bottom: 0.008, opening: 0.02}   # optional; opening optional
//                                       # (cylinder: diameter; box: [x, y]; default: the inside)
//       contents: [vodka]               # optional, containers only: FOON ingredient names
//       cell: cell_0_0                  # or `on: other_object` (stacked, centred on it)
//       yaw: 0.0                        # optional, default 0
//       posture: upright                # optional: upright | tipped
//   randomization:                      # optional
//     shuffle: true
//     yaw: [-0.3, 0.3]                  # added yaw range (within [-2 pi, 2 pi])
//     tip: {objects: [drinking_glass], probability: 0.25}
//     obstacles: [obstacle_box_1, obstacle_box_2]
//     stack: {targets: [drinking_glass, cup_ice], probability: 0.3}
//     between: {probability: 0.3}
//     mirror: {probability: 0.5}        # layout variations (docs/scenes.md), each optional
//     base_offset: [0.10, 0.10]         # base moved by up to +-x, +-y (m, each in [0, 1])
//     base_yaw: [-0.1745, 0.1745]       # base turned by [min, max] (rad, within [-pi, pi])
//     extra_obstacles: {count: [1, 2], size: [0.07, 0.07, 0.05], mass: 0.12}
//                                       # optional there: friction (0.5), category (small)
//
// Loading checks everything: YAML syntax, a second YAML document (a scene is
// one document), unknown and duplicate keys, missing
// keys, wrong types, non-positive sizes and masses, walls too thick for their
// object, unknown cells and objects, duplicate names, two objects on one cell or
// one object, an object's category differing from its cell's, stacking cycles,
// objects whose footprint (with yaw and posture) does not fit their cell, rows
// too long or too many for the table, cell centres beyond the robot's reach or inside
// its min_reach (with a base_offset only those of cells objects stand on), and the
// randomization's references, probabilities and ranges. All problems are reported at
// once in one SceneError, their quoted input through foon::printable(). Work is
// linear in the number of objects however they are stacked, with no recursion.
#pragma once

#include <string>
#include <vector>

#include "foon/scene/scene.hpp"
#include "foon/scene/scene_error.hpp"

namespace foon::sim {

/// The data roots a scene's robot is looked for in by default: FOON_DATA_ROOT
/// (when set), the install tree's <prefix>/share/foon and the source tree the
/// library was built from (both as configured).
std::vector<std::string> default_data_folders();

/// Where the loader finds robots beyond the scene's folder and its ancestors.
struct SceneLoadOptions {
  /// Data roots (folders holding robots/), searched in order: `package: NAME`
  /// is robots/NAME/NAME.urdf under one of them; a relative `urdf:` not found
  /// from the scene's folder upwards is looked up under them too (and becomes
  /// the absolute path found). A `package:` found nowhere is a SceneError at
  /// its line and column; a missing `urdf:` is left for resolve_data_path (an
  /// IoError when the robot is built), as before.
  std::vector<std::string> data_folders = default_data_folders();
};

/// Reads and validates a scene file. Throws foon::IoError when the file cannot
/// be read and SceneError when its contents are wrong. With `package:`,
/// Scene::robot.urdf is the URDF found (see SceneLoadOptions).
Scene load_scene_file(const std::string& path);
Scene load_scene_file(const std::string& path, const SceneLoadOptions& options);

/// The same for YAML text; `file_name` names it in messages and becomes
/// Scene::source_file (relative data paths are then looked up from its directory).
Scene load_scene_string(const std::string& yaml_text, const std::string& file_name = "<scene>");
Scene load_scene_string(const std::string& yaml_text, const std::string& file_name,
                        const SceneLoadOptions& options);

}  // namespace foon::sim
