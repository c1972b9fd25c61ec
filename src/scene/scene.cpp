// Scene geometry (cells, placements), validation and randomization.
#include "foon/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "foon/error.hpp"
#include "foon/printable.hpp"
#include "scene/scene_rng.hpp"

namespace foon::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFitTolerance_m = 1e-9;

std::string fmt(double v) {
  std::ostringstream out;
  out.precision(3);
  out << v;
  return out.str();
}

/// Quarter turn onto the side: cylinders about their y axis, boxes about x.
Eigen::Matrix3d tip_rotation(const SceneObject& object) {
  if (object.posture == Posture::Upright) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d axis = object.shape.kind == Shape::Kind::Cylinder
                                   ? Eigen::Vector3d::UnitY()
                                   : Eigen::Vector3d::UnitX();
  return Eigen::AngleAxisd(kPi / 2.0, axis).toRotationMatrix();
}

/// Half extents of the axis-aligned box around the shape rotated by R.
Eigen::Vector3d rotated_half_extents(const Shape& shape, const Eigen::Matrix3d& R) {
  if (shape.kind == Shape::Kind::Box) {
    return R.cwiseAbs() * (shape.box_size_m / 2.0);
  }
  const Eigen::Vector3d axis_object =
      shape.axis == Shape::Axis::Z ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d a = R * axis_object;
  Eigen::Vector3d half;
  for (int i = 0; i < 3; ++i) {
    const double ai = std::min(1.0, std::abs(a[i]));
    half[i] = ai * shape.length_m / 2.0 + shape.radius_m * std::sqrt(std::max(0.0, 1.0 - ai * ai));
  }
  return half;
}

/// Extents of a cell in its own frame (x along the longer side).
Eigen::Vector2d cell_frame_size(const Cell& cell) {
  return cell.rotated ? Eigen::Vector2d(cell.size_m.y(), cell.size_m.x()) : cell.size_m;
}

bool is_pddl_name(const std::string& name) {
  static const std::regex re("[a-z][a-z0-9_-]*");
  return std::regex_match(name, re);
}

bool is_reserved_name(const std::string& name) {
  return name == "air" || name == "hand" || name == "table" || name == "floor" ||
         name.rfind("cell_", 0) == 0;
}

/// Problems with the source line of the part being checked.
struct Problems {
  std::vector<SceneProblem> list;
  std::size_t line = 0;
  void push_back(std::string message) { list.push_back({line, 0, std::move(message)}); }
};

std::string where(const SceneObject& o) { return "object '" + o.name + "': "; }

void check_positive(Problems& out, const std::string& prefix, const char* what, double v) {
  if (!(v > 0.0) || !std::isfinite(v))
    out.push_back(prefix + what + " must be a positive number of metres, got " + fmt(v));
}

void check_probability(Problems& out, const char* what, double p) {
  if (!(p >= 0.0 && p <= 1.0))
    out.push_back(std::string("randomization: ") + what + " must be a probability in [0, 1], got " +
                  fmt(p));
}

/// Whether the object, placed with its yaw and posture, fits its cell.
bool fits_cell(const SceneObject& object, const Cell& cell) {
  const Eigen::Vector3d half = rotated_half_extents(object.shape, placement_rotation(object));
  const Eigen::Vector2d cell_half = cell_frame_size(cell) / 2.0;
  return half.x() <= cell_half.x() + kFitTolerance_m && half.y() <= cell_half.y() + kFitTolerance_m;
}

void shape_problems(Problems& out, const SceneObject& o) {
  out.line = o.source_line;
  const std::string w = where(o);
  if (o.shape.kind == Shape::Kind::Box) {
    check_positive(out, w, "box size x", o.shape.box_size_m.x());
    check_positive(out, w, "box size y", o.shape.box_size_m.y());
    check_positive(out, w, "box size z", o.shape.box_size_m.z());
  } else {
    check_positive(out, w, "radius", o.shape.radius_m);
    check_positive(out, w, "length", o.shape.length_m);
  }
  if (!(o.mass_kg > 0.0) || !std::isfinite(o.mass_kg))
    out.push_back(w + "mass must be a positive number of kg, got " + fmt(o.mass_kg));
  if (!(o.friction >= 0.0) || !std::isfinite(o.friction))
    out.push_back(w + "friction must be >= 0, got " + fmt(o.friction));
  if (!std::isfinite(o.yaw_rad)) out.push_back(w + "yaw must be a finite number of radians");
  if (!o.container) {
    if (!o.contents.empty())
      out.push_back(w + "has contents but is not a container (add a `container` entry)");
    return;
  }
  const ContainerSpec& c = *o.container;
  if (o.shape.kind == Shape::Kind::Cylinder && o.shape.axis != Shape::Axis::Z) {
    out.push_back(w + "a container must be a box or a cylinder with axis z");
    return;
  }
  check_positive(out, w, "container wall", c.wall_thickness_m);
  check_positive(out, w, "container bottom", c.bottom_thickness_m);
  const Eigen::Vector3d ext = o.shape.extents_m();
  const double inner_x = ext.x() - 2.0 * c.wall_thickness_m;
  const double inner_y = ext.y() - 2.0 * c.wall_thickness_m;
  if (c.wall_thickness_m > 0.0 && !(inner_x > 0.0 && inner_y > 0.0))
    out.push_back(w + "container wall " + fmt(c.wall_thickness_m) +
                  " leaves no inside (outer width " + fmt(std::min(ext.x(), ext.y())) + ")");
  const bool closed_top = c.opening_m.x() < inner_x - 1e-9 || c.opening_m.y() < inner_y - 1e-9;
  const double inner_z = ext.z() - c.bottom_thickness_m - (closed_top ? c.wall_thickness_m : 0.0);
  if (c.bottom_thickness_m > 0.0 && !(inner_z > 0.0))
    out.push_back(w + "container bottom " + fmt(c.bottom_thickness_m) +
                  " leaves no inside (height " + fmt(ext.z()) + ")");
  if (!(c.opening_m.x() > 0.0 && c.opening_m.y() > 0.0))
    out.push_back(w + "container opening must be positive");
  else if (c.opening_m.x() > inner_x + 1e-9 || c.opening_m.y() > inner_y + 1e-9)
    out.push_back(w + "container opening " + fmt(c.opening_m.x()) + " is wider than the inside (" +
                  fmt(inner_x) + ")");
  for (const auto& ingredient : o.contents)
    if (ingredient.empty()) out.push_back(w + "an ingredient name in contents is empty");
}

