// Path checks: can the arm follow a tcp path free of collisions (skill_geometry.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <random>

#include "foon/motion/forward_kinematics.hpp"
#include "foon/motion/joint_space_planner.hpp"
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

namespace {

/// What the arm, fingers and held object may touch on the way to pose i of a path.
ArmCollisionQuery query_towards(const Geometry& g, const PathCollisions& collisions,
                                std::size_t i) {
  ArmCollisionQuery query;
  if (i >= collisions.target_held_from) query.links_may_touch = collisions.target;
  query.fingers_may_touch = collisions.target;
  query.held_may_touch = collisions.held_may_touch;
  query.held_clearance_m = collisions.held_clearance_m;
  query.check_fingers = true;
  query.clearance_m = g.tuning().arm_clearance_m;
  if (i < collisions.finger_opening_m.size() && collisions.finger_opening_m[i] > 0)
    query.finger_opening_m = collisions.finger_opening_m[i];
  return query;
}

/// Follows the straight tcp segment from `a` to `b` (pose `i` of a path of
/// `count`) from q, each sample's IK warm-started from the previous one; on
/// return q is the last sample reached. With `query`, every sample is
/// checked for collisions. `samples`, when set, receives each reached
/// sample's configuration.
bool follow_straight(const Geometry& g, IkSolver& along, const Eigen::Isometry3d& a,
                     const Eigen::Isometry3d& b, std::size_t i, std::size_t count,
                     Eigen::VectorXd& q, const ArmCollisionQuery* query, PathVerdict& verdict,
                     std::vector<Eigen::VectorXd>* samples = nullptr) {
  const SkillTuning& tuning = g.tuning();
  const Eigen::Isometry3d T_base_world = g.robot.T_world_base().inverse();
  const double d = (b.translation() - a.translation()).norm();
  const double angle = rotation_angle(a.linear(), b.linear());
  const int n =
      std::max(1, static_cast<int>(std::ceil(std::max(d / tuning.path_sample_step_m,
                                                      angle / tuning.path_sample_step_rad))));
  const auto where = [&](int k) {
    return "towards pose " + std::to_string(i) + " of " + std::to_string(count - 1) + " (sample " +
           std::to_string(k) + "/" + std::to_string(n) + ")";
  };
  for (int k = 1; k <= n; ++k) {
    Eigen::VectorXd q_next = q;
    if (!along.solve(T_base_world * interpolate_pose(a, b, double(k) / n), q_next).converged) {
      verdict = {"IK does not converge " + where(k), ""};
      return false;
    }
    if ((q_next - q).cwiseAbs().maxCoeff() > tuning.path_max_joint_jump_rad) {
      verdict = {"the arm would swing to another configuration " + where(k), ""};
      return false;
    }
    if (query) {
      const std::vector<std::string> touching = g.robot.collisions_at(q_next, *query);
      if (!touching.empty()) {
        if (g.path_blockers)
          for (const std::string& entry : touching)
            if (const std::string name = contact_object(entry); !name.empty())
              ++(*g.path_blockers)[name];
        verdict = {touching.front() + " " + where(k), contact_object(touching.front())};
        return false;
      }
    }
    q = q_next;
    if (samples) samples->push_back(q);
  }
  return true;
}

/// The arm's configuration for the first pose of a path: IK from the current
/// configuration, a few restarts.
bool first_configuration(const Geometry& g, const Eigen::Isometry3d& T_world_tcp,
                         Eigen::VectorXd& q) {
  IkSolver first(g.robot.arm(), planning_ik_options(g));
  q = g.robot.arm_positions();
  g.robot.arm().clamp_to_limits(q);  // the simulated joints may stand a hair past a limit
  return first.solve(g.robot.T_world_base().inverse() * T_world_tcp, q).converged;
}

IkOptions along_ik_options(const Geometry& g) {
  IkOptions options = planning_ik_options(g);
  options.max_restarts = 0;
  options.max_iterations = 30;
  return options;
}

bool reject(const Geometry& g, PathVerdict* verdict, const PathVerdict& why) {
  if (g.options.trace) *g.options.trace << "    path check: " << why.reason << "\n";
  if (verdict) *verdict = why;
  return false;
}

}  // namespace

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
  Eigen::VectorXd q;
  if (!first_configuration(g, poses.front(), q))
    return reject(g, verdict, {"IK finds no solution for the first pose", ""});
  IkSolver along(g.robot.arm(), along_ik_options(g));
  for (std::size_t i = 1; i < poses.size(); ++i) {
    std::optional<ArmCollisionQuery> query;
    if (collisions && g.options.check_collisions) query = query_towards(g, *collisions, i);
    PathVerdict why;
    if (!follow_straight(g, along, poses[i - 1], poses[i], i, poses.size(), q,
                         query ? &*query : nullptr, why))
      return reject(g, verdict, why);
  }
  return true;
}

