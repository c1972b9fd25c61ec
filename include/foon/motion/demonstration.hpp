// foon::Demonstration: one demonstrated execution of a skill, as a teacher
// (a person with a motion-capture rig, kinesthetic teaching, or libfoon's
// scripted teacher in the simulation) gives it: the tool centre point's
// Cartesian path cut into segments, with what the gripper does after each,
// and optionally a periodic part (stirring).
//
// Frame: every pose is T_target_tcp, in the target frame of the action (see
// foon/motion/action_context.hpp): the frame of the object or cell the action
// is about, as the executor defines it. Units: metres, seconds.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "foon/motion/cartesian_trajectory.hpp"

namespace foon {

/// What the gripper does once a segment's motion has ended.
enum class GripperCommand { None, Open, Close };
/// "none", "open", "close".
const char* to_string(GripperCommand command);
/// Inverse of to_string; std::nullopt for other text.
std::optional<GripperCommand> gripper_command_from_string(const std::string& text);

struct DemonstratedSegment {
  std::string label;               ///< "approach", "grasp", "lift", "tilt", ...
  CartesianTrajectory trajectory;  ///< T_target_tcp samples, time from 0
  GripperCommand gripper_after = GripperCommand::None;
  double hold_s = 0.0;  ///< time to hold still after the motion (and the gripper command)
};

/// A periodic part: one period of tcp positions (M x 3, T_target_tcp
/// translations, evenly spread over period_s), played for duration_s after
/// segment `after_segment` (0-based) with that segment's final orientation.
struct RhythmicDemonstration {
  Eigen::MatrixXd samples;
  double period_s = 1.0;
  double duration_s = 1.0;
  std::size_t after_segment = 0;
};

struct Demonstration {
  std::string target;  ///< the object or cell whose frame the poses are in
  std::vector<DemonstratedSegment> segments;
  std::optional<RhythmicDemonstration> rhythm;
};

}  // namespace foon
