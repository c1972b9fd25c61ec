#include "foon/sim/bullet_robot.hpp"

#include <gtest/gtest.h>

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <cmath>

#include "foon/error.hpp"
#include "foon/motion/forward_kinematics.hpp"
#include "foon/motion/inverse_kinematics.hpp"
#include "foon/motion/urdf_model.hpp"
#include "foon/sim/tcp_motion.hpp"
#include "motion/robot_paths.hpp"
#include "sim/robot_test_world.hpp"

namespace foon::sim {
namespace {

constexpr double kDt = test::RobotTestWorld::kTimeStep_s;

Eigen::VectorXd home() {
  Eigen::VectorXd q(7);
  q << 0.0, 0.5, 0.0, -1.5, 0.0, 1.14, 0.0;
  return q;
}

/// Tool pointing down (tcp z = world -z), fingers closing along world y.
Eigen::Isometry3d tool_down_at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  T.translation() = p;
  return T;
}

Eigen::Vector3d position_of(const btRigidBody& body) {
  const btVector3 p = body.getCenterOfMassPosition();
  return {p.x(), p.y(), p.z()};
}

struct Cell {
  test::RobotTestWorld world;
  btRigidBody* table = nullptr;
  btRigidBody* box = nullptr;
  std::unique_ptr<BulletRobot> robot;
  static constexpr double kBox = 0.05;  // 5 cm cube, 0.2 kg

