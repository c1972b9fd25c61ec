// Scene files: YAML (yaml-cpp) to foon::sim::Scene, every problem collected
// with its line and column before one SceneError is thrown.
//
// Two passes: the structure (keys, types, signs) is read with the position of
// each value; then scene_problems() checks the meaning (names, cells,
// categories, fits, reach, cycles) with the line of the part concerned. A part
// (object, table, grid row, robot, randomization block) with a structural
// problem is left out of the second pass's report, so one mistake is not
// reported twice.
#include "foon/scene/scene_loader.hpp"

#include "foon/motion/robot_description.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

#include "foon/error.hpp"
#include "foon/printable.hpp"

// Where `robot: {package: NAME}` is looked for by default, baked in at
// configure time (CMakeLists.txt defines them for this file only).
#ifndef FOON_INSTALL_DATA_ROOT
#define FOON_INSTALL_DATA_ROOT ""
#endif
#ifndef FOON_SOURCE_DATA_ROOT
#define FOON_SOURCE_DATA_ROOT ""
#endif

namespace foon::sim {

std::vector<std::string> default_data_folders() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("FOON_DATA_ROOT"); env && *env) out.emplace_back(env);
  for (const char* baked : {FOON_INSTALL_DATA_ROOT, FOON_SOURCE_DATA_ROOT})
    if (*baked) out.emplace_back(baked);
  return out;
}

namespace {

/// What a node is, for messages: a scalar quoted (through foon::printable) and
/// cut after 40 bytes (a binary file is one long scalar).
std::string quoted_scalar(const YAML::Node& n) {
  constexpr std::size_t kShownBytes = 40;
  if (n.IsScalar()) return "'" + printable(n.Scalar(), kShownBytes) + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

/// A mapping's entries by key, with its node for positions.
struct Map {
  YAML::Node node;
  std::map<std::string, YAML::Node> values;
  std::map<std::string, YAML::Node> keys;
  bool ok = false;
  bool has(const std::string& k) const { return values.count(k) != 0; }
  const YAML::Node& at(const std::string& k) const { return values.at(k); }
};

/// "table.height", "object 'cup' length".
std::string field(const std::string& what, const std::string& key) {
  return what + (!what.empty() && what.back() == '\'' ? " " : ".") + key;
}

class Reader {
 public:
  std::vector<SceneProblem> problems;
  /// Source lines of parts with a structural problem.
  std::set<std::size_t> broken_lines;
  /// The line of the part being read (an object, the table, ...).
  std::size_t part_line = 0;
  /// robot.package when given (resolved after reading), and its node for positions.
  std::string robot_package;
  /// `robot: NAME` alone: mounted by default_robot_mount once the grid is known.
  bool robot_mounted_by_default = false;
  YAML::Node robot_package_node;

  static std::size_t line_of(const YAML::Node& n) {
    return static_cast<std::size_t>(n.Mark().line) + 1;
  }

  void problem(const YAML::Node& at, const std::string& message) {
    const YAML::Mark m = at.Mark();
    problems.push_back(
        {static_cast<std::size_t>(m.line) + 1, static_cast<std::size_t>(m.column) + 1, message});
    broken_lines.insert(part_line);
  }

  /// A mapping with only `allowed` keys, all of `required`.
  Map map(const YAML::Node& n, const std::string& what, std::initializer_list<const char*> allowed,
          std::initializer_list<const char*> required) {
    Map m;
    m.node = n;
    if (!n.IsMap()) {
      problem(n, what + ": expected a mapping of keys to values, got " + quoted_scalar(n));
      return m;
    }
    m.ok = true;
    const std::set<std::string> allowed_set(allowed.begin(), allowed.end());
    for (auto it = n.begin(); it != n.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar()) {
        problem(key, what + ": keys must be plain words");
        continue;
      }
      const std::string k = key.Scalar();
      if (allowed_set.count(k) == 0) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        problem(key, what + ": unknown key '" + k + "' (expected one of: " + list + ")");
        continue;
      }
      if (m.values.count(k) != 0) {
        problem(key, what + ": key '" + k + "' given twice");
        continue;
      }
      m.values[k] = it->second;
      m.keys[k] = key;
    }
    for (const char* r : required)
      if (m.values.count(r) == 0) problem(n, what + ": missing key '" + std::string(r) + "'");
    return m;
  }

