// Cairo snapshots of a table-top scene: see scene_snapshot.hpp.
#include "scene_snapshot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <optional>

#include "foon/error.hpp"
#include "foon/pddl/writer.hpp"

namespace foon_exec {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
constexpr int kRimPoints = 24;

[[noreturn]] void scene_error(const std::string& source, const std::string& field,
                              const std::string& what) {
  throw foon::InputError(source + ": " + field + ": " + what);
}

const json& field(const json& object, const char* key, const std::string& source,
                  const std::string& where) {
  const std::string name = where.empty() ? std::string(key) : where + "." + key;
  if (!object.is_object() || !object.contains(key)) scene_error(source, name, "missing");
  return object[key];
}

Eigen::VectorXd numbers(const json& value, std::size_t count, const std::string& source,
                        const std::string& name) {
  if (!value.is_array() || value.size() != count)
    scene_error(source, name, "expected " + std::to_string(count) + " numbers");
  Eigen::VectorXd out(static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i) {
    if (!value[i].is_number())
      scene_error(source, name, "expected " + std::to_string(count) + " numbers");
    out[static_cast<Eigen::Index>(i)] = value[i].get<double>();
    if (!std::isfinite(out[static_cast<Eigen::Index>(i)])) scene_error(source, name, "not finite");
  }
  return out;
}

Vector3d vec3(const json& object, const char* key, const std::string& source,
              const std::string& where) {
  return numbers(field(object, key, source, where), 3, source,
                 where.empty() ? key : where + "." + key);
}

Eigen::Quaterniond quaternion(const json& object, const std::string& source,
                              const std::string& where) {
  const Eigen::VectorXd q = numbers(field(object, "orientation_wxyz", source, where), 4, source,
                                    where + ".orientation_wxyz");
  Eigen::Quaterniond out(q[0], q[1], q[2], q[3]);
  if (out.norm() < 1e-9) scene_error(source, where + ".orientation_wxyz", "zero quaternion");
  return out.normalized();
}

SnapshotBody parse_body(const json& object, const std::string& source, const std::string& where,
                        bool is_table) {
  SnapshotBody body;
  body.position_m = vec3(object, "position_m", source, where);
  body.orientation = quaternion(object, source, where);
  body.size_m = vec3(object, "size_m", source, where);
  if ((body.size_m.array() <= 0.0).any())
    scene_error(source, where + ".size_m", "sizes must be positive");
  if (is_table) {
    body.name = "table";
    return body;
  }
  const json& name = field(object, "name", source, where);
  if (!name.is_string()) scene_error(source, where + ".name", "expected a string");
  body.name = name.get<std::string>();
  const json& shape = field(object, "shape", source, where);
  const std::string shape_name = shape.is_string() ? shape.get<std::string>() : std::string();
  if (shape_name == "box")
    body.shape = SnapshotShape::Box;
  else if (shape_name == "cylinder")
    body.shape = SnapshotShape::Cylinder;
  else if (shape_name == "sphere")
    body.shape = SnapshotShape::Sphere;
  else
    scene_error(source, where + ".shape", "expected \"box\", \"cylinder\" or \"sphere\"");
  if (object.contains("upright")) {
    if (!object["upright"].is_boolean())
      scene_error(source, where + ".upright", "expected true or false");
    body.upright = object["upright"].get<bool>();
  }
  return body;
}

/// Points on the surface outline of a body, in the world frame.
std::vector<Vector3d> body_points(const SnapshotBody& body) {
  std::vector<Vector3d> local;
  const Vector3d h = body.size_m / 2.0;
  switch (body.shape) {
    case SnapshotShape::Box:
      for (int i = 0; i < 8; ++i)
        local.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(),
                           (i & 4 ? 1 : -1) * h.z());
      break;
    case SnapshotShape::Cylinder:
      for (int rim = 0; rim < 2; ++rim)
        for (int i = 0; i < kRimPoints; ++i) {
          const double a = 2.0 * kPi * i / kRimPoints;
          local.emplace_back(h.x() * std::cos(a), h.y() * std::sin(a), rim == 0 ? -h.z() : h.z());
        }
      break;
    case SnapshotShape::Sphere:
      for (int circle = 0; circle < 3; ++circle)
        for (int i = 0; i < kRimPoints; ++i) {
          const double a = 2.0 * kPi * i / kRimPoints;
          const double c = std::cos(a), s = std::sin(a);
          local.push_back(circle == 0   ? Vector3d(h.x() * c, h.y() * s, 0)
                          : circle == 1 ? Vector3d(h.x() * c, 0, h.z() * s)
                                        : Vector3d(0, h.y() * c, h.z() * s));
        }
      break;
  }
  std::vector<Vector3d> world;
  world.reserve(local.size());
  for (const auto& p : local) world.push_back(body.position_m + body.orientation * p);
  return world;
}

