// foon::plan_joint_path(): a collision-free path for an arm in joint space,
// from a start to a goal configuration, with OMPL's RRT-Connect (a bidirectional
// RRT) and then shortcutting.
//
// The caller's validity check (`JointStateValid`) is the collision test: the
// planner never knows what the world holds. Motions between states are valid
// when every state on the straight joint-space line between them, at most
// `check_step_rad` apart in any joint, is valid.
//
// Deterministic: the same inputs and options give the same path in any
// process (the sampler is seeded from `seed`, nearest neighbours are exact,
// the shortcutting is greedy), whatever was planned before.
//
// Units: radians, seconds. Frames: none (joint space). Errors: a size
// mismatch or bounds with lower > upper throws foon::InputError; every
// planning outcome is a result (JointPathStatus).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace foon {

/// Is the arm free at this configuration (radians, the planner's joint order)?
using JointStateValid = std::function<bool(const Eigen::VectorXd& q_rad)>;

struct JointPathPlannerOptions {
  /// Wall-clock limit of the search (s); the shortcutting is not counted.
  double time_limit_s = 0.5;
  /// Largest joint step (rad) between the states checked along a motion.
  double check_step_rad = 0.02;
  /// RRT-Connect's extension range in joint space (rad, Euclidean); 0: OMPL's default.
  double range_rad = 0.0;
  /// Shortcutting passes over the path after the search.
  int shortcut_passes = 3;
  std::uint32_t seed = 1;
};

enum class JointPathStatus {
  Solved,
  StartInvalid,  ///< the start configuration is in collision (or out of bounds)
  GoalInvalid,   ///< the goal configuration is in collision (or out of bounds)
  NoPathInTime,  ///< the search found no path within the time limit
};

/// "solved", "start-invalid", "goal-invalid", "no-path-in-time".
std::string to_string(JointPathStatus status);

struct JointPathResult {
  JointPathStatus status = JointPathStatus::NoPathInTime;
  /// Start, waypoints, goal (empty unless solved); consecutive ones are joined
  /// by straight joint-space motions that passed the validity check.
  std::vector<Eigen::VectorXd> waypoints_rad;
  double search_s = 0.0;         ///< wall time of the search (s)
  double shortcut_s = 0.0;       ///< wall time of the shortcutting (s)
  std::size_t state_checks = 0;  ///< calls of the validity check
  bool solved() const { return status == JointPathStatus::Solved; }
};

/// A path from `start_rad` to `goal_rad` within [lower_rad, upper_rad].
JointPathResult plan_joint_path(const Eigen::VectorXd& lower_rad, const Eigen::VectorXd& upper_rad,
                                const Eigen::VectorXd& start_rad, const Eigen::VectorXd& goal_rad,
                                const JointStateValid& valid,
                                const JointPathPlannerOptions& options = {});

/// Is every state on the straight joint-space line from `a` to `b`, at most
/// `check_step_rad` apart in any joint, valid (a and b included)? `checks`,
/// when set, counts the calls of `valid`.
bool joint_motion_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                        const JointStateValid& valid, double check_step_rad,
                        std::size_t* checks = nullptr);

/// Greedy shortcutting: each waypoint joined straight to the furthest later
/// one the motion check (joint_motion_valid) allows; repeated `passes` times,
/// or until nothing changes. The first and last waypoints stay.
std::vector<Eigen::VectorXd> shortcut_joint_path(std::vector<Eigen::VectorXd> path,
                                                 const JointStateValid& valid,
                                                 double check_step_rad, int passes = 1,
                                                 std::size_t* checks = nullptr);

}  // namespace foon
