// The object catalogue (foon/scene/object_catalogue.hpp): YAML to entries,
// every problem collected with its line and column; lookups by type and rule.
#include "foon/scene/object_catalogue.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "foon/error.hpp"
#include "foon/printable.hpp"

namespace foon::sim {
namespace {

std::string shown(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + printable(n.Scalar(), 40) + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

/// The fixed text of a rule and where it must stand: "* bowl" -> " bowl" at the end.
struct Rule {
  bool is_rule = false;
  bool suffix = false;  ///< "* x": the type ends in " x"; "x *": starts with "x "
  std::string fixed;
};

Rule rule_of(const std::string& pattern) {
  Rule r;
  if (pattern.size() > 2 && pattern.compare(0, 2, "* ") == 0) {
    r = {true, true, pattern.substr(1)};
  } else if (pattern.size() > 2 && pattern.compare(pattern.size() - 2, 2, " *") == 0) {
    r = {true, false, pattern.substr(0, pattern.size() - 1)};
  }
  return r;
}

bool rule_matches(const Rule& r, const std::string& type) {
  if (type.size() <= r.fixed.size()) return false;
  return r.suffix ? type.compare(type.size() - r.fixed.size(), r.fixed.size(), r.fixed) == 0
                  : type.compare(0, r.fixed.size(), r.fixed) == 0;
}

class Reader {
 public:
  std::vector<SceneProblem> problems;

  void problem(const YAML::Node& at, const std::string& message) {
    const YAML::Mark m = at.Mark();
    problems.push_back(
        {static_cast<std::size_t>(m.line) + 1, static_cast<std::size_t>(m.column) + 1, message});
  }

  static std::size_t line_of(const YAML::Node& n) {
    return static_cast<std::size_t>(n.Mark().line) + 1;
  }

  /// The entries of a mapping, each key checked against `allowed`.
  bool check_keys(const YAML::Node& n, const std::string& what,
                  const std::set<std::string>& allowed) {
    if (!n.IsMap()) {
      problem(n, what + ": expected a mapping, got " + shown(n));
      return false;
    }
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
      if (allowed.count(key) == 0) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        problem(it->first,
                what + ": unknown key " + shown(it->first) + " (expected one of: " + list + ")");
      } else if (!seen.insert(key).second) {
        problem(it->first, what + ": key '" + key + "' given twice");
      }
    }
    return true;
  }