namespace {

/// A path whose free-space segments may be planned in joint space.
class PlannedPath {
 public:
  /// `plannable[i]`: the segment to pose i is a free-space one; `passable[i]`:
  /// the hand may pass pose i without stopping.
  /// `plan_round`: a run that cannot go straight is planned round in joint
  /// space (else the path fails there).
  PlannedPath(const Geometry& g, const std::vector<Eigen::Isometry3d>& poses,
              const PathCollisions& collisions, const std::vector<bool>& plannable,
              const std::vector<bool>& passable, bool plan_round)
      : plan_round_(plan_round),
        g_(g),
        poses_(poses),
        collisions_(collisions),
        plannable_(plannable),
        passable_(passable),
        along_(g.robot.arm(), along_ik_options(g)),
        paths_(poses.size()),
        rests_(poses.size()),
        skipped_(poses.size(), false),
        round_(poses.size(), false) {}

  /// Does the path go through from q at pose i - 1 on (paths() and skipped()
  /// then say which segments were planned in joint space)? Else `verdict`
  /// says why.
  bool from(std::size_t i, Eigen::VectorXd q, PathVerdict& verdict) {
    if (i >= poses_.size()) return true;
    if (!plannable_[i]) {
      const ArmCollisionQuery query = query_towards(g_, collisions_, i);
      return follow_straight(g_, along_, poses_[i - 1], poses_[i], i, poses_.size(), q, &query,
                             verdict) &&
             from(i + 1, q, verdict);
    }
    // A run of free-space segments i..j: the hand may pass poses i..j-1
    // without stopping (no gripper command, hold or check on them).
    std::size_t j = i;
    while (j + 1 < poses_.size() && plannable_[j + 1] && passable_[j]) ++j;
    // Straight through the run as far as it goes ...
    const Eigen::VectorXd q_start = q;
    std::vector<Eigen::VectorXd> straight{q};
    std::vector<bool> rest{true};  // where the straight run comes to rest
    bool went_straight = true;
    for (std::size_t k = i; k <= j && went_straight; ++k) {
      const ArmCollisionQuery query = query_towards(g_, collisions_, k);
      went_straight = follow_straight(g_, along_, poses_[k - 1], poses_[k], k, poses_.size(), q,
                                      &query, verdict, &straight);
      rest.resize(straight.size(), false);
      rest.back() = k == j || turns_sharply_at(k);
    }
    std::optional<Eigen::VectorXd> not_again;  // the run's end the straight path reached
    if (went_straight) {
      if (from(j + 1, q, verdict)) {
        // The run is played along its checked samples, in one motion.
        if (g_.tuning().straight_runs_in_joint_space >= 0.5)
          keep_run(i, j, std::move(straight), std::move(rest), false);
        return true;
      }
      if (!plan_round_) return false;
      not_again = q;
      q = q_start;  // planned from the run's start to another solution of its end
      straight = {q};
    }
    if (!plan_round_) return false;
    // ... then planned round, in joint space, to one of a few IK solutions of
    // the run's last pose (the poses between are passed by, not visited).
    const PathVerdict straight_verdict = verdict;
    // In free space nothing is touched: the held object and the fingers may
    // not touch what the skill is about (the receiver, the target) either.
    ArmCollisionQuery query = query_towards(g_, collisions_, j);
    query.held_may_touch.clear();
    query.fingers_may_touch.clear();
    const auto valid = [&](const Eigen::VectorXd& s) {
      return g_.robot.arm().within_limits(s) && g_.robot.collisions_at(s, query).empty();
    };
    const SkillTuning& tuning = g_.tuning();
    std::string failure = "no IK solution of pose " + std::to_string(j) + " is free";
    for (const Eigen::VectorXd& goal : goal_configurations(poses_[j], q, valid)) {
      if (not_again && (goal - *not_again).cwiseAbs().maxCoeff() < 0.1) continue;
      if (queries_ >= kMaxQueries) break;
      ++queries_;
      JointPathPlannerOptions options;
      options.time_limit_s = tuning.joint_plan_time_limit_s;
      options.check_step_rad = tuning.joint_plan_check_step_rad;
      options.seed = static_cast<std::uint32_t>(j + 1);
      // A held object keeps its tilt between the start's and the goal's: a
      // container is not tipped on the way, nor an item turned in the grasp.
      const Eigen::Matrix3d R_start = tcp_rotation(q), R_goal = tcp_rotation(goal);
      const double allowed = tilt_between(R_start, R_goal) + tuning.joint_plan_max_tilt_rad;
      const auto upright_enough = [&](const Eigen::VectorXd& s) {
        if (!g_.world.held_object()) return true;
        const Eigen::Matrix3d R = tcp_rotation(s);
        return tilt_between(R_start, R) <= allowed && tilt_between(R_goal, R) <= allowed;
      };
      const auto valid_on_the_way = [&](const Eigen::VectorXd& s) {
        return upright_enough(s) && valid(s);
      };
      const JointPathResult result =
          plan_joint_path(g_.robot.arm().position_min(), g_.robot.arm().position_max(), q, goal,
                          valid_on_the_way, options);
      if (g_.options.trace)
        *g_.options.trace << "    joint-space planning poses " << i << ".." << j << ": "
                          << to_string(result.status) << " (" << result.waypoints_rad.size()
                          << " waypoints, " << result.state_checks << " checks, " << result.search_s
                          << " s)\n";
      if (!result.solved()) {
        failure = "joint-space planning: " + to_string(result.status);
        continue;
      }
      std::vector<Eigen::VectorXd> path = straight;
      path.insert(path.end(), result.waypoints_rad.begin() + 1, result.waypoints_rad.end());
      PathVerdict later;
      if (from(j + 1, goal, later)) {
        keep_run(i, j,
                 shortcut_joint_path(std::move(path), valid_on_the_way,
                                     tuning.joint_plan_check_step_rad),
                 {}, true);
        return true;
      }
      failure = "after the joint-space path: " + later.reason;
    }
    verdict = {straight_verdict.reason + "; " + failure, straight_verdict.blocking_object};
    return false;
  }