void table_problems(Problems& out, const Scene& s) {
  const Table& t = s.table;
  out.line = t.source_line;
  check_positive(out, "table: ", "size x", t.size_m.x());
  check_positive(out, "table: ", "size y", t.size_m.y());
  check_positive(out, "table: ", "height", t.height_m);
  check_positive(out, "table: ", "thickness", t.thickness_m);
  if (t.thickness_m > t.height_m)
    out.push_back("table: thickness " + fmt(t.thickness_m) + " exceeds the height " +
                  fmt(t.height_m));
  const GridSpec& g = t.grid;
  out.line = g.source_line != 0 ? g.source_line : t.source_line;
  if (!(g.margin_m >= 0.0))
    out.push_back("table grid: margin must be >= 0, got " + fmt(g.margin_m));
  if (!(g.gap_m >= 0.0)) out.push_back("table grid: gap must be >= 0, got " + fmt(g.gap_m));
  if (g.rows.empty()) out.push_back("table grid: no rows (the table needs cells)");
  const std::size_t grid_line = out.line;
  for (const auto& [category, size] : g.cell_size_m) {
    const std::string p = std::string("table grid: cell size ") + to_string(category) + " ";
    check_positive(out, p, "length", size.x());
    check_positive(out, p, "breadth", size.y());
  }
  {
    const std::vector<Cell> expected = compute_cells(t);
    bool same = expected.size() == s.cells.size();
    for (std::size_t i = 0; same && i < expected.size(); ++i)
      same = expected[i].name == s.cells[i].name && expected[i].category == s.cells[i].category &&
             (expected[i].centre_table_m - s.cells[i].centre_table_m).norm() < 1e-9 &&
             (expected[i].size_m - s.cells[i].size_m).norm() < 1e-9 &&
             expected[i].rotated == s.cells[i].rotated;
    if (!same)
      out.push_back(
          "table grid: Scene::cells do not match the grid (call compute_cells after changing it)");
  }
  double depth_used = g.margin_m;
  for (std::size_t r = 0; r < g.rows.size(); ++r) {
    const auto& row = g.rows[r];
    out.line = row.source_line != 0 ? row.source_line : grid_line;
    const std::string p = "table grid: row " + std::to_string(r) + ": ";
    check_positive(out, p, "depth", row.depth_m);
    if (row.cells.empty()) out.push_back(p + "has no cells");
    depth_used += row.depth_m + (r > 0 ? g.gap_m : 0.0);
    for (SizeCategory c : row.cells)
      if (g.cell_size_m.count(c) == 0)
        out.push_back(p + "uses category '" + to_string(c) +
                      "' but cell_sizes does not give its size");
  }
  out.line = grid_line;
  if (depth_used > t.size_m.x() - g.margin_m + 1e-9)
    out.push_back("table grid: the rows need " + fmt(depth_used + g.margin_m) +
                  " m of depth (with margins) but the table is " + fmt(t.size_m.x()) + " m deep");
  for (const Cell& cell : s.cells) {
    if (!(cell.size_m.x() > 0.0 && cell.size_m.y() > 0.0)) continue;
    const auto& row = g.rows[static_cast<std::size_t>(cell.row)];
    out.line = row.source_line != 0 ? row.source_line : grid_line;
    if (cell.size_m.x() > row.depth_m + 1e-9)
      out.push_back("table grid: " + cell.name + " (" + to_string(cell.category) + ", " +
                    fmt(cell.size_m.x()) + " m deep) does not fit row " + std::to_string(cell.row) +
                    " of depth " + fmt(row.depth_m));
    if (std::abs(cell.centre_table_m.y()) + cell.size_m.y() / 2.0 >
        t.size_m.y() / 2.0 - g.margin_m + 1e-9)
      out.push_back("table grid: row " + std::to_string(cell.row) + " is wider than the table (" +
                    cell.name + " reaches " +
                    fmt(std::abs(cell.centre_table_m.y()) + cell.size_m.y() / 2.0) +
                    " m from the centre line, the table " + fmt(t.size_m.y() / 2.0 - g.margin_m) +
                    " m with margin)");
  }
}

/// Horizontal distance of a cell's centre from the robot's base axis (m).
double base_distance_m(const Scene& s, const Cell& cell) {
  const Eigen::Vector3d centre_world =
      T_world_table(s.table) *
      Eigen::Vector3d(cell.centre_table_m.x(), cell.centre_table_m.y(), 0.0);
  return (centre_world.head<2>() - Eigen::Vector2d(s.robot.x_m, s.robot.y_m)).norm();
}

