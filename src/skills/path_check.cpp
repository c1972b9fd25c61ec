// Path checks: can the arm follow a tcp path free of collisions (skill_geometry.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>

#include "skills/skill_geometry.hpp"

namespace foon::skills::detail {

/// The IK of the plan checks: the skill posture in the null space, a few
/// restarts, 0.1 mm / 1 mrad.
IkOptions planning_ik_options(const Geometry& g) {
  IkOptions options;
  options.posture = g.options.posture.size() == static_cast<Eigen::Index>(g.robot.arm().dof())
                        ? g.options.posture
                        : skill_posture(g.robot.description(), g.robot.arm());
  options.max_restarts = 6;
  options.max_iterations = 60;
  options.position_tolerance_m = 1e-4;
  options.orientation_tolerance_rad = 1e-3;
  return options;
}

/// Can the arm follow the straight tcp path through `poses` (position linearly,
/// orientation by slerp), starting from an IK solution of the first pose found
/// from the current configuration (a few restarts)? Samples every
/// path_sample_step_m / path_sample_step_rad, each solved warm-started from
/// the previous sample; a sample whose solution jumps by more than
/// path_max_joint_jump_rad in a joint counts as unreachable (the arm would
/// have to swing through another configuration). With `collisions`, every
/// sample after the first is also checked for collisions of the arm and the
/// held object (RobotQuery::collisions_at).
bool path_reachable(const Geometry& g, const std::vector<Eigen::Isometry3d>& poses,
                    const PathCollisions* collisions, PathVerdict* verdict) {
  if (poses.empty()) return true;
  IkOptions options = planning_ik_options(g);
  IkSolver first(g.robot.arm(), options);
  const Eigen::Isometry3d T_base_world = g.robot.T_world_base().inverse();
  Eigen::VectorXd q = g.robot.arm_positions();
  g.robot.arm().clamp_to_limits(q);  // the simulated joints may stand a hair past a limit
  std::ostream* trace = g.options.trace;
  const auto reject = [&](const std::string& reason, const std::string& blocking) {
    if (trace) *trace << "    path check: " << reason << "\n";
    if (verdict) *verdict = PathVerdict{reason, blocking};
    return false;
  };
  if (!first.solve(T_base_world * poses.front(), q).converged)
    return reject("IK finds no solution for the first pose", "");
  options.max_restarts = 0;
  options.max_iterations = 30;
  IkSolver along(g.robot.arm(), options);
  const SkillTuning& tuning = g.tuning();
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const double d = (poses[i].translation() - poses[i - 1].translation()).norm();
    const double a = rotation_angle(poses[i - 1].linear(), poses[i].linear());
    const int n =
        std::max(1, static_cast<int>(std::ceil(
                        std::max(d / tuning.path_sample_step_m, a / tuning.path_sample_step_rad))));
    const auto where = [&](int k) {
      return "towards pose " + std::to_string(i) + " of " + std::to_string(poses.size() - 1) +
             " (sample " + std::to_string(k) + "/" + std::to_string(n) + ")";
    };
    for (int k = 1; k <= n; ++k) {
      const Eigen::VectorXd q_before = q;
      if (!along.solve(T_base_world * interpolate_pose(poses[i - 1], poses[i], double(k) / n), q)
               .converged)
        return reject("IK does not converge " + where(k), "");
      if ((q - q_before).cwiseAbs().maxCoeff() > tuning.path_max_joint_jump_rad)
        return reject("the arm would swing to another configuration " + where(k), "");
      if (collisions && g.options.check_collisions) {
        ArmCollisionQuery query;
        if (i >= collisions->target_held_from) query.links_may_touch = collisions->target;
        query.fingers_may_touch = collisions->target;
        query.held_may_touch = collisions->held_may_touch;
        query.held_clearance_m = collisions->held_clearance_m;
        query.check_fingers = true;
        query.clearance_m = tuning.arm_clearance_m;
        if (i < collisions->finger_opening_m.size() && collisions->finger_opening_m[i] > 0)
          query.finger_opening_m = collisions->finger_opening_m[i];
        const std::vector<std::string> touching = g.robot.collisions_at(q, query);
        if (!touching.empty()) {
          if (g.path_blockers)
            for (const std::string& entry : touching)
              if (const std::string name = contact_object(entry); !name.empty())
                ++(*g.path_blockers)[name];
          return reject(touching.front() + " " + where(k), contact_object(touching.front()));
        }
      }
    }
  }
  return true;
}

