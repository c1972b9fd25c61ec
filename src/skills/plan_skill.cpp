// plan_skill(): the skill families under the declared strategies
// (foon/skills/skill_plan.hpp).
#include <algorithm>
#include <map>
#include <ostream>

#include "skills/skill_geometry.hpp"

namespace foon::skills {
namespace {

using detail::Geometry;

std::optional<SkillPlan> plan_family(Skill skill, const pddl::PlanStep& action,
                                     const SkillContext& context, const Geometry& g,
                                     const Eigen::Isometry3d& now, std::string& why) {
  switch (skill) {
    case Skill::PickFromCell:
    case Skill::PickFromObject:
    case Skill::PickFromBoard:
      return detail::plan_pick(action, context, g, now, why);
    case Skill::Place:
    case Skill::PlaceOnBoard:
    case Skill::PlaceInContainer:
      return detail::plan_place(action, skill, g, now, why);
    case Skill::Insert:
      return detail::plan_insert(action, g, now, why);
    case Skill::Pour:
    case Skill::Sprinkle:
      return detail::plan_pour(action, skill, g, now, why);
    case Skill::Stir:
      return detail::plan_stir(action, g, now, why);
    case Skill::Slice:
    case Skill::Dice:
    case Skill::Chop:
      return detail::plan_cut(action, skill, g, now, why);
    case Skill::Rotate:
      return detail::plan_rotate(action, g, now, why);
  }
  return std::nullopt;
}

/// The options a strategy plans with.
SkillPlanOptions apply(const PlanStrategy& strategy, const SkillPlanOptions& options,
                       const RobotQuery& robot) {
  SkillPlanOptions out = options;
  out.tuning.transport_clearance_m += strategy.more_clearance_m;
  if (strategy.turn_with_azimuth) out.turn_with_azimuth = true;
  if (strategy.elbow_posture_rad) {
    out.posture = skill_posture(robot.description(), robot.arm());
    out.posture[robot.description().elbow_joint] = *strategy.elbow_posture_rad;
  }
  if (!strategy.check_collisions) out.check_collisions = false;
  if (strategy.joint_space) out.joint_space_transports = true;
  return out;
}

/// One skill planned under the strategies in turn.
class StrategySearch {
 public:
  StrategySearch(Skill skill, const pddl::PlanStep& action, const SkillContext& context,
                 const WorldQuery& world, const RobotQuery& robot, const Eigen::Isometry3d& now,
                 std::string& why)
      : skill_(skill),
        action_(action),
        context_(context),
        world_(world),
        robot_(robot),
        now_(now),
        why_(why) {}

  /// The skill planned with `options` under `strategy`, and whether the arm
  /// can follow it (free of collisions when the options check them).
  std::pair<std::optional<SkillPlan>, bool> plan(const std::string& strategy,
                                                 const SkillPlanOptions& options) {
    Geometry g{
        world_,     robot_,     options, robot_.T_world_base().translation(), world_.table_top_z(),
        &blockers_, &rejected_, strategy};
    const std::size_t rejected_before = rejected_.size();
    std::optional<SkillPlan> plan = plan_family(skill_, action_, context_, g, now_, why_);
    if (!plan) {
      rejected_.push_back(RejectedCandidate{strategy, "every candidate", why_, ""});
      return {std::nullopt, false};
    }
    plan->skill = skill_;
    plan->strategy = strategy;
    // The skill's own checks have recorded why its candidates failed; record
    // the verdict on the plan only when they recorded none.
    const Verdict verdict = detail::follow_and_attach_joint_paths(g, now_, *plan);
    if (verdict.kind != Verdict::Kind::Feasible && rejected_.size() == rejected_before)
      rejected_.push_back(
          RejectedCandidate{strategy, "the skill's plan", verdict.reason, verdict.blocking_object});
    return {std::move(plan), verdict.kind == Verdict::Kind::Feasible};
  }

  std::vector<RejectedCandidate>& rejected() { return rejected_; }
  /// What stood in the way of the checked candidates, most often first, other
  /// than what the plan handles.
  std::vector<std::string> blockers_of(const SkillPlan& plan) const {
    std::vector<std::pair<int, std::string>> ranked;
    for (const auto& [name, count] : blockers_)
      if (name != plan.target && name != plan.source && name != plan.receiver &&
          name != plan.pass_through && !(world_.held_object() && *world_.held_object() == name))
        ranked.emplace_back(-count, name);
    std::sort(ranked.begin(), ranked.end());
    std::vector<std::string> out;
    for (const auto& r : ranked) out.push_back(r.second);
    return out;
  }

