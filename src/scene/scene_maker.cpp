// make_scene() (foon/scene/scene_maker.hpp): the recipe's start objects as
// items and contents, a grid of cells within the robot's reach, the items
// on the cells.
#include "foon/scene/scene_maker.hpp"

#include "foon/planning/kitchen_reading.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "foon/error.hpp"
#include "foon/planning/macro_translator.hpp"
#include "scene/scene_rng.hpp"

namespace foon::sim {
namespace {

constexpr double kMargin_m = 0.02;
constexpr double kGap_m = 0.01;
constexpr double kTableHeight_m = 0.75;
constexpr double kTableThickness_m = 0.04;
/// Cell centres this far inside the robot's min_reach and reach.
constexpr double kInnerClearance_m = 0.01;
constexpr double kOuterClearance_m = 0.02;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// Relative objects that are not objects of the scene.
bool is_place(const std::string& name) {
  const std::string n = lower(name);
  return n == "table" || n == "surface" || n == "hand" || n == "air" || n == "floor";
}

std::optional<std::string> relative_of(const ObjectNode& node, const char* state) {
  for (const ObjectState& s : node.states)
    if (lower(s.name) == state && s.relative_object && !s.relative_object->empty())
      return *s.relative_object;
  return std::nullopt;
}

std::vector<std::string> contains_of(const ObjectNode& node) {
  for (const ObjectState& s : node.states)
    if (lower(s.name) == "contains" && s.ingredients) return *s.ingredients;
  return {};
}

/// One item to be made.
struct Planned {
  std::string type;  ///< with instance suffix
  Classification cls;
  std::vector<std::string> contents;
  std::optional<std::string> support;  ///< the type it stands on
};

/// The containers (types, with instance suffix) some node of the recipe puts
/// a food item with a body of its own into (`in [C]`, or C `contains {x}`).
std::set<std::string> food_receivers(const FoonGraph& recipe, const ObjectCatalogue& catalogue) {
  const auto is_food_item = [&](const std::string& type) {
    const Classification c = catalogue.classify(type);
    return c.role == ObjectRole::Food && c.model.has_value();
  };
  std::set<std::string> out;
  for (const ObjectNode& node : recipe.objects()) {
    const std::optional<std::string> in = relative_of(node, "in");
    if (in && is_food_item(node.type)) out.insert(*in);
    for (const std::string& x : contains_of(node))
      if (is_food_item(x)) out.insert(node.type);
  }
  return out;
}

/// The catalogue's first wide container model (an entry's own), if any.
std::optional<PhysicalModel> wide_container_model(const ObjectCatalogue& catalogue) {
  for (const CatalogueEntry& e : catalogue.entries())
    if (e.role == ObjectRole::Container && e.model && e.model->container &&
        e.model->category == SizeCategory::Wide)
      return e.model;
  return std::nullopt;
}

struct Grid {
  std::vector<GridSpec::Row> rows;
  double base_to_edge_m = 0.0;       ///< robot base axis to the table's -x edge
  double width_m = 0.0;              ///< of the widest row
  std::map<SizeCategory, int> left;  ///< cells that found no row
};

/// Width along the row (table y) and depth needed of a cell of `c` in a row `depth` deep.
double cell_width(const std::map<SizeCategory, Eigen::Vector2d>& sizes, SizeCategory c,
                  double depth) {
  const Eigen::Vector2d& s = sizes.at(c);
  if (c == SizeCategory::Long && depth + 1e-9 < s.x()) return s.x();  // along the row
  return s.y();
}

/// A shallow row holds small cells and long cells along it; a deep one also
/// wide cells, and long cells across it.
double row_depth(bool shallow, const std::map<SizeCategory, Eigen::Vector2d>& sizes) {
  double depth = 0.0;
  for (const auto& [c, s] : sizes) {
    if (shallow && c == SizeCategory::Wide) continue;
    depth = std::max(depth, c == SizeCategory::Long && shallow ? s.y() : s.x());
  }
  return depth;
}

/// Fills one row of the given kind `start_m` from the base axis (its near
/// edge) with the needed cells, in priority order, as many as keep every cell
/// centre within `outer_m`; an empty row when none fits.
GridSpec::Row fill_row(bool shallow, double start_m, std::map<SizeCategory, int>& needed,
                       const std::map<SizeCategory, Eigen::Vector2d>& sizes, double outer_m,
                       double& width_m) {
  const std::vector<SizeCategory> order =
      shallow
          ? std::vector<SizeCategory>{SizeCategory::Small, SizeCategory::Long}
          : std::vector<SizeCategory>{SizeCategory::Wide, SizeCategory::Long, SizeCategory::Small};
  GridSpec::Row row;
  row.depth_m = row_depth(shallow, sizes);
  width_m = 0.0;
  const double centre_m = start_m + row.depth_m / 2.0;
  if (centre_m > outer_m) return row;
  const double half_span = std::sqrt(outer_m * outer_m - centre_m * centre_m);
  double narrowest = 1e9;
  for (SizeCategory c : order) {
    if (!sizes.count(c)) continue;
    const double w = cell_width(sizes, c, row.depth_m);
    while (needed[c] > 0) {
      const double t = width_m + (row.cells.empty() ? 0.0 : kGap_m) + w;
      const double n = std::min(narrowest, w);
      // Any cell may end up at an end of the row: the narrowest is the worst case.
      if (t / 2.0 - n / 2.0 > half_span + 1e-9) break;
      width_m = t;
      narrowest = n;
      row.cells.push_back(c);
      --needed[c];
    }
  }
  return row;
}

int count_left(const std::map<SizeCategory, int>& needed) {
  int n = 0;
  for (const auto& [c, k] : needed) n += k;
  return n;
}

/// Fewer cells without a row (on a tie the first layout tried stays: a
/// shallow row before a deep one, as in data/scenes/*.yaml).
bool better_grid(const Grid& a, const Grid& b) { return count_left(a.left) < count_left(b.left); }

/// The rows from `start_m` on: each row shallow or deep, whichever makes the
/// better grid (better_grid; shallow first on a tie).
Grid best_rows(double start_m, const std::map<SizeCategory, int>& needed,
               const std::map<SizeCategory, Eigen::Vector2d>& sizes, double outer_m) {
  Grid best;
  best.left = needed;
  if (count_left(needed) == 0) return best;
  bool found = false;
  for (bool shallow : {true, false}) {
    std::map<SizeCategory, int> rest = needed;
    double width = 0.0;
    GridSpec::Row row = fill_row(shallow, start_m, rest, sizes, outer_m, width);
    if (row.cells.empty()) continue;
    Grid g = best_rows(start_m + row.depth_m + kGap_m, rest, sizes, outer_m);
    g.rows.insert(g.rows.begin(), row);
    g.width_m = std::max(g.width_m, width);
    const bool better = !found || better_grid(g, best);
    if (better) best = g;
    found = true;
  }
  return best;
}

Grid make_grid(const std::map<SizeCategory, int>& needed,
               const std::map<SizeCategory, Eigen::Vector2d>& sizes, double inner_m,
               double outer_m) {
  // Row 0's centre at inner_m; its depth fixes where the robot stands.
  Grid best;
  bool found = false;
  for (bool shallow : {true, false}) {
    const double depth = row_depth(shallow, sizes);
    Grid g = best_rows(inner_m - depth / 2.0, needed, sizes, outer_m);
    if (g.rows.empty() || row_depth(shallow, sizes) != g.rows.front().depth_m) continue;
    g.base_to_edge_m = inner_m - kMargin_m - depth / 2.0;
    const bool better = !found || better_grid(g, best);
    if (better) best = g;
    found = true;
  }
  for (auto it = best.left.begin(); it != best.left.end();)
    it = it->second > 0 ? std::next(it) : best.left.erase(it);
  return best;
}

std::string unique_name(const std::string& base, std::set<std::string>& taken) {
  std::string name = base;
  if (name == "air" || name == "hand" || name == "table" || name == "floor" ||
      name.rfind("cell_", 0) == 0)
    name = "item_" + name;
  const std::string stem = name;
  for (int k = 2; taken.count(name); ++k) name = stem + "_" + std::to_string(k);
  taken.insert(name);
  return name;
}

}  // namespace

const char* to_string(MadeType::Use use) {
  switch (use) {
    case MadeType::Use::Item:
      return "item";
    case MadeType::Use::Contents:
      return "contents";
    case MadeType::Use::LeftOutAppliance:
      return "left out (appliance)";
    case MadeType::Use::LeftOutNoCell:
      return "left out (no cell within reach)";
    case MadeType::Use::LeftOutNoModel:
      return "left out (no physical model)";
  }
  return "item";
}

MadeScene make_scene(const FoonGraph& recipe, const ObjectCatalogue& catalogue,
                     const SceneMakerOptions& options) {
  const std::vector<NodeIndex> starts = options.start_nodes.value_or(recipe.start_nodes());
  for (NodeIndex i : starts)
    if (i >= recipe.objects().size())
      throw InputError("make_scene: start node " + std::to_string(i) +
                       " is not a node (the recipe has " + std::to_string(recipe.objects().size()) +
                       ")");
  MadeScene out;
  std::map<std::string, std::size_t> type_index;
  const auto note = [&](const std::string& type, MadeType::Use use) -> MadeType& {
    auto it = type_index.find(type);
    if (it == type_index.end()) {
      it = type_index.emplace(type, out.types.size()).first;
      out.types.push_back({type, catalogue.classify(type), use});
    } else if (use == MadeType::Use::Item) {
      out.types[it->second].use = use;
    }
    return out.types[it->second];
  };
  const auto container_model = [&](const std::string& type) {
    const Classification c = catalogue.classify(type);
    return c.model && c.model->container && c.role != ObjectRole::Appliance;
  };

  // Containers holding ingredients by the start nodes' `contains {...}`.
  std::vector<Planned> planned;
  std::map<std::string, std::size_t> item_of_type;     // non-container items by type
  std::set<std::pair<std::string, std::string>> held;  // (container type, ingredient)
  const auto add_container = [&](const std::string& type, std::vector<std::string> contents) {
    for (Planned& p : planned)
      if (p.type == type && p.contents == contents) return;
    planned.push_back({type, catalogue.classify(type), contents, std::nullopt});
    for (const std::string& c : contents) held.insert({type, lower(c)});
  };
  for (NodeIndex i : starts) {
    const ObjectNode& node = recipe.object(i);
    const std::vector<std::string> contents = contains_of(node);
    if (!contents.empty() && container_model(node.type)) {
      note(node.type, MadeType::Use::Item);
      add_container(node.type, contents);
    }
  }
  // Everything else.
  for (NodeIndex i : starts) {
    const ObjectNode& node = recipe.object(i);
    const Classification cls = catalogue.classify(node.type);
    if (cls.role == ObjectRole::Appliance || is_place(node.type)) {
      note(node.type, MadeType::Use::LeftOutAppliance);
      continue;
    }
    if (!contains_of(node).empty() && container_model(node.type)) continue;  // made above
    const bool edible = cls.role == ObjectRole::Food || cls.role == ObjectRole::Ingredient;
    const std::optional<std::string> in = relative_of(node, "in");
    if (edible && in && !is_place(*in) && container_model(*in)) {
      note(node.type, MadeType::Use::Contents);
      note(*in, MadeType::Use::Item);
      if (!held.count({*in, lower(node.type)})) add_container(*in, {node.type});
      continue;
    }
    if (!cls.model) {
      // An ingredient on its own: in a new container of its held_in type.
      const std::string holder = cls.held_in.value_or("bowl");
      if (edible && container_model(holder)) {
        note(node.type, MadeType::Use::Contents);
        note(holder, MadeType::Use::Item);
        bool already = false;
        for (const Planned& p : planned)
          already = already ||
                    std::find(p.contents.begin(), p.contents.end(), node.type) != p.contents.end();
        if (!already) add_container(holder, {node.type});
      } else {
        note(node.type, MadeType::Use::LeftOutNoModel);
      }
      continue;
    }
    note(node.type, MadeType::Use::Item);
    if (item_of_type.count(node.type)) continue;
    bool is_container_item = false;
    for (const Planned& p : planned) is_container_item = is_container_item || p.type == node.type;
    if (is_container_item && cls.model->container) {
      // An empty one besides those holding ingredients.
      add_container(node.type, {});
      continue;
    }
    Planned p{node.type, cls, {}, std::nullopt};
    const std::optional<std::string> on = relative_of(node, "on");
    if (on && !is_place(*on)) p.support = *on;
    item_of_type[node.type] = planned.size();
    planned.push_back(p);
  }

  // The micro domain puts food items into wide containers only
  // (place-in-container): a container that receives one is made wide.
  const std::set<std::string> receivers = food_receivers(recipe, catalogue);
  const std::optional<PhysicalModel> wide = wide_container_model(catalogue);
  for (Planned& p : planned)
    if (wide && receivers.count(p.type) && p.cls.model && p.cls.model->container &&
        p.cls.model->category != SizeCategory::Wide)
      p.cls.model = wide;

  // Names, objects.
  std::set<std::string> taken;
  Scene& scene = out.scene;
  scene.name = options.scene_name;
  for (const Planned& p : planned) {
    SceneObject o;
    std::string base = MacroTranslator::sanitize(p.type);
    if (!p.contents.empty()) base += "_" + MacroTranslator::sanitize(p.contents.front());
    o.name = unique_name(base, taken);
    o.type = strip_instance_suffix(p.type);
    if (o.type != p.type) o.foon_name = p.type;
    const PhysicalModel& m = *p.cls.model;
    o.category = m.category;
    o.shape = m.shape;
    o.mass_kg = m.mass_kg;
    o.friction = m.friction;
    o.container = m.container;
    o.contents = p.contents;
    o.role = p.cls.role;
    scene.objects.push_back(o);
  }
  // Stacking: on the first item of the support's type that stands on a cell
  // and carries nothing yet.
  std::set<std::size_t> carrying;
  std::vector<bool> stacked(planned.size(), false);
  for (std::size_t i = 0; i < planned.size(); ++i) {
    if (!planned[i].support) continue;
    for (std::size_t j = 0; j < planned.size(); ++j) {
      if (j == i || planned[j].type != *planned[i].support || carrying.count(j) || stacked[j] ||
          carrying.count(i))
        continue;
      scene.objects[i].on_object = scene.objects[j].name;
      stacked[i] = true;
      carrying.insert(j);
      break;
    }
  }

  // The grid.
  const double inner = options.min_reach_m + kInnerClearance_m;
  const double outer = options.reach_m - kOuterClearance_m;
  std::map<SizeCategory, int> needed;
  for (std::size_t i = 0; i < planned.size(); ++i)
    if (!stacked[i]) ++needed[scene.objects[i].category];
  if (needed.empty()) needed[SizeCategory::Small] = 1;  // a table needs a cell
  const std::map<SizeCategory, Eigen::Vector2d>& sizes = catalogue.cell_sizes();
  Grid grid = make_grid(needed, sizes, inner, outer);
  SceneRng rng(options.seed);
  for (GridSpec::Row& row : grid.rows) rng.shuffle(row.cells);

  double depth = 2 * kMargin_m;
  for (std::size_t r = 0; r < grid.rows.size(); ++r)
    depth += grid.rows[r].depth_m + (r > 0 ? kGap_m : 0.0);
  const auto up_to_cm = [](double v) { return std::ceil(v * 100.0 - 1e-6) / 100.0; };
  Table& table = scene.table;
  table.size_m = Eigen::Vector2d(up_to_cm(std::max(depth, 0.2)),
                                 up_to_cm(std::max(grid.width_m + 2 * kMargin_m, 0.3)));
  table.height_m = kTableHeight_m;
  table.thickness_m = kTableThickness_m;
  table.grid.margin_m = kMargin_m;
  table.grid.gap_m = kGap_m;
  table.grid.cell_size_m = sizes;
  table.grid.rows = grid.rows;
  scene.cells = compute_cells(table);

  RobotMount& robot = scene.robot;
  out.robot_package = options.robot_package;
  robot.urdf = "robots/" + options.robot_package + "/" + options.robot_package + ".urdf";
  // To 0.1 mm, so that the file reads "-0.56" (row 0 keeps its clearance from min_reach).
  robot.x_m = std::round((-table.size_m.x() / 2.0 - grid.base_to_edge_m) * 1e4) / 1e4;
  robot.z_m = kTableHeight_m;
  robot.reach_m = options.reach_m;
  robot.min_reach_m = options.min_reach_m;

  // Objects on cells: per category, the cells in (shuffled) row order, the
  // objects in a drawn order.
  std::map<SizeCategory, std::vector<std::string>> free_cells;
  for (const Cell& c : scene.cells) free_cells[c.category].push_back(c.name);
  std::map<SizeCategory, std::vector<std::size_t>> by_category;
  for (std::size_t i = 0; i < planned.size(); ++i)
    if (!stacked[i]) by_category[scene.objects[i].category].push_back(i);
  std::set<std::string> left_names;
  // With more objects than cells, those the recipe's units use most keep a
  // cell (the order of the plan on a tie).
  std::map<std::string, int> uses;
  for (const FunctionalUnit& unit : recipe.units())
    for (const UnitObject& input : unit.inputs) ++uses[lower(recipe.object(input.node).type)];
  const auto use_count = [&](std::size_t i) {
    int n = uses[lower(planned[i].type)];
    for (const std::string& c : planned[i].contents) n += uses[lower(c)];
    return n;
  };
  for (auto& [category, indices] : by_category) {
    const std::vector<std::string>& cells = free_cells[category];
    if (indices.size() > cells.size()) {
      std::stable_sort(indices.begin(), indices.end(),
                       [&](std::size_t a, std::size_t b) { return use_count(a) > use_count(b); });
      for (std::size_t k = cells.size(); k < indices.size(); ++k)
        left_names.insert(scene.objects[indices[k]].name);
      indices.resize(cells.size());
    }
    rng.shuffle(indices);
    for (std::size_t k = 0; k < indices.size(); ++k) scene.objects[indices[k]].cell = cells[k];
  }
  // Left out: the items without a cell and whatever stands on them.
  for (bool changed = true; changed;) {
    changed = false;
    for (const SceneObject& o : scene.objects)
      if (!o.on_object.empty() && left_names.count(o.on_object) && !left_names.count(o.name)) {
        left_names.insert(o.name);
        changed = true;
      }
  }
  std::vector<SceneObject> kept;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (left_names.count(scene.objects[i].name)) {
      out.left_out.push_back(planned[i].type);
      auto it = type_index.find(planned[i].type);
      if (it != type_index.end()) out.types[it->second].use = MadeType::Use::LeftOutNoCell;
    } else {
      kept.push_back(scene.objects[i]);
    }
  }
  scene.objects = kept;

  if (options.randomization_yaw_rad > 0.0) {
    scene.randomization.shuffle = true;
    scene.randomization.yaw_min_rad = -options.randomization_yaw_rad;
    scene.randomization.yaw_max_rad = options.randomization_yaw_rad;
  }
  validate_scene(scene);
  return out;
}

MadeScene make_recipe_scene(const FoonGraph& recipe, const ObjectCatalogue& catalogue,
                            const SceneMakerOptions& options) {
  const KitchenReading reading = read_as_cook(recipe);
  SceneMakerOptions read_options = options;
  read_options.start_nodes = reading.start_nodes;
  return make_scene(reading.graph, catalogue, read_options);
}

}  // namespace foon::sim