  std::optional<double> number(const Map& m, const std::string& key, const std::string& what,
                               const char* unit) {
    if (!m.has(key)) return std::nullopt;
    const YAML::Node& n = m.at(key);
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
      problem(n, field(what, key) + ": expected a number (" + unit + "), got " + quoted_scalar(n));
      return std::nullopt;
    }
    return v;
  }

  /// A number that must be > 0 (or >= 0 with allow_zero).
  std::optional<double> positive(const Map& m, const std::string& key, const std::string& what,
                                 const char* unit, bool allow_zero = false) {
    auto v = number(m, key, what, unit);
    if (v && (allow_zero ? *v < 0.0 : *v <= 0.0)) {
      problem(m.at(key), field(what, key) + ": must be " + (allow_zero ? ">= 0" : "> 0") + " (" +
                             unit + "), got " + m.at(key).Scalar());
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::string> text(const Map& m, const std::string& key, const std::string& what) {
    if (!m.has(key)) return std::nullopt;
    const YAML::Node& n = m.at(key);
    if (!n.IsScalar() || n.Scalar().empty()) {
      problem(n, field(what, key) + ": expected a word, got " + quoted_scalar(n));
      return std::nullopt;
    }
    return n.Scalar();
  }

  std::optional<bool> boolean(const Map& m, const std::string& key, const std::string& what) {
    if (!m.has(key)) return std::nullopt;
    const YAML::Node& n = m.at(key);
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
      problem(n, field(what, key) + ": expected true or false, got " + quoted_scalar(n));
      return std::nullopt;
    }
    return v;
  }

  /// A list of `count` numbers (count 0: any length), each > 0 when `positive_only`.
  std::optional<std::vector<double>> numbers(const YAML::Node& n, const std::string& what,
                                             std::size_t count, const char* unit,
                                             bool positive_only) {
    if (!n.IsSequence() || (count != 0 && n.size() != count)) {
      problem(n, what + ": expected a list of " +
                     (count ? std::to_string(count) + " " : std::string()) + "numbers (" + unit +
                     "), got " + quoted_scalar(n) +
                     (n.IsSequence() ? " of " + std::to_string(n.size()) : std::string()));
      return std::nullopt;
    }
    std::vector<double> out;
    bool ok = true;
    for (const auto& item : n) {
      double v = 0.0;
      if (!item.IsScalar() || !YAML::convert<double>::decode(item, v) || !std::isfinite(v)) {
        problem(item, what + ": expected a number (" + unit + "), got " + quoted_scalar(item));
        ok = false;
      } else if (positive_only && v <= 0.0) {
        problem(item, what + ": must be > 0 (" + unit + "), got " + item.Scalar());
        ok = false;
      }
      out.push_back(v);
    }
    if (!ok) return std::nullopt;
    return out;
  }

  std::vector<std::string> words(const YAML::Node& n, const std::string& what) {
    std::vector<std::string> out;
    if (!n.IsSequence()) {
      problem(n, what + ": expected a list of names, got " + quoted_scalar(n));
      return out;
    }
    for (const auto& item : n) {
      if (!item.IsScalar() || item.Scalar().empty())
        problem(item, what + ": expected a name, got " + quoted_scalar(item));
      else
        out.push_back(item.Scalar());
    }
    return out;
  }

  std::optional<SizeCategory> category(const YAML::Node& n, const std::string& what) {
    if (n.IsScalar())
      if (auto c = size_category_from_string(n.Scalar())) return c;
    problem(n, what + ": expected small, long or wide, got " + quoted_scalar(n));
    return std::nullopt;
  }

  // ---- parts -----------------------------------------------------------------

  void read_pose(const Map& parent, Table& table) {
    if (!parent.has("pose")) return;
    const Map m = map(parent.at("pose"), "table.pose", {"x", "y", "yaw"}, {});
    if (!m.ok) return;
    table.x_m = number(m, "x", "table.pose", "metres").value_or(0.0);
    table.y_m = number(m, "y", "table.pose", "metres").value_or(0.0);
    table.yaw_rad = number(m, "yaw", "table.pose", "radians").value_or(0.0);
  }

  void read_grid(const YAML::Node& n, GridSpec& grid) {
    const Map m =
        map(n, "table.grid", {"margin", "gap", "cell_sizes", "rows"}, {"cell_sizes", "rows"});
    grid.source_line = part_line;
    if (!m.ok) return;
    grid.margin_m = positive(m, "margin", "table.grid", "metres", true).value_or(0.0);
    grid.gap_m = positive(m, "gap", "table.grid", "metres", true).value_or(0.0);
    if (m.has("cell_sizes")) {
      const Map sizes =
          map(m.at("cell_sizes"), "table.grid.cell_sizes", {"small", "long", "wide"}, {});
      for (const auto& [key, value] : sizes.values) {
        if (auto v =
                numbers(value, "table.grid.cell_sizes." + key, 2, "metres: length, breadth", true))
          grid.cell_size_m[*size_category_from_string(key)] = Eigen::Vector2d((*v)[0], (*v)[1]);
      }
    }
    if (!m.has("rows")) return;
    const YAML::Node& rows = m.at("rows");
    if (!rows.IsSequence()) {
      problem(rows, "table.grid.rows: expected a list of rows, got " + quoted_scalar(rows));
      return;
    }
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const std::string what = "table.grid.rows[" + std::to_string(r) + "]";
      const std::size_t saved = part_line;
      part_line = line_of(rows[r]);
      GridSpec::Row row;
      row.source_line = part_line;
      const Map rm = map(rows[r], what, {"depth", "cells"}, {"depth", "cells"});
      if (rm.ok) {
        row.depth_m = positive(rm, "depth", what, "metres").value_or(0.0);
        if (rm.has("cells")) {
          const YAML::Node& cells = rm.at("cells");
          if (!cells.IsSequence()) {
            problem(cells, what + ".cells: expected a list of small, long or wide, got " +
                               quoted_scalar(cells));
          } else {
            for (const auto& c : cells)
              if (auto cat = category(c, field(what, "cells"))) row.cells.push_back(*cat);
          }
        }
      }
      grid.rows.push_back(row);
      part_line = saved;
    }
  }

  /// `key_line`: the line of the part's key ("table:"), which names it in messages.
  void read_table(const YAML::Node& n, std::size_t key_line, Table& table) {
    part_line = key_line;
    table.source_line = part_line;
    const Map m = map(n, "table", {"size", "height", "thickness", "pose", "grid"},
                      {"size", "height", "thickness", "grid"});
    if (!m.ok) return;
    if (m.has("size"))
      if (auto v = numbers(m.at("size"), "table.size", 2, "metres: x, y", true))
        table.size_m = Eigen::Vector2d((*v)[0], (*v)[1]);
    table.height_m = positive(m, "height", "table", "metres").value_or(0.0);
    table.thickness_m = positive(m, "thickness", "table", "metres").value_or(0.0);
    read_pose(m, table);
    if (m.has("grid")) {
      part_line = line_of(m.keys.at("grid"));
      read_grid(m.at("grid"), table.grid);
    }
  }

  void read_robot(const YAML::Node& n, std::size_t key_line, RobotMount& robot) {
    part_line = key_line;
    robot.source_line = part_line;
    if (n.IsScalar()) {  // `robot: iiwa7`: the package, mounted by default
      robot_package = n.Scalar();
      robot_package_node = n;
      robot_mounted_by_default = true;
      return;
    }
    const Map m =
        map(n, "robot", {"urdf", "package", "base", "reach", "min_reach"}, {"base", "reach"});
    if (!m.ok) return;
    if (m.has("urdf") == m.has("package"))
      problem(m.has("urdf") ? m.keys.at("package") : n,
              m.has("urdf") ? "robot: give `urdf` or `package`, not both"
                            : "robot: missing key 'urdf' (a URDF path) or 'package' (a robot "
                              "folder's name, e.g. iiwa7)");
    if (m.has("urdf")) robot.urdf = text(m, "urdf", "robot").value_or("");
    if (m.has("package") && !m.has("urdf")) {
      if (auto package = text(m, "package", "robot")) {
        robot_package = *package;
        robot_package_node = m.at("package");
      }
    }
    robot.reach_m = positive(m, "reach", "robot", "metres").value_or(0.0);
    if (m.has("min_reach"))
      robot.min_reach_m = positive(m, "min_reach", "robot", "metres").value_or(0.0);
    if (m.has("base")) {
      const Map b = map(m.at("base"), "robot.base", {"x", "y", "z", "yaw"}, {"x", "y", "z"});
      if (b.ok) {
        robot.x_m = number(b, "x", "robot.base", "metres").value_or(0.0);
        robot.y_m = number(b, "y", "robot.base", "metres").value_or(0.0);
        robot.z_m = number(b, "z", "robot.base", "metres").value_or(0.0);
        robot.yaw_rad = number(b, "yaw", "robot.base", "radians").value_or(0.0);
      }
    }
  }

  void read_container(const Map& m, const std::string& what, SceneObject& o) {
    const Map c = map(m.at("container"), field(what, "container"), {"wall", "bottom", "opening"},
                      {"wall", "bottom"});
    if (!c.ok) return;
    ContainerSpec spec;
    spec.wall_thickness_m = positive(c, "wall", field(what, "container"), "metres").value_or(0.0);
    spec.bottom_thickness_m =
        positive(c, "bottom", field(what, "container"), "metres").value_or(0.0);
    const Eigen::Vector3d ext = o.shape.extents_m();
    spec.opening_m =
        Eigen::Vector2d(ext.x() - 2 * spec.wall_thickness_m, ext.y() - 2 * spec.wall_thickness_m);
    if (c.has("opening")) {
      const YAML::Node& op = c.at("opening");
      if (o.shape.kind == Shape::Kind::Cylinder) {
        if (auto d = positive(c, "opening", field(what, "container"), "metres: diameter"))
          spec.opening_m = Eigen::Vector2d(*d, *d);
      } else if (auto v = numbers(op, field(what, "container.opening"), 2, "metres: x, y", true)) {
        spec.opening_m = Eigen::Vector2d((*v)[0], (*v)[1]);
      }
    }
    o.container = spec;
  }

  void read_shape(const Map& m, const std::string& what, SceneObject& o) {
    const auto shape = text(m, "shape", what);
    if (!shape) return;
    if (*shape == "box") {
      o.shape.kind = Shape::Kind::Box;
      for (const char* k : {"radius", "length", "axis"})
        if (m.has(k))
          problem(m.keys.at(k),
                  what + ": '" + k + "' is for cylinders; a box has `size: [x, y, z]`");
      if (!m.has("size")) {
        problem(m.at("shape"), what + ": a box needs `size: [x, y, z]`");
      } else if (auto v = numbers(m.at("size"), field(what, "size"), 3, "metres: x, y, z", true)) {
        o.shape.box_size_m = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
      }
    } else if (*shape == "cylinder") {
      o.shape.kind = Shape::Kind::Cylinder;
      if (m.has("size"))
        problem(m.keys.at("size"),
                what + ": 'size' is for boxes; a cylinder has radius and length");
      for (const char* k : {"radius", "length"})
        if (!m.has(k)) problem(m.at("shape"), what + ": a cylinder needs `" + k + "`");
      o.shape.radius_m = positive(m, "radius", what, "metres").value_or(0.0);
      o.shape.length_m = positive(m, "length", what, "metres").value_or(0.0);
      if (auto axis = text(m, "axis", what)) {
        if (*axis == "z")
          o.shape.axis = Shape::Axis::Z;
        else if (*axis == "x")
          o.shape.axis = Shape::Axis::X;
        else
          problem(m.at("axis"), what + ".axis: expected z or x, got '" + *axis + "'");
      }
    } else {
      problem(m.at("shape"), what + ".shape: expected box or cylinder, got '" + *shape + "'");
    }
  }

  SceneObject read_object(const YAML::Node& n, std::size_t index) {
    SceneObject o;
    part_line = line_of(n);
    o.source_line = part_line;
    std::string what = "objects[" + std::to_string(index) + "]";
    if (n.IsMap() && n["name"] && n["name"].IsScalar() && !n["name"].Scalar().empty())
      what = "object '" + n["name"].Scalar() + "'";
    const Map m =
        map(n, what,
            {"name", "type", "foon_name", "category", "shape", "size", "radius", "length", "axis",
             "mass", "friction", "container", "contents", "cell", "on", "yaw", "posture", "role"},
            {"name", "type", "category", "shape", "mass"});
    if (!m.ok) return o;
    o.name = text(m, "name", what).value_or("");
    o.type = text(m, "type", what).value_or("");
    o.foon_name = text(m, "foon_name", what);
    if (m.has("category"))
      if (auto c = category(m.at("category"), field(what, "category"))) o.category = *c;
    read_shape(m, what, o);
    o.mass_kg = positive(m, "mass", what, "kg").value_or(0.0);
    o.friction = positive(m, "friction", what, "Coulomb coefficient", true).value_or(0.5);
    if (m.has("container")) read_container(m, what, o);
    if (m.has("contents")) {
      o.contents = words(m.at("contents"), field(what, "contents"));
      if (!o.container)
        problem(m.keys.at("contents"), what + ": has contents but no `container` entry");
    }
    o.cell = text(m, "cell", what).value_or("");
    o.on_object = text(m, "on", what).value_or("");
    o.yaw_rad = number(m, "yaw", what, "radians").value_or(0.0);
    if (auto p = text(m, "posture", what)) {
      if (*p == "upright")
        o.posture = Posture::Upright;
      else if (*p == "tipped")
        o.posture = Posture::Tipped;
      else
        problem(m.at("posture"), what + ".posture: expected upright or tipped, got '" + *p + "'");
    }
    if (auto r = text(m, "role", what)) {
      o.role = object_role_from_string(*r);
      if (!o.role || !has_physical_model(*o.role))
        problem(m.at("role"), what +
                                  ".role: expected container, shaker, board, cutter, stirrer, "
                                  "utensil or food, got '" +
                                  *r + "'");
    }
    return o;
  }

  void read_probability_block(const Map& parent, const std::string& key,
                              const std::string& list_key, std::vector<std::string>* list,
                              double& probability) {
    if (!parent.has(key)) return;
    const std::string what = "randomization." + key;
    std::initializer_list<const char*> with_list = {list_key.c_str(), "probability"};
    std::initializer_list<const char*> without = {"probability"};
    const Map m = list ? map(parent.at(key), what, with_list, with_list)
                       : map(parent.at(key), what, without, without);
    if (!m.ok) return;
    if (list && m.has(list_key)) *list = words(m.at(list_key), field(what, list_key));
    if (auto p = number(m, "probability", what, "0 to 1")) {
      if (*p < 0.0 || *p > 1.0)
        problem(m.at("probability"),
                what + ".probability: must be in [0, 1], got " + m.at("probability").Scalar());
      else
        probability = *p;
    }
  }

  void read_randomization(const YAML::Node& n, std::size_t key_line, Randomization& r) {
    part_line = key_line;
    r.source_line = part_line;
    const Map m = map(n, "randomization",
                      {"shuffle", "yaw", "tip", "obstacles", "stack", "between", "mirror",
                       "base_offset", "base_yaw", "extra_obstacles"},
                      {});
    if (!m.ok) return;
    r.shuffle = boolean(m, "shuffle", "randomization").value_or(false);
    if (m.has("yaw"))
      if (auto v = numbers(m.at("yaw"), "randomization.yaw", 2, "radians: min, max", false)) {
        r.yaw_min_rad = (*v)[0];
        r.yaw_max_rad = (*v)[1];
        // Beyond a full turn a range adds nothing, and max - min could overflow.
        constexpr double kFullTurn = 2 * 3.14159265358979323846;
        if (r.yaw_min_rad > r.yaw_max_rad)
          problem(m.at("yaw"), "randomization.yaw: min is greater than max");
        else if (!(r.yaw_min_rad >= -kFullTurn && r.yaw_max_rad <= kFullTurn))
          problem(m.at("yaw"),
                  "randomization.yaw: min and max must lie within [-2 pi, 2 pi] (a full turn "
                  "either way)");
      }
    read_probability_block(m, "tip", "objects", &r.tip_objects, r.tip_probability);
    if (m.has("obstacles")) r.obstacles = words(m.at("obstacles"), "randomization.obstacles");
    read_probability_block(m, "stack", "targets", &r.stack_targets, r.stack_probability);
    read_probability_block(m, "between", "", nullptr, r.between_probability);
    read_probability_block(m, "mirror", "", nullptr, r.mirror_probability);
    read_base_variation(m, r);
    if (m.has("extra_obstacles")) read_extra_obstacles(m.at("extra_obstacles"), r);
  }

  /// base_offset: [x, y] (m, each in [0, kMaxBaseOffsetM]); base_yaw: [min, max]
  /// (rad, within [-pi, pi]).
  void read_base_variation(const Map& m, Randomization& r) {
    if (m.has("base_offset"))
      if (auto v = numbers(m.at("base_offset"), "randomization.base_offset", 2,
                           "metres: largest x, y offset", false)) {
        if (!((*v)[0] >= 0.0 && (*v)[1] >= 0.0 && (*v)[0] <= kMaxBaseOffsetM &&
              (*v)[1] <= kMaxBaseOffsetM)) {
          std::ostringstream bound;
          bound << kMaxBaseOffsetM;
          problem(m.at("base_offset"), "randomization.base_offset: each must be in [0, " +
                                           bound.str() +
                                           "] metres (the base moves by up to +-x, +-y)");
        } else
          r.base_offset_max_m = Eigen::Vector2d((*v)[0], (*v)[1]);
      }
    if (m.has("base_yaw"))
      if (auto v =
              numbers(m.at("base_yaw"), "randomization.base_yaw", 2, "radians: min, max", false)) {
        constexpr double kHalfTurn = 3.14159265358979323846;
        if ((*v)[0] > (*v)[1])
          problem(m.at("base_yaw"), "randomization.base_yaw: min is greater than max");
        else if (!((*v)[0] >= -kHalfTurn && (*v)[1] <= kHalfTurn))
          problem(m.at("base_yaw"),
                  "randomization.base_yaw: min and max must lie within [-pi, pi] (radians)");
        else {
          r.base_yaw_min_rad = (*v)[0];
          r.base_yaw_max_rad = (*v)[1];
        }
      }
  }

  /// extra_obstacles: {count: [min, max], size: [x, y, z], mass, friction?, category?}.
  void read_extra_obstacles(const YAML::Node& n, Randomization& r) {
    const std::string what = "randomization.extra_obstacles";
    Randomization::ExtraObstacles& e = r.extra_obstacles;
    e.source_line = line_of(n);
    // Its own part: a structural problem here hides only its own second-pass ones.
    const std::size_t saved = part_line;
    part_line = e.source_line;
    read_extra_obstacle_keys(n, what, e);
    part_line = saved;
  }

  void read_extra_obstacle_keys(const YAML::Node& n, const std::string& what,
                                Randomization::ExtraObstacles& e) {
    const Map m =
        map(n, what, {"count", "size", "mass", "friction", "category"}, {"count", "size", "mass"});
    if (!m.ok) return;
    if (m.has("count"))
      if (auto v =
              numbers(m.at("count"), field(what, "count"), 2, "whole numbers: min, max", false)) {
        const double lo = (*v)[0];
        const double hi = (*v)[1];
        if (lo != std::floor(lo) || hi != std::floor(hi) || lo < 0 || lo > hi ||
            hi > kMaxExtraObstacles)
          problem(m.at("count"), field(what, "count") +
                                     ": expected whole numbers min, max with 0 <= min <= max "
                                     "<= " +
                                     std::to_string(kMaxExtraObstacles));
        else {
          e.count_min = static_cast<int>(lo);
          e.count_max = static_cast<int>(hi);
        }
      }
    if (m.has("size"))
      if (auto v = numbers(m.at("size"), field(what, "size"), 3, "metres: box x, y, z", true))
        e.size_m = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
    e.mass_kg = positive(m, "mass", what, "kg").value_or(0.0);
    e.friction = positive(m, "friction", what, "Coulomb coefficient", true).value_or(0.5);
    if (m.has("category"))
      if (auto c = category(m.at("category"), field(what, "category"))) e.category = *c;
  }

  Scene read_scene(const YAML::Node& root) {
    Scene s;
    const Map m = map(root, "scene file", {"scene", "table", "robot", "objects", "randomization"},
                      {"scene", "table", "robot", "objects"});
    if (!m.ok) return s;
    s.name = text(m, "scene", "scene file").value_or("");
    if (m.has("table")) read_table(m.at("table"), line_of(m.keys.at("table")), s.table);
    if (m.has("robot")) read_robot(m.at("robot"), line_of(m.keys.at("robot")), s.robot);
    if (m.has("objects")) {
      const YAML::Node& objects = m.at("objects");
      if (!objects.IsSequence()) {
        problem(objects, "objects: expected a list of objects, got " + quoted_scalar(objects));
      } else {
        for (std::size_t i = 0; i < objects.size(); ++i)
          s.objects.push_back(read_object(objects[i], i));
      }
    }
    if (m.has("randomization"))
      read_randomization(m.at("randomization"), line_of(m.keys.at("randomization")),
                         s.randomization);
    s.cells = compute_cells(s.table);
    return s;
  }
};