/// How far (rad) the last joint (the wrist's roll, which a half turn of the
/// hand about the tool axis changes by pi) of the arm's IK solution for a tcp
/// pose (from the current configuration, a few restarts) stays from its
/// limits; nullopt when the pose is unreachable.
std::optional<double> wrist_roll_margin_at(const Geometry& g,
                                           const Eigen::Isometry3d& T_world_tcp) {
  IkSolver ik(g.robot.arm(), planning_ik_options(g));
  Eigen::VectorXd q = g.robot.arm_positions();
  g.robot.arm().clamp_to_limits(q);
  if (!ik.solve(g.robot.T_world_base().inverse() * T_world_tcp, q).converged) return std::nullopt;
  const Eigen::VectorXd& lo = g.robot.arm().position_min();
  const Eigen::VectorXd& hi = g.robot.arm().position_max();
  const Eigen::Index last = q.size() - 1;
  return std::min(q[last] - lo[last], hi[last] - q[last]);
}

/// Can the arm reach the tcp pose (IK from the current configuration, a few restarts)?
bool reachable(const Geometry& g, const Eigen::Isometry3d& T_world_tcp) {
  return path_reachable(g, {T_world_tcp});
}

namespace {

/// The path of a plan and what it may touch on the way.
bool plan_path_reachable(const Geometry& g, const Eigen::Isometry3d& now, const SkillPlan& plan,
                         PathVerdict* verdict) {
  std::vector<Eigen::Isometry3d> path{now};
  for (const SkillKeypoint& k : plan.keypoints) path.push_back(k.T_world_tcp);
  PathCollisions collisions;
  collisions.target = {plan.target};
  collisions.held_may_touch = {plan.receiver, plan.pass_through};
  // What lies inside the receiver (food being mixed) is stirred through.
  for (const ObjectView* o : g.contents_of(plan.receiver))
    collisions.held_may_touch.push_back(o->spec.name);
  for (std::size_t i = 0; i < plan.keypoints.size(); ++i)
    if (plan.keypoints[i].gripper_after == GripperCommand::Close) {
      collisions.target_held_from = i + 2;  // the pose after the grasp's (path[0] is now)
      break;
    }
  // The fingers as the plan opens them (after a close they are checked as
  // opened before it: wider than on the object, so on the safe side).
  collisions.finger_opening_m.assign(path.size(), 0.0);
  double opening = 0.0;
  for (std::size_t i = 0; i < plan.keypoints.size(); ++i) {
    collisions.finger_opening_m[i + 1] = opening;
    const SkillKeypoint& k = plan.keypoints[i];
    if (k.gripper_after == GripperCommand::Open)
      opening = k.opening_m > 0 ? k.opening_m : g.robot.max_gripper_opening_m();
  }
  return path_reachable(g, path, &collisions, verdict);
}

}  // namespace

bool arm_follows(const Geometry& g, const Eigen::Isometry3d& now, const SkillPlan& plan,
                 const std::string& candidate) {
  PathVerdict verdict;
  if (plan_path_reachable(g, now, plan, &verdict)) return true;
  if (g.rejected)
    g.rejected->push_back(RejectedCandidate{g.strategy,
                                            candidate.empty() ? "first candidate" : candidate,
                                            verdict.reason, verdict.blocking_object});
  return false;
}

Verdict follow_verdict(const Geometry& g, const Eigen::Isometry3d& now, const SkillPlan& plan) {
  PathVerdict verdict;
  if (plan_path_reachable(g, now, plan, &verdict)) return Verdict::feasible();
  return Verdict::rejected(verdict.reason, verdict.blocking_object);
}

}  // namespace foon::skills::detail