void robot_problems(Problems& out, const Scene& s) {
  const RobotMount& r = s.robot;
  out.line = r.source_line;
  if (r.urdf.empty()) out.push_back("robot: urdf path is empty");
  check_positive(out, "robot: ", "reach", r.reach_m);
  if (!(r.reach_m > 0.0)) return;
  if (r.min_reach_m >= r.reach_m)
    out.push_back("robot: min_reach " + fmt(r.min_reach_m) + " m must be less than reach " +
                  fmt(r.reach_m) + " m");
  // Every cell; when the randomization moves the base, only the cells objects
  // stand on (a free cell may then lie out of reach: the symbolic world
  // leaves it out, so nothing is put there).
  const bool only_occupied = moves_the_base(s.randomization);
  std::set<std::string> occupied;
  for (const SceneObject& o : s.objects)
    if (!o.cell.empty()) occupied.insert(o.cell);
  for (const Cell& cell : s.cells) {
    if (only_occupied && occupied.count(cell.name) == 0) continue;
    const double distance = base_distance_m(s, cell);
    if (distance > r.reach_m + 1e-9)
      out.push_back("robot: " + cell.name + " has its centre " + fmt(distance) +
                    " m from the robot base, beyond its reach of " + fmt(r.reach_m) + " m");
    if (distance < r.min_reach_m - 1e-9)
      out.push_back("robot: " + cell.name + " has its centre " + fmt(distance) +
                    " m from the robot base, nearer than its min_reach of " + fmt(r.min_reach_m) +
                    " m");
  }
}

void object_problems(Problems& out, const Scene& s) {
  std::map<std::string, const SceneObject*> by_name;
  std::map<std::string, const Cell*> cell_by_name;
  for (const Cell& cell : s.cells) cell_by_name.emplace(cell.name, &cell);
  std::map<std::string, std::string> cell_owner;
  std::map<std::string, std::string> support_owner;
  for (const SceneObject& o : s.objects) {
    out.line = o.source_line;
    const std::string w = where(o);
    if (!is_pddl_name(o.name))
      out.push_back(
          w + "the name must be lower-case letters, digits, '_' or '-', starting with a letter");
    else if (is_reserved_name(o.name))
      out.push_back(w +
                    "the name is reserved (air, hand, table, floor and cell_* name other things)");
    if (!by_name.emplace(o.name, &o).second) out.push_back(w + "duplicate object name");
    if (o.type.empty()) out.push_back(w + "type is empty");
    if (o.foon_name && o.foon_name->empty()) out.push_back(w + "foon_name is empty");
    shape_problems(out, o);
  }
  for (const SceneObject& o : s.objects) {
    out.line = o.source_line;
    const std::string w = where(o);
    if (o.cell.empty() == o.on_object.empty()) {
      out.push_back(w + (o.cell.empty() ? "needs a cell or an object to stand on (`cell:` or `on:`)"
                                        : "has both a cell and an object to stand on; give one"));
      continue;
    }
    if (!o.cell.empty()) {
      const auto found_cell = cell_by_name.find(o.cell);
      const Cell* cell = found_cell == cell_by_name.end() ? nullptr : found_cell->second;
      if (cell == nullptr) {
        out.push_back(w + "unknown cell '" + o.cell + "' (the grid has cell_0_0 .. " +
                      (s.cells.empty() ? std::string("none") : s.cells.back().name) + ")");
        continue;
      }
      if (cell->category != o.category)
        out.push_back(w + "is " + to_string(o.category) + " but " + cell->name + " is a " +
                      to_string(cell->category) + " cell");
      auto [it, inserted] = cell_owner.emplace(o.cell, o.name);
      if (!inserted) out.push_back(w + o.cell + " is already taken by '" + it->second + "'");
      if (cell->category == o.category && !fits_cell(o, *cell)) {
        const Eigen::Vector3d half = rotated_half_extents(o.shape, placement_rotation(o));
        out.push_back(w + "its footprint " + fmt(2 * half.x()) + " x " + fmt(2 * half.y()) +
                      " m (with yaw and posture) does not fit " + cell->name + " (" +
                      fmt(cell_frame_size(*cell).x()) + " x " + fmt(cell_frame_size(*cell).y()) +
                      " m)");
      }
    } else {
      if (o.on_object == o.name) {
        out.push_back(w + "cannot stand on itself");
        continue;
      }
      if (by_name.count(o.on_object) == 0) {
        out.push_back(w + "stands on unknown object '" + o.on_object + "'");
        continue;
      }
      auto [it, inserted] = support_owner.emplace(o.on_object, o.name);
      if (!inserted)
        out.push_back(w + "'" + o.on_object + "' already carries '" + it->second +
                      "' (one object on another at the start)");
    }
  }
  // Stacking cycles. Each object is walked over once: a walk follows `on` from
  // an object not yet seen until it reaches an object with no support, one an
  // earlier walk finished (no cycle there) or one of its own chain (a cycle,
  // reported at the object where the walk entered it). Linear in the objects,
  // and iterative: a stack as tall as the file allows costs no recursion.
  // Objects with a duplicate name (reported above) stand for the first one.
  enum class Walk : unsigned char { Unseen, OnChain, Done };
  std::vector<Walk> walk(s.objects.size(), Walk::Unseen);
  const auto index_of = [&](const SceneObject* o) {
    return static_cast<std::size_t>(o - s.objects.data());
  };
  std::vector<std::size_t> chain;
  for (std::size_t start = 0; start < s.objects.size(); ++start) {
    if (by_name.at(s.objects[start].name) != &s.objects[start]) continue;
    chain.clear();
    std::optional<std::size_t> closes;  // the object where the chain runs into itself
    for (std::size_t cur = start;;) {
      if (walk[cur] != Walk::Unseen) {
        if (walk[cur] == Walk::OnChain) closes = cur;
        break;
      }
      walk[cur] = Walk::OnChain;
      chain.push_back(cur);
      const auto below = by_name.find(s.objects[cur].on_object);
      if (s.objects[cur].on_object.empty() || below == by_name.end()) break;
      cur = index_of(below->second);
    }
    if (closes) {
      const SceneObject& entry = s.objects[*closes];
      std::string text;
      for (auto it = std::find(chain.begin(), chain.end(), *closes); it != chain.end(); ++it)
        text += s.objects[*it].name + " on ";
      out.line = entry.source_line;
      out.push_back(where(entry) + "stacking cycle: " + text + entry.name);
    }
    for (std::size_t i : chain) walk[i] = Walk::Done;
  }
}

