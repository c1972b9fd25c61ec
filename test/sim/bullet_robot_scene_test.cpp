// The robot in a BulletWorld (the Greek salad scene): it grasps the salt
// shaker, the world reports it as held, and it puts it back.
#include <gtest/gtest.h>

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "foon/motion/forward_kinematics.hpp"
#include "foon/motion/inverse_kinematics.hpp"
#include "foon/scene/scene_loader.hpp"
#include "foon/sim/bullet_robot.hpp"
#include "foon/sim/bullet_world.hpp"
#include "foon/sim/tcp_motion.hpp"

namespace foon::sim {
namespace {

namespace fs = std::filesystem;

/// Tool pointing down, fingers closing along world x.
Eigen::Isometry3d tool_down_at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  T.translation() = p;
  return T;
}

TEST(BulletRobotInScene, GraspsTheSaltShakerAndTheWorldReportsItHeld) {
  const Scene scene = load_scene_file(
      (fs::path(FOON_SOURCE_DIR) / "data" / "scenes" / "greek_salad.yaml").string());
  BulletWorld world(scene);
  ASSERT_TRUE(world.settle(2.0).at_rest);
  const fs::path urdf = resolve_data_path(scene, scene.robot.urdf);
  BulletRobot robot(world, urdf, T_world_robot_base(scene.robot));

  // Start above the shaker from an IK solution (with restarts).
  const Eigen::Isometry3d T_world_shaker = world.T_world_object("shaker_salt");
  const Eigen::Vector3d bottom = T_world_shaker.translation() - Eigen::Vector3d(0, 0, 0.045);
  IkOptions global;
  global.max_restarts = 20;
  IkSolver start_ik(robot.arm(), global);
  Eigen::VectorXd q(7);
  q << 0.0, 0.5, 0.0, -1.5, 0.0, 1.14, 0.0;
  ASSERT_TRUE(start_ik
                  .solve(robot.T_world_base().inverse() *
                             tool_down_at(bottom + Eigen::Vector3d(0, 0, 0.25)),
                         q)
                  .converged);
  robot.set_arm_positions(q);
  robot.open_gripper();
  world.step(700);

  TcpMotion mover(robot, [&] { world.step(); });
  // The pads straddle the shaker 6 cm above the table (the palm clears its top).
  ASSERT_TRUE(mover.move_linear(tool_down_at(bottom + Eigen::Vector3d(0, 0, 0.06)), 1.5).reached);
  EXPECT_EQ(robot.grasp().status, GraspStatus::NoContact);
  robot.close_gripper(30.0);
  world.step(800);
  const GraspResult grasp = robot.grasp();
  ASSERT_TRUE(grasp.grasped()) << grasp.message;
  EXPECT_EQ(grasp.object_name, "shaker_salt");
  EXPECT_EQ(grasp.object, world.body("shaker_salt"));
  ASSERT_TRUE(world.held_object().has_value());
  EXPECT_EQ(*world.held_object(), "shaker_salt");

  const double gap_held = robot.gripper_opening_m();
  ASSERT_TRUE(mover.move_linear(tool_down_at(bottom + Eigen::Vector3d(0, 0, 0.16)), 1.0).reached);
  // Held, the shaker no longer touches the fingers: they stay where they closed on
  // it, backed off 1.5 mm each (no drift, no squeeze against the grasp constraint).
  EXPECT_NEAR(robot.gripper_opening_m(), gap_held + 0.003, 5e-4);
  EXPECT_NEAR(
      world.T_world_object("shaker_salt").translation().z() - T_world_shaker.translation().z(),
      0.10, 5e-3);

  // Carrying the shaker squeezed between the pads, the joint servos track the
  // tcp within a few millimetres.
  TcpMotionOptions loaded;
  loaded.position_tolerance_m = 0.005;
  loaded.orientation_tolerance_rad = 0.03;
  TcpMotion loaded_mover(
      robot, [&] { world.step(); }, loaded);
  const TcpMotionResult down =
      loaded_mover.move_linear(tool_down_at(bottom + Eigen::Vector3d(0, 0, 0.064)), 1.0);
  ASSERT_TRUE(down.reached) << down.message;
  robot.open_gripper();
  EXPECT_FALSE(world.held_object().has_value());
  world.step(600);
  ASSERT_TRUE(mover.move_linear(tool_down_at(bottom + Eigen::Vector3d(0, 0, 0.25)), 1.0).reached);
  const Eigen::Isometry3d T_after = world.T_world_object("shaker_salt");
  EXPECT_LT((T_after.translation() - T_world_shaker.translation()).norm(), 0.01);
  EXPECT_GT((T_after.linear().col(2)).z(), 0.99);  // standing upright
}

/// IK from the robot's current configuration (a few restarts) for a tool-down tcp at p.
Eigen::VectorXd ik_tool_down(const BulletRobot& robot, const Eigen::Vector3d& p) {
  IkOptions options;
  options.max_restarts = 20;
  IkSolver ik(robot.arm(), options);
  Eigen::VectorXd q = robot.arm_positions();
  EXPECT_TRUE(ik.solve(robot.T_world_base().inverse() * tool_down_at(p), q).converged);
  return q;
}

bool has(const std::vector<std::string>& v, const std::string& entry) {
  return std::find(v.begin(), v.end(), entry) != v.end();
}

TEST(BulletRobotInScene, CollisionsAtNamesWhatTheArmAndTheHeldObjectWouldTouchAndChangesNothing) {
  const Scene scene = load_scene_file(
      (fs::path(FOON_SOURCE_DIR) / "data" / "scenes" / "greek_salad.yaml").string());
  BulletWorld world(scene);
  ASSERT_TRUE(world.settle(2.0).at_rest);
  BulletRobot robot(world, resolve_data_path(scene, scene.robot.urdf),
                    T_world_robot_base(scene.robot));
  const Eigen::Vector3d bottom =
      world.T_world_object("shaker_salt").translation() - Eigen::Vector3d(0, 0, 0.045);
  robot.set_arm_positions(ik_tool_down(robot, bottom + Eigen::Vector3d(0, 0, 0.25)));
  robot.open_gripper();
  world.step(700);

  // High above the shaker nothing is touched.
  EXPECT_TRUE(robot.collisions_at(robot.arm_positions()).empty());
  // With the tcp 2 cm above the table, the palm (4 cm above the tcp) is inside
  // the 9 cm shaker; the fingers and pads are checked only when asked.
  const Eigen::VectorXd q_low = ik_tool_down(robot, bottom + Eigen::Vector3d(0, 0, 0.02));
  const Eigen::VectorXd q_before = robot.arm_positions(), qd_before = robot.arm_velocities();
  const Eigen::Isometry3d T_before = robot.T_world_tcp();
  const std::vector<std::string> low = robot.collisions_at(q_low);
  EXPECT_TRUE(has(low, "link_7 touches 'shaker_salt'")) << ::testing::PrintToString(low);
  for (const std::string& entry : low) EXPECT_EQ(entry.find("pad"), std::string::npos) << entry;
  // Allowed objects are left out.
  ArmCollisionQuery allowed;
  allowed.links_may_touch = {"shaker_salt"};
  EXPECT_FALSE(has(robot.collisions_at(q_low, allowed), "link_7 touches 'shaker_salt'"));
  // With the tcp 5 mm above the table the pads (3.75 cm long about the tcp)
  // are in it; they are open around the shaker, which they may touch.
  ArmCollisionQuery with_fingers;
  with_fingers.check_fingers = true;
  with_fingers.fingers_may_touch = {"shaker_salt"};
  const std::vector<std::string> fingers =
      robot.collisions_at(ik_tool_down(robot, bottom + Eigen::Vector3d(0, 0, 0.005)), with_fingers);
  EXPECT_TRUE(has(fingers, "left_pad touches the table") ||
              has(fingers, "left_finger touches the table"))
      << ::testing::PrintToString(fingers);
  // The simulation is exactly as it was.
  EXPECT_EQ(robot.arm_positions(), q_before);
  EXPECT_EQ(robot.arm_velocities(), qd_before);
  EXPECT_TRUE(robot.T_world_tcp().isApprox(T_before, 0.0));

  // Held, the shaker moves with the hand in the check: 3 cm lower than where
  // it was grasped, it is inside the table.
  TcpMotion mover(robot, [&] { world.step(); });
  ASSERT_TRUE(mover.move_linear(tool_down_at(bottom + Eigen::Vector3d(0, 0, 0.06)), 1.5).reached);
  robot.close_gripper(30.0);
  world.step(800);
  ASSERT_TRUE(robot.grasp().grasped());
  EXPECT_TRUE(robot.collisions_at(robot.arm_positions()).empty())
      << "resting on the table is not a collision";
  const Eigen::Vector3d shaker_before = world.T_world_object("shaker_salt").translation();
  const std::vector<std::string> sunk =
      robot.collisions_at(ik_tool_down(robot, bottom + Eigen::Vector3d(0, 0, 0.03)));
  EXPECT_TRUE(has(sunk, "held 'shaker_salt' touches the table")) << ::testing::PrintToString(sunk);
  EXPECT_EQ(world.T_world_object("shaker_salt").translation(), shaker_before);
}

}  // namespace
}  // namespace foon::sim
