// BulletFaults: faults made by the environment in the Bullet world.
#include "foon/sim/bullet_faults.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "sim/shape_extent.hpp"

namespace foon {
namespace {

constexpr double kDropHeight_m = 0.03;
constexpr double kPerturbImpulse_Ns = 0.4;
constexpr double kTipLean_rad = 1.2;  // about 70 deg
constexpr int kSettleSteps = 1000;    // 1 s at 1 kHz

struct Perceived {
  std::map<std::string, std::vector<std::string>> items_on_cell;
  std::map<std::string, std::string> cell_of;
  std::set<std::string> upright, clear_on_top;
  bool anything_off_table = false;
};

Perceived read(const PredicateSet& atoms, const sim::BulletWorld& world) {
  Perceived p;
  for (const pddl::Atom& a : atoms) {
    if (a.args.size() != 2 && !(a.predicate == "is-upright" && a.args.size() == 1)) continue;
    if (a.predicate == "is-upright") p.upright.insert(a.args[0]);
    if (a.predicate == "on" && a.args[0].rfind("cell_", 0) == 0 && world.object(a.args[1])) {
      p.items_on_cell[a.args[0]].push_back(a.args[1]);
      p.cell_of[a.args[1]] = a.args[0];
    }
    if (a.predicate == "on" && a.args[1] == "air") p.clear_on_top.insert(a.args[0]);
    if (a.predicate == "on" && a.args[0] == "floor") p.anything_off_table = true;
  }
  return p;
}

template <typename T>
const T& draw(const std::vector<T>& from, std::mt19937_64& random) {
  return from[std::uniform_int_distribution<std::size_t>(0, from.size() - 1)(random)];
}

bool named_by(const pddl::PlanStep& action, const std::string& name) {
  return std::find(action.args.begin(), action.args.end(), name) != action.args.end();
}

}  // namespace

std::optional<std::string> BulletFaults::make_fault(FaultKind kind, const pddl::PlanStep& action,
                                                    bool before, std::mt19937_64& random,
                                                    bool* recoverable) {
  if (!fault_eligible(kind, action, before)) return std::nullopt;
  const sim::Scene& scene = world_.scene();
  const Perceived now = read(executor_.perceive(), world_);
  // Items alone on a cell, nothing on them, not named by the action.
  std::vector<std::string> movable;
  for (const auto& [cell, items] : now.items_on_cell)
    if (items.size() == 1 && !named_by(action, items.front()) &&
        now.clear_on_top.count(items.front()) && world_.held_object() != items.front())
      movable.push_back(items.front());
  const auto free_cells = [&](sim::SizeCategory category) {
    std::vector<std::string> out;
    for (const sim::Cell& c : scene.cells)
      if (c.category == category && !now.items_on_cell.count(c.name)) out.push_back(c.name);
    return out;
  };
  // Let `item` go just above `cell`, keeping its orientation.
  const auto drop_onto = [&](const std::string& item, const std::string& cell) {
    const sim::WorldObject* o = world_.object(item);
    const Eigen::AlignedBox3d box = sim::world_aabb(*o->body);
    Eigen::Isometry3d T = world_.T_world_object(item);
    const Eigen::Vector3d target = sim::T_world_cell(scene, cell).translation();
    const double above_bottom = T.translation().z() - box.min().z();
    T.translation() =
        Eigen::Vector3d(target.x(), target.y(), target.z() + above_bottom + kDropHeight_m);
    world_.set_T_world_object(item, T);
    o->body->activate(true);
  };

  std::string description;
  std::string tipped;
  switch (kind) {
    case FaultKind::Slip:
    case FaultKind::Perturb: {
      const std::optional<std::string> held = world_.held_object();
      if (!held || !robot_.holding()) return std::nullopt;
      if (kind == FaultKind::Slip) {
        robot_.open_gripper();
        description = "the grasp broke: " + *held + " fell";
      } else {
        const double angle = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(random);
        btRigidBody* body = world_.object(*held)->body;
        body->activate(true);
        body->applyCentralImpulse(btVector3(std::cos(angle), std::sin(angle), 0.0) *
                                  kPerturbImpulse_Ns);
        description = "pushed the held " + *held;
      }
      break;
    }
    case FaultKind::Knock: {
      std::vector<std::string> candidates;
      for (const std::string& item : movable)
        if (!free_cells(world_.object(item)->spec.category).empty()) candidates.push_back(item);
      if (candidates.empty()) return std::nullopt;
      const std::string item = draw(candidates, random);
      const std::string to = draw(free_cells(world_.object(item)->spec.category), random);
      description = "knocked " + item + " from " + now.cell_of.at(item) + " to " + to;
      drop_onto(item, to);
      break;
    }
    case FaultKind::Block: {
      if (action.args.size() < 2 || now.items_on_cell.count(action.args[1])) return std::nullopt;
      // An obstacle (not a container) of the target cell's size: the cell it
      // leaves is one the held item can go to.
      const auto cell = std::find_if(scene.cells.begin(), scene.cells.end(),
                                     [&](const sim::Cell& c) { return c.name == action.args[1]; });
      if (cell == scene.cells.end()) return std::nullopt;
      std::vector<std::string> candidates;
      for (const std::string& item : movable)
        if (world_.object(item)->spec.category == cell->category &&
            !world_.object(item)->spec.is_container())
          candidates.push_back(item);
      if (candidates.empty()) return std::nullopt;
      const std::string item = draw(candidates, random);
      description = "dropped " + item + " (from " + now.cell_of.at(item) + ") onto the target " +
                    action.args[1];
      drop_onto(item, action.args[1]);
      break;
    }
    case FaultKind::Tip: {
      std::vector<std::string> candidates;
      for (const std::string& item : movable) {
        const sim::WorldObject* o = world_.object(item);
        if (o->spec.is_container() && o->spec.category == sim::SizeCategory::Small &&
            now.upright.count(item))
          candidates.push_back(item);
      }
      if (candidates.empty()) return std::nullopt;
      tipped = draw(candidates, random);
      // Leaned past its tipping point about a random horizontal axis through
      // its centre, bottom just above the table, and let go: it falls.
      const double angle = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(random);
      const Eigen::Vector3d axis(std::cos(angle), std::sin(angle), 0.0);
      Eigen::Isometry3d T = world_.T_world_object(tipped);
      const double table_z = world_.T_world_table().translation().z();
      T.linear() = Eigen::AngleAxisd(kTipLean_rad, axis).toRotationMatrix() * T.linear();
      world_.set_T_world_object(tipped, T);
      const double lowest = sim::world_aabb(*world_.object(tipped)->body).min().z();
      T.translation().z() += table_z + 0.01 - lowest;
      world_.set_T_world_object(tipped, T);
      world_.object(tipped)->body->activate(true);
      description = "pushed " + tipped + " over";
      break;
    }
  }
  world_.step(kSettleSteps);
  const Perceived after = read(executor_.perceive(), world_);
  if (!tipped.empty()) {
    if (after.upright.count(tipped)) {
      description += "; it stayed upright";
    } else {
      const std::vector<std::string> spilled = executor_.spill(tipped);
      if (spilled.empty()) {
        description += " (empty)";
      } else {
        description += "; spilled";
        for (const std::string& s : spilled) description += " " + s;
        if (recoverable) *recoverable = false;
      }
    }
  }
  if (after.anything_off_table) {
    description += "; something fell off the table";
    if (recoverable) *recoverable = false;
  }
  return description;
}

}  // namespace foon