/// An extra obstacle as the randomization describes it (name and cell unset).
SceneObject extra_obstacle_model(const Randomization& r) {
  SceneObject box;
  box.name = "extra_obstacle";
  box.type = "box";
  box.category = r.extra_obstacles.category;
  box.shape.kind = Shape::Kind::Box;
  box.shape.box_size_m = r.extra_obstacles.size_m;
  box.mass_kg = r.extra_obstacles.mass_kg;
  box.friction = r.extra_obstacles.friction;
  box.source_line = r.extra_obstacles.source_line;
  return box;
}

void randomization_problems(Problems& out, const Scene& s) {
  const Randomization& r = s.randomization;
  out.line = r.source_line;
  std::set<std::string> names;
  for (const SceneObject& o : s.objects) names.insert(o.name);
  const std::set<std::string> targets(r.stack_targets.begin(), r.stack_targets.end());
  auto known = [&](const std::string& list, const std::string& name) {
    if (names.count(name) == 0)
      out.push_back("randomization: " + list + " names unknown object '" + name + "'");
  };
  if (!(r.yaw_min_rad <= r.yaw_max_rad) || !std::isfinite(r.yaw_min_rad) ||
      !std::isfinite(r.yaw_max_rad))
    out.push_back("randomization: yaw range [" + fmt(r.yaw_min_rad) + ", " + fmt(r.yaw_max_rad) +
                  "] must be finite with min <= max");
  for (const auto& n : r.tip_objects) known("tip", n);
  for (const auto& n : r.stack_targets) known("stack targets", n);
  std::set<std::string> seen;
  for (const auto& n : r.obstacles) {
    known("obstacles", n);
    if (!seen.insert(n).second)
      out.push_back("randomization: obstacle '" + n + "' is listed twice");
    if (targets.count(n) != 0)
      out.push_back("randomization: obstacle '" + n + "' cannot also be a stack target");
  }
  check_probability(out, "tip probability", r.tip_probability);
  check_probability(out, "stack probability", r.stack_probability);
  check_probability(out, "between probability", r.between_probability);
  check_probability(out, "mirror probability", r.mirror_probability);
  for (int i = 0; i < 2; ++i)
    if (!(r.base_offset_max_m[i] >= 0.0 && r.base_offset_max_m[i] <= kMaxBaseOffsetM))
      out.push_back(std::string("randomization: base_offset ") + (i == 0 ? "x" : "y") +
                    " must be in [0, " + fmt(kMaxBaseOffsetM) + "] m, got " +
                    fmt(r.base_offset_max_m[i]));
  if (!(r.base_yaw_min_rad <= r.base_yaw_max_rad && r.base_yaw_min_rad >= -kPi &&
        r.base_yaw_max_rad <= kPi))
    out.push_back("randomization: base_yaw range [" + fmt(r.base_yaw_min_rad) + ", " +
                  fmt(r.base_yaw_max_rad) + "] must lie within [-pi, pi] with min <= max");
  const Randomization::ExtraObstacles& e = r.extra_obstacles;
  if (e.count_max == 0 && e.count_min == 0) return;
  out.line = e.source_line != 0 ? e.source_line : r.source_line;
  if (!(e.count_min >= 0 && e.count_min <= e.count_max && e.count_max <= kMaxExtraObstacles))
    out.push_back("randomization: extra_obstacles count [" + std::to_string(e.count_min) + ", " +
                  std::to_string(e.count_max) + "] must be whole numbers with 0 <= min <= max <= " +
                  std::to_string(kMaxExtraObstacles));
  SceneObject box = extra_obstacle_model(r);
  Problems shape;
  shape_problems(shape, box);
  for (const SceneProblem& p : shape.list)
    out.push_back("randomization: extra_obstacles: " + p.message.substr(where(box).size()));
  if (!shape.list.empty()) return;
  const bool fits_somewhere = std::any_of(s.cells.begin(), s.cells.end(), [&](const Cell& c) {
    return c.category == box.category && fits_cell(box, c);
  });
  if (!fits_somewhere) {
    const Eigen::Vector3d& size = e.size_m;
    out.push_back("randomization: extra_obstacles: a " + fmt(size.x()) + " x " + fmt(size.y()) +
                  " m box fits no " + to_string(box.category) + " cell of the grid");
  }
}

// ---- randomization helpers ---------------------------------------------------

bool carries_something(const Scene& s, const std::string& name) {
  return std::any_of(s.objects.begin(), s.objects.end(),
                     [&](const SceneObject& o) { return o.on_object == name; });
}

bool is_obstacle(const Scene& s, const std::string& name) {
  const auto& obs = s.randomization.obstacles;
  return std::find(obs.begin(), obs.end(), name) != obs.end();
}

std::set<std::string> occupied_cells(const Scene& s) {
  std::set<std::string> cells;
  for (const auto& o : s.objects)
    if (!o.cell.empty()) cells.insert(o.cell);
  return cells;
}

/// Tries the given yaws in order; keeps the first with which the object fits its cell.
bool try_yaws(SceneObject& o, const Cell& cell, const std::vector<double>& yaws) {
  const double original = o.yaw_rad;
  for (double yaw : yaws) {
    o.yaw_rad = yaw;
    if (fits_cell(o, cell)) return true;
  }
  o.yaw_rad = original;
  return false;
}

