// foon::sim::plan_skill(): the skills' planner (foon/skills/skill_plan.hpp)
// in a Bullet world: the world and robot answer the skills' queries through
// BulletWorldQuery and BulletRobotQuery (foon/sim/bullet_world_query.hpp).
// The plan types are the skills' (aliased here for the Bullet callers).
//
// Also the Bullet world's names for action contexts (BulletContextGeometry).
//
// Frames: world. Units: metres, radians, seconds. Failures are results
// (nullopt with `why`); throws nothing for a valid world.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "foon/motion/action_context.hpp"
#include "foon/pddl/plan.hpp"
#include "foon/skill_executor.hpp"
#include "foon/skills/skill.hpp"
#include "foon/skills/skill_plan.hpp"

namespace foon::sim {

class BulletWorld;
class BulletRobot;

using skills::action_target;
using skills::SegmentCheck;
using skills::Skill;
using skills::skill_of;
using skills::SkillKeypoint;
using skills::SkillPlan;
using skills::SkillPlanOptions;
using skills::SkillRhythm;

/// skills::plan_skill in the Bullet world with the Bullet robot.
std::optional<SkillPlan> plan_skill(const pddl::PlanStep& action, const SkillContext& context,
                                    const BulletWorld& world, const BulletRobot& robot,
                                    const Eigen::Isometry3d& T_world_tcp_now, std::string& why,
                                    const SkillPlanOptions& options = {});

/// skills::target_frame in the Bullet world; nullopt for an unknown name.
std::optional<Eigen::Isometry3d> target_frame(const BulletWorld& world, const std::string& name,
                                              const Eigen::Vector3d& p_world_base,
                                              const skills::SkillTuning& tuning = {});

/// skills::skill_posture of the robot (its description and arm).
Eigen::VectorXd skill_posture(const BulletRobot& robot);

/// The world's names for action contexts: cells and objects by cell (an
/// object's cell: the cell nearest its centre), classes "small" / "long" /
/// "wide" for items, "cell-small" ... for cells, "ingredient" otherwise.
class BulletContextGeometry : public ContextGeometry {
 public:
  explicit BulletContextGeometry(const BulletWorld& world) : world_(world) {}
  std::string target_of(const pddl::PlanStep& action) const override {
    return action_target(action);
  }
  std::optional<GridCell> cell_of(const std::string& name) const override;
  std::string class_of(const std::string& name) const override;

 private:
  const BulletWorld& world_;
};

}  // namespace foon::sim