/// Records where the documents of a YAML text start (and nothing else).
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;
  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

/// Whether a line of the text starts with `---` or `...`: only then can it
/// hold a document marker, and so a second document.
bool has_marker_like_line(std::string_view text) {
  for (std::size_t start = 0; start < text.size();) {
    const std::string_view head = text.substr(start, 3);
    if (head == "---" || head == "...") return true;
    const std::size_t end = text.find_first_of("\r\n", start);
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return false;
}

/// Where a second YAML document begins (its `---`, or its first token after a
/// `...`), if the text has one. YAML::Load reads the first document only.
std::optional<YAML::Mark> second_document(const std::string& yaml_text) {
  if (!has_marker_like_line(yaml_text)) return std::nullopt;  // no second parse needed
  std::istringstream in(yaml_text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  try {
    // The first document parsed again, then the second one's start.
    if (parser.HandleNextDocument(starts)) parser.HandleNextDocument(starts);
  } catch (const YAML::Exception&) {
    // A syntax error inside the second document: its start is recorded.
  }
  if (starts.marks.size() < 2) return std::nullopt;
  return starts.marks[1];
}

/// The scene file's folder and its ancestors (the working directory's for a
/// scene read from text without a file), then the loader's data folders.
std::vector<std::filesystem::path> search_folders(const std::string& file_name,
                                                  const SceneLoadOptions& options,
                                                  bool with_data_folders) {
  namespace fs = std::filesystem;
  std::vector<fs::path> out;
  std::error_code ec;
  fs::path dir = fs::absolute(fs::path(file_name.empty() ? "x" : file_name), ec).parent_path();
  for (; !dir.empty(); dir = dir.parent_path()) {
    out.push_back(dir);
    if (dir == dir.parent_path()) break;
  }
  if (with_data_folders)
    for (const std::string& d : options.data_folders) out.emplace_back(d);
  return out;
}

bool is_package_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return true;
}

/// robot.package as robot.urdf: robots/<name>/<name>.urdf relative when it is
/// found from the scene's folder upwards (where resolve_data_path looks), else
/// the absolute path found in a data folder; a path (with '/') is a robot
/// folder holding <folder name>.urdf. A problem at the package when not found.
void resolve_robot_package(Reader& reader, Scene& scene, const SceneLoadOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string& package = reader.robot_package;
  reader.part_line = scene.robot.source_line;
  if (package.find('/') != std::string::npos) {
    fs::path folder(package);
    if (folder.is_relative())
      folder = fs::absolute(fs::path(scene.source_file.empty() ? "x" : scene.source_file), ec)
                   .parent_path() /
               folder;
    folder = folder.lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path();
    const fs::path urdf = folder / (folder.filename().string() + ".urdf");
    if (fs::is_regular_file(urdf, ec)) {
      scene.robot.urdf = urdf.string();
      return;
    }
    reader.problem(reader.robot_package_node, "robot.package: no robot description " +
                                                  urdf.string() +
                                                  " (a robot folder holds <folder name>.urdf)");
    return;
  }
  if (!is_package_name(package)) {
    reader.problem(reader.robot_package_node,
                   "robot.package: expected a robot folder's name (letters, digits, '_', '-', "
                   "'.') or a path to one, got '" +
                       package + "'");
    return;
  }
  const fs::path relative = fs::path("robots") / package / (package + ".urdf");
  const std::vector<fs::path> ancestors = search_folders(scene.source_file, options, false);
  for (const fs::path& dir : ancestors)
    if (fs::is_regular_file(dir / relative, ec)) {
      scene.robot.urdf = relative.string();
      return;
    }
  std::string looked;
  for (const std::string& d : options.data_folders) {
    const fs::path candidate = fs::path(d) / relative;
    if (fs::is_regular_file(candidate, ec)) {
      scene.robot.urdf = fs::absolute(candidate, ec).lexically_normal().string();
      return;
    }
    looked += (looked.empty() ? "" : ", ") + d;
  }
  reader.problem(reader.robot_package_node,
                 "robot.package: no robot '" + package + "': " + relative.string() +
                     " is neither in the scene's folder or its ancestors nor in the data "
                     "folders (" +
                     (looked.empty() ? std::string("none given") : looked) + ")");
}

/// A relative robot.urdf that is not found from the scene's folder upwards
/// but under a data folder becomes that absolute path (else it is left for
/// resolve_data_path to report when the robot is built).
void resolve_robot_urdf(Scene& scene, const SceneLoadOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path urdf(scene.robot.urdf);
  if (urdf.empty() || urdf.is_absolute() || options.data_folders.empty()) return;
  for (const fs::path& dir : search_folders(scene.source_file, options, false))
    if (fs::is_regular_file(dir / urdf, ec)) return;
  for (const std::string& d : options.data_folders) {
    const fs::path candidate = fs::path(d) / urdf;
    if (fs::is_regular_file(candidate, ec)) {
      scene.robot.urdf = fs::absolute(candidate, ec).lexically_normal().string();
      return;
    }
  }
}

}  // namespace