/// Polylines drawn over a body's filled silhouette (indices into body_points; closed when the flag
/// is set).
std::vector<std::pair<std::vector<int>, bool>> body_edges(SnapshotShape shape) {
  std::vector<std::pair<std::vector<int>, bool>> edges;
  switch (shape) {
    case SnapshotShape::Box:
      for (int a = 0; a < 8; ++a)
        for (int bit : {1, 2, 4})
          if (!(a & bit)) edges.push_back({{a, a | bit}, false});
      break;
    case SnapshotShape::Cylinder:
      for (int rim = 0; rim < 2; ++rim) {
        std::vector<int> loop;
        for (int i = 0; i < kRimPoints; ++i) loop.push_back(rim * kRimPoints + i);
        edges.push_back({loop, true});
      }
      break;
    case SnapshotShape::Sphere: {
      std::vector<int> equator;
      for (int i = 0; i < kRimPoints; ++i) equator.push_back(i);
      edges.push_back({equator, true});
      break;
    }
  }
  return edges;
}

/// Convex hull of 2-D points (Andrew's monotone chain), counter-clockwise.
std::vector<Vector2d> convex_hull(std::vector<Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Vector2d& a, const Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) return points;
  auto cross = [](const Vector2d& o, const Vector2d& a, const Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

// ---- the look of a scene -----------------------------------------------------

constexpr double kNearestDepth_m = 0.05;  // points nearer the camera (or behind it) are not drawn
constexpr DrawColour kBackground{1.0, 1.0, 1.0, 1.0};
constexpr DrawColour kFloorLines{0.88, 0.88, 0.88, 1.0};
constexpr DrawColour kTableColour{0.87, 0.78, 0.62, 1.0};
constexpr DrawColour kPedestalColour{0.62, 0.63, 0.66, 1.0};
constexpr DrawColour kNotUprightLine{0.85, 0.05, 0.05, 1.0};
constexpr DrawColour kArmColour{0.96, 0.55, 0.10, 1.0};
constexpr DrawColour kJointColour{0.25, 0.25, 0.25, 1.0};
constexpr DrawColour kLabelBackground{1.0, 1.0, 1.0, 0.8};
constexpr DrawColour kCaptionColour{0.1, 0.1, 0.1, 1.0};
constexpr double kFloorSpacing_m = 0.25;
constexpr int kFloorHalfLines = 6;
constexpr double kArmWidth_px = 7.0;
constexpr double kFingerWidth_px = 3.0;
constexpr double kJointRadius_px = 3.5;
constexpr double kCaptionFont_px = 14.0;
constexpr double kCaptionX_px = 10.0, kCaptionBaseline_px = 22.0;
constexpr double kLabelGap_px = 6.0;   // between a label and the top of its object
constexpr double kLabelGrid_px = 4.0;  // the last resort's search grid
constexpr double kLeaderWidth_px = 0.8;

/// A pastel colour that depends only on the name (std::hash is not stable across
/// libraries, so a small FNV-1a is used).
DrawColour name_colour(const std::string& name) {
  std::uint32_t h = 2166136261u;
  for (unsigned char c : name) h = (h ^ c) * 16777619u;
  const double hue = (h % 360) / 60.0;
  const double x = 1.0 - std::fabs(std::fmod(hue, 2.0) - 1.0);
  const double r = hue < 1 || hue >= 5 ? 1 : hue < 2 || hue >= 4 ? x : 0;
  const double g = hue < 1 ? x : hue < 3 ? 1 : hue < 4 ? x : 0;
  const double b = hue < 2 ? 0 : hue < 3 ? x : hue < 5 ? 1 : x;
  return {0.45 + 0.45 * r, 0.45 + 0.45 * g, 0.45 + 0.45 * b, 1.0};
}

DrawColour scaled(const DrawColour& c, double factor) {
  return {c.r * factor, c.g * factor, c.b * factor, c.a};
}

DrawItem path_item(std::vector<Vector2d> points, bool closed, std::optional<DrawColour> fill,
                   std::optional<DrawColour> stroke, double width_px) {
  DrawItem item;
  item.kind = DrawItem::Kind::Path;
  item.points = std::move(points);
  item.closed = closed;
  item.fill = fill;
  item.stroke = stroke;
  item.width_px = width_px;
  return item;
}

DrawItem text_item(const std::string& text, const Vector2d& baseline, double font_px, bool bold,
                   const DrawColour& colour, double max_width_px) {
  DrawItem item;
  item.kind = DrawItem::Kind::Text;
  item.points = {baseline};
  item.text = text;
  item.font_px = font_px;
  item.bold = bold;
  item.fill = colour;
  item.max_width_px = max_width_px;
  return item;
}

std::vector<DrawItem> floor_group(const SnapshotScene& scene, const SnapshotCamera& camera) {
  std::vector<DrawItem> group;
  group.push_back(path_item(
      {{0, 0}, {camera.width_px, 0}, {camera.width_px, camera.height_px}, {0, camera.height_px}},
      true, kBackground, std::nullopt, 0.0));
  const Vector3d c = scene.table.position_m;
  const double half = kFloorSpacing_m * kFloorHalfLines;
  for (int i = -kFloorHalfLines; i <= kFloorHalfLines; ++i) {
    const double d = kFloorSpacing_m * i;
    for (int axis = 0; axis < 2; ++axis) {
      const Vector3d a =
          axis == 0 ? Vector3d(c.x() + d, c.y() - half, 0) : Vector3d(c.x() - half, c.y() + d, 0);
      const Vector3d b =
          axis == 0 ? Vector3d(c.x() + d, c.y() + half, 0) : Vector3d(c.x() + half, c.y() + d, 0);
      const Vector3d pa = camera.project(a), pb = camera.project(b);
      if (pa.z() < kNearestDepth_m || pb.z() < kNearestDepth_m) continue;
      group.push_back(
          path_item({pa.head<2>(), pb.head<2>()}, false, std::nullopt, kFloorLines, 1.0));
    }
  }
  return group;
}

/// The point a body's label names: the middle of its top, in the image.
struct LabelRequest {
  std::string text;
  Vector2d anchor_px;
  DrawColour colour;
};

/// A body's silhouette and outline edges; its label request appended to `labels` when given.
std::vector<DrawItem> body_group(const SnapshotBody& body, const SnapshotCamera& camera,
                                 DrawColour fill, std::vector<LabelRequest>* labels) {
  std::vector<DrawItem> group;
  const std::vector<Vector3d> world = body_points(body);
  std::vector<Vector2d> image;
  double top_z = body.position_m.z();
  for (const auto& p : world) {
    const Vector3d q = camera.project(p);
    if (q.z() < kNearestDepth_m) return group;  // behind the camera
    image.emplace_back(q.x(), q.y());
    top_z = std::max(top_z, p.z());
  }
  const DrawColour line = body.upright ? scaled(fill, 0.45) : kNotUprightLine;
  fill.a = 0.9;
  group.push_back(path_item(convex_hull(image), true, fill, line, body.upright ? 1.2 : 2.5));
  for (const auto& [indices, closed] : body_edges(body.shape)) {
    std::vector<Vector2d> points;
    for (int i : indices) points.push_back(image[static_cast<std::size_t>(i)]);
    group.push_back(path_item(std::move(points), closed, std::nullopt, line, 0.8));
  }
  if (labels != nullptr)
    labels->push_back(
        {body.name,
         camera.project(Vector3d(body.position_m.x(), body.position_m.y(), top_z)).head<2>(),
         scaled(line, 0.7)});
  return group;
}

/// The link number of "link_<n>", or -1.
int link_number(const std::string& name) {
  if (name.rfind("link_", 0) != 0 || name.size() == 5) return -1;
  for (std::size_t i = 5; i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return -1;
  return std::stoi(name.substr(5));
}

bool is_finger(const std::string& name) {
  return name.find("finger") != std::string::npos || name.find("pad") != std::string::npos;
}

/// The robot as line segments through its link origins, the fingers from the gripper.
std::vector<DrawItem> robot_group(const std::vector<SnapshotLink>& links,
                                  const SnapshotCamera& camera) {
  std::vector<DrawItem> group;
  std::vector<std::pair<int, Vector3d>> chain;
  std::vector<Vector3d> hand, fingers;
  std::optional<Vector3d> gripper;  // where the fingers are drawn from, when the robot has one
  for (const auto& link : links) {
    if (link.name == "gripper_base") gripper = link.position_m;
    const int n = link_number(link.name);
    if (n >= 0)
      chain.emplace_back(n, link.position_m);
    else if (is_finger(link.name))
      fingers.push_back(link.position_m);
    else
      hand.push_back(link.position_m);
  }
  std::stable_sort(chain.begin(), chain.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vector2d> path;
  auto add = [&](const Vector3d& p) {
    const Vector3d q = camera.project(p);
    if (q.z() >= kNearestDepth_m) path.emplace_back(q.x(), q.y());
  };
  for (const auto& [n, p] : chain) add(p);
  for (const auto& p : hand) add(p);
  if (path.empty()) return group;
  DrawItem arm = path_item(path, false, std::nullopt, kArmColour, kArmWidth_px);
  arm.round = true;
  group.push_back(arm);
  const Vector2d wrist = gripper ? camera.project(*gripper).head<2>() : path.back();
  for (const auto& p : fingers) {
    const Vector3d q = camera.project(p);
    if (q.z() < kNearestDepth_m) continue;
    DrawItem finger =
        path_item({wrist, q.head<2>()}, false, std::nullopt, kJointColour, kFingerWidth_px);
    finger.round = true;
    group.push_back(finger);
  }
  for (const auto& p : path) {
    DrawItem joint;
    joint.kind = DrawItem::Kind::Dot;
    joint.points = {p};
    joint.width_px = kJointRadius_px;
    joint.fill = kJointColour;
    group.push_back(joint);
  }
  return group;
}

/// Text extents with Cairo's toy sans-serif (the font the painters use).
struct TextMetrics {
  double width_px = 0.0;  // advance
  double ascent_px = 0.0;
  double descent_px = 0.0;
};

TextMetrics measure_text(const std::string& text, double font_px, bool bold) {
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1), &cairo_surface_destroy);
  ContextPtr cr(cairo_create(surface.get()), &cairo_destroy);
  cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr.get(), font_px);
  cairo_text_extents_t text_extents;
  cairo_text_extents(cr.get(), text.c_str(), &text_extents);
  cairo_font_extents_t font_extents;
  cairo_font_extents(cr.get(), &font_extents);
  return {std::max(text_extents.x_advance, text_extents.width), font_extents.ascent,
          font_extents.descent};
}

