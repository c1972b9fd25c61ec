// Cairo snapshots of a table-top scene: see scene_snapshot.hpp.
#include "scene_snapshot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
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

struct Rgb {
  double r, g, b;
};

/// A pastel colour that depends only on the name (std::hash is not stable across
/// libraries, so a small FNV-1a is used).
Rgb name_colour(const std::string& name) {
  std::uint32_t h = 2166136261u;
  for (unsigned char c : name) h = (h ^ c) * 16777619u;
  const double hue = (h % 360) / 60.0;
  const double x = 1.0 - std::fabs(std::fmod(hue, 2.0) - 1.0);
  Rgb base = hue < 1   ? Rgb{1, x, 0}
             : hue < 2 ? Rgb{x, 1, 0}
             : hue < 3 ? Rgb{0, 1, x}
             : hue < 4 ? Rgb{0, x, 1}
             : hue < 5 ? Rgb{x, 0, 1}
                       : Rgb{1, 0, x};
  return {0.45 + 0.45 * base.r, 0.45 + 0.45 * base.g, 0.45 + 0.45 * base.b};
}

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void draw_polyline(cairo_t* cr, const std::vector<Vector2d>& points, bool closed) {
  if (points.empty()) return;
  cairo_move_to(cr, points[0].x(), points[0].y());
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x(), points[i].y());
  if (closed) cairo_close_path(cr);
}

void draw_floor(cairo_t* cr, const SnapshotScene& scene, const SnapshotCamera& camera) {
  cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
  cairo_set_line_width(cr, 1.0);
  const Vector3d c = scene.table.position_m;
  for (int i = -6; i <= 6; ++i) {
    const double d = 0.25 * i;
    for (int axis = 0; axis < 2; ++axis) {
      Vector3d a =
          axis == 0 ? Vector3d(c.x() + d, c.y() - 1.5, 0) : Vector3d(c.x() - 1.5, c.y() + d, 0);
      Vector3d b =
          axis == 0 ? Vector3d(c.x() + d, c.y() + 1.5, 0) : Vector3d(c.x() + 1.5, c.y() + d, 0);
      const Vector3d pa = camera.project(a), pb = camera.project(b);
      if (pa.z() < 0.05 || pb.z() < 0.05) continue;
      cairo_move_to(cr, pa.x(), pa.y());
      cairo_line_to(cr, pb.x(), pb.y());
    }
  }
  cairo_stroke(cr);
}

/// A body's name, drawn after every body and the robot so that none hides it.
struct Label {
  std::string text;
  Vector3d anchor;  ///< image position (x, y) of the top of the body
  Rgb colour;
};

void draw_label(cairo_t* cr, const Label& label) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11.0);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, label.text.c_str(), &extents);
  const double x = label.anchor.x() - extents.width / 2.0, y = label.anchor.y() - 6.0;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.75);
  cairo_rectangle(cr, x - 2, y - extents.height - 2, extents.width + 4, extents.height + 5);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, label.colour.r, label.colour.g, label.colour.b);
  cairo_move_to(cr, x - extents.x_bearing, y);
  cairo_show_text(cr, label.text.c_str());
}

/// Draws a body; appends its name to `labels` when given.
void draw_body(cairo_t* cr, const SnapshotBody& body, const SnapshotCamera& camera, Rgb fill,
               std::vector<Label>* labels) {
  const std::vector<Vector3d> world = body_points(body);
  std::vector<Vector2d> image;
  double top_z = body.position_m.z();
  for (const auto& p : world) {
    const Vector3d q = camera.project(p);
    if (q.z() < 0.05) return;  // behind the camera
    image.emplace_back(q.x(), q.y());
    top_z = std::max(top_z, p.z());
  }
  const Rgb line =
      body.upright ? Rgb{fill.r * 0.45, fill.g * 0.45, fill.b * 0.45} : Rgb{0.85, 0.05, 0.05};
  draw_polyline(cr, convex_hull(image), true);
  cairo_set_source_rgba(cr, fill.r, fill.g, fill.b, 0.9);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, line.r, line.g, line.b);
  cairo_set_line_width(cr, body.upright ? 1.2 : 2.5);
  cairo_stroke(cr);
  cairo_set_line_width(cr, 0.8);
  for (const auto& [indices, closed] : body_edges(body.shape)) {
    std::vector<Vector2d> points;
    for (int i : indices) points.push_back(image[static_cast<std::size_t>(i)]);
    draw_polyline(cr, points, closed);
    cairo_stroke(cr);
  }
  if (labels != nullptr)
    labels->push_back({body.name,
                       camera.project(Vector3d(body.position_m.x(), body.position_m.y(), top_z)),
                       Rgb{line.r * 0.7, line.g * 0.7, line.b * 0.7}});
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

void draw_robot(cairo_t* cr, const std::vector<SnapshotLink>& links, const SnapshotCamera& camera) {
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
    if (q.z() >= 0.05) path.emplace_back(q.x(), q.y());
  };
  for (const auto& [n, p] : chain) add(p);
  for (const auto& p : hand) add(p);
  if (path.empty()) return;
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_source_rgb(cr, 0.96, 0.55, 0.10);
  cairo_set_line_width(cr, 7.0);
  draw_polyline(cr, path, false);
  cairo_stroke(cr);
  const Vector3d gripper_image =
      gripper ? camera.project(*gripper) : Vector3d(path.back().x(), path.back().y(), 1.0);
  const Vector2d wrist(gripper_image.x(), gripper_image.y());
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  cairo_set_line_width(cr, 3.0);
  for (const auto& p : fingers) {
    const Vector3d q = camera.project(p);
    if (q.z() < 0.05) continue;
    cairo_move_to(cr, wrist.x(), wrist.y());
    cairo_line_to(cr, q.x(), q.y());
    cairo_stroke(cr);
  }
  for (const auto& p : path) {
    cairo_arc(cr, p.x(), p.y(), 3.5, 0, 2 * kPi);
    cairo_fill(cr);
  }
}

void draw_scene(cairo_t* cr, const SnapshotScene& scene, const SnapshotCamera& camera,
                const std::string& caption) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  draw_floor(cr, scene, camera);
  draw_body(cr, scene.table, camera, Rgb{0.87, 0.78, 0.62}, nullptr);
  std::vector<const SnapshotBody*> order;
  for (const auto& o : scene.objects) order.push_back(&o);
  std::stable_sort(order.begin(), order.end(), [&](const SnapshotBody* a, const SnapshotBody* b) {
    return camera.project(a->position_m).z() > camera.project(b->position_m).z();  // far first
  });
  std::vector<Label> labels;
  for (const SnapshotBody* o : order) draw_body(cr, *o, camera, name_colour(o->name), &labels);
  draw_robot(cr, scene.robot_links, camera);
  for (const Label& label : labels) draw_label(cr, label);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 14.0);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_move_to(cr, 10, 22);
  cairo_show_text(cr, caption.c_str());
}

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
  draw_scene(cr.get(), scene, camera, caption);
  if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
    throw foon::Error(std::string("cairo: drawing failed: ") +
                      cairo_status_to_string(cairo_status(cr.get())));
  cairo_surface_flush(surface.get());
  return surface;
}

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

json SnapshotCamera::to_json() const {
  return json{{"eye_m", {eye_m.x(), eye_m.y(), eye_m.z()}},
              {"target_m", {target_m.x(), target_m.y(), target_m.z()}},
              {"focal_px", focal_px},
              {"width_px", width_px},
              {"height_px", height_px}};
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