  std::vector<bool>& skipped() { return skipped_; }
  std::vector<bool>& planned_round() { return round_; }
  std::vector<std::vector<bool>>& rests() { return rests_; }
  std::vector<std::vector<Eigen::VectorXd>>& paths() { return paths_; }

 private:
  static constexpr int kMaxQueries = 6;
  /// A segment moving the tcp less than this (m) turns it in place: a rest.
  static constexpr double kStillM = 1e-3;

  /// The run of poses i..j is played along `path`, at rest where `rest`
  /// says (empty: at every waypoint; `round`: planned round what blocks the
  /// straight path), its poses before j passed by.
  void keep_run(std::size_t i, std::size_t j, std::vector<Eigen::VectorXd> path,
                std::vector<bool> rest, bool round) {
    for (std::size_t k = i; k < j; ++k) {
      paths_[k].clear();
      rests_[k].clear();
      skipped_[k] = true;
      round_[k] = false;
    }
    paths_[j] = std::move(path);
    rests_[j] = std::move(rest);
    round_[j] = round;
  }

  /// Does the tcp path turn at pose k (from the segment to it to the one
  /// after) by more than joint_path_pass_corner_rad, or stand still there?
  bool turns_sharply_at(std::size_t k) const {
    if (k + 1 >= poses_.size()) return true;
    const Eigen::Vector3d in = poses_[k].translation() - poses_[k - 1].translation();
    const Eigen::Vector3d out = poses_[k + 1].translation() - poses_[k].translation();
    if (in.norm() < kStillM || out.norm() < kStillM) return true;
    const double turn = std::acos(std::clamp(in.normalized().dot(out.normalized()), -1.0, 1.0));
    return turn > g_.tuning().joint_path_pass_corner_rad;
  }