LabelBox caption_box(const std::string& caption) {
  if (caption.empty()) return {};
  const TextMetrics m = measure_text(caption, kCaptionFont_px, true);
  return {kCaptionX_px - kLabelPadding_px, kCaptionBaseline_px - m.ascent_px - kLabelPadding_px,
          m.width_px + 2 * kLabelPadding_px, m.ascent_px + m.descent_px + 2 * kLabelPadding_px};
}

/// Overlap area of two boxes (0 when disjoint).
double overlap_area(const LabelBox& a, const LabelBox& b) {
  const double w = std::min(a.x + a.width, b.x + b.width) - std::max(a.x, b.x);
  const double h = std::min(a.y + a.height, b.y + b.height) - std::max(a.y, b.y);
  return w > 0 && h > 0 ? w * h : 0.0;
}

/// Distance from a point to a box (0 inside).
double distance_to(const LabelBox& box, const Vector2d& p) {
  const double dx = std::max({box.x - p.x(), 0.0, p.x() - (box.x + box.width)});
  const double dy = std::max({box.y - p.y(), 0.0, p.y() - (box.y + box.height)});
  return std::hypot(dx, dy);
}

/// The point of a box's outline nearest `p`.
Vector2d nearest_on_box(const LabelBox& box, const Vector2d& p) {
  return {std::clamp(p.x(), box.x, box.x + box.width),
          std::clamp(p.y(), box.y, box.y + box.height)};
}