/// Moves an obstacle to the free cell best "between" the robot base and a
/// target object; false when no free cell of its category qualifies.
bool place_between(Scene& s, SceneObject& obstacle, const SceneObject& target) {
  const Eigen::Isometry3d T_wt = T_world_table(s.table);
  const Eigen::Vector2d base(s.robot.x_m, s.robot.y_m);
  const Eigen::Vector2d goal = (T_world_cell(s, target.cell).translation()).head<2>();
  const Eigen::Vector2d dir = goal - base;
  const double len2 = dir.squaredNorm();
  if (len2 <= 0.0) return false;
  const std::set<std::string> occupied = occupied_cells(s);
  const Cell* best = nullptr;
  double best_lateral = 0.0;
  double best_along = 0.0;
  for (const Cell& cell : s.cells) {
    if (cell.category != obstacle.category) continue;
    if (occupied.count(cell.name) != 0 && cell.name != obstacle.cell) continue;
    if (cell.name == target.cell || !within_reach(s, cell)) continue;
    const Eigen::Vector2d c =
        (T_wt * Eigen::Vector3d(cell.centre_table_m.x(), cell.centre_table_m.y(), 0.0)).head<2>();
    const double along = (c - base).dot(dir) / len2;  // 0 at the base, 1 at the target
    if (along <= 0.0 || along >= 1.0) continue;
    const double lateral =
        std::abs((c - base).x() * dir.y() - (c - base).y() * dir.x()) / std::sqrt(len2);
    // Between: the robot's straight path to the target passes over the cell.
    if (lateral > 0.5 * std::min(cell.size_m.x(), cell.size_m.y()) + 0.05) continue;
    if (best == nullptr || lateral < best_lateral - 1e-9 ||
        (std::abs(lateral - best_lateral) <= 1e-9 && along > best_along)) {
      best = &cell;
      best_lateral = lateral;
      best_along = along;
    }
  }
  if (best == nullptr) return false;
  SceneObject moved = obstacle;
  moved.cell = best->name;
  if (!try_yaws(moved, *best, {moved.yaw_rad, 0.0})) return false;
  obstacle = moved;
  return true;
}

/// An angle in (-pi, pi].
double wrapped(double angle_rad) {
  double a = std::remainder(angle_rad, 2 * kPi);
  if (a <= -kPi) a += 2 * kPi;
  return a;
}

/// The table mirrored about its centre line (the table's x axis): each row's
/// cells reversed, each object on the mirrored cell (cell_<r>_<n-1-c>) with
/// its heading mirrored, stacked objects' yaws mirrored, the robot base too.
void mirror_table(Scene& s) {
  std::map<std::string, std::string> mirrored;
  for (const Cell& c : s.cells) {
    const auto n =
        static_cast<int>(s.table.grid.rows[static_cast<std::size_t>(c.row)].cells.size());
    mirrored[c.name] = "cell_" + std::to_string(c.row) + "_" + std::to_string(n - 1 - c.col);
  }
  std::map<std::string, bool> rotated;
  for (const Cell& c : s.cells) rotated[c.name] = c.rotated;
  for (GridSpec::Row& row : s.table.grid.rows) std::reverse(row.cells.begin(), row.cells.end());
  s.cells = compute_cells(s.table);
  for (SceneObject& o : s.objects) {
    if (o.cell.empty()) {
      o.yaw_rad = -o.yaw_rad;  // from the table frame
      continue;
    }
    // A rotated cell's frame is the table's turned by pi/2: the heading
    // pi/2 + yaw mirrors to -(pi/2 + yaw), which is pi - yaw from the
    // mirrored cell (rotated as well: same row, same category).
    o.yaw_rad = rotated[o.cell] ? wrapped(kPi - o.yaw_rad) : -o.yaw_rad;
    o.cell = mirrored[o.cell];
  }
  const Eigen::Isometry3d T_wt = T_world_table(s.table);
  Eigen::Vector3d base_table = T_wt.inverse() * Eigen::Vector3d(s.robot.x_m, s.robot.y_m, 0.0);
  base_table.y() = -base_table.y();
  const Eigen::Vector3d base_world = T_wt * base_table;
  s.robot.x_m = base_world.x();
  s.robot.y_m = base_world.y();
  s.robot.yaw_rad = 2 * s.table.yaw_rad - s.robot.yaw_rad;
}

/// Whether every object on a cell can stand on a cell within the robot's
/// reach: where it is, or (shuffle) on one of the reachable cells of its
/// category, which must then be enough for them all.
bool objects_within_reach(const Scene& s, bool shuffle) {
  std::map<SizeCategory, int> needed;
  std::map<SizeCategory, int> reachable;
  for (const Cell& c : s.cells)
    if (within_reach(s, c)) ++reachable[c.category];
  for (const SceneObject& o : s.objects) {
    if (o.cell.empty()) continue;
    if (shuffle)
      ++needed[o.category];
    else if (!within_reach(s, *s.find_cell(o.cell)))
      return false;
  }
  return std::all_of(needed.begin(), needed.end(),
                     [&](const auto& n) { return reachable[n.first] >= n.second; });
}

/// The base moved and turned as the randomization says (see Randomization).
void move_base(Scene& s, const Randomization& r, SceneRng& rng) {
  if (r.base_yaw_min_rad != 0.0 || r.base_yaw_max_rad != 0.0)
    s.robot.yaw_rad += rng.uniform(r.base_yaw_min_rad, r.base_yaw_max_rad);
  const Eigen::Vector2d max = r.base_offset_max_m;
  if (max.isZero()) return;
  const Eigen::Vector2d written(s.robot.x_m, s.robot.y_m);
  const auto put = [&](const Eigen::Vector2d& offset) {
    s.robot.x_m = written.x() + offset.x();
    s.robot.y_m = written.y() + offset.y();
    return objects_within_reach(s, r.shuffle);
  };
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  for (int k = 0; k < kBaseOffsetDraws; ++k) {
    offset = Eigen::Vector2d(rng.uniform(-max.x(), max.x()), rng.uniform(-max.y(), max.y()));
    if (put(offset)) return;
  }
  // Halved until it fits: below a micrometre it is no offset at all.
  while (offset.norm() > 1e-6) {
    offset /= 2.0;
    if (put(offset)) return;
  }
  put(Eigen::Vector2d::Zero());  // the written base: valid, as the scene was
}

