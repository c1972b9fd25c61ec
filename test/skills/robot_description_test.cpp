// Reading robot.yaml (foon/motion/robot_description.hpp).
#include <gtest/gtest.h>

#include "foon/error.hpp"
#include "foon/motion/kinematic_model.hpp"
#include "foon/motion/robot_description.hpp"
#include "foon/skills/skill_plan.hpp"

namespace foon {
namespace {

TEST(RobotDescription, TheIiwaFileGivesTheGripperElbowAndPosture) {
  const RobotDescription d =
      load_robot_description(std::string(FOON_SOURCE_DIR) + "/robots/iiwa7/robot.yaml");
  EXPECT_EQ(d.name, "iiwa7");
  EXPECT_DOUBLE_EQ(d.gripper_graspable_width_m, 0.080);
  EXPECT_DOUBLE_EQ(d.gripper_pad_reach_m, 0.019);
  EXPECT_DOUBLE_EQ(d.gripper_hang_m, 0.045);
  EXPECT_EQ(d.elbow_joint, 2);
  EXPECT_DOUBLE_EQ(d.elbow_swing_rad, 0.8);
  EXPECT_EQ(d.skill_posture_rad, (std::vector<double>{0.0, 0.7, 0.0, -1.4, 0.0, 0.9, 0.0}));
  EXPECT_DOUBLE_EQ(d.home_reach_m, 0.52);
  EXPECT_DOUBLE_EQ(d.home_above_table_m, 0.30);
  EXPECT_DOUBLE_EQ(d.max_joint_speed_rad_s, 3.0);
  EXPECT_DOUBLE_EQ(d.workspace_reach_m, 0.75);
  EXPECT_DOUBLE_EQ(d.workspace_min_reach_m, 0.42);
}

TEST(RobotDescription, TheWorkspaceIsReadAndAnInnerReachBeyondTheOuterIsAnError) {
  const RobotDescription d =
      parse_robot_description("workspace:\n  reach_m: 0.9\n  min_reach_m: 0.3\n", "robot.yaml");
  EXPECT_DOUBLE_EQ(d.workspace_reach_m, 0.9);
  EXPECT_DOUBLE_EQ(d.workspace_min_reach_m, 0.3);
  EXPECT_THROW(
      parse_robot_description("workspace:\n  reach_m: 0.3\n  min_reach_m: 0.4\n", "robot.yaml"),
      ParseError);
  EXPECT_THROW(parse_robot_description("workspace:\n  depth_m: 0.3\n", "robot.yaml"), ParseError);
}

TEST(RobotDescription, TheHomePoseIsReadFromTheFileAndAnUnknownHomeKeyIsAnError) {
  const RobotDescription d =
      parse_robot_description("home:\n  reach_m: 0.4\n  above_table_m: 0.2\n", "robot.yaml");
  EXPECT_DOUBLE_EQ(d.home_reach_m, 0.4);
  EXPECT_DOUBLE_EQ(d.home_above_table_m, 0.2);
  EXPECT_THROW(parse_robot_description("home:\n  height_m: 0.2\n", "robot.yaml"), ParseError);
}

TEST(RobotDescription, TheFileBesideTheUrdfIsFoundAndTheDefaultsWithout) {
  const RobotDescription d =
      robot_description_for_urdf(std::string(FOON_SOURCE_DIR) + "/robots/iiwa7/iiwa7.urdf");
  EXPECT_EQ(d.name, "iiwa7");
  const RobotDescription none = robot_description_for_urdf("/nonexistent/folder/arm.urdf");
  EXPECT_EQ(none.name, "");
  EXPECT_EQ(none.skill_posture_rad.size(), 7u);
}

TEST(RobotDescription, AnUnknownKeyIsAnErrorWithItsLine) {
  const std::string text = "name: arm\ngripper:\n  graspable_width_m: 0.05\n  pad_lenght_m: 0.02\n";
  try {
    (void)parse_robot_description(text, "robot.yaml");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "robot.yaml");
    EXPECT_EQ(e.line(), 4u);
    EXPECT_NE(std::string(e.what()).find("pad_lenght_m"), std::string::npos) << e.what();
  }
}

TEST(RobotDescription, AValueOutOfRangeIsAnErrorWithItsLine) {
  try {
    (void)parse_robot_description("elbow:\n  joint: 2\n  swing_rad: 9.0\n", "robot.yaml");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 3u);
  }
}

TEST(RobotDescription, TheSkillPostureAppliesOnlyToAnArmWithAsManyJoints) {
  const KinematicModel arm =
      KinematicModel::from_file(std::string(FOON_SOURCE_DIR) + "/robots/iiwa7/iiwa7.urdf");
  RobotDescription d;
  EXPECT_EQ(skills::skill_posture(d, arm).size(), 7);
  d.skill_posture_rad = {0.0, 0.5};
  EXPECT_EQ(skills::skill_posture(d, arm).size(), 0);
}

}  // namespace
}  // namespace foon
