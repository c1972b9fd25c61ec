// ScriptedTeacher: the skill planned in the Bullet world, demonstrated by
// skills::demonstrate_plan (foon/skills/plan_demonstration.hpp).
#include "foon/sim/scripted_teacher.hpp"

#include "foon/skills/plan_demonstration.hpp"

namespace foon::sim {

ScriptedTeacher::ScriptedTeacher(const BulletWorld& world, const BulletRobot& robot,
                                 std::function<Eigen::Isometry3d()> T_world_tcp_command,
                                 SkillPlanOptions options, double sample_period_s)
    : world_(world),
      robot_(robot),
      command_(std::move(T_world_tcp_command)),
      options_(options),
      sample_period_s_(sample_period_s) {}

std::optional<Demonstration> ScriptedTeacher::demonstrate(const pddl::PlanStep& action,
                                                          const SkillContext& context,
                                                          std::string& why) {
  const Eigen::Isometry3d start = command_();
  const std::optional<SkillPlan> plan =
      plan_skill(action, context, world_, robot_, start, why, options_);
  if (!plan) return std::nullopt;
  return demonstrate(*plan, start, sample_period_s_);
}

Demonstration ScriptedTeacher::demonstrate(const SkillPlan& plan,
                                           const Eigen::Isometry3d& T_world_tcp_start,
                                           double sample_period_s) {
  return skills::demonstrate_plan(plan, T_world_tcp_start, sample_period_s);
}

}  // namespace foon::sim