/// The extra obstacles, each on a free cell of its category within reach,
/// while more than kExtraObstacleFreeCellsKept such cells are free.
void add_extra_obstacles(Scene& s, const Randomization& r, SceneRng& rng) {
  const Randomization::ExtraObstacles& e = r.extra_obstacles;
  if (e.count_max <= 0) return;
  const auto span = static_cast<std::uint64_t>(e.count_max - e.count_min + 1);
  const int count = e.count_min + static_cast<int>(rng.index(span));
  const SceneObject model = extra_obstacle_model(r);
  int number = 1;
  for (int placed = 0; placed < count; ++placed) {
    const std::set<std::string> occupied = occupied_cells(s);
    std::vector<const Cell*> free;
    for (const Cell& c : s.cells)
      if (c.category == model.category && occupied.count(c.name) == 0 && within_reach(s, c) &&
          fits_cell(model, c))
        free.push_back(&c);
    if (free.size() <= kExtraObstacleFreeCellsKept) return;
    SceneObject box = model;
    while (s.find_object("extra_obstacle_" + std::to_string(number)) != nullptr) ++number;
    box.name = "extra_obstacle_" + std::to_string(number);
    const Cell& cell = *free[static_cast<std::size_t>(rng.index(free.size()))];
    box.cell = cell.name;
    try_yaws(box, cell, {rng.uniform(r.yaw_min_rad, r.yaw_max_rad), 0.0});
    s.objects.push_back(box);
    s.randomization.obstacles.push_back(box.name);
  }
}

/// Mixed into the seed for the layout variations' own generator stream.
constexpr std::uint64_t kLayoutStream = 0x6c61796f75742d76ULL;  // "layout-v"

}  // namespace

// ---- small helpers -------------------------------------------------------------

Eigen::Vector3d Shape::extents_m() const {
  if (kind == Kind::Box) return box_size_m;
  if (axis == Axis::Z) return Eigen::Vector3d(2 * radius_m, 2 * radius_m, length_m);
  return Eigen::Vector3d(length_m, 2 * radius_m, 2 * radius_m);
}

bool InnerVolume::contains(const Eigen::Vector3d& p, double below_bottom_m) const {
  const bool within =
      cylindrical ? p.head<2>().norm() <= 0.5 * size_m.x()
                  : std::abs(p.x()) <= 0.5 * size_m.x() && std::abs(p.y()) <= 0.5 * size_m.y();
  return within && p.z() >= bottom_z_m - below_bottom_m && p.z() <= top_z_m;
}

InnerVolume inner_volume(const SceneObject& object) {
  if (!object.container)
    throw InputError("object '" + printable(object.name) + "' is not a container");
  const ContainerSpec& c = *object.container;
  const Eigen::Vector3d ext = object.shape.extents_m();
  const double inner_x = ext.x() - 2 * c.wall_thickness_m;
  const double inner_y = ext.y() - 2 * c.wall_thickness_m;
  const bool closed_top = c.opening_m.x() < inner_x - 1e-9 || c.opening_m.y() < inner_y - 1e-9;
  InnerVolume v;
  v.bottom_z_m = -ext.z() / 2 + c.bottom_thickness_m;
  v.top_z_m = ext.z() / 2 - (closed_top ? c.wall_thickness_m : 0.0);
  v.size_m = Eigen::Vector3d(inner_x, inner_y, v.top_z_m - v.bottom_z_m);
  v.cylindrical = object.shape.kind == Shape::Kind::Cylinder;
  return v;
}

const SceneObject* Scene::find_object(const std::string& n) const {
  for (const auto& o : objects)
    if (o.name == n) return &o;
  return nullptr;
}

SceneObject* Scene::find_object(const std::string& n) {
  for (auto& o : objects)
    if (o.name == n) return &o;
  return nullptr;
}

const Cell* Scene::find_cell(const std::string& n) const {
  for (const auto& c : cells)
    if (c.name == n) return &c;
  return nullptr;
}

std::vector<Cell> compute_cells(const Table& table) {
  std::vector<Cell> cells;
  const GridSpec& g = table.grid;
  double row_start_x = -table.size_m.x() / 2 + g.margin_m;
  for (std::size_t r = 0; r < g.rows.size(); ++r) {
    const auto& row = g.rows[r];
    if (r > 0) row_start_x += g.gap_m;
    std::vector<Cell> row_cells;
    double width = 0.0;
    for (std::size_t c = 0; c < row.cells.size(); ++c) {
      Cell cell;
      cell.name = "cell_" + std::to_string(r) + "_" + std::to_string(c);
      cell.row = static_cast<int>(r);
      cell.col = static_cast<int>(c);
      cell.category = row.cells[c];
      auto it = g.cell_size_m.find(cell.category);
      const Eigen::Vector2d lb = it == g.cell_size_m.end() ? Eigen::Vector2d::Zero() : it->second;
      const double length = std::max(lb.x(), lb.y());
      const double breadth = std::min(lb.x(), lb.y());
      if (cell.category == SizeCategory::Long && row.depth_m + 1e-9 < length) {
        cell.size_m = Eigen::Vector2d(breadth, length);  // along the row (table y)
        cell.rotated = true;
      } else {
        cell.size_m = Eigen::Vector2d(lb.x(), lb.y());
        cell.rotated = false;
        if (cell.category == SizeCategory::Long) cell.size_m = Eigen::Vector2d(length, breadth);
      }
      width += cell.size_m.y() + (c > 0 ? g.gap_m : 0.0);
      row_cells.push_back(cell);
    }
    double y = -width / 2;
    for (Cell& cell : row_cells) {
      cell.centre_table_m = Eigen::Vector2d(row_start_x + row.depth_m / 2, y + cell.size_m.y() / 2);
      y += cell.size_m.y() + g.gap_m;
      cells.push_back(cell);
    }
    row_start_x += row.depth_m;
  }
  return cells;
}

