#include "foon/sim/urdf_multibody.hpp"

#include <gtest/gtest.h>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <random>
#include <string>

#include "foon/error.hpp"
#include "foon/motion/forward_kinematics.hpp"
#include "foon/motion/kinematic_model.hpp"
#include "foon/motion/urdf_model.hpp"
#include "motion/robot_paths.hpp"
#include "sim/robot_test_world.hpp"

namespace foon::sim {
namespace {

Eigen::Isometry3d some_base_pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.3, -0.2, 0.75);
  T.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

double rotation_error_rad(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

// Sets random in-limit positions on every joint of the multibody and checks
// every link frame against FK of the chain from the root to that link.
void expect_fk_agrees(const std::filesystem::path& urdf, int configurations, unsigned seed,
                      const UrdfMultiBodyOptions& options = {}) {
  test::RobotTestWorld world;
  const Eigen::Isometry3d T_world_base = some_base_pose();
  UrdfMultiBody robot(urdf, world.dynamics(), T_world_base, options);
  std::vector<KinematicModel> chains;
  for (std::size_t i = 1; i < robot.link_names().size(); ++i)
    chains.push_back(KinematicModel::from_file(urdf, "", robot.link_names()[i]));
  std::mt19937 rng(seed);
  double worst_m = 0, worst_rad = 0;
  for (int k = 0; k < configurations; ++k) {
    for (std::size_t j = 0; j < robot.joints().size(); ++j) {
      const JointLimits& l = robot.joints()[j].limits;
      const double lo = std::isfinite(l.position_min) ? l.position_min : -3.0;
      const double hi = std::isfinite(l.position_max) ? l.position_max : 3.0;
      robot.set_joint_position(j, std::uniform_real_distribution<double>(lo, hi)(rng));
    }
    robot.update_link_transforms();
    EXPECT_LT((robot.T_world_link(robot.link_names()[0]).matrix() - T_world_base.matrix()).norm(),
              1e-9);
    for (const KinematicModel& chain : chains) {
      Eigen::VectorXd q(static_cast<Eigen::Index>(chain.dof()));
      for (std::size_t j = 0; j < chain.dof(); ++j)
        q[static_cast<Eigen::Index>(j)] =
            robot.joint_position(robot.joint_index(chain.joints()[j].name));
      const Eigen::Isometry3d expected = T_world_base * tip_pose(chain, q);
      const Eigen::Isometry3d actual = robot.T_world_link(chain.tip_link());
      const double dp = (expected.translation() - actual.translation()).norm();
      const double dr = rotation_error_rad(expected, actual);
      worst_m = std::max(worst_m, dp);
      worst_rad = std::max(worst_rad, dr);
      EXPECT_LT(dp, 1e-6) << chain.tip_link();
      EXPECT_LT(dr, 1e-6) << chain.tip_link();
    }
  }
  std::printf("%s: worst link frame error %.2e m, %.2e rad\n", urdf.filename().c_str(), worst_m,
              worst_rad);
}

TEST(UrdfMultiBody, ForwardKinematicsAgreesWithBulletAtRandomConfigurations) {
  expect_fk_agrees(test::iiwa7_urdf(), 100, 1);
}

TEST(UrdfMultiBody, RotatedOriginsInertialOffsetsAndPrismaticJointsAgreeToo) {
  expect_fk_agrees(test::tilted_chain_urdf(), 100, 2);
}

TEST(UrdfMultiBody, ForwardKinematicsAgreesWithFixedLinksKeptAsBulletLinks) {
  UrdfMultiBodyOptions unfolded;
  unfolded.fold_fixed_links = false;
  expect_fk_agrees(test::iiwa7_urdf(), 20, 3, unfolded);
  UrdfMultiBodyOptions pads_kept;
  pads_kept.keep_links = {"left_pad", "right_pad"};
  expect_fk_agrees(test::iiwa7_urdf(), 20, 4, pads_kept);
}

TEST(UrdfMultiBody, LinksJointsAndMassesComeFromTheUrdf) {
  test::RobotTestWorld world;
  UrdfMultiBody robot(test::iiwa7_urdf(), world.dynamics(), Eigen::Isometry3d::Identity());
  EXPECT_EQ(robot.robot_name(), "iiwa7");
  // All 15 URDF links by name, depth first from the root.
  ASSERT_EQ(robot.link_names().size(), 15u);
  EXPECT_EQ(robot.link_names()[0], "link_0");
  EXPECT_EQ(robot.link_index("link_0"), -1);
  EXPECT_EQ(robot.link_index("link_1"), 0);
  EXPECT_FALSE(robot.find_link("no_such_link").has_value());
  EXPECT_THROW(robot.link_index("no_such_link"), InputError);
  EXPECT_THROW(robot.T_world_link("no_such_link"), InputError);
  // Fixed links are folded: 7 arm links and 2 fingers are Bullet links.
  EXPECT_EQ(robot.multibody().getNumLinks(), 9);
  EXPECT_EQ(robot.bullet_link_count(), 9);
  EXPECT_TRUE(robot.multibody().hasFixedBase());
  for (const char* name : {"flange", "gripper_base", "tcp", "left_pad", "right_pad"}) {
    EXPECT_TRUE(robot.is_folded(name)) << name;
  }
  EXPECT_FALSE(robot.is_folded("link_7"));
  EXPECT_EQ(robot.link_index("tcp"), robot.link_index("link_7"));
  EXPECT_EQ(robot.link_index("left_pad"), robot.link_index("left_finger"));
  EXPECT_EQ(robot.bullet_link_name(robot.link_index("tcp")), "link_7");
  EXPECT_EQ(robot.collider(robot.link_index("left_pad")).m_link, robot.link_index("left_pad"));
  EXPECT_TRUE(robot.has_geometry(robot.link_index("left_finger")));
  // 7 arm joints and 2 fingers move; the right finger mimics the left.
  ASSERT_EQ(robot.joints().size(), 9u);
  const MultiBodyJoint& right = robot.joints()[robot.joint_index("right_finger_joint")];
  EXPECT_EQ(right.type, JointType::Prismatic);
  ASSERT_TRUE(right.mimic.has_value());
  EXPECT_EQ(right.mimic->joint, "left_finger_joint");
  EXPECT_DOUBLE_EQ(robot.joints()[robot.joint_index("joint_a1")].limits.effort_max, 176.0);
  // Every link keeps its mass: 23.9 kg arm + 0.9 kg gripper.
  double mass = robot.multibody().getBaseMass();
  for (int i = 0; i < robot.multibody().getNumLinks(); ++i)
    mass += robot.multibody().getLinkMass(i);
  EXPECT_NEAR(mass, 24.8, 1e-9);
  EXPECT_NEAR(robot.multibody().getLinkMass(robot.link_index("link_7")), 0.3 + 0.7, 1e-12);
  // Joint limit constraints for the 9 limited joints, and the mimic tie.
  EXPECT_EQ(world.dynamics().getNumMultiBodyConstraints(), 10);
  // A collider per Bullet link and the base.
  EXPECT_EQ(world.dynamics().getNumCollisionObjects(), 10);

  test::RobotTestWorld other;
  UrdfMultiBodyOptions keep;
  keep.keep_links = {"left_pad", "right_pad"};
  UrdfMultiBody with_pads(test::iiwa7_urdf(), other.dynamics(), Eigen::Isometry3d::Identity(),
                          keep);
  EXPECT_EQ(with_pads.bullet_link_count(), 11);
  EXPECT_FALSE(with_pads.is_folded("left_pad"));
  EXPECT_EQ(with_pads.bullet_link_name(with_pads.link_index("left_pad")), "left_pad");
  EXPECT_THROW(UrdfMultiBody(test::iiwa7_urdf(), other.dynamics(), Eigen::Isometry3d::Identity(),
                             UrdfMultiBodyOptions{
                                 0.8, 0.001, true, true, 0.2, 0.0, 0.0, true, {"no_such_pad"}}),
               InputError);
}

// Folding fixed links merges masses and inertias (parallel-axis theorem):
// the dynamics must not change. Both arms fall from the same state.
TEST(UrdfMultiBody, FoldedFixedLinksLeaveTheDynamicsUnchanged) {
  test::RobotTestWorld world_a, world_b;
  UrdfMultiBodyOptions unfolded;
  unfolded.fold_fixed_links = false;
  UrdfMultiBody folded_arm(test::iiwa7_urdf(), world_a.dynamics(), Eigen::Isometry3d::Identity());
  UrdfMultiBody unfolded_arm(test::iiwa7_urdf(), world_b.dynamics(), Eigen::Isometry3d::Identity(),
                             unfolded);
  ASSERT_EQ(unfolded_arm.bullet_link_count(), 14);
  for (UrdfMultiBody* arm : {&folded_arm, &unfolded_arm}) {
    arm->set_joint_position(arm->joint_index("joint_a1"), 0.4);
    arm->set_joint_position(arm->joint_index("joint_a2"), 0.3);
    arm->set_joint_position(arm->joint_index("joint_a4"), -0.5);
    arm->set_joint_position(arm->joint_index("joint_a6"), 0.7);
    arm->update_link_transforms();
  }
  double largest_motion = 0;
  for (int step = 0; step < 400; ++step) {
    world_a.step();
    world_b.step();
    for (std::size_t j = 0; j < 7; ++j) {
      EXPECT_NEAR(folded_arm.joint_position(j), unfolded_arm.joint_position(j), 1e-6)
          << "joint " << j << " step " << step;
    }
    largest_motion = std::max(largest_motion, std::abs(folded_arm.joint_position(1) - 0.3));
    if (HasFailure()) break;
  }
  EXPECT_GT(largest_motion, 0.1);  // it did fall
  EXPECT_LT((folded_arm.T_world_link("tcp").translation() -
             unfolded_arm.T_world_link("tcp").translation())
                .norm(),
            1e-5);
}

TEST(UrdfMultiBody, InertiaIsDiagonalisedIntoPrincipalAxesAtTheCentreOfMass) {
  test::RobotTestWorld world;
  const Eigen::Isometry3d T_world_base = some_base_pose();
  UrdfMultiBody robot(test::tilted_chain_urdf(), world.dynamics(), T_world_base);
  const auto model = load_urdf_file(test::tilted_chain_urdf());
  for (const std::string& name : robot.link_names()) {
    const auto link = model->getLink(name);
    if (!link->inertial) continue;
    const int index = robot.link_index(name);
    ASSERT_FALSE(robot.is_folded(name));
    const btMultiBody& mb = robot.multibody();
    const btVector3 d = index < 0 ? mb.getBaseInertia() : mb.getLinkInertia(index);
    // Bullet's link frame is the centre of mass: the inertial origin in the link frame.
    const Eigen::Isometry3d T_world_link = robot.T_world_link(name);
    const Eigen::Isometry3d T_world_inertial = T_world_link * robot.T_inertial_link(name).inverse();
    const Eigen::Isometry3d T_link_origin = to_isometry(link->inertial->origin);
    EXPECT_LT(
        ((T_world_link * T_link_origin).translation() - T_world_inertial.translation()).norm(),
        1e-12)
        << name;
    // R diag(d) R^T in the world equals the URDF tensor rotated into the world.
    const urdf::Inertial& in = *link->inertial;
    Eigen::Matrix3d I_urdf;
    I_urdf << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d R_o = (T_world_link * T_link_origin).linear();
    const Eigen::Matrix3d R_i = T_world_inertial.linear();
    const Eigen::Matrix3d I_bullet =
        R_i * Eigen::Vector3d(d.x(), d.y(), d.z()).asDiagonal() * R_i.transpose();
    EXPECT_LT((I_bullet - R_o * I_urdf * R_o.transpose()).norm(), 1e-12) << name;
  }
}

TEST(UrdfMultiBody, CollidersFollowTheLinksThroughSimulationSteps) {
  test::RobotTestWorld world;
  const Eigen::Isometry3d T_world_base = some_base_pose();
  UrdfMultiBody robot(test::iiwa7_urdf(), world.dynamics(), T_world_base);
  const auto tcp_chain = KinematicModel::from_file(test::iiwa7_urdf());
  robot.set_joint_position(robot.joint_index("joint_a2"), 0.3);
  robot.set_joint_position(robot.joint_index("joint_a4"), -0.4);
  robot.update_link_transforms();
  // No motors: the arm falls under gravity. After each step the colliders
  // must match FK of the joint positions Bullet integrated.
  for (int step = 0; step < 300; ++step) {
    world.step();
    if (step % 50 != 49) continue;
    Eigen::VectorXd q(7);
    for (Eigen::Index j = 0; j < 7; ++j)
      q[j] = robot.joint_position(robot.joint_index("joint_a" + std::to_string(j + 1)));
    const Eigen::Isometry3d expected = T_world_base * tip_pose(tcp_chain, q);
    const Eigen::Isometry3d actual = robot.T_world_link("tcp");
    EXPECT_LT((expected.translation() - actual.translation()).norm(), 1e-6) << "step " << step;
    EXPECT_LT(rotation_error_rad(expected, actual), 1e-6) << "step " << step;
  }
  // It did move.
  EXPECT_GT(std::abs(robot.joint_position(robot.joint_index("joint_a2")) - 0.3), 0.05);
}

TEST(UrdfMultiBody, JointLimitConstraintsStopAFallingArm) {
  test::RobotTestWorld world;
  UrdfMultiBody robot(test::iiwa7_urdf(), world.dynamics(), Eigen::Isometry3d::Identity());
  const std::size_t a2 = robot.joint_index("joint_a2");
  robot.set_joint_position(a2, 0.5);
  robot.update_link_transforms();
  double largest = 0;
  for (int step = 0; step < 3000; ++step) {
    world.step();
    largest = std::max(largest, robot.joint_position(a2));
  }
  const double limit = robot.joints()[a2].limits.position_max;  // 120 deg
  EXPECT_GT(largest, limit - 0.05);                             // it fell all the way ...
  EXPECT_LT(largest, limit + 0.02);                             // ... and the limit held
  EXPECT_NEAR(robot.joint_position(a2), limit, 0.02);
}

TEST(UrdfMultiBody, MimicJointFollowsItsLeader) {
  test::RobotTestWorld world;
  UrdfMultiBody robot(test::iiwa7_urdf(), world.dynamics(), Eigen::Isometry3d::Identity());
  const std::size_t left = robot.joint_index("left_finger_joint");
  const std::size_t right = robot.joint_index("right_finger_joint");
  // Push only the leader; the follower moves with it.
  for (int step = 0; step < 400; ++step) {
    robot.multibody().addJointTorque(robot.joints()[left].link, 2.0);  // 2 N opening force
    world.step();
  }
  EXPECT_GT(robot.joint_position(left), 0.02);
  EXPECT_NEAR(robot.joint_position(right), robot.joint_position(left), 5e-4);
}

TEST(UrdfMultiBody, RemovesEverythingFromTheWorldWhenDestroyed) {
  test::RobotTestWorld world;
  {
    UrdfMultiBody robot(test::iiwa7_urdf(), world.dynamics(), Eigen::Isometry3d::Identity());
    EXPECT_EQ(world.dynamics().getNumMultibodies(), 1);
    EXPECT_EQ(world.dynamics().getNumCollisionObjects(), 10);
  }
  EXPECT_EQ(world.dynamics().getNumMultibodies(), 0);
  EXPECT_EQ(world.dynamics().getNumCollisionObjects(), 0);
  EXPECT_EQ(world.dynamics().getNumMultiBodyConstraints(), 0);
  world.step(10);
}

TEST(UrdfMultiBody, RefusesMeshesMasslessJointsAndMissingFiles) {
  test::RobotTestWorld world;
  for (const char* name : {"mesh_link.urdf", "massless_joint.urdf"}) {
    const auto path = std::filesystem::path(FOON_TEST_DATA_DIR) / "robots" / name;
    try {
      UrdfMultiBody robot(path, world.dynamics(), Eigen::Isometry3d::Identity());
      FAIL() << name;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path.string(), 0), 0u) << e.what();
    }
    EXPECT_EQ(world.dynamics().getNumMultibodies(), 0);
    EXPECT_EQ(world.dynamics().getNumCollisionObjects(), 0);
  }
  const auto missing = std::filesystem::path(FOON_TEST_DATA_DIR) / "robots" / "missing.urdf";
  try {
    UrdfMultiBody robot(missing, world.dynamics(), Eigen::Isometry3d::Identity());
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos);
  }
}

}  // namespace
}  // namespace foon::sim
