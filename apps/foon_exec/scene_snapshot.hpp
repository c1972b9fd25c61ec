// Snapshots of a table-top scene: the table, the robot's pedestal (a cylinder
// from the floor up to its base), every object as the outline of its box,
// cylinder or sphere (posed, so a tipped bottle looks tipped; objects that are
// not upright are outlined in red), its name in a box placed so that no two
// names overlap and none leaves the image (a leader line joins a name set
// away from its object), and the robot as line segments through its link
// origins. One fixed perspective camera (SnapshotCamera) framed on the table,
// from beyond its far edge, is shared by the report's snapshots, its browser
// replay and the video.
//
// One renderer: draw_scene() turns a scene into a SceneDrawing (primitives in
// pixels: paths, dots, texts) and decides everything about the look (shapes,
// colours, labels, pedestal, caption); paint_drawing() paints it with Cairo
// (PNG snapshots, video frames) and the report's JavaScript paints the same
// primitives (group_to_json) on a canvas for the replay.
//
// Input: a scene as foon_exec writes trial_<seed>/scene_<k>_{before,after}.json:
//   {"t_s", "table": {"position_m", "orientation_wxyz", "size_m"},
//    "objects": [{"name", "shape": "box"|"cylinder"|"sphere", "size_m",
//                 "position_m", "orientation_wxyz", "upright"}],
//    "robot": {"joints_rad": [7], "links": [{"name", "position_m", "orientation_wxyz"}]}}
// in metres and the world frame (z up, the floor at z = 0); size_m is a box's
// edge lengths, a cylinder's [diameter, diameter, height] (axis along its
// local z), a sphere's [d, d, d]. Errors: foon::InputError "SOURCE: FIELD: what
// is wrong".
#pragma once

#include <cairo.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "run_output.hpp"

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
};

/// The fixed view of a scene: from above and beyond the table's far side
/// (relative to the table's pose), framing the table and the arm above it.
SnapshotCamera snapshot_camera(const SnapshotBody& table, int width_px = 640, int height_px = 480);

/// A colour, components in 0..1.
struct DrawColour {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;
};

/// One primitive of a drawing, in image pixels (x right, y down).
struct DrawItem {
  enum class Kind { Path, Dot, Text };
  Kind kind = Kind::Path;
  /// Path: its vertices; Dot: its centre; Text: the left end of its baseline.
  std::vector<Eigen::Vector2d> points;
  bool closed = false;               ///< Path: back to the first vertex
  bool round = false;                ///< Path: round caps and joins
  std::optional<DrawColour> fill;    ///< Path, Dot; Text: the text's colour
  std::optional<DrawColour> stroke;  ///< Path
  double width_px = 1.0;             ///< Path: line width; Dot: radius
  std::string text;                  ///< Text (UTF-8)
  double font_px = 11.0;             ///< Text: sans-serif at this size
  bool bold = false;                 ///< Text
  double max_width_px = 0.0;         ///< Text: the width measured for it (0: none)
};

/// A scene as primitives painted in order, in groups: the background (floor),
/// the table and the robot's pedestal, one group per object, the robot, one
/// group per label, the caption. This is the one place that decides what a scene looks
/// like; paint_drawing (Cairo: PNG snapshots, video frames) and the report's
/// JavaScript (drawing_to_json) only paint it.
struct SceneDrawing {
  int width_px = 640;
  int height_px = 480;
  std::vector<std::vector<DrawItem>> groups;
};

/// An axis-aligned box in image pixels.
struct LabelBox {
  double x = 0.0, y = 0.0, width = 0.0, height = 0.0;
  bool overlaps(const LabelBox& other) const;
};

/// A placed object name: its box (text inside, kLabelPadding_px from the
/// edges), the text's baseline start, and the point of the object it names;
/// `leader` when the box is away from that point (a line joins them).
struct PlacedLabel {
  std::string text;
  LabelBox box;
  Eigen::Vector2d baseline_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d anchor_px = Eigen::Vector2d::Zero();
  bool leader = false;
};

/// The padding between a label's text and its box.
constexpr double kLabelPadding_px = 2.0;
/// Labels are drawn in sans-serif at this size.
constexpr double kLabelFont_px = 11.0;

/// Places one box of size sizes[i] per anchors[i], in that order: inside the
/// width_px x height_px image, clear of `obstacles` and of the boxes placed
/// before it, at the first free spot of: centred above the anchor, below,
/// right, left, then farther away in 8 directions (joined by a leader line),
/// then the free spot of a 4 px grid nearest the anchor. Only when no spot is
/// free anywhere (the image is full) does a box overlap others (it takes the
/// spot of least overlap). A box wider or taller than the image is clamped to
/// its top-left corner.
std::vector<LabelBox> layout_label_boxes(const std::vector<Eigen::Vector2d>& anchors,
                                         const std::vector<Eigen::Vector2d>& sizes, int width_px,
                                         int height_px, const std::vector<LabelBox>& obstacles);

/// The object names of `scene` as the drawing places them (text measured with
/// Cairo's sans-serif at kLabelFont_px; the caption's box is kept clear).
std::vector<PlacedLabel> scene_labels(const SnapshotScene& scene, const SnapshotCamera& camera,
                                      const std::string& caption);

/// The robot's pedestal: a cylinder of kPedestalDiameter_m from the floor
/// (z = 0) up to the origin of "link_0" (the robot's base), or nullopt when the
/// scene has no link_0 or it stands on the floor.
std::optional<SnapshotBody> robot_pedestal(const SnapshotScene& scene);
constexpr double kPedestalDiameter_m = 0.22;

/// The scene as primitives, with `caption` in the top-left corner.
SceneDrawing draw_scene(const SnapshotScene& scene, const SnapshotCamera& camera,
                        const std::string& caption);

/// One group as JSON for the report's painter: an array of items, each
/// ["p", [x0, y0, x1, y1, ...], closed, round, fill, stroke, width] |
/// ["d", x, y, radius, fill] | ["t", x, y, text, font_px, bold, fill, max_width],
/// colours "#rrggbb" or "#rrggbbaa" (null: none), pixels to 0.1.
nlohmann::json group_to_json(const std::vector<DrawItem>& group);

/// Paints `drawing` onto a Cairo context (the snapshots' and the video's painter).
void paint_drawing(cairo_t* cr, const SceneDrawing& drawing);

/// The scene drawn with `caption` in the top-left corner, as PNG bytes.
std::vector<unsigned char> render_snapshot_png(const SnapshotScene& scene,
                                               const SnapshotCamera& camera,
                                               const std::string& caption);

/// `shapes` (a parsed scene_1_before.json) posed as in sample `frame` of
/// `track`: objects poses.csv tracks take their pose there (upright from
/// kUprightMinAxisZ), every other body of the track is a robot link.
SnapshotScene posed_scene(const SnapshotScene& shapes, const PoseTrack& track, std::size_t frame);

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
