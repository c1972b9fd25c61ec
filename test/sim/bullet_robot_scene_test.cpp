// The robot in a BulletWorld (the Greek salad scene): it grasps the salt
// shaker, the world reports it as held, and it puts it back.
#include <gtest/gtest.h>

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <cmath>
#include <filesystem>

#include "foon/motion/forward_kinematics.hpp"
#include "foon/motion/inverse_kinematics.hpp"
#include "foon/sim/bullet_robot.hpp"
#include "foon/sim/bullet_world.hpp"
#include "foon/sim/scene_loader.hpp"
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
  const Scene scene =
      load_scene_file((fs::path(FOON_SOURCE_DIR) / "data" / "scenes" / "greek_salad.yaml").string());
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
  ASSERT_TRUE(start_ik.solve(robot.T_world_base().inverse() * tool_down_at(bottom + Eigen::Vector3d(0, 0, 0.25)), q)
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
  EXPECT_NEAR(world.T_world_object("shaker_salt").translation().z() - T_world_shaker.translation().z(), 0.10, 5e-3);

  // Carrying the shaker squeezed between the pads, the joint servos track the
  // tcp within a few millimetres.
  TcpMotionOptions loaded;
  loaded.position_tolerance_m = 0.005;
  loaded.orientation_tolerance_rad = 0.03;
  TcpMotion loaded_mover(robot, [&] { world.step(); }, loaded);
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

}  // namespace
}  // namespace foon::sim