  /// Up to joint_plan_goal_solutions distinct IK solutions of the pose that
  /// are free, nearest to q first.
  std::vector<Eigen::VectorXd> goal_configurations(const Eigen::Isometry3d& T_world_tcp,
                                                   const Eigen::VectorXd& q,
                                                   const JointStateValid& valid) const {
    const int wanted = static_cast<int>(g_.tuning().joint_plan_goal_solutions);
    std::vector<Eigen::VectorXd> out;
    const Eigen::Isometry3d T_base_tcp = g_.robot.T_world_base().inverse() * T_world_tcp;
    IkOptions options = planning_ik_options(g_);
    options.max_restarts = 0;
    IkSolver ik(g_.robot.arm(), options);
    const Eigen::VectorXd& lo = g_.robot.arm().position_min();
    const Eigen::VectorXd& hi = g_.robot.arm().position_max();
    std::mt19937 rng(7);  // the same seeds for the same pose: deterministic plans
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int attempt = 0; attempt < 4 * wanted && static_cast<int>(out.size()) < wanted;
         ++attempt) {
      // From q, from the skill posture, then from random configurations.
      Eigen::VectorXd s = attempt == 0 ? q : posture_or(q);
      if (attempt >= 2)
        for (Eigen::Index j = 0; j < s.size(); ++j) s[j] = lo[j] + (hi[j] - lo[j]) * unit(rng);
      g_.robot.arm().clamp_to_limits(s);
      if (!ik.solve(T_base_tcp, s).converged) continue;
      bool distinct = true;
      for (const Eigen::VectorXd& o : out) distinct &= (o - s).cwiseAbs().maxCoeff() > 0.1;
      if (distinct && valid(s)) out.push_back(s);
    }
    std::sort(out.begin(), out.end(), [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
      return (a - q).squaredNorm() < (b - q).squaredNorm();
    });
    return out;
  }

  /// The tcp's orientation in the world at q.
  Eigen::Matrix3d tcp_rotation(const Eigen::VectorXd& q) const {
    return g_.robot.T_world_base().linear() * tip_pose(g_.robot.arm(), q).linear();
  }

  /// How far (rad) turning the hand from `a` to `b` tilts the world's
  /// vertical as the hand carries it (turns about the vertical do not count).
  static double tilt_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    const Eigen::Vector3d carried = b * a.transpose() * up();
    return std::acos(std::clamp(carried.dot(up()), -1.0, 1.0));
  }

  Eigen::VectorXd posture_or(const Eigen::VectorXd& q) const {
    const Eigen::VectorXd posture = planning_ik_options(g_).posture;
    return posture.size() == q.size() ? posture : q;
  }

  bool plan_round_;
  const Geometry& g_;
  const std::vector<Eigen::Isometry3d>& poses_;
  const PathCollisions& collisions_;
  const std::vector<bool>& plannable_;
  const std::vector<bool>& passable_;
  IkSolver along_;
  std::vector<std::vector<Eigen::VectorXd>> paths_;
  std::vector<std::vector<bool>> rests_;
  std::vector<bool> skipped_, round_;
  int queries_ = 0;
};

}  // namespace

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