Eigen::Isometry3d T_world_table(const Table& table) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(table.x_m, table.y_m, table.height_m);
  T.linear() = Eigen::AngleAxisd(table.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

Eigen::Isometry3d T_world_robot_base(const RobotMount& robot) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(robot.x_m, robot.y_m, robot.z_m);
  T.linear() = Eigen::AngleAxisd(robot.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

Eigen::Isometry3d T_world_cell(const Scene& scene, const std::string& cell_name) {
  const Cell* cell = scene.find_cell(cell_name);
  if (cell == nullptr)
    throw InputError("scene '" + printable(scene.name) + "' has no cell '" + printable(cell_name) +
                     "'");
  Eigen::Isometry3d T_table_cell = Eigen::Isometry3d::Identity();
  T_table_cell.translation() =
      Eigen::Vector3d(cell->centre_table_m.x(), cell->centre_table_m.y(), 0.0);
  if (cell->rotated)
    T_table_cell.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T_world_table(scene.table) * T_table_cell;
}

Eigen::Matrix3d placement_rotation(const SceneObject& object) {
  return Eigen::AngleAxisd(object.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
         tip_rotation(object);
}

double resting_half_height_m(const SceneObject& object) {
  return rotated_half_extents(object.shape, tip_rotation(object)).z();
}

Eigen::Isometry3d initial_T_world_object(const Scene& scene, const std::string& object_name,
                                         double clearance_m) {
  // By name, the first object of each (as Scene::find_object): the walk down a
  // stack then costs one look-up per object in it, not a search of the scene.
  std::unordered_map<std::string_view, const SceneObject*> by_name;
  by_name.reserve(scene.objects.size());
  for (const SceneObject& object : scene.objects) by_name.emplace(object.name, &object);
  const auto found = by_name.find(object_name);
  if (found == by_name.end())
    throw InputError("scene '" + printable(scene.name) + "' has no object '" +
                     printable(object_name) + "'");
  // Walk down to the object standing on a cell.
  std::vector<const SceneObject*> stack{found->second};
  std::unordered_set<const SceneObject*> in_stack{found->second};
  while (!stack.back()->on_object.empty()) {
    const auto below = by_name.find(stack.back()->on_object);
    if (below == by_name.end())
      throw InputError("object '" + printable(stack.back()->name) + "' stands on unknown object '" +
                       printable(stack.back()->on_object) + "'");
    if (!in_stack.insert(below->second).second)
      throw InputError("stacking cycle through object '" + printable(below->second->name) + "'");
    stack.push_back(below->second);
  }
  const SceneObject* bottom = stack.back();
  Eigen::Isometry3d T = T_world_cell(scene, bottom->cell);
  T.translation() += Eigen::Vector3d(0, 0, resting_half_height_m(*bottom) + clearance_m);
  T.linear() = T.linear() * placement_rotation(*bottom);
  // Up the stack: each centred on the one below.
  for (std::size_t i = stack.size() - 1; i-- > 0;) {
    const SceneObject* below = stack[i + 1];
    const SceneObject* above = stack[i];
    const double top_z = T.translation().z() + resting_half_height_m(*below);
    Eigen::Isometry3d next = Eigen::Isometry3d::Identity();
    next.translation() = Eigen::Vector3d(T.translation().x(), T.translation().y(),
                                         top_z + clearance_m + resting_half_height_m(*above));
    next.linear() = T_world_table(scene.table).linear() * placement_rotation(*above);
    T = next;
  }
  return T;
}

std::vector<SceneProblem> scene_problems(const Scene& scene) {
  Problems out;
  if (scene.name.empty()) out.push_back("the scene has no name");
  table_problems(out, scene);
  robot_problems(out, scene);
  object_problems(out, scene);
  randomization_problems(out, scene);
  return out.list;
}

void validate_scene(const Scene& scene) {
  auto problems = scene_problems(scene);
  if (problems.empty()) return;
  throw SceneError(scene.source_file.empty() ? "<scene " + scene.name + ">" : scene.source_file,
                   std::move(problems));
}

Scene randomized(const Scene& scene, std::uint64_t seed) {
  validate_scene(scene);
  SceneRng rng(seed);
  SceneRng layout_rng(seed ^ kLayoutStream);
  Scene out = scene;
  const Randomization& r = scene.randomization;

  if (layout_rng.uniform(0.0, 1.0) < r.mirror_probability) mirror_table(out);
  move_base(out, r, layout_rng);

  if (r.shuffle) {
    for (SizeCategory category : {SizeCategory::Small, SizeCategory::Long, SizeCategory::Wide}) {
      std::vector<std::string> cells;
      for (const Cell& c : out.cells)
        if (c.category == category && within_reach(out, c)) cells.push_back(c.name);
      std::vector<SceneObject*> objects;
      for (SceneObject& o : out.objects)
        if (!o.cell.empty() && o.category == category) objects.push_back(&o);
      rng.shuffle(cells);
      for (std::size_t i = 0; i < objects.size(); ++i) objects[i]->cell = cells[i];
    }
  }

  // Yaw: a few draws, the first that fits the cell; else the yaw as written.
  for (SceneObject& o : out.objects) {
    std::vector<double> yaws;
    for (int k = 0; k < 6; ++k)
      yaws.push_back(o.yaw_rad + rng.uniform(r.yaw_min_rad, r.yaw_max_rad));
    if (o.cell.empty()) {
      o.yaw_rad = yaws.front();
    } else {
      try_yaws(o, *out.find_cell(o.cell), yaws);
    }
  }

  for (const std::string& name : r.tip_objects) {
    const bool tip = rng.uniform(0.0, 1.0) < r.tip_probability;
    SceneObject* o = out.find_object(name);
    if (!tip || o->posture == Posture::Tipped || o->cell.empty() || carries_something(out, name))
      continue;
    SceneObject tipped = *o;
    tipped.posture = Posture::Tipped;
    const double drawn = tipped.yaw_rad;
    // Lying as drawn, else along the yaw the scene gives it, else along or across the row.
    const double written = scene.find_object(name)->yaw_rad;
    if (try_yaws(tipped, *out.find_cell(o->cell), {drawn, written, 0.0, kPi / 2})) *o = tipped;
  }

  std::size_t next_obstacle = 0;
  if (!r.obstacles.empty() && rng.uniform(0.0, 1.0) < r.stack_probability &&
      !out.find_object(r.obstacles[next_obstacle])->cell.empty()) {
    SceneObject* obstacle = out.find_object(r.obstacles[next_obstacle]);
    std::vector<std::string> targets;
    for (const auto& t : r.stack_targets) {
      const SceneObject* target = out.find_object(t);
      if (target->posture == Posture::Upright && !target->cell.empty() &&
          !carries_something(out, t) && !is_obstacle(out, t))
        targets.push_back(t);
    }
    if (!targets.empty()) {
      obstacle->on_object = targets[rng.index(targets.size())];
      obstacle->cell.clear();
      obstacle->posture = Posture::Upright;
      ++next_obstacle;
    }
  }

  if (next_obstacle < r.obstacles.size() && rng.uniform(0.0, 1.0) < r.between_probability &&
      !out.find_object(r.obstacles[next_obstacle])->cell.empty()) {
    SceneObject* obstacle = out.find_object(r.obstacles[next_obstacle]);
    std::vector<std::string> targets;
    for (const SceneObject& o : out.objects)
      if (!o.cell.empty() && !is_obstacle(out, o.name)) targets.push_back(o.name);
    rng.shuffle(targets);
    for (const auto& t : targets) {
      if (place_between(out, *obstacle, *out.find_object(t))) break;
    }
  }

  add_extra_obstacles(out, r, layout_rng);

  const auto problems = scene_problems(out);
  if (!problems.empty())
    throw InputError("randomized('" + scene.name + "', " + std::to_string(seed) +
                     ") made an invalid scene (a libfoon bug): " + problems.front().message);
  return out;
}

bool moves_the_base(const Randomization& randomization) {
  return !randomization.base_offset_max_m.isZero();
}

bool within_reach(const Scene& scene, const Cell& cell) {
  const double distance = base_distance_m(scene, cell);
  return distance <= scene.robot.reach_m + 1e-9 && distance >= scene.robot.min_reach_m - 1e-9;
}

void add_layout_variations(Randomization& r) {
  if (r.base_offset_max_m.isZero())
    r.base_offset_max_m = Eigen::Vector2d(kLayoutBaseOffsetM, kLayoutBaseOffsetM);
  if (r.base_yaw_min_rad == 0.0 && r.base_yaw_max_rad == 0.0) {
    r.base_yaw_min_rad = -kLayoutBaseYawRad;
    r.base_yaw_max_rad = kLayoutBaseYawRad;
  }
  if (r.mirror_probability == 0.0) r.mirror_probability = kLayoutMirrorProbability;
  if (r.extra_obstacles.count_max == 0) {
    Randomization::ExtraObstacles& e = r.extra_obstacles;
    e.count_min = kLayoutExtraObstaclesMin;
    e.count_max = kLayoutExtraObstaclesMax;
    e.category = SizeCategory::Small;
    e.size_m = Eigen::Vector3d(kLayoutExtraObstacleSizeXM, kLayoutExtraObstacleSizeYM,
                               kLayoutExtraObstacleSizeZM);
    e.mass_kg = kLayoutExtraObstacleMassKg;
    e.friction = kLayoutExtraObstacleFriction;
  }
}

std::string resolve_data_path(const Scene& scene, const std::string& relative) {
  namespace fs = std::filesystem;
  const fs::path rel(relative);
  if (rel.is_absolute()) {
    if (fs::is_regular_file(rel)) return rel.string();
    throw IoError("file '" + printable(relative) + "' (from scene '" + printable(scene.name) +
                  "') does not exist");
  }
  std::error_code ec;
  fs::path dir = scene.source_file.empty()
                     ? fs::current_path(ec)
                     : fs::absolute(fs::path(scene.source_file), ec).parent_path();
  std::string looked;
  for (; !dir.empty(); dir = dir.parent_path()) {
    const fs::path candidate = dir / rel;
    if (fs::is_regular_file(candidate, ec)) return candidate.lexically_normal().string();
    looked += "\n  " + printable(candidate.string());
    if (dir == dir.parent_path()) break;
  }
  throw IoError("file '" + printable(relative) + "' (from scene '" + printable(scene.name) +
                "') not found; looked for:" + looked);
}

RobotMount default_robot_mount(const Table& table, const std::vector<Cell>& cells, double reach_m,
                               double min_reach_m) {
  double row0_x_table_m = -0.5 * table.size_m.x();  // no cells: at the near edge
  std::size_t row0_cells = 0;
  double sum_x = 0.0;
  for (const Cell& cell : cells)
    if (cell.row == 0) {
      sum_x += cell.centre_table_m.x();
      ++row0_cells;
    }
  if (row0_cells) row0_x_table_m = sum_x / static_cast<double>(row0_cells);
  const double base_x_table_m = row0_x_table_m - (min_reach_m + kDefaultMountClearanceM);
  RobotMount mount;
  mount.x_m = table.x_m + std::cos(table.yaw_rad) * base_x_table_m;
  mount.y_m = table.y_m + std::sin(table.yaw_rad) * base_x_table_m;
  mount.z_m = table.height_m;
  mount.yaw_rad = table.yaw_rad;
  mount.reach_m = reach_m;
  mount.min_reach_m = min_reach_m;
  return mount;
}

}  // namespace foon::sim
