// Writing a foon::sim::Scene as a scene file (the format of
// foon/scene/scene_loader.hpp) that load_scene_string() reads back into an
// equal Scene: every field written, numbers in the shortest text that reads
// back to the same double.
//
// With SceneWriteOptions::robot_package the robot is named by its package
// (`package: iiwa7`, resolved by the loader) instead of the scene's urdf path.
// write_scene_file() writes a temporary file beside the target and renames
// it, so that a failed write leaves nothing half-written.
// Errors: foon::IoError when the file cannot be written.
#pragma once

#include <string>

#include "foon/scene/scene.hpp"

namespace foon::sim {

struct SceneWriteOptions {
  /// Written as the robot's `package:` instead of `urdf:` when not empty.
  std::string robot_package;
  /// Comment lines written first ("# " is added to each line).
  std::string header_comment;
};

std::string write_scene_string(const Scene& scene, const SceneWriteOptions& options = {});
void write_scene_file(const Scene& scene, const std::string& path,
                      const SceneWriteOptions& options = {});

}  // namespace foon::sim
