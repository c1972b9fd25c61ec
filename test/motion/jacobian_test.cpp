#include "foon/motion/jacobian.hpp"

#include <gtest/gtest.h>

#include <random>

#include "foon/error.hpp"
#include "foon/motion/forward_kinematics.hpp"
#include "motion/robot_paths.hpp"

namespace foon {
namespace {

// Central differences of the tip pose: linear velocity of the tip origin and
// angular velocity, both in the base frame.
Jacobian numeric_jacobian(const KinematicModel& model, const Eigen::VectorXd& q) {
  const double h = 1e-6;
  Jacobian J(6, static_cast<Eigen::Index>(model.dof()));
  for (Eigen::Index i = 0; i < J.cols(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const auto Tp = tip_pose(model, qp), Tm = tip_pose(model, qm);
    J.col(i).head<3>() = (Tp.translation() - Tm.translation()) / (2 * h);
    const Eigen::AngleAxisd dR(Tp.linear() * Tm.linear().transpose());
    J.col(i).tail<3>() = dR.angle() * dR.axis() / (2 * h);
  }
  return J;
}

void check_random_configurations(const KinematicModel& model, unsigned seed) {
  std::mt19937 rng(seed);
  Jacobian J;
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(model.dof()));
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      double lo = model.position_min()[i], hi = model.position_max()[i];
      if (!std::isfinite(lo)) lo = -3;
      if (!std::isfinite(hi)) hi = 3;
      q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    const Eigen::Isometry3d T = tip_jacobian(model, q, J);
    EXPECT_TRUE(T.isApprox(tip_pose(model, q), 1e-12));
    const Jacobian J_numeric = numeric_jacobian(model, q);
    EXPECT_LT((J - J_numeric).cwiseAbs().maxCoeff(), 1e-6) << "q = " << q.transpose() << "\n"
                                                           << J << "\nvs\n"
                                                           << J_numeric;
  }
}

TEST(Jacobian, Iiwa7MatchesFiniteDifferences) {
  check_random_configurations(KinematicModel::from_file(test::iiwa7_urdf()), 1);
}

TEST(Jacobian, TiltedChainWithPrismaticAndContinuousJointsMatchesFiniteDifferences) {
  check_random_configurations(KinematicModel::from_file(test::tilted_chain_urdf()), 2);
}

TEST(Jacobian, Iiwa7StraightUpHasTheExpectedColumns) {
  const auto model = KinematicModel::from_file(test::iiwa7_urdf());
  Jacobian J;
  tip_jacobian(model, Eigen::VectorXd::Zero(7), J);
  ASSERT_EQ(J.cols(), 7);
  // A2 (about +y at 0.34 m) moves the tcp (at 1.406 m) along +x by 1.066 m/rad.
  EXPECT_NEAR(J(0, 1), 1.406 - 0.34, 1e-12);
  EXPECT_NEAR(J(4, 1), 1.0, 1e-12);
  // A4 (about -y at 0.74 m) moves it along -x.
  EXPECT_NEAR(J(0, 3), -(1.406 - 0.74), 1e-12);
  EXPECT_NEAR(J(4, 3), -1.0, 1e-12);
  // The axial joints only turn the tool about z (the straight arm is singular).
  for (int i : {0, 2, 4, 6}) {
    EXPECT_LT(J.col(i).head<3>().norm(), 1e-12);
    EXPECT_NEAR(J(5, i), 1.0, 1e-12);
  }
}

TEST(Jacobian, WrongConfigurationSizeThrows) {
  const auto model = KinematicModel::from_file(test::iiwa7_urdf());
  Jacobian J;
  EXPECT_THROW(tip_jacobian(model, Eigen::VectorXd::Zero(3), J), InputError);
}

}  // namespace
}  // namespace foon
