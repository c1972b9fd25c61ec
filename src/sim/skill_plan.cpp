// plan_skill() in the Bullet world: the skills' planner over the Bullet
// world queries (foon/sim/skill_plan.hpp).
#include "foon/sim/skill_plan.hpp"

#include <limits>

#include "foon/sim/bullet_robot.hpp"
#include "foon/sim/bullet_world.hpp"
#include "foon/sim/bullet_world_query.hpp"

namespace foon::sim {

std::optional<SkillPlan> plan_skill(const pddl::PlanStep& action, const SkillContext& context,
                                    const BulletWorld& world, const BulletRobot& robot,
                                    const Eigen::Isometry3d& T_world_tcp_now, std::string& why,
                                    const SkillPlanOptions& options) {
  const BulletWorldQuery world_query(world);
  const BulletRobotQuery robot_query(robot);
  return skills::plan_skill(action, context, world_query, robot_query, T_world_tcp_now, why,
                            options);
}

std::optional<Eigen::Isometry3d> target_frame(const BulletWorld& world, const std::string& name,
                                              const Eigen::Vector3d& p_world_base,
                                              const skills::SkillTuning& tuning) {
  return skills::target_frame(BulletWorldQuery(world), name, p_world_base, tuning);
}

Eigen::VectorXd skill_posture(const BulletRobot& robot) {
  return skills::skill_posture(robot.description(), robot.arm());
}

std::optional<GridCell> BulletContextGeometry::cell_of(const std::string& name) const {
  const Scene& scene = world_.scene();
  if (const Cell* cell = scene.find_cell(name)) return GridCell{cell->row, cell->col};
  if (!world_.object(name)) return std::nullopt;
  const Eigen::Vector3d p = world_.T_world_object(name).translation();
  const Eigen::Isometry3d T_table_world = T_world_table(scene.table).inverse();
  const Eigen::Vector2d p_table = (T_table_world * p).head<2>();
  const Cell* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const Cell& cell : scene.cells) {
    const double d = (cell.centre_table_m - p_table).norm();
    if (d < best) {
      best = d;
      nearest = &cell;
    }
  }
  if (!nearest) return std::nullopt;
  return GridCell{nearest->row, nearest->col};
}

std::string BulletContextGeometry::class_of(const std::string& name) const {
  if (const Cell* cell = world_.scene().find_cell(name))
    return std::string("cell-") + to_string(cell->category);
  if (const WorldObject* o = world_.object(name)) return to_string(o->spec.category);
  return "ingredient";
}

}  // namespace foon::sim
