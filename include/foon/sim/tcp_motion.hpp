// foon::sim::TcpMotion: straight-line tcp motions of a BulletRobot, executed
// step by step in the simulation.
//
// move_linear() interpolates the commanded tcp pose from the last command to
// the goal (position along the line, orientation by slerp, smooth-step timing
// s = 3t² - 2t³ so that it starts and stops at rest), and at every fixed
// time step solves IK warm-started from the previous command (IkSolver),
// sends the joint targets with velocity feed-forward
// (BulletRobot::set_joint_targets) and advances the world once by calling
// `step_world`. Afterwards it holds the goal for `settle_s`.
//
// Frames: poses are T_world_tcp in the robot's world frame. Units: metres,
// radians, seconds. The step must be BulletRobotOptions::time_step_s.
//
// Not reaching the goal (IK failures on the way, the tcp off the goal at the
// end, e.g. because something blocked the arm) is a result, not an error.
// Errors: a non-positive duration or negative settle time throws
// foon::InputError.
#pragma once

#include <functional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "foon/motion/inverse_kinematics.hpp"
#include "foon/sim/bullet_robot.hpp"
#include "foon/skills/pose_interpolation.hpp"

namespace foon::sim {

/// The pose at s in [0, 1] on the straight line from a to b (foon/skills/pose_interpolation.hpp).
using skills::interpolate_pose;

struct TcpMotionOptions {
  IkOptions ik;                             ///< of the per-step solves (warm started)
  double position_tolerance_m = 0.002;      ///< measured tcp vs goal at the end ...
  double orientation_tolerance_rad = 0.02;  ///< ... for `reached`
};

struct TcpMotionResult {
  bool reached = false;  ///< no IK failure on the way and the tcp within tolerance at the end
  int steps = 0;         ///< world steps taken (motion and settling)
  int ik_failures = 0;   ///< steps whose IK solve did not converge
  double worst_tracking_error_m = 0.0;  ///< commanded vs measured tcp position during the motion
  double final_position_error_m = 0.0;  ///< measured tcp vs goal after settling
  double final_orientation_error_rad = 0.0;
  std::string message;  ///< why not reached; empty when reached
};

class TcpMotion {
 public:
  /// `step_world` advances the robot's world by one fixed step, e.g.
  /// [&] { bullet_world.step(); }. The command starts at the robot's
  /// measured configuration.
  TcpMotion(BulletRobot& robot, std::function<void()> step_world, TcpMotionOptions options = {});

  TcpMotionResult move_linear(const Eigen::Isometry3d& T_world_goal, double duration_s,
                              double settle_s = 0.2);
  /// Steps the world for `seconds` holding the current command.
  void wait(double seconds);
  /// Takes the robot's measured configuration as the command (after a teleport).
  void sync();

  const Eigen::VectorXd& q_command() const { return q_command_; }
  const Eigen::Isometry3d& T_world_command() const { return T_world_command_; }

 private:
  BulletRobot& robot_;
  std::function<void()> step_world_;
  TcpMotionOptions options_;
  IkSolver ik_;
  Eigen::VectorXd q_command_, q_previous_;
  Eigen::Isometry3d T_world_command_;
};

}  // namespace foon::sim
