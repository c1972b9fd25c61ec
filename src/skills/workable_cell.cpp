// find_workable_cell(): where a skill would work (foon/skills/workable_cell.hpp).
#include "foon/skills/workable_cell.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace foon::skills {
namespace {

/// The world as it is, one object shifted horizontally (its orientation kept).
class ShiftedWorld : public WorldQuery {
 public:
  ShiftedWorld(const WorldQuery& world, std::string name, const Eigen::Vector3d& shift_world_m)
      : world_(world), name_(std::move(name)), shift_(shift_world_m) {}
  const sim::Scene& scene() const override { return world_.scene(); }
  const std::vector<ObjectView>& objects() const override { return world_.objects(); }
  const ObjectView* object(const std::string& name) const override { return world_.object(name); }
  Eigen::Isometry3d T_world_object(const std::string& name) const override {
    Eigen::Isometry3d T = world_.T_world_object(name);
    if (name == name_) T.translation() += shift_;
    return T;
  }
  const std::optional<std::string>& held_object() const override { return world_.held_object(); }
  double top_z(const std::string& name) const override { return world_.top_z(name); }
  double bottom_z(const std::string& name) const override { return world_.bottom_z(name); }
  Eigen::AlignedBox3d world_aabb(const std::string& name) const override {
    Eigen::AlignedBox3d box = world_.world_aabb(name);
    if (name == name_) box.translate(shift_);
    return box;
  }

 private:
  const WorldQuery& world_;
  std::string name_;
  Eigen::Vector3d shift_;
};

bool moves_receiver(Skill skill) {
  return skill == Skill::Pour || skill == Skill::Sprinkle || skill == Skill::Stir ||
         skill == Skill::Insert || skill == Skill::PlaceInContainer;
}

}  // namespace

std::string relocatable_object(const pddl::PlanStep& action) {
  const std::optional<Skill> skill = skill_of(action.action);
  if (!skill || action.args.size() != skill_arity(*skill)) return "";
  if (*skill == Skill::Place) return action.args[0];
  if (moves_receiver(*skill)) return action.args[1];
  return "";
}

std::optional<WorkableCell> find_workable_cell(const pddl::PlanStep& action,
                                               const SkillContext& context, const WorldQuery& world,
                                               const RobotQuery& robot,
                                               const Eigen::Isometry3d& T_world_tcp_now,
                                               const std::vector<std::string>& free_cells,
                                               const SkillPlanOptions& options) {
  const std::string object = relocatable_object(action);
  if (object.empty() || !world.object(object)) return std::nullopt;
  const bool place = skill_of(action.action) == Skill::Place;
  const sim::Scene& scene = world.scene();
  const Eigen::Vector3d p_base = robot.T_world_base().translation();
  const double r_mid_m = 0.5 * (scene.robot.min_reach_m + scene.robot.reach_m);
  std::vector<std::pair<double, std::string>> ranked;  // |r - r_mid| (m), cell
  for (const std::string& name : free_cells) {
    if (!scene.find_cell(name)) continue;
    const Eigen::Vector3d p = sim::T_world_cell(scene, name).translation();
    ranked.emplace_back(std::abs((p - p_base).head<2>().norm() - r_mid_m), name);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  SkillPlanOptions reach_only = options;
  reach_only.check_collisions = false;
  reach_only.trace = nullptr;
  WorkableCell found{object, "", 0};
  for (const auto& [distance_m, cell] : ranked) {
    (void)distance_m;
    ++found.cells_tried;
    std::string why;
    std::optional<SkillPlan> plan;
    if (place) {
      pddl::PlanStep elsewhere = action;
      elsewhere.args[1] = cell;
      plan = plan_skill(elsewhere, context, world, robot, T_world_tcp_now, why, reach_only);
    } else {
      Eigen::Vector3d shift =
          sim::T_world_cell(scene, cell).translation() - world.T_world_object(object).translation();
      shift.z() = 0.0;
      const ShiftedWorld shifted(world, object, shift);
      plan = plan_skill(action, context, shifted, robot, T_world_tcp_now, why, reach_only);
    }
    if (plan && plan->arm_can_follow) {
      found.cell = cell;
      return found;
    }
  }
  return std::nullopt;
}

}  // namespace foon::skills