/// The tcp path of a plan (the pose now, then each keypoint's) and what it
/// may touch on the way.
PathCollisions plan_collisions(const Geometry& g, const SkillPlan& plan, std::size_t poses) {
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
  collisions.finger_opening_m.assign(poses, 0.0);
  double opening = 0.0;
  for (std::size_t i = 0; i < plan.keypoints.size(); ++i) {
    collisions.finger_opening_m[i + 1] = opening;
    const SkillKeypoint& k = plan.keypoints[i];
    if (k.gripper_after == GripperCommand::Open)
      opening = k.opening_m > 0 ? k.opening_m : g.robot.max_gripper_opening_m();
  }
  return collisions;
}

std::vector<Eigen::Isometry3d> plan_poses(const Eigen::Isometry3d& now, const SkillPlan& plan) {
  std::vector<Eigen::Isometry3d> path{now};
  for (const SkillKeypoint& k : plan.keypoints) path.push_back(k.T_world_tcp);
  return path;
}

/// The plan's path with its free-space segments planned in joint space where
/// they cannot go straight; `joint_paths` receives one path per pose (empty:
/// straight).
bool plan_path_planned(const Geometry& g, const Eigen::Isometry3d& now, const SkillPlan& plan,
                       PathVerdict* verdict, SkillPlan* with_paths) {
  const std::vector<Eigen::Isometry3d> poses = plan_poses(now, plan);
  const PathCollisions collisions = plan_collisions(g, plan, poses.size());
  std::vector<bool> plannable(poses.size(), false), passable(poses.size(), false);
  for (std::size_t i = 0; i < plan.keypoints.size(); ++i) {
    const SkillKeypoint& k = plan.keypoints[i];
    plannable[i + 1] = is_free_space_segment(k.label);
    passable[i + 1] =
        k.gripper_after == GripperCommand::None && k.hold_s <= 0 && k.check == SegmentCheck::None;
  }
  Eigen::VectorXd q;
  if (!first_configuration(g, poses.front(), q))
    return reject(g, verdict, {"IK finds no solution for the first pose", ""});
  PlannedPath planned(g, poses, collisions, plannable, passable, g.options.joint_space_transports);
  PathVerdict why;
  if (!planned.from(1, q, why)) return reject(g, verdict, why);
  if (with_paths)
    for (std::size_t i = 0; i < with_paths->keypoints.size(); ++i) {
      with_paths->keypoints[i].joint_path_rad = std::move(planned.paths()[i + 1]);
      with_paths->keypoints[i].passed_by = planned.skipped()[i + 1];
      with_paths->keypoints[i].planned_round = planned.planned_round()[i + 1];
      with_paths->keypoints[i].joint_path_rest = std::move(planned.rests()[i + 1]);
    }
  return true;
}

/// The path of a plan and what it may touch on the way.
bool plan_path_reachable(const Geometry& g, const Eigen::Isometry3d& now, const SkillPlan& plan,
                         PathVerdict* verdict) {
  if (g.options.joint_space_transports && g.options.check_collisions)
    return plan_path_planned(g, now, plan, verdict, nullptr);
  const std::vector<Eigen::Isometry3d> path = plan_poses(now, plan);
  const PathCollisions collisions = plan_collisions(g, plan, path.size());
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

Verdict follow_and_attach_joint_paths(const Geometry& g, const Eigen::Isometry3d& now,
                                      SkillPlan& plan) {
  if (!g.options.check_collisions ||
      (!g.options.joint_space_transports && g.tuning().straight_runs_in_joint_space < 0.5))
    return follow_verdict(g, now, plan);
  PathVerdict verdict;
  if (plan_path_planned(g, now, plan, &verdict, &plan)) return Verdict::feasible();
  return Verdict::rejected(verdict.reason, verdict.blocking_object);
}

}  // namespace foon::skills::detail
