// Reading robot.yaml (foon/motion/robot_description.hpp).
#include "foon/motion/robot_description.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>

#include "foon/error.hpp"

namespace foon {
namespace {

std::size_t line_of(const YAML::Node& n) { return static_cast<std::size_t>(n.Mark().line) + 1; }
std::size_t column_of(const YAML::Node& n) { return static_cast<std::size_t>(n.Mark().column) + 1; }

[[noreturn]] void fail(const std::string& file, const YAML::Node& at, const std::string& message) {
  throw ParseError(file, line_of(at), column_of(at), message);
}

double number(const std::string& file, const YAML::Node& n, const std::string& key, double min,
              double max) {
  double value = 0.0;
  try {
    value = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(file, n, key + ": expected a number");
  }
  if (!(value >= min && value <= max))
    fail(file, n,
         key + ": " + std::to_string(value) + " is out of range [" + std::to_string(min) + ", " +
             std::to_string(max) + "]");
  return value;
}

void read_gripper(const std::string& file, const YAML::Node& gripper, RobotDescription& out) {
  if (!gripper.IsMap()) fail(file, gripper, "gripper: expected a mapping");
  for (auto it = gripper.begin(); it != gripper.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const YAML::Node value = it->second;
    if (key == "graspable_width_m")
      out.gripper_graspable_width_m = number(file, value, "gripper." + key, 0.0, 1.0);
    else if (key == "pad_reach_m")
      out.gripper_pad_reach_m = number(file, value, "gripper." + key, 0.0, 0.5);
    else if (key == "hang_m")
      out.gripper_hang_m = number(file, value, "gripper." + key, 0.0, 0.5);
    else
      fail(file, it->first,
           "gripper: unknown key '" + key + "' (graspable_width_m, pad_reach_m, hang_m)");
  }
}

void read_elbow(const std::string& file, const YAML::Node& elbow, RobotDescription& out) {
  if (!elbow.IsMap()) fail(file, elbow, "elbow: expected a mapping");
  for (auto it = elbow.begin(); it != elbow.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const YAML::Node value = it->second;
    if (key == "joint")
      out.elbow_joint = static_cast<int>(number(file, value, "elbow.joint", -1, 64));
    else if (key == "swing_rad")
      out.elbow_swing_rad = number(file, value, "elbow.swing_rad", 0.0, 3.2);
    else
      fail(file, it->first, "elbow: unknown key '" + key + "' (joint, swing_rad)");
  }
}

void read_workspace(const std::string& file, const YAML::Node& workspace, RobotDescription& out) {
  if (!workspace.IsMap()) fail(file, workspace, "workspace: expected a mapping");
  for (auto it = workspace.begin(); it != workspace.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const YAML::Node value = it->second;  // a copy: the iterator yields a temporary
    if (key == "reach_m")
      out.workspace_reach_m = number(file, value, "workspace.reach_m", 0.01, 5.0);
    else if (key == "min_reach_m")
      out.workspace_min_reach_m = number(file, value, "workspace.min_reach_m", 0.0, 5.0);
    else
      fail(file, it->first, "workspace: unknown key '" + key + "' (reach_m, min_reach_m)");
  }
  if (out.workspace_min_reach_m >= out.workspace_reach_m)
    fail(file, workspace, "workspace: min_reach_m must be less than reach_m");
}

void read_home(const std::string& file, const YAML::Node& home, RobotDescription& out) {
  if (!home.IsMap()) fail(file, home, "home: expected a mapping");
  for (auto it = home.begin(); it != home.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const YAML::Node value = it->second;
    if (key == "reach_m")
      out.home_reach_m = number(file, value, "home.reach_m", 0.0, 2.0);
    else if (key == "above_table_m")
      out.home_above_table_m = number(file, value, "home.above_table_m", 0.0, 2.0);
    else
      fail(file, it->first, "home: unknown key '" + key + "' (reach_m, above_table_m)");
  }
}

}  // namespace

RobotDescription parse_robot_description(const std::string& yaml_text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ParseError(file, static_cast<std::size_t>(e.mark.line) + 1,
                     static_cast<std::size_t>(e.mark.column) + 1, e.msg);
  }
  if (!root.IsMap())
    throw ParseError(
        file, 1, 0,
        "expected a mapping (name, gripper, elbow, skill_posture_rad, home, workspace, "
        "max_joint_speed_rad_s, max_joint_acceleration_rad_s2)");
  RobotDescription out;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const YAML::Node value = it->second;
    if (key == "name") {
      if (!value.IsScalar()) fail(file, value, "name: expected a string");
      out.name = value.as<std::string>();
    } else if (key == "gripper") {
      read_gripper(file, value, out);
    } else if (key == "elbow") {
      read_elbow(file, value, out);
    } else if (key == "home") {
      read_home(file, value, out);
    } else if (key == "workspace") {
      read_workspace(file, value, out);
    } else if (key == "max_joint_speed_rad_s") {
      out.max_joint_speed_rad_s = number(file, value, key, 0.01, 100.0);
    } else if (key == "max_joint_acceleration_rad_s2") {
      out.max_joint_acceleration_rad_s2 = number(file, value, key, 0.01, 1000.0);
    } else if (key == "skill_posture_rad") {
      if (!value.IsSequence())
        fail(file, value, "skill_posture_rad: expected a list of joint positions");
      out.skill_posture_rad.clear();
      for (const YAML::Node& q : value)
        out.skill_posture_rad.push_back(number(file, q, "skill_posture_rad", -7.0, 7.0));
    } else {
      fail(file, it->first,
           "unknown key '" + key +
               "' (name, gripper, elbow, skill_posture_rad, home, workspace, "
               "max_joint_speed_rad_s, max_joint_acceleration_rad_s2)");
    }
  }
  return out;
}

RobotDescription load_robot_description(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw IoError("cannot read robot description " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return parse_robot_description(text.str(), file.string());
}

RobotDescription robot_description_for_urdf(const std::filesystem::path& urdf_file) {
  const std::filesystem::path beside = urdf_file.parent_path() / "robot.yaml";
  std::error_code ec;
  if (!std::filesystem::exists(beside, ec)) return RobotDescription{};
  return load_robot_description(beside);
}

}  // namespace foon