/// One group per label (a replay stores the labels that did not move once).
std::vector<std::vector<DrawItem>> label_groups(const std::vector<PlacedLabel>& placed,
                                                const std::vector<LabelRequest>& requests) {
  std::vector<std::vector<DrawItem>> groups;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    std::vector<DrawItem>& group = groups.emplace_back();
    const PlacedLabel& label = placed[i];
    if (label.leader)
      group.push_back(path_item({label.anchor_px, nearest_on_box(label.box, label.anchor_px)},
                                false, std::nullopt, requests[i].colour, kLeaderWidth_px));
    const LabelBox& b = label.box;
    group.push_back(path_item(
        {{b.x, b.y}, {b.x + b.width, b.y}, {b.x + b.width, b.y + b.height}, {b.x, b.y + b.height}},
        true, kLabelBackground, std::nullopt, 0.0));
    group.push_back(text_item(label.text, label.baseline_px, kLabelFont_px, false,
                              requests[i].colour, b.width - 2 * kLabelPadding_px));
  }
  return groups;
}

std::vector<PlacedLabel> place_labels(const std::vector<LabelRequest>& requests,
                                      const SnapshotCamera& camera, const std::string& caption) {
  std::vector<Vector2d> anchors, sizes;
  std::vector<TextMetrics> metrics;
  for (const auto& r : requests) {
    metrics.push_back(measure_text(r.text, kLabelFont_px, false));
    anchors.push_back(r.anchor_px);
    sizes.emplace_back(metrics.back().width_px + 2 * kLabelPadding_px,
                       metrics.back().ascent_px + metrics.back().descent_px + 2 * kLabelPadding_px);
  }
  std::vector<LabelBox> obstacles;
  if (!caption.empty()) obstacles.push_back(caption_box(caption));
  const std::vector<LabelBox> boxes =
      layout_label_boxes(anchors, sizes, camera.width_px, camera.height_px, obstacles);
  std::vector<PlacedLabel> placed;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    PlacedLabel label;
    label.text = requests[i].text;
    label.box = boxes[i];
    label.anchor_px = anchors[i];
    label.baseline_px = {boxes[i].x + kLabelPadding_px,
                         boxes[i].y + kLabelPadding_px + metrics[i].ascent_px};
    label.leader = distance_to(boxes[i], anchors[i]) > kLabelGap_px + 1.0;
    placed.push_back(label);
  }
  return placed;
}

