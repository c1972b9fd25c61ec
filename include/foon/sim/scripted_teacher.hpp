// foon::sim::ScriptedTeacher: the simulation's Demonstrator. For a micro
// action it plans the skill's keypoints from the objects' geometry
// (plan_skill) and demonstrates a smooth Cartesian path through them: each
// segment a minimum-jerk profile (position along the straight line,
// orientation by slerp) from the previous keypoint (the first from the
// commanded tcp pose), sampled every sample_period_s, as T_target_tcp; a
// stir's periodic part as one period of tcp positions in the target frame.
// The path synthesis needs no simulation: skills::demonstrate_plan
// (foon/skills/plan_demonstration.hpp); this class adds the Bullet world.
// Outcomes are values: an action it cannot plan gives std::nullopt and why.
#pragma once

#include <functional>

#include "foon/demonstrator.hpp"
#include "foon/sim/skill_plan.hpp"

namespace foon::sim {

class BulletWorld;
class BulletRobot;

class ScriptedTeacher : public Demonstrator {
 public:
  /// `T_world_tcp_command` gives where the robot's commanded tcp is now.
  ScriptedTeacher(const BulletWorld& world, const BulletRobot& robot,
                  std::function<Eigen::Isometry3d()> T_world_tcp_command,
                  SkillPlanOptions options = {}, double sample_period_s = 0.01);

  std::optional<Demonstration> demonstrate(const pddl::PlanStep& action,
                                           const SkillContext& context, std::string& why) override;

  /// The demonstration of an already planned skill from `T_world_tcp_start`
  /// (skills::demonstrate_plan).
  static Demonstration demonstrate(const SkillPlan& plan,
                                   const Eigen::Isometry3d& T_world_tcp_start,
                                   double sample_period_s);

 private:
  const BulletWorld& world_;
  const BulletRobot& robot_;
  std::function<Eigen::Isometry3d()> command_;
  SkillPlanOptions options_;
  double sample_period_s_;
};

}  // namespace foon::sim