  std::optional<double> number(const YAML::Node& n, const std::string& what, bool positive) {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
      problem(n, what + ": expected a number, got " + shown(n));
      return std::nullopt;
    }
    if (positive ? !(v > 0.0) : !(v >= 0.0)) {
      problem(n, what + ": must be " + (positive ? "> 0" : ">= 0") + ", got " + n.Scalar());
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::vector<double>> numbers(const YAML::Node& n, const std::string& what,
                                             std::size_t count) {
    if (!n.IsSequence() || n.size() != count) {
      problem(n,
              what + ": expected a list of " + std::to_string(count) + " numbers, got " + shown(n));
      return std::nullopt;
    }
    std::vector<double> out;
    for (const auto& item : n) {
      auto v = number(item, what, true);
      if (!v) return std::nullopt;
      out.push_back(*v);
    }
    return out;
  }

  std::optional<std::string> word(const YAML::Node& n, const std::string& what) {
    if (!n.IsScalar() || n.Scalar().empty()) {
      problem(n, what + ": expected a word, got " + shown(n));
      return std::nullopt;
    }
    return n.Scalar();
  }

  /// A model from the keys of `n` (category, shape, ...); `what` names it.
  std::optional<PhysicalModel> model(const YAML::Node& n, const std::string& what) {
    PhysicalModel m;
    const std::size_t before = problems.size();
    for (const char* key : {"category", "shape", "mass"})
      if (!n[key]) problem(n, what + ": missing key '" + key + "'");
    if (n["category"]) {
      const auto c = n["category"].IsScalar() ? size_category_from_string(n["category"].Scalar())
                                              : std::nullopt;
      if (c)
        m.category = *c;
      else
        problem(n["category"],
                what + ".category: expected small, long or wide, got " + shown(n["category"]));
    }
    if (n["shape"]) {
      const auto shape = word(n["shape"], what + ".shape");
      if (shape && *shape == "box") {
        m.shape.kind = Shape::Kind::Box;
        if (!n["size"])
          problem(n, what + ": a box needs `size: [x, y, z]`");
        else if (auto v = numbers(n["size"], what + ".size", 3))
          m.shape.box_size_m = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
      } else if (shape && *shape == "cylinder") {
        m.shape.kind = Shape::Kind::Cylinder;
        for (const char* key : {"radius", "length"}) {
          if (!n[key]) {
            problem(n, what + ": a cylinder needs `" + key + "`");
            continue;
          }
          const auto v = number(n[key], what + "." + key, true);
          (std::string(key) == "radius" ? m.shape.radius_m : m.shape.length_m) = v.value_or(0.0);
        }
        if (n["axis"]) {
          const auto axis = word(n["axis"], what + ".axis");
          if (axis && *axis == "x")
            m.shape.axis = Shape::Axis::X;
          else if (axis && *axis != "z")
            problem(n["axis"], what + ".axis: expected z or x, got " + shown(n["axis"]));
        }
      } else if (shape) {
        problem(n["shape"], what + ".shape: expected box or cylinder, got " + shown(n["shape"]));
      }
    }
    if (n["mass"]) m.mass_kg = number(n["mass"], what + ".mass", true).value_or(0.0);
    if (n["friction"]) m.friction = number(n["friction"], what + ".friction", false).value_or(0.5);
    if (const YAML::Node c = n["container"]) {
      if (check_keys(c, what + ".container", {"wall", "bottom", "opening"})) {
        ContainerSpec spec;
        for (const char* key : {"wall", "bottom"})
          if (!c[key]) problem(c, what + ".container: missing key '" + key + "'");
        if (c["wall"])
          spec.wall_thickness_m = number(c["wall"], what + ".container.wall", true).value_or(0.0);
        if (c["bottom"])
          spec.bottom_thickness_m =
              number(c["bottom"], what + ".container.bottom", true).value_or(0.0);
        const Eigen::Vector3d ext = m.shape.extents_m();
        spec.opening_m = Eigen::Vector2d(ext.x() - 2 * spec.wall_thickness_m,
                                         ext.y() - 2 * spec.wall_thickness_m);
        if (const YAML::Node op = c["opening"]) {
          if (m.shape.kind == Shape::Kind::Cylinder) {
            if (auto d = number(op, what + ".container.opening", true))
              spec.opening_m = Eigen::Vector2d(*d, *d);
          } else if (auto v = numbers(op, what + ".container.opening", 2)) {
            spec.opening_m = Eigen::Vector2d((*v)[0], (*v)[1]);
          }
        }
        m.container = spec;
      }
    }
    if (problems.size() != before) return std::nullopt;
    return m;
  }
};

const std::set<std::string> kModelKeys = {"category", "shape", "size",     "radius",   "length",
                                          "axis",     "mass",  "friction", "container"};

/// The problems of a model as scene_problems() sees them: the model alone on
/// one cell of its category, far within a robot's reach.
std::vector<std::string> model_problems(const PhysicalModel& m,
                                        const std::map<SizeCategory, Eigen::Vector2d>& cells) {
  const auto cell = cells.find(m.category);
  if (cell == cells.end())
    return {std::string("no cell size for category '") + to_string(m.category) + "' in cell_sizes"};
  Scene s;
  s.name = "catalogue";
  s.table.size_m = Eigen::Vector2d(cell->second.x() + 1.0, cell->second.x() + 1.0);
  s.table.height_m = 0.75;
  s.table.thickness_m = 0.04;
  s.table.grid.cell_size_m = cells;
  s.table.grid.rows.push_back({cell->second.x(), {m.category}, 0});
  s.cells = compute_cells(s.table);
  s.robot.urdf = "robot.urdf";
  s.robot.reach_m = 10.0;
  SceneObject o;
  o.name = "model";
  o.type = "model";
  o.category = m.category;
  o.shape = m.shape;
  o.mass_kg = m.mass_kg;
  o.friction = m.friction;
  o.container = m.container;
  o.cell = s.cells.front().name;
  s.objects.push_back(o);
  std::vector<std::string> out;
  for (const SceneProblem& p : scene_problems(s)) {
    std::string text = p.message;
    const std::string prefix = "object 'model': ";
    if (text.compare(0, prefix.size(), prefix) == 0) text = text.substr(prefix.size());
    out.push_back(text);
  }
  return out;
}

}  // namespace

const char* to_string(CatalogueMatch match) {
  switch (match) {
    case CatalogueMatch::Exact:
      return "exact";
    case CatalogueMatch::ClassRule:
      return "class rule";
    case CatalogueMatch::None:
      return "none";
  }
  return "none";
}

std::string strip_instance_suffix(const std::string& type) {
  const std::size_t hash = type.find('#');
  return hash == std::string::npos ? type : type.substr(0, hash);
}

const PhysicalModel* ObjectCatalogue::role_default(ObjectRole role) const {
  const auto it = defaults_.find(role);
  return it == defaults_.end() ? nullptr : &it->second;
}

Classification ObjectCatalogue::classify(const std::string& type) const {
  Classification c;
  c.type = strip_instance_suffix(type);
  const CatalogueEntry* best = nullptr;
  std::size_t best_fixed = 0;
  for (const CatalogueEntry& e : entries_) {
    if (e.type == c.type) {
      best = &e;
      c.match = CatalogueMatch::Exact;
      break;
    }
    const Rule r = rule_of(e.type);
    if (r.is_rule && rule_matches(r, c.type) && r.fixed.size() > best_fixed) {
      best = &e;
      best_fixed = r.fixed.size();
      c.match = CatalogueMatch::ClassRule;
    }
  }
  c.entry = best;
  c.role = best ? best->role : fallback_role_;
  if (best) c.held_in = best->held_in;
  if (!has_physical_model(c.role)) return c;
  if (best && best->model) {
    c.model = best->model;
  } else if (const auto it = defaults_.find(c.role); it != defaults_.end()) {
    c.model = it->second;
    c.model_from_role_default = true;
  }
  return c;
}

ObjectCatalogue load_object_catalogue_string(const std::string& yaml_text,
                                             const std::string& file_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw CatalogueError(file_name,
                         {{static_cast<std::size_t>(e.mark.line) + 1,
                           static_cast<std::size_t>(e.mark.column) + 1, "YAML syntax: " + e.msg}});
  }
  ObjectCatalogue cat;
  cat.source_file_ = file_name;
  Reader r;
  try {
    if (r.check_keys(root, "catalogue", {"cell_sizes", "fallback_role", "defaults", "objects"})) {
      for (const char* key : {"cell_sizes", "objects"})
        if (!root[key]) r.problem(root, std::string("catalogue: missing key '") + key + "'");
      if (const YAML::Node sizes = root["cell_sizes"];
          sizes && r.check_keys(sizes, "cell_sizes", {"small", "long", "wide"})) {
        for (auto it = sizes.begin(); it != sizes.end(); ++it) {
          const auto category = size_category_from_string(it->first.Scalar());
          if (!category) continue;
          if (auto v = r.numbers(it->second, "cell_sizes." + it->first.Scalar(), 2))
            cat.cell_sizes_[*category] = Eigen::Vector2d((*v)[0], (*v)[1]);
        }
      }
      if (const YAML::Node fallback = root["fallback_role"]) {
        const auto role =
            fallback.IsScalar() ? object_role_from_string(fallback.Scalar()) : std::nullopt;
        if (!role)
          r.problem(fallback, "fallback_role: expected a role, got " + shown(fallback));
        else
          cat.fallback_role_ = *role;
      }
      if (const YAML::Node defaults = root["defaults"]; defaults) {
        if (!defaults.IsMap()) r.problem(defaults, "defaults: expected a mapping of roles");
        for (auto it = defaults.begin(); defaults.IsMap() && it != defaults.end(); ++it) {
          const auto role =
              it->first.IsScalar() ? object_role_from_string(it->first.Scalar()) : std::nullopt;
          const std::string what = "defaults." + (it->first.IsScalar() ? it->first.Scalar() : "?");
          if (!role || !has_physical_model(*role)) {
            r.problem(it->first, what +
                                     ": expected a role with a model (container, shaker, "
                                     "board, cutter, stirrer, utensil, food)");
            continue;
          }
          if (!r.check_keys(it->second, what, kModelKeys)) continue;
          if (auto m = r.model(it->second, what)) {
            for (const std::string& p : model_problems(*m, cat.cell_sizes_))
              r.problem(it->second, what + ": " + p);
            cat.defaults_[*role] = *m;
          }
        }
      }
      const YAML::Node objects = root["objects"];
      if (objects && !objects.IsSequence())
        r.problem(objects, "objects: expected a list of entries, got " + shown(objects));
      std::set<std::string> types;
      for (std::size_t i = 0; objects && objects.IsSequence() && i < objects.size(); ++i) {
        const YAML::Node n = objects[i];
        std::string what = "objects[" + std::to_string(i) + "]";
        if (n.IsMap() && n["type"] && n["type"].IsScalar())
          what = "entry '" + n["type"].Scalar() + "'";
        std::set<std::string> allowed = kModelKeys;
        allowed.insert({"type", "role", "held_in"});
        if (!r.check_keys(n, what, allowed)) continue;
        CatalogueEntry e;
        e.source_line = Reader::line_of(n);
        bool ok = true;
        for (const char* key : {"type", "role"})
          if (!n[key]) {
            r.problem(n, what + ": missing key '" + key + "'");
            ok = false;
          }
        if (n["type"]) {
          if (auto t = r.word(n["type"], what + ".type")) {
            e.type = *t;
            if (!types.insert(e.type).second) r.problem(n["type"], what + ": type given twice");
          } else {
            ok = false;
          }
        }
        if (n["role"]) {
          const auto role =
              n["role"].IsScalar() ? object_role_from_string(n["role"].Scalar()) : std::nullopt;
          if (!role) {
            r.problem(n["role"], what +
                                     ".role: expected container, shaker, board, cutter, "
                                     "stirrer, utensil, food, ingredient or appliance, got " +
                                     shown(n["role"]));
            ok = false;
          } else {
            e.role = *role;
          }
        }
        if (n["held_in"]) {
          e.held_in = r.word(n["held_in"], what + ".held_in");
          if (ok && e.role != ObjectRole::Ingredient)
            r.problem(n["held_in"], what + ": held_in is for ingredients");
        }
        const bool has_model_keys = n["shape"] || n["category"] || n["mass"];
        if (has_model_keys) {
          if (ok && !has_physical_model(e.role)) {
            r.problem(n, what + ": a " + std::string(to_string(e.role)) +
                             " has no physical model (leave out shape, category and mass)");
          } else if (auto m = r.model(n, what)) {
            for (const std::string& p : model_problems(*m, cat.cell_sizes_))
              r.problem(n, what + ": " + p);
            e.model = *m;
          }
        } else {
          for (const char* key : {"size", "radius", "length", "axis", "friction", "container"})
            if (n[key]) r.problem(n[key], what + ": '" + key + "' without a shape");
        }
        cat.entries_.push_back(e);
      }
    }
  } catch (const YAML::Exception& e) {
    r.problems.push_back({static_cast<std::size_t>(e.mark.line) + 1,
                          static_cast<std::size_t>(e.mark.column) + 1, "YAML: " + e.msg});
  }
  if (!r.problems.empty()) throw CatalogueError(file_name, std::move(r.problems));
  return cat;
}

ObjectCatalogue load_object_catalogue_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError("cannot read object catalogue '" + path + "': is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open object catalogue '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError("cannot read object catalogue '" + path + "'");
  return load_object_catalogue_string(ss.str(), path);
}

}  // namespace foon::sim
