#include "foon/sim/tcp_motion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "foon/error.hpp"
#include "foon/motion/forward_kinematics.hpp"

namespace foon::sim {

TcpMotion::TcpMotion(BulletRobot& robot, std::function<void()> step_world, TcpMotionOptions options)
    : robot_(robot),
      step_world_(std::move(step_world)),
      options_(std::move(options)),
      ik_(robot.arm(), options_.ik) {
  if (!step_world_) throw InputError("TcpMotion: no step function");
  sync();
}

void TcpMotion::sync() {
  q_command_ = robot_.arm_positions();
  robot_.arm().clamp_to_limits(q_command_);
  q_previous_ = q_command_;
  T_world_command_ = robot_.T_world_base() * tip_pose(robot_.arm(), q_command_);
}

void TcpMotion::wait(double seconds) {
  if (!(seconds >= 0)) throw InputError("TcpMotion::wait: negative time");
  robot_.set_joint_targets(q_command_);
  const int steps = static_cast<int>(std::lround(seconds / robot_.options().time_step_s));
  for (int k = 0; k < steps; ++k) step_world_();
}

TcpMotionResult TcpMotion::move_linear(const Eigen::Isometry3d& T_world_goal, double duration_s,
                                       double settle_s) {
  if (!(duration_s > 0)) throw InputError("TcpMotion::move_linear: the duration must be > 0 s");
  if (!(settle_s >= 0)) throw InputError("TcpMotion::move_linear: negative settle time");
  const double dt = robot_.options().time_step_s;
  const Eigen::Isometry3d T_base_world = robot_.T_world_base().inverse();
  const Eigen::Isometry3d start = T_world_command_;
  const int steps = std::max(1, static_cast<int>(std::ceil(duration_s / dt - 1e-9)));
  TcpMotionResult result;
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps, s = t * t * (3.0 - 2.0 * t);
    const Eigen::Isometry3d T = interpolate_pose(start, T_world_goal, s);
    q_previous_ = q_command_;
    if (!ik_.solve(T_base_world * T, q_command_).converged) ++result.ik_failures;
    robot_.set_joint_targets(q_command_, (q_command_ - q_previous_) / dt);
    step_world_();
    ++result.steps;
    T_world_command_ = T;
    result.worst_tracking_error_m =
        std::max(result.worst_tracking_error_m,
                 (robot_.T_world_tcp().translation() - T.translation()).norm());
  }
  robot_.set_joint_targets(q_command_);
  const int settle_steps = static_cast<int>(std::lround(settle_s / dt));
  for (int k = 0; k < settle_steps; ++k) step_world_();
  result.steps += settle_steps;
  const Eigen::Isometry3d measured = robot_.T_world_tcp();
  result.final_position_error_m = (measured.translation() - T_world_goal.translation()).norm();
  result.final_orientation_error_rad =
      Eigen::AngleAxisd(measured.linear().transpose() * T_world_goal.linear()).angle();
  if (result.ik_failures > 0) {
    result.message = "IK did not converge at " + std::to_string(result.ik_failures) + " of " +
                     std::to_string(steps) + " steps (goal out of reach or past a joint limit?)";
  } else if (result.final_position_error_m > options_.position_tolerance_m ||
             result.final_orientation_error_rad > options_.orientation_tolerance_rad) {
    result.message = "the tcp ended " + std::to_string(result.final_position_error_m * 1e3) +
                     " mm and " + std::to_string(result.final_orientation_error_rad) +
                     " rad off the goal (blocked?)";
  }
  result.reached = result.message.empty();
  return result;
}

}  // namespace foon::sim