/// Everything of a scene up to its labels: the groups, and the label requests in drawing order.
std::vector<std::vector<DrawItem>> body_groups(const SnapshotScene& scene,
                                               const SnapshotCamera& camera,
                                               std::vector<LabelRequest>& labels) {
  std::vector<std::vector<DrawItem>> groups;
  groups.push_back(floor_group(scene, camera));
  // The table and the pedestal, the farther first.
  std::vector<std::pair<const SnapshotBody*, DrawColour>> fixtures = {{&scene.table, kTableColour}};
  const std::optional<SnapshotBody> pedestal = robot_pedestal(scene);
  if (pedestal) fixtures.emplace_back(&*pedestal, kPedestalColour);
  std::stable_sort(fixtures.begin(), fixtures.end(), [&](const auto& a, const auto& b) {
    return camera.project(a.first->position_m).z() > camera.project(b.first->position_m).z();
  });
  std::vector<DrawItem> fixed_bodies;
  for (const auto& [body, colour] : fixtures) {
    std::vector<DrawItem> items = body_group(*body, camera, colour, nullptr);
    fixed_bodies.insert(fixed_bodies.end(), items.begin(), items.end());
  }
  groups.push_back(std::move(fixed_bodies));
  std::vector<const SnapshotBody*> order;
  for (const auto& o : scene.objects) order.push_back(&o);
  std::stable_sort(order.begin(), order.end(), [&](const SnapshotBody* a, const SnapshotBody* b) {
    return camera.project(a->position_m).z() > camera.project(b->position_m).z();  // far first
  });
  for (const SnapshotBody* o : order)
    groups.push_back(body_group(*o, camera, name_colour(o->name), &labels));
  groups.push_back(robot_group(scene.robot_links, camera));
  return groups;
}

void set_source(cairo_t* cr, const DrawColour& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

SurfacePtr render_surface(const SnapshotScene& scene, const SnapshotCamera& camera,
                          const std::string& caption) {
  if (camera.width_px <= 0 || camera.height_px <= 0 || camera.width_px > 8192 ||
      camera.height_px > 8192)
    throw foon::InputError("snapshot size " + std::to_string(camera.width_px) + "x" +
                           std::to_string(camera.height_px) + " is out of range (1..8192)");
  SurfacePtr surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, camera.width_px, camera.height_px),
      &cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw foon::Error(std::string("cairo: cannot create an image: ") +
                      cairo_status_to_string(cairo_surface_status(surface.get())));
  ContextPtr cr(cairo_create(surface.get()), &cairo_destroy);
  paint_drawing(cr.get(), draw_scene(scene, camera, caption));
  if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
    throw foon::Error(std::string("cairo: drawing failed: ") +
                      cairo_status_to_string(cairo_status(cr.get())));
  cairo_surface_flush(surface.get());
  return surface;
}

std::string css_colour(const DrawColour& c) {
  auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  char buffer[16];
  if (byte(c.a) == 255)
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  else
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b),
                  byte(c.a));
  return buffer;
}

json colour_json(const std::optional<DrawColour>& c) {
  return c ? json(css_colour(*c)) : json(nullptr);
}