  Cell() {
    table = &world.add_table(0.6, 0.0, 0.0, Eigen::Vector3d(0.8, 1.2, 0.1));
    box = &world.add_box(Eigen::Vector3d(0.6, 0.0, kBox / 2 + 0.0005),
                         Eigen::Vector3d::Constant(kBox), 0.2, 0.8);
    robot = std::make_unique<BulletRobot>(world.dynamics(), test::iiwa7_urdf(),
                                          Eigen::Isometry3d::Identity());
    robot->set_arm_positions(home());
    robot->open_gripper();
    world.step(800);
  }
};

TEST(BulletRobot, HoldsItsPoseAgainstGravityAndTracksJointTargets) {
  Cell cell;
  BulletRobot& robot = *cell.robot;
  EXPECT_LT((robot.arm_positions() - home()).cwiseAbs().maxCoeff(), 2e-3);
  EXPECT_NEAR(robot.gripper_opening_m(), 0.085, 1e-3);
  // A joint step beyond the velocity limit: A1 moves at (at most) 98 deg/s.
  Eigen::VectorXd target = home();
  target[0] += 1.0;
  robot.set_joint_targets(target);
  double fastest = 0;
  for (int k = 0; k < 1500; ++k) {
    cell.world.step();
    fastest = std::max(fastest, std::abs(robot.arm_velocities()[0]));
  }
  const double limit = robot.arm().velocity_max()[0];
  EXPECT_GT(fastest, 0.95 * limit);
  EXPECT_LT(fastest, 1.01 * limit);
  EXPECT_NEAR(robot.arm_positions()[0], target[0], 2e-3);
  // Bullet's link pose equals FK of Bullet's joint positions.
  EXPECT_LT((robot.T_base_tcp().translation() -
             tip_pose(robot.arm(), robot.arm_positions()).translation())
                .norm(),
            1e-6);
}

// Gravity torque about A2 of the arm stretched out horizontally along +x:
// sum over links of (p_com - p_A2) x (m g), from the URDF inertials and FK.
double gravity_torque_about_a2(const Eigen::VectorXd& q) {
  const auto model = load_urdf_file(test::iiwa7_urdf());
  const auto arm = KinematicModel(*model);
  std::vector<Eigen::Isometry3d> T;
  forward_kinematics(arm, q, T);
  const Eigen::Vector3d p_a2 = T[arm.link_index("link_2")].translation();
  const Eigen::Vector3d axis = T[arm.link_index("link_2")].linear() * Eigen::Vector3d::UnitY();
  double tau = 0;
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  for (const auto& link : links) {
    if (!link->inertial || link->name == "link_0" || link->name == "link_1") continue;
    // Every link below A2 is on the tcp chain or a finger (fingers at q = 0.0425).
    Eigen::Isometry3d T_base_link;
    if (const auto i = arm.find_link(link->name)) {
      T_base_link = T[*i];
    } else {
      const auto finger = KinematicModel(*model, "gripper_base", link->name);
      T_base_link = T[arm.link_index("gripper_base")] *
                    tip_pose(finger, Eigen::VectorXd::Constant(
                                         static_cast<Eigen::Index>(finger.dof()), 0.0425));
    }
    const Eigen::Vector3d com = T_base_link * to_vector(link->inertial->origin.position);
    const Eigen::Vector3d force = link->inertial->mass * Eigen::Vector3d(0, 0, -9.81);
    tau += (com - p_a2).cross(force).dot(axis);
  }
  return tau;
}

TEST(BulletRobot, MotorsHoldGravityWithTheTorqueTheMassesNeed) {
  Cell cell;
  BulletRobot& robot = *cell.robot;
  const Eigen::VectorXd out = (Eigen::VectorXd(7) << 0, M_PI / 2, 0, 0, 0, 0, 0).finished();
  robot.set_arm_positions(out);
  cell.world.step(500);
  EXPECT_NEAR(robot.arm_positions()[1], M_PI / 2, 2e-3);
  const double expected = gravity_torque_about_a2(robot.arm_positions());
  // The motor pushes up against gravity: minus the gravity torque.
  EXPECT_NEAR(robot.arm_motor_torques()[1], -expected, 0.02 * std::abs(expected));
  EXPECT_GT(std::abs(expected), 50.0);  // a real load, below the 176 N·m limit
}

TEST(BulletRobot, MotorTorqueSaturatesAtTheUrdfEffortLimit) {
  Cell cell;
  BulletRobot& robot = *cell.robot;
  Eigen::VectorXd target = home();
  target[0] += 1.0;  // A1 turns the whole bent arm: 176 N·m at most
  robot.set_joint_targets(target);
  double peak = 0;
  int saturated_steps = 0;
  for (int k = 0; k < 200; ++k) {
    cell.world.step();
    const double tau = std::abs(robot.arm_motor_torques()[0]);
    peak = std::max(peak, tau);
    saturated_steps += tau > 0.999 * 176.0;
  }
  EXPECT_LE(peak, 176.0 + 1e-9);
  // Reaching 98 deg/s in one step would need far more: it accelerates at the limit.
  EXPECT_GT(saturated_steps, 3);
}

TEST(BulletRobot, GraspWithoutPadContactFailsAndSaysWhy) {
  Cell cell;
  BulletRobot& robot = *cell.robot;
  GraspResult r = robot.grasp();
  EXPECT_EQ(r.status, GraspStatus::NoContact);
  EXPECT_FALSE(r.grasped());
  EXPECT_EQ(r.message, "neither finger pad touches an object");
  EXPECT_FALSE(robot.holding());
  // Closing on nothing: the fingers close fully and there is still nothing to hold.
  robot.close_gripper();
  cell.world.step(800);
  EXPECT_LT(robot.gripper_opening_m(), 1e-3);
  EXPECT_EQ(robot.grasp().status, GraspStatus::NoContact);
}

TEST(BulletRobot, GraspWithOnlyOnePadTouchingFails) {
  Cell cell;
  BulletRobot& robot = *cell.robot;
  TcpMotion mover(robot, [&] { cell.world.step(); });
  ASSERT_TRUE(mover.move_linear(tool_down_at({0.6, 0.0, Cell::kBox / 2}), 2.0, 0.0).reached);
  // Put the box against the left pad's inner face only (the left pad is at +y).
  const Eigen::Isometry3d T_left = robot.multibody().T_world_link("left_pad");
  btTransform T = cell.box->getWorldTransform();
  T.setOrigin(
      btVector3(0.6, T_left.translation().y() - Cell::kBox / 2 + 0.0002, Cell::kBox / 2 + 0.0002));
  cell.box->setWorldTransform(T);
  cell.box->setLinearVelocity(btVector3(0, 0, 0));
  cell.world.step(5);
  const GraspResult r = robot.grasp();
  EXPECT_EQ(r.status, GraspStatus::OnePadOnly) << r.message;
  EXPECT_EQ(r.object, cell.box);
  EXPECT_NE(r.message.find("only the left pad"), std::string::npos) << r.message;
  EXPECT_FALSE(robot.holding());
}

TEST(BulletRobot, GraspLiftMovePlaceRelease) {
  Cell cell;
  BulletRobot& robot = *cell.robot;
  TcpMotion mover(robot, [&] { cell.world.step(); });
  const Eigen::Vector3d box_start = position_of(*cell.box);
  ASSERT_NEAR(box_start.z(), Cell::kBox / 2, 1e-3);  // resting on the table

  // Approach from above, then descend so the pads straddle the box.
  ASSERT_TRUE(
      mover.move_linear(tool_down_at(box_start + Eigen::Vector3d(0, 0, 0.15)), 2.0).reached);
  const TcpMotionResult descent = mover.move_linear(tool_down_at(box_start), 1.5);
  ASSERT_TRUE(descent.reached) << descent.message;
  EXPECT_LT(descent.worst_tracking_error_m, 0.002);
  EXPECT_LT((robot.T_world_tcp().translation() - box_start).norm(), 2e-3);
  EXPECT_LT((position_of(*cell.box) - box_start).norm(), 1e-3);  // not disturbed

  // A light grip: 1 N per pad cannot carry the 0.2 kg box by friction
  // (2 x 0.64 x 1 N < 1.96 N), so the box follows only if grasp() attached it.
  robot.close_gripper(1.0);
  mover.wait(0.6);
  EXPECT_NEAR(robot.gripper_opening_m(), Cell::kBox, 1.5e-3);  // stopped by the box
  EXPECT_LT(robot.finger_speed_m_s(), 1e-3);
  const GraspResult grasp = robot.grasp();
  ASSERT_TRUE(grasp.grasped()) << grasp.message;
  EXPECT_EQ(grasp.object, cell.box);
  EXPECT_EQ(robot.held_body(), cell.box);
  EXPECT_EQ(robot.grasp().status, GraspStatus::AlreadyHolding);

  // Lift 10 cm: the box follows the tcp.
  const Eigen::Vector3d offset = position_of(*cell.box) - robot.T_world_tcp().translation();
  ASSERT_TRUE(
      mover.move_linear(tool_down_at(box_start + Eigen::Vector3d(0, 0, 0.10)), 1.0).reached);
  EXPECT_NEAR(position_of(*cell.box).z() - box_start.z(), 0.10, 3e-3);
  EXPECT_LT((position_of(*cell.box) - robot.T_world_tcp().translation() - offset).norm(), 2e-3);

  // Carry it 20 cm along y and set it down.
  const Eigen::Vector3d place = box_start + Eigen::Vector3d(0, 0.2, 0.0);
  ASSERT_TRUE(mover.move_linear(tool_down_at(place + Eigen::Vector3d(0, 0, 0.10)), 1.5).reached);
  EXPECT_LT((position_of(*cell.box) - (place + Eigen::Vector3d(0, 0, 0.10))).norm(), 5e-3);
  ASSERT_TRUE(mover.move_linear(tool_down_at(place + Eigen::Vector3d(0, 0, 0.001)), 1.0).reached);

  // Open: released, the box stays on the table where it was put.
  robot.open_gripper();
  EXPECT_FALSE(robot.holding());
  mover.wait(0.6);
  EXPECT_NEAR(robot.gripper_opening_m(), 0.085, 1e-3);
  ASSERT_TRUE(mover.move_linear(tool_down_at(place + Eigen::Vector3d(0, 0, 0.15)), 1.0).reached);
  const Eigen::Vector3d box_end = position_of(*cell.box);
  EXPECT_NEAR(box_end.z(), Cell::kBox / 2, 1.5e-3);
  EXPECT_LT((box_end - place).head<2>().norm(), 0.01);
  const btVector3 v = cell.box->getLinearVelocity();
  EXPECT_LT(v.length(), 1e-2);
  // It is no longer attached: the tcp left, the box did not follow.
  EXPECT_GT(robot.T_world_tcp().translation().z() - box_end.z(), 0.12);
  EXPECT_EQ(robot.grasp().status, GraspStatus::NoContact);
}

TEST(BulletRobot, OpensTheFingersToAGivenGapAndChecksCollisionsWithThem) {
  Cell cell;
  BulletRobot& robot = *cell.robot;
  EXPECT_NEAR(robot.max_gripper_opening_m(), 0.085, 1e-3);
  EXPECT_NEAR(robot.min_gripper_opening_m(), 0.0, 1e-3);
  robot.open_gripper(0.050);
  cell.world.step(600);
  EXPECT_NEAR(robot.gripper_opening_m(), 0.050, 1e-3);
  robot.open_gripper(0.5);  // wider than the fingers go: as wide as they go
  cell.world.step(600);
  EXPECT_NEAR(robot.gripper_opening_m(), 0.085, 1e-3);

  // The tool down with the 5 cm box between the pads, 1 cm clear of each:
  // opened to 7 cm the fingers touch nothing; opened to 4 cm they would
  // touch the box. The check leaves the fingers as they stand.
  Eigen::VectorXd q = robot.arm_positions();
  IkSolver ik(robot.arm());
  const Eigen::Vector3d box = position_of(*cell.box);
  const Eigen::Isometry3d T_base_grasp = robot.T_world_base().inverse() * tool_down_at(box);
  ASSERT_TRUE(ik.solve(T_base_grasp, q).converged);
  ArmCollisionQuery query;
  query.check_fingers = true;
  query.finger_opening_m = 0.070;
  EXPECT_TRUE(robot.collisions_at(q, query).empty());
  query.finger_opening_m = 0.040;
  EXPECT_FALSE(robot.collisions_at(q, query).empty());
  EXPECT_NEAR(robot.gripper_opening_m(), 0.085, 1e-3);
}

TEST(TcpMotion, InterpolatesPosesAlongTheLineAndSlerpsTheOrientation) {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = Eigen::Isometry3d::Identity();
  a.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  b.translation() = Eigen::Vector3d(0.5, -0.2, 0.7);
  b.linear() = Eigen::AngleAxisd(1.2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  EXPECT_TRUE(interpolate_pose(a, b, 0.0).isApprox(a, 1e-12));
  EXPECT_TRUE(interpolate_pose(a, b, 1.0).isApprox(b, 1e-12));
  const Eigen::Isometry3d mid = interpolate_pose(a, b, 0.5);
  EXPECT_TRUE(mid.translation().isApprox(Eigen::Vector3d(0.3, 0.0, 0.5), 1e-12));
  const Eigen::AngleAxisd half(mid.linear());
  EXPECT_NEAR(half.angle(), 0.6, 1e-12);
  EXPECT_TRUE(half.axis().isApprox(Eigen::Vector3d(1, 2, 3).normalized(), 1e-12));
}

TEST(TcpMotion, ReportsUnreachableAndBlockedGoals) {
  Cell cell;
  BulletRobot& robot = *cell.robot;
  TcpMotion motion(robot, [&] { cell.world.step(); });
  const Eigen::Vector3d above(0.6, -0.25, 0.15);
  ASSERT_TRUE(motion.move_linear(tool_down_at(above), 2.0).reached);
  // Beyond the arm's reach: IK fails on the way.
  const TcpMotionResult far = motion.move_linear(tool_down_at({1.6, -0.25, 0.15}), 1.0);
  EXPECT_FALSE(far.reached);
  EXPECT_GT(far.ik_failures, 0);
  EXPECT_NE(far.message.find("IK did not converge"), std::string::npos) << far.message;
  motion.sync();
  ASSERT_TRUE(motion.move_linear(tool_down_at(above), 2.0).reached);
  // Into the table: IK is fine, the table stops the fingers 3 cm short.
  const TcpMotionResult blocked = motion.move_linear(tool_down_at({0.6, -0.25, -0.01}), 1.0);
  EXPECT_FALSE(blocked.reached);
  EXPECT_EQ(blocked.ik_failures, 0);
  EXPECT_GT(blocked.final_position_error_m, 0.01);
  EXPECT_NE(blocked.message.find("off the goal"), std::string::npos) << blocked.message;
  EXPECT_GT(robot.T_world_tcp().translation().z(), 0.015);  // the pads rest on the table top
}

TEST(BulletRobot, RejectsWrongSizesAndMissingLinks) {
  test::RobotTestWorld world;
  BulletRobot robot(world.dynamics(), test::iiwa7_urdf(), Eigen::Isometry3d::Identity());
  EXPECT_EQ(robot.arm_dof(), 7u);
  EXPECT_THROW(robot.set_joint_targets(Eigen::VectorXd::Zero(6)), InputError);
  EXPECT_THROW(robot.set_arm_positions(Eigen::VectorXd::Zero(9)), InputError);
  EXPECT_THROW(robot.close_gripper(0.0), InputError);
  // The arm alone has no tcp and no gripper.
  EXPECT_THROW(BulletRobot(world.dynamics(), test::iiwa7_arm_urdf(), Eigen::Isometry3d::Identity()),
               InputError);
}

}  // namespace
}  // namespace foon::sim
