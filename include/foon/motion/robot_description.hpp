// foon::RobotDescription: the robot-specific numbers the skills need beyond
// the URDF's kinematics -- the gripper's geometry, which joint is the elbow
// and how far the skills may swing it, the null-space posture the IK prefers
// while skills run. Read from a small YAML file beside the URDF
// (robots/<robot>/robot.yaml; the keys are documented in robots/README.md),
// so that another arm or gripper needs no code change.
//
// Units: metres, radians. Joint indices are 0-based, in the arm's chain order
// (KinematicModel order).
//
// Errors: a file that cannot be read throws foon::IoError; malformed YAML, an
// unknown key, a missing required key or a value out of range throws
// foon::ParseError with the file and line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace foon {

struct RobotDescription {
  std::string name;  ///< e.g. "iiwa7"
  /// Widest object the fingers close on (m): the pads' full opening less a margin.
  double gripper_graspable_width_m = 0.080;
  /// How far the pads reach along the tool axis beyond the tcp (m).
  double gripper_pad_reach_m = 0.019;
  /// From the tcp down to the lowest point of the empty gripper, tool down (m).
  double gripper_hang_m = 0.045;
  /// The elbow joint (0-based, arm order): the skill search swings it aside by
  /// +-elbow_swing_rad in the posture when no path with the skill posture is
  /// free; negative: the arm has no such joint (the strategy is skipped).
  int elbow_joint = 2;
  double elbow_swing_rad = 0.8;
  /// The IK's preferred configuration while skills run (rad, arm order); used
  /// only when it has one entry per arm joint (else the middle of the limits).
  std::vector<double> skill_posture_rad = {0.0, 0.7, 0.0, -1.4, 0.0, 0.9, 0.0};
  /// The home pose a trial starts from: the tcp this far in front of the base
  /// (along world x, m) and this high above the table top (m), tool down.
  double home_reach_m = 0.52;
  double home_above_table_m = 0.30;
  /// The fastest a joint is commanded to move while a skill runs (rad/s):
  /// the executor's command moves at most this times its time step per joint.
  double max_joint_speed_rad_s = 3.0;
  /// The largest joint acceleration (rad/s^2) a planned joint-space path is
  /// timed with (the URDF gives speed limits, not accelerations).
  double max_joint_acceleration_rad_s2 = 5.0;
  /// Where on a table the arm works with the tool pointing down near the top,
  /// as horizontal distances from the base axis to a cell centre (m): at most
  /// workspace_reach_m, at least workspace_min_reach_m. A scene that names
  /// the robot by package alone (`robot: iiwa7`) is laid out with them.
  double workspace_reach_m = 0.75;
  double workspace_min_reach_m = 0.42;
};

/// Parses a robot description from YAML text; `file` names it in errors.
RobotDescription parse_robot_description(const std::string& yaml_text,
                                         const std::string& file = "");

/// Reads a robot description file (robot.yaml).
RobotDescription load_robot_description(const std::filesystem::path& file);

/// The description beside a URDF: `robot.yaml` in the URDF's folder, read
/// with load_robot_description; the defaults above when there is none.
RobotDescription robot_description_for_urdf(const std::filesystem::path& urdf_file);

}  // namespace foon