Scene load_scene_string(const std::string& yaml_text, const std::string& file_name) {
  return load_scene_string(yaml_text, file_name, SceneLoadOptions{});
}

Scene load_scene_string(const std::string& yaml_text, const std::string& file_name,
                        const SceneLoadOptions& options) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw SceneError(file_name,
                     {{static_cast<std::size_t>(e.mark.line) + 1,
                       static_cast<std::size_t>(e.mark.column) + 1, "YAML syntax: " + e.msg}});
  }
  Reader reader;
  Scene scene;
  try {
    scene = reader.read_scene(root);
  } catch (const YAML::Exception& e) {
    reader.problems.push_back({static_cast<std::size_t>(e.mark.line) + 1,
                               static_cast<std::size_t>(e.mark.column) + 1, "YAML: " + e.msg});
  }
  if (const auto second = second_document(yaml_text))
    reader.problems.push_back(
        {static_cast<std::size_t>(second->line) + 1, static_cast<std::size_t>(second->column) + 1,
         "a second YAML document starts here; a scene file holds one document (this one and "
         "any after it would be ignored)"});
  scene.source_file = file_name;
  if (!reader.robot_package.empty())
    resolve_robot_package(reader, scene, options);
  else
    resolve_robot_urdf(scene, options);
  if (reader.robot_mounted_by_default && !scene.robot.urdf.empty()) {
    const RobotDescription robot =
        robot_description_for_urdf(resolve_data_path(scene, scene.robot.urdf));
    const std::string urdf = scene.robot.urdf;
    scene.robot = default_robot_mount(scene.table, scene.cells, robot.workspace_reach_m,
                                      robot.workspace_min_reach_m);
    scene.robot.urdf = urdf;
    scene.robot.source_line = reader.part_line;
  }
  std::vector<SceneProblem> problems = reader.problems;
  for (SceneProblem& p : scene_problems(scene))
    if (reader.broken_lines.count(p.line) == 0) problems.push_back(std::move(p));
  if (!problems.empty()) throw SceneError(file_name, std::move(problems));
  return scene;
}

Scene load_scene_file(const std::string& path) { return load_scene_file(path, SceneLoadOptions{}); }

Scene load_scene_file(const std::string& path, const SceneLoadOptions& options) {
  // A directory opens as a stream but reads as nothing: say so instead of "empty scene".
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError("cannot read scene file '" + path + "': is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open scene file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError("cannot read scene file '" + path + "'");
  return load_scene_string(ss.str(), path, options);
}

}  // namespace foon::sim
