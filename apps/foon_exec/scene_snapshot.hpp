// Snapshots of a table-top scene drawn with Cairo: the table, every object as
// the outline of its box, cylinder or sphere (posed, so a tipped bottle looks
// tipped; objects that are not upright are outlined in red), its name, and the
// robot as line segments through its link origins. One fixed perspective
// camera (SnapshotCamera) framed on the table, from beyond its far edge, is
// shared by the report's snapshots, its browser replay and the video, so the
// three look alike.
//
// Input: a scene as foon_exec writes trial_<seed>/scene_<k>_{before,after}.json:
//   {"t_s", "table": {"position_m", "orientation_wxyz", "size_m"},
//    "objects": [{"name", "shape": "box"|"cylinder"|"sphere", "size_m",
//                 "position_m", "orientation_wxyz", "upright"}],
//    "robot": {"joints_rad": [7], "links": [{"name", "position_m", "orientation_wxyz"}]}}
// in metres and the world frame (z up); size_m is a box's edge lengths, a
// cylinder's [diameter, diameter, height] (axis along its local z), a
// sphere's [d, d, d]. Errors: foon::InputError "SOURCE: FIELD: what is wrong".
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace foon_exec {

enum class SnapshotShape { Box, Cylinder, Sphere };

/// A posed solid: the table or one scene object.
struct SnapshotBody {
  std::string name;
  SnapshotShape shape = SnapshotShape::Box;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< centre
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  bool upright = true;
};

/// Origin of one robot link ("link_0".."link_7", fingers, ...).
struct SnapshotLink {
  std::string name;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

struct SnapshotScene {
  double t_s = 0.0;
  SnapshotBody table;
  std::vector<SnapshotBody> objects;
  std::vector<SnapshotLink> robot_links;  ///< as listed in the file
};

/// Replays and videos, which have poses but no perceived "upright" flag, draw an
/// object as upright when its local z axis is within 30 degrees of the world's z.
constexpr double kUprightMinAxisZ = 0.866;

/// Parses a scene JSON (see the top of this file); `source` names it in errors.
SnapshotScene parse_snapshot_scene(const nlohmann::json& scene, const std::string& source);

/// A pinhole camera: image x to the right, y down, in pixels.
struct SnapshotCamera {
  Eigen::Vector3d eye_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_m = Eigen::Vector3d::UnitX();
  double focal_px = 1.0;
  int width_px = 640;
  int height_px = 480;

  /// Pixel position of a world point and its depth along the view axis (m).
  Eigen::Vector3d project(const Eigen::Vector3d& world_m) const;
  /// {"eye_m", "target_m", "focal_px", "width_px", "height_px"}: for the replay's JavaScript.
  nlohmann::json to_json() const;
};

/// The fixed view of a scene: from above and beyond the table's far side
/// (relative to the table's pose), framing the table and the arm above it.
SnapshotCamera snapshot_camera(const SnapshotBody& table, int width_px = 640, int height_px = 480);

/// The scene drawn with `caption` in the top-left corner, as PNG bytes.
std::vector<unsigned char> render_snapshot_png(const SnapshotScene& scene,
                                               const SnapshotCamera& camera,
                                               const std::string& caption);

/// Parses `scene` (named `source` in errors) and renders it with its own snapshot_camera.
std::vector<unsigned char> render_snapshot_png(const nlohmann::json& scene,
                                               const std::string& source,
                                               const std::string& caption, int width_px = 640,
                                               int height_px = 480);

/// As above, written to `png` atomically. Throws foon::IoError when it cannot be written.
void write_snapshot_png(const nlohmann::json& scene, const std::string& source,
                        const std::filesystem::path& png, const std::string& caption,
                        int width_px = 640, int height_px = 480);

/// The scene drawn into `frame` as camera.width_px x camera.height_px pixels of
/// 4 bytes in memory order B, G, R, A (ffmpeg's "bgra"), rows top to bottom.
void render_snapshot_bgra(const SnapshotScene& scene, const SnapshotCamera& camera,
                          const std::string& caption, std::vector<unsigned char>& frame);

}  // namespace foon_exec
