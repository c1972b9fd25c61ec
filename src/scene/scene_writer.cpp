// Scene -> YAML text in the scene file format (foon/scene/scene_writer.hpp).
#include "foon/scene/scene_writer.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include "foon/error.hpp"

namespace foon::sim {
namespace {

/// The shortest decimal text that reads back to the same double.
std::string num(double v) {
  if (v == 0.0) return "0.0";
  for (int digits = 1; digits <= std::numeric_limits<double>::max_digits10; ++digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) {
      std::string s = buf;
      // A YAML number either way, but "1" reads as an integer-looking scalar; keep a point.
      if (s.find_first_of(".eE") == std::string::npos) s += ".0";
      return s;
    }
  }
  return std::to_string(v);
}

/// A double-quoted YAML string.
std::string str(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + str(items[i]);
  return out + "]";
}

void write_object(std::ostream& out, const SceneObject& o) {
  out << "  - name: " << str(o.name) << "\n";
  out << "    type: " << str(o.type) << "\n";
  if (o.foon_name) out << "    foon_name: " << str(*o.foon_name) << "\n";
  out << "    category: " << to_string(o.category) << "\n";
  if (o.shape.kind == Shape::Kind::Box) {
    const Eigen::Vector3d& s = o.shape.box_size_m;
    out << "    shape: box\n    size: [" << num(s.x()) << ", " << num(s.y()) << ", " << num(s.z())
        << "]\n";
  } else {
    out << "    shape: cylinder\n";
    if (o.shape.axis == Shape::Axis::X) out << "    axis: x\n";
    out << "    radius: " << num(o.shape.radius_m) << "\n";
    out << "    length: " << num(o.shape.length_m) << "\n";
  }
  out << "    mass: " << num(o.mass_kg) << "\n";
  out << "    friction: " << num(o.friction) << "\n";
  if (o.container) {
    const ContainerSpec& c = *o.container;
    out << "    container: {wall: " << num(c.wall_thickness_m)
        << ", bottom: " << num(c.bottom_thickness_m) << ", opening: ";
    if (o.shape.kind == Shape::Kind::Cylinder)
      out << num(c.opening_m.x());
    else
      out << "[" << num(c.opening_m.x()) << ", " << num(c.opening_m.y()) << "]";
    out << "}\n";
    if (!o.contents.empty()) out << "    contents: " << list(o.contents) << "\n";
  }
  if (!o.cell.empty())
    out << "    cell: " << str(o.cell) << "\n";
  else
    out << "    on: " << str(o.on_object) << "\n";
  if (o.yaw_rad != 0.0) out << "    yaw: " << num(o.yaw_rad) << "\n";
  if (o.posture == Posture::Tipped) out << "    posture: tipped\n";
  if (o.role) out << "    role: " << to_string(*o.role) << "\n";
}

void write_randomization(std::ostream& out, const Randomization& r) {
  out << "randomization:\n";
  out << "  shuffle: " << (r.shuffle ? "true" : "false") << "\n";
  out << "  yaw: [" << num(r.yaw_min_rad) << ", " << num(r.yaw_max_rad) << "]\n";
  if (!r.tip_objects.empty() || r.tip_probability != 0.0)
    out << "  tip: {objects: " << list(r.tip_objects) << ", probability: " << num(r.tip_probability)
        << "}\n";
  if (!r.obstacles.empty()) out << "  obstacles: " << list(r.obstacles) << "\n";
  if (!r.stack_targets.empty() || r.stack_probability != 0.0)
    out << "  stack: {targets: " << list(r.stack_targets)
        << ", probability: " << num(r.stack_probability) << "}\n";
  if (r.between_probability != 0.0)
    out << "  between: {probability: " << num(r.between_probability) << "}\n";
  if (r.mirror_probability != 0.0)
    out << "  mirror: {probability: " << num(r.mirror_probability) << "}\n";
  if (!r.base_offset_max_m.isZero())
    out << "  base_offset: [" << num(r.base_offset_max_m.x()) << ", "
        << num(r.base_offset_max_m.y()) << "]\n";
  if (r.base_yaw_min_rad != 0.0 || r.base_yaw_max_rad != 0.0)
    out << "  base_yaw: [" << num(r.base_yaw_min_rad) << ", " << num(r.base_yaw_max_rad) << "]\n";
  const Randomization::ExtraObstacles& e = r.extra_obstacles;
  if (e.count_max != 0)
    out << "  extra_obstacles: {count: [" << e.count_min << ", " << e.count_max
        << "], category: " << to_string(e.category) << ", size: [" << num(e.size_m.x()) << ", "
        << num(e.size_m.y()) << ", " << num(e.size_m.z()) << "], mass: " << num(e.mass_kg)
        << ", friction: " << num(e.friction) << "}\n";
}

bool has_randomization(const Randomization& r) {
  return r.shuffle || r.yaw_min_rad != 0.0 || r.yaw_max_rad != 0.0 || !r.tip_objects.empty() ||
         r.tip_probability != 0.0 || !r.obstacles.empty() || !r.stack_targets.empty() ||
         r.stack_probability != 0.0 || r.between_probability != 0.0 ||
         r.mirror_probability != 0.0 || !r.base_offset_max_m.isZero() ||
         r.base_yaw_min_rad != 0.0 || r.base_yaw_max_rad != 0.0 || r.extra_obstacles.count_max != 0;
}

}  // namespace