double tenth(double v) { return std::round(v * 10.0) / 10.0; }

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::vector<unsigned char>*>(closure);
  out->insert(out->end(), data, data + length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

SnapshotScene parse_snapshot_scene(const json& scene, const std::string& source) {
  if (!scene.is_object()) throw foon::InputError(source + ": expected a JSON object (a scene)");
  SnapshotScene out;
  if (scene.contains("t_s")) {
    if (!scene["t_s"].is_number()) scene_error(source, "t_s", "expected a number");
    out.t_s = scene["t_s"].get<double>();
  }
  out.table = parse_body(field(scene, "table", source, ""), source, "table", true);
  const json& objects = field(scene, "objects", source, "");
  if (!objects.is_array()) scene_error(source, "objects", "expected an array");
  for (std::size_t i = 0; i < objects.size(); ++i)
    out.objects.push_back(
        parse_body(objects[i], source, "objects[" + std::to_string(i) + "]", false));
  const json& robot = field(scene, "robot", source, "");
  const json& links = field(robot, "links", source, "robot");
  if (!links.is_array()) scene_error(source, "robot.links", "expected an array");
  for (std::size_t i = 0; i < links.size(); ++i) {
    const std::string where = "robot.links[" + std::to_string(i) + "]";
    const json& name = field(links[i], "name", source, where);
    if (!name.is_string()) scene_error(source, where + ".name", "expected a string");
    out.robot_links.push_back(
        {name.get<std::string>(), vec3(links[i], "position_m", source, where)});
  }
  return out;
}

Eigen::Vector3d SnapshotCamera::project(const Vector3d& world_m) const {
  const Vector3d forward = (target_m - eye_m).normalized();
  Vector3d right = forward.cross(Vector3d::UnitZ());
  if (right.norm() < 1e-9) right = Vector3d::UnitX();
  right.normalize();
  const Vector3d up = right.cross(forward);
  const Vector3d d = world_m - eye_m;
  const double depth = d.dot(forward);
  const double safe = std::max(depth, 1e-6);
  return Vector3d(width_px / 2.0 + focal_px * d.dot(right) / safe,
                  height_px / 2.0 - focal_px * d.dot(up) / safe, depth);
}

SnapshotCamera snapshot_camera(const SnapshotBody& table, int width_px, int height_px) {
  // Yaw of the table only: the view stays level however the table is posed.
  const Vector3d x_axis = table.orientation * Vector3d::UnitX();
  const double yaw = std::atan2(x_axis.y(), x_axis.x());
  const Eigen::AngleAxisd turn(yaw, Vector3d::UnitZ());
  SnapshotCamera camera;
  camera.width_px = width_px;
  camera.height_px = height_px;
  // Aim between the robot's base (behind the table's near edge) and the table's
  // middle, a little above the top; look from beyond the far edge, to one side and above.
  camera.target_m = table.position_m + turn * Vector3d(-0.22, 0.0, 0.25);
  camera.eye_m = camera.target_m + turn * Vector3d(1.75, -1.05, 1.25);
  camera.focal_px = 1.15 * width_px;
  return camera;
}

bool LabelBox::overlaps(const LabelBox& other) const { return overlap_area(*this, other) > 0.0; }

std::vector<LabelBox> layout_label_boxes(const std::vector<Vector2d>& anchors,
                                         const std::vector<Vector2d>& sizes, int width_px,
                                         int height_px, const std::vector<LabelBox>& obstacles) {
  if (anchors.size() != sizes.size())
    throw foon::Error("layout_label_boxes: one size per anchor is needed");
  std::vector<LabelBox> taken = obstacles, placed;
  const auto clamped = [&](double x, double y, const Vector2d& size) {
    LabelBox box{x, y, size.x(), size.y()};
    box.x = std::max(0.0, std::min(box.x, width_px - box.width));
    box.y = std::max(0.0, std::min(box.y, height_px - box.height));
    return box;
  };
  const auto overlap = [&](const LabelBox& box) {
    double total = 0.0;
    for (const auto& t : taken) total += overlap_area(box, t);
    return total;
  };
  constexpr double kRings_px[] = {16, 28, 42, 58, 76, 100, 130};
  for (std::size_t i = 0; i < anchors.size(); ++i) {
    const Vector2d a = anchors[i], size = sizes[i];
    const double w = size.x(), h = size.y();
    std::vector<LabelBox> candidates = {
        clamped(a.x() - w / 2, a.y() - kLabelGap_px - h, size),  // above
        clamped(a.x() - w / 2, a.y() + kLabelGap_px, size),      // below
        clamped(a.x() + kLabelGap_px, a.y() - h / 2, size),      // right
        clamped(a.x() - kLabelGap_px - w, a.y() - h / 2, size),  // left
    };
    for (double r : kRings_px)
      for (int k = 0; k < 8; ++k) {
        const double angle = -kPi / 2 + k * kPi / 4;  // up first, then clockwise
        const Vector2d c(a.x() + r * std::cos(angle), a.y() + r * std::sin(angle));
        candidates.push_back(clamped(c.x() - w / 2, c.y() - h / 2, size));
      }
    std::optional<LabelBox> chosen;
    for (const auto& c : candidates)
      if (overlap(c) == 0.0) {
        chosen = c;
        break;
      }
    if (!chosen) {  // the free spot of a grid nearest the anchor
      double best = std::numeric_limits<double>::infinity();
      for (double y = 0; y + h <= height_px; y += kLabelGrid_px)
        for (double x = 0; x + w <= width_px; x += kLabelGrid_px) {
          const LabelBox c{x, y, w, h};
          const double d = distance_to(c, a);
          if (d < best && overlap(c) == 0.0) best = d, chosen = c;
        }
    }
    if (!chosen) {  // nowhere free: the candidate of least overlap
      chosen = candidates.front();
      for (const auto& c : candidates)
        if (overlap(c) < overlap(*chosen)) chosen = c;
    }
    taken.push_back(*chosen);
    placed.push_back(*chosen);
  }
  return placed;
}

std::optional<SnapshotBody> robot_pedestal(const SnapshotScene& scene) {
  for (const auto& link : scene.robot_links) {
    if (link.name != "link_0") continue;
    const double height = link.position_m.z();
    if (height <= 0.01) return std::nullopt;
    SnapshotBody pedestal;
    pedestal.name = "pedestal";
    pedestal.shape = SnapshotShape::Cylinder;
    pedestal.size_m = Vector3d(kPedestalDiameter_m, kPedestalDiameter_m, height);
    pedestal.position_m = Vector3d(link.position_m.x(), link.position_m.y(), height / 2.0);
    return pedestal;
  }
  return std::nullopt;
}

std::vector<PlacedLabel> scene_labels(const SnapshotScene& scene, const SnapshotCamera& camera,
                                      const std::string& caption) {
  std::vector<LabelRequest> requests;
  body_groups(scene, camera, requests);
  return place_labels(requests, camera, caption);
}

SceneDrawing draw_scene(const SnapshotScene& scene, const SnapshotCamera& camera,
                        const std::string& caption) {
  SceneDrawing drawing;
  drawing.width_px = camera.width_px;
  drawing.height_px = camera.height_px;
  std::vector<LabelRequest> requests;
  drawing.groups = body_groups(scene, camera, requests);
  for (auto& group : label_groups(place_labels(requests, camera, caption), requests))
    drawing.groups.push_back(std::move(group));
  std::vector<DrawItem> caption_group;
  if (!caption.empty())
    caption_group.push_back(text_item(caption, {kCaptionX_px, kCaptionBaseline_px}, kCaptionFont_px,
                                      true, kCaptionColour, 0.0));
  drawing.groups.push_back(std::move(caption_group));
  return drawing;
}

json group_to_json(const std::vector<DrawItem>& group) {
  json out = json::array();
  for (const DrawItem& item : group) {
    switch (item.kind) {
      case DrawItem::Kind::Path: {
        json points = json::array();
        for (const auto& p : item.points)
          points.push_back(tenth(p.x())), points.push_back(tenth(p.y()));
        out.push_back({"p", points, item.closed ? 1 : 0, item.round ? 1 : 0, colour_json(item.fill),
                       colour_json(item.stroke), tenth(item.width_px)});
        break;
      }
      case DrawItem::Kind::Dot:
        out.push_back({"d", tenth(item.points[0].x()), tenth(item.points[0].y()),
                       tenth(item.width_px), colour_json(item.fill)});
        break;
      case DrawItem::Kind::Text:
        out.push_back({"t", tenth(item.points[0].x()), tenth(item.points[0].y()), item.text,
                       tenth(item.font_px), item.bold ? 1 : 0, colour_json(item.fill),
                       tenth(item.max_width_px)});
        break;
    }
  }
  return out;
}

void paint_drawing(cairo_t* cr, const SceneDrawing& drawing) {
  for (const auto& group : drawing.groups)
    for (const DrawItem& item : group) {
      if (item.points.empty()) continue;
      switch (item.kind) {
        case DrawItem::Kind::Path:
          cairo_move_to(cr, item.points[0].x(), item.points[0].y());
          for (std::size_t i = 1; i < item.points.size(); ++i)
            cairo_line_to(cr, item.points[i].x(), item.points[i].y());
          if (item.closed) cairo_close_path(cr);
          if (item.fill) {
            set_source(cr, *item.fill);
            cairo_fill_preserve(cr);
          }
          if (item.stroke) {
            set_source(cr, *item.stroke);
            cairo_set_line_width(cr, item.width_px);
            cairo_set_line_cap(cr, item.round ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
            cairo_set_line_join(cr, item.round ? CAIRO_LINE_JOIN_ROUND : CAIRO_LINE_JOIN_MITER);
            cairo_stroke_preserve(cr);
          }
          cairo_new_path(cr);
          break;
        case DrawItem::Kind::Dot:
          if (!item.fill) break;
          set_source(cr, *item.fill);
          cairo_new_sub_path(cr);
          cairo_arc(cr, item.points[0].x(), item.points[0].y(), item.width_px, 0, 2 * kPi);
          cairo_fill(cr);
          break;
        case DrawItem::Kind::Text:
          if (!item.fill) break;
          cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                                 item.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
          cairo_set_font_size(cr, item.font_px);
          set_source(cr, *item.fill);
          cairo_move_to(cr, item.points[0].x(), item.points[0].y());
          cairo_show_text(cr, item.text.c_str());
          cairo_new_path(cr);
          break;
      }
    }
}

SnapshotScene posed_scene(const SnapshotScene& shapes, const PoseTrack& track, std::size_t frame) {
  SnapshotScene scene = shapes;
  scene.t_s = track.times_s.at(frame);
  for (auto& object : scene.objects) {
    const auto column = track.body_index(object.name);
    if (!column) continue;
    const BodyPose& pose = track.frames[frame][*column];
    object.position_m = pose.position_m;
    object.orientation = pose.orientation;
    object.upright = (pose.orientation * Vector3d::UnitZ()).z() >= kUprightMinAxisZ;
  }
  scene.robot_links.clear();
  for (std::size_t b = 0; b < track.bodies.size(); ++b) {
    const bool is_object =
        std::any_of(shapes.objects.begin(), shapes.objects.end(),
                    [&](const SnapshotBody& o) { return o.name == track.bodies[b]; });
    if (!is_object)
      scene.robot_links.push_back({track.bodies[b], track.frames[frame][b].position_m});
  }
  return scene;
}

std::vector<unsigned char> render_snapshot_png(const SnapshotScene& scene,
                                               const SnapshotCamera& camera,
                                               const std::string& caption) {
  const SurfacePtr surface = render_surface(scene, camera, caption);
  std::vector<unsigned char> png;
  const cairo_status_t status =
      cairo_surface_write_to_png_stream(surface.get(), &append_bytes, &png);
  if (status != CAIRO_STATUS_SUCCESS)
    throw foon::Error(std::string("cairo: cannot encode PNG: ") + cairo_status_to_string(status));
  return png;
}

std::vector<unsigned char> render_snapshot_png(const json& scene, const std::string& source,
                                               const std::string& caption, int width_px,
                                               int height_px) {
  const SnapshotScene parsed = parse_snapshot_scene(scene, source);
  return render_snapshot_png(parsed, snapshot_camera(parsed.table, width_px, height_px), caption);
}

void write_snapshot_png(const json& scene, const std::string& source,
                        const std::filesystem::path& png, const std::string& caption, int width_px,
                        int height_px) {
  const std::vector<unsigned char> bytes =
      render_snapshot_png(scene, source, caption, width_px, height_px);
  foon::pddl::write_text_file_atomically(png, std::string(bytes.begin(), bytes.end()));
}

void render_snapshot_bgra(const SnapshotScene& scene, const SnapshotCamera& camera,
                          const std::string& caption, std::vector<unsigned char>& frame) {
  const SurfacePtr surface = render_surface(scene, camera, caption);
  const int stride = cairo_image_surface_get_stride(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const std::size_t row = static_cast<std::size_t>(camera.width_px) * 4;
  frame.resize(row * static_cast<std::size_t>(camera.height_px));
  // ARGB32 is a native-endian 32-bit word: B, G, R, A in memory on little-endian machines.
  for (int y = 0; y < camera.height_px; ++y) {
    const unsigned char* src = data + static_cast<std::ptrdiff_t>(y) * stride;
    unsigned char* dst = frame.data() + static_cast<std::size_t>(y) * row;
    for (int x = 0; x < camera.width_px; ++x) {
      std::uint32_t word;
      std::memcpy(&word, src + 4 * x, 4);
      dst[4 * x + 0] = static_cast<unsigned char>(word & 0xFF);
      dst[4 * x + 1] = static_cast<unsigned char>((word >> 8) & 0xFF);
      dst[4 * x + 2] = static_cast<unsigned char>((word >> 16) & 0xFF);
      dst[4 * x + 3] = static_cast<unsigned char>((word >> 24) & 0xFF);
    }
  }
}

}  // namespace foon_exec