 private:
  Skill skill_;
  const pddl::PlanStep& action_;
  const SkillContext& context_;
  const WorldQuery& world_;
  const RobotQuery& robot_;
  const Eigen::Isometry3d& now_;
  std::string& why_;
  std::map<std::string, int> blockers_;  // what the rejected candidates would touch
  std::vector<RejectedCandidate> rejected_;
};

}  // namespace

std::vector<PlanStrategy> plan_strategies(const RobotDescription& robot,
                                          const KinematicModel& arm) {
  std::vector<PlanStrategy> out;
  // The skill as planned; then a path that would touch something planned
  // again with more clearance above what lies near the transport ...
  out.push_back({"checked", 0.0, false, std::nullopt, true});
  out.push_back({"more-clearance-5cm", 0.05, false, std::nullopt, true});
  out.push_back({"more-clearance-10cm", 0.10, false, std::nullopt, true});
  // ... or with the hand turning with the arm about the base axis (the last
  // joint near a limit: the other way round) ...
  out.push_back({"turn-with-azimuth", 0.0, true, std::nullopt, true});
  out.push_back({"turn-with-azimuth-more-clearance-5cm", 0.05, true, std::nullopt, true});
  // ... or with the elbow swung to either side (the forearm beside a tall
  // object instead of over it), the executor tracking with that posture ...
  const Eigen::VectorXd posture = skill_posture(robot, arm);
  if (robot.elbow_joint >= 0 && robot.elbow_joint < posture.size()) {
    out.push_back({"elbow-aside-plus", 0.0, false, robot.elbow_swing_rad, true});
    out.push_back({"elbow-aside-minus", 0.0, false, -robot.elbow_swing_rad, true});
  }
  // ... or with the free-space segments planned in joint space where they
  // cannot go straight (round what stands in the way, or through another
  // configuration of the arm) ...
  out.push_back({"joint-space", 0.0, false, std::nullopt, true, true});
  // ... else without the collision checks: a path the arm can follow, though
  // it may brush something, beats one it cannot. Reported by name.
  out.push_back({"unchecked", 0.0, false, std::nullopt, false});
  return out;
}

bool is_free_space_segment(const std::string& label) {
  return label == "rise" || label == "transport" || label == "reach" || label == "above" ||
         label == "clear" || label == "retreat" || label == "up";
}

Eigen::VectorXd skill_posture(const RobotDescription& robot, const KinematicModel& arm) {
  if (robot.skill_posture_rad.size() != arm.dof()) return {};
  return Eigen::Map<const Eigen::VectorXd>(
      robot.skill_posture_rad.data(), static_cast<Eigen::Index>(robot.skill_posture_rad.size()));
}

std::optional<SkillPlan> plan_skill(const pddl::PlanStep& action, const SkillContext& context,
                                    const WorldQuery& world, const RobotQuery& robot,
                                    const Eigen::Isometry3d& T_world_tcp_now, std::string& why,
                                    const SkillPlanOptions& options,
                                    std::vector<RejectedCandidate>* rejected) {
  const auto skill = skill_of(action.action);
  if (!skill) {
    why = "unknown skill " + action.action;
    return std::nullopt;
  }
  const std::size_t arity = skill_arity(*skill);
  if (action.args.size() != arity) {
    why = action.text() + ": expected " + std::to_string(arity) + " arguments";
    return std::nullopt;
  }
  const std::vector<PlanStrategy> strategies = plan_strategies(robot.description(), robot.arm());
  StrategySearch search(*skill, action, context, world, robot, T_world_tcp_now, why);
  const std::string first_name =
      options.check_collisions ? strategies.front().name : strategies.back().name;
  auto [plan, follows] = search.plan(first_name, options);
  const auto finish = [&](std::optional<SkillPlan> chosen) {
    if (rejected) *rejected = search.rejected();
    if (chosen) chosen->rejected = search.rejected();
    return chosen;
  };
  if (plan && !options.check_collisions) plan->arm_can_follow = follows;
  if ((plan && follows) || !options.check_collisions) return finish(std::move(plan));
  const std::string why_first = why;
  // The strategies between the first and the unchecked last resort, in order.
  std::vector<Candidate<PlanStrategy>> retries;
  for (std::size_t i = 1; i + 1 < strategies.size(); ++i)
    retries.push_back({strategies[i].name, strategies[i]});
  std::optional<SkillPlan> found;
  first_feasible(
      retries, "",
      [&](const PlanStrategy& strategy) {
        auto [candidate, ok] = search.plan(strategy.name, apply(strategy, options, robot));
        if (!ok) return Verdict::rejected("");
        if (strategy.elbow_posture_rad) {
          candidate->posture = apply(strategy, options, robot).posture;
          if (options.trace)
            *options.trace << "    path check: passes with the elbow swung (A"
                           << robot.description().elbow_joint + 1 << " "
                           << *strategy.elbow_posture_rad << " rad in the posture)\n";
        }
        found = std::move(candidate);
        return Verdict::feasible();
      },
      nullptr);  // the strategies' own candidates are recorded by name
  if (found) return finish(std::move(found));
  const PlanStrategy& last_resort = strategies.back();
  auto [candidate, candidate_follows] =
      search.plan(last_resort.name, apply(last_resort, options, robot));
  std::optional<SkillPlan> chosen = plan;
  if (candidate && (!plan || candidate_follows))
    chosen = candidate;
  else
    why = why_first;
  if (chosen) {
    // Without collisions the first candidate the arm can follow is chosen;
    // when none is, no path of the skill is within reach here.
    chosen->arm_can_follow = candidate_follows;
    chosen->blocked_by = search.blockers_of(*chosen);
    chosen->unchecked = true;
    chosen->strategy = last_resort.name;
  }
  return finish(std::move(chosen));
}

}  // namespace foon::skills