std::string write_scene_string(const Scene& scene, const SceneWriteOptions& options) {
  std::ostringstream out;
  if (!options.header_comment.empty()) {
    std::istringstream lines(options.header_comment);
    for (std::string line; std::getline(lines, line);)
      out << (line.empty() ? "#" : "# " + line) << "\n";
  }
  out << "scene: " << str(scene.name) << "\n";
  const Table& t = scene.table;
  out << "table:\n";
  out << "  size: [" << num(t.size_m.x()) << ", " << num(t.size_m.y()) << "]\n";
  out << "  height: " << num(t.height_m) << "\n";
  out << "  thickness: " << num(t.thickness_m) << "\n";
  out << "  pose: {x: " << num(t.x_m) << ", y: " << num(t.y_m) << ", yaw: " << num(t.yaw_rad)
      << "}\n";
  out << "  grid:\n";
  out << "    margin: " << num(t.grid.margin_m) << "\n";
  out << "    gap: " << num(t.grid.gap_m) << "\n";
  out << "    cell_sizes:\n";
  for (const auto& [category, size] : t.grid.cell_size_m)
    out << "      " << to_string(category) << ": [" << num(size.x()) << ", " << num(size.y())
        << "]\n";
  out << "    rows:\n";
  for (const GridSpec::Row& row : t.grid.rows) {
    out << "      - {depth: " << num(row.depth_m) << ", cells: [";
    for (std::size_t i = 0; i < row.cells.size(); ++i)
      out << (i ? ", " : "") << to_string(row.cells[i]);
    out << "]}\n";
  }
  const RobotMount& r = scene.robot;
  out << "robot:\n";
  if (!options.robot_package.empty())
    out << "  package: " << str(options.robot_package) << "\n";
  else
    out << "  urdf: " << str(r.urdf) << "\n";
  out << "  base: {x: " << num(r.x_m) << ", y: " << num(r.y_m) << ", z: " << num(r.z_m)
      << ", yaw: " << num(r.yaw_rad) << "}\n";
  out << "  reach: " << num(r.reach_m) << "\n";
  if (r.min_reach_m != 0.0) out << "  min_reach: " << num(r.min_reach_m) << "\n";
  out << "objects:" << (scene.objects.empty() ? " []" : "") << "\n";
  for (const SceneObject& o : scene.objects) write_object(out, o);
  if (has_randomization(scene.randomization)) write_randomization(out, scene.randomization);
  return out.str();
}

void write_scene_file(const Scene& scene, const std::string& path,
                      const SceneWriteOptions& options) {
  namespace fs = std::filesystem;
  const std::string text = write_scene_string(scene, options);
  const fs::path target(path);
  const fs::path temp = target.parent_path() / ("." + target.filename().string() + ".tmp");
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError("cannot write scene file '" + temp.string() + "'");
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(temp, ec);
      throw IoError("cannot write scene file '" + temp.string() + "'");
    }
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw IoError("cannot rename '" + temp.string() + "' to '" + path + "': " + ec.message());
  }
}

}  // namespace foon::sim
