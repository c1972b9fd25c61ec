#include "foon/motion/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "foon/error.hpp"
#include "motion/robot_paths.hpp"

namespace foon {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Datasheet distances plus the gripper's tcp offset (0.140 m from the flange).
constexpr double kBaseToA2 = 0.34, kA2ToA4 = 0.40, kA4ToA6 = 0.40, kA6ToFlange = 0.126,
                 kFlangeToTcp = 0.14;

Eigen::VectorXd q7(double a1, double a2, double a3, double a4, double a5, double a6, double a7) {
  Eigen::VectorXd q(7);
  q << a1, a2, a3, a4, a5, a6, a7;
  return q;
}

void expect_pose(const Eigen::Isometry3d& T, const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  EXPECT_LT((T.translation() - p).norm(), 1e-12)
      << T.translation().transpose() << " vs " << p.transpose();
  EXPECT_LT((T.linear() - R).norm(), 1e-12);
}

Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

TEST(ForwardKinematics, Iiwa7StraightUpStacksTheDatasheetDistances) {
  const auto model = KinematicModel::from_file(test::iiwa7_urdf());
  std::vector<Eigen::Isometry3d> T;
  forward_kinematics(model, Eigen::VectorXd::Zero(7), T);
  ASSERT_EQ(T.size(), model.links().size());
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  expect_pose(T[model.link_index("link_0")], Eigen::Vector3d::Zero(), I);
  expect_pose(T[model.link_index("link_2")], {0, 0, kBaseToA2}, I);
  expect_pose(T[model.link_index("link_4")], {0, 0, kBaseToA2 + kA2ToA4}, I);
  expect_pose(T[model.link_index("link_6")], {0, 0, kBaseToA2 + kA2ToA4 + kA4ToA6}, I);
  const double flange_z = kBaseToA2 + kA2ToA4 + kA4ToA6 + kA6ToFlange;
  expect_pose(T[model.link_index("flange")], {0, 0, flange_z}, I);
  expect_pose(T.back(), {0, 0, flange_z + kFlangeToTcp}, I);
  expect_pose(tip_pose(model, Eigen::VectorXd::Zero(7)), {0, 0, flange_z + kFlangeToTcp}, I);
}

TEST(ForwardKinematics, Iiwa7KnownConfigurations) {
  const auto model = KinematicModel::from_file(test::iiwa7_urdf());
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  const double reach = kA2ToA4 + kA4ToA6 + kA6ToFlange + kFlangeToTcp;
  // A2 +90 deg (about +y) lays the arm along +x at the shoulder height.
  expect_pose(tip_pose(model, q7(0, kPi / 2, 0, 0, 0, 0, 0)), {reach, 0, kBaseToA2},
              rot(Y, kPi / 2));
  // ... and A1 +90 deg (about +z) turns it to +y.
  expect_pose(tip_pose(model, q7(kPi / 2, kPi / 2, 0, 0, 0, 0, 0)), {0, reach, kBaseToA2},
              rot(Z, kPi / 2) * rot(Y, kPi / 2));
  // A4 turns about -y: +90 deg folds the forearm towards -x.
  expect_pose(tip_pose(model, q7(0, 0, 0, kPi / 2, 0, 0, 0)),
              {-(kA4ToA6 + kA6ToFlange + kFlangeToTcp), 0, kBaseToA2 + kA2ToA4}, rot(Y, -kPi / 2));
  // A6 +90 deg: the wrist points along +x.
  expect_pose(tip_pose(model, q7(0, 0, 0, 0, 0, kPi / 2, 0)),
              {kA6ToFlange + kFlangeToTcp, 0, kBaseToA2 + kA2ToA4 + kA4ToA6}, rot(Y, kPi / 2));
  // A7 only turns the tool about its axis.
  expect_pose(tip_pose(model, q7(0, 0, 0, 0, 0, 0, 0.7)), {0, 0, 1.406}, rot(Z, 0.7));
  // Elbow at 90 deg with A3 turning the forearm's plane: forearm along +y.
  expect_pose(tip_pose(model, q7(0, 0, kPi / 2, -kPi / 2, 0, 0, 0)),
              {0, kA4ToA6 + kA6ToFlange + kFlangeToTcp, kBaseToA2 + kA2ToA4},
              rot(Z, kPi / 2) * rot(Y, kPi / 2));
  (void)X;
}

TEST(ForwardKinematics, FingerPadsMoveSymmetricallyByTheFingerPosition) {
  const auto left = KinematicModel::from_file(test::iiwa7_urdf(), "gripper_base", "left_pad");
  const auto right = KinematicModel::from_file(test::iiwa7_urdf(), "gripper_base", "right_pad");
  Eigen::VectorXd q(1);
  q << 0.03;
  // Pad frames lie on the pads' inner faces, 0.14 m out from the flange.
  expect_pose(tip_pose(left, q), {0, 0.03, 0.14}, Eigen::Matrix3d::Identity());
  expect_pose(tip_pose(right, q), {0, -0.03, 0.14}, Eigen::Matrix3d::Identity());
}

TEST(ForwardKinematics, EveryLinkAgreesWithTheChainEndingThere) {
  const auto model = KinematicModel::from_file(test::tilted_chain_urdf());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Isometry3d> T;
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd q(4);
    q << 2 * u(rng), 1.5 * u(rng), 0.05 + 0.1 * u(rng), 5 * u(rng);
    forward_kinematics(model, q, T);
    for (std::size_t i = 1; i < model.links().size(); ++i) {
      const auto sub =
          KinematicModel::from_file(test::tilted_chain_urdf(), "", model.links()[i].name);
      const Eigen::VectorXd q_sub = q.head(static_cast<Eigen::Index>(sub.dof()));
      EXPECT_TRUE(tip_pose(sub, q_sub).isApprox(T[i], 1e-12)) << model.links()[i].name;
    }
    EXPECT_TRUE(tip_pose(model, q).isApprox(T.back(), 1e-12));
  }
  // A rotated joint origin: j1 sits at rpy (0.3, -0.2, 0.5) in the base.
  forward_kinematics(model, Eigen::VectorXd::Zero(4), T);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  expect_pose(T[1], {0.02, 0.01, 0.12}, R);
}

TEST(ForwardKinematics, WrongConfigurationSizeThrows) {
  const auto model = KinematicModel::from_file(test::iiwa7_urdf());
  std::vector<Eigen::Isometry3d> T;
  EXPECT_THROW(forward_kinematics(model, Eigen::VectorXd::Zero(6), T), InputError);
  EXPECT_THROW(tip_pose(model, Eigen::VectorXd::Zero(8)), InputError);
}

}  // namespace
}  // namespace foon
