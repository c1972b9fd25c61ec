// The 1 kHz loop allocates nothing (STYLE.md habit 7): CartesianDmp::step and
// RhythmicDmp::step run with Eigen's malloc check armed. Built as its own
// executable (test/CMakeLists.txt, "DMP allocation check") that compiles
// src/motion/dmp.cpp with EIGEN_RUNTIME_NO_MALLOC and assertions enabled, so
// any heap allocation by Eigen inside step() aborts the test.
#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "build with EIGEN_RUNTIME_NO_MALLOC"
#endif
#ifdef NDEBUG
#error "build without NDEBUG (Eigen's malloc check is an assertion)"
#endif
#include <gtest/gtest.h>

#include <cmath>

#include "foon/motion/dmp.hpp"

namespace foon {
namespace {

constexpr double kPi = 3.14159265358979323846;

CartesianTrajectory demonstration() {
  CartesianTrajectory d;
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.01 * k, u = t / 2.0, s = u * u * u * (10 - 15 * u + 6 * u * u);
    d.push_back(t, Eigen::Vector3d(0.4 + 0.2 * s, 0.1 * std::sin(kPi * s), 0.3 - 0.1 * s),
                Eigen::Quaterniond(Eigen::AngleAxisd(1.2 * s, Eigen::Vector3d::UnitZ())));
  }
  return d;
}

TEST(DmpNoMalloc, EigenMallocCheckIsArmed) {
  Eigen::internal::set_is_malloc_allowed(false);
  EXPECT_DEATH(
      {
        Eigen::VectorXd v(100);
        v.setZero();
      },
      "");
  Eigen::internal::set_is_malloc_allowed(true);
}

TEST(DmpNoMalloc, CartesianStepAllocatesNothing) {
  CartesianDmp dmp = CartesianDmp::learn(demonstration(), 30);
  const auto& p = dmp.parameters();
  dmp.reset(p.start_position_m + Eigen::Vector3d(0.01, 0.0, 0.0), p.start_orientation,
            p.goal_position_m, p.goal_orientation, 2.5);
  // With the obstacle coupling term active (obstacles on the path's way).
  dmp.set_obstacles(
      {0.5 * (p.start_position_m + p.goal_position_m) + Eigen::Vector3d(0.0, 0.02, 0.0),
       p.goal_position_m + Eigen::Vector3d(0.05, 0.0, 0.0)});
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 2000; ++k) {
    dmp.step(0.001);
    omega += dmp.angular_velocity_rad_s();
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(dmp.position_m().allFinite());
  EXPECT_TRUE(omega.allFinite());
  EXPECT_NEAR(dmp.time_s(), 2.0, 1e-9);
}

TEST(DmpNoMalloc, RhythmicStepAllocatesNothing) {
  Eigen::MatrixXd samples(100, 3);
  for (int k = 0; k < 100; ++k) {
    const double ph = 2 * kPi * k / 100;
    samples.row(k) << 0.03 * std::cos(ph), 0.03 * std::sin(ph), 0.2;
  }
  RhythmicDmp dmp = RhythmicDmp::learn(samples, 1.0, 25);
  const Eigen::VectorXd start = Eigen::Vector3d(0.0, 0.0, 0.2),
                        anchor = Eigen::Vector3d(0.1, 0.0, 0.2);
  dmp.reset(start, anchor, 1.5, 0.8);
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 2000; ++k) dmp.step(0.001);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(dmp.position().allFinite());
}

}  // namespace
}  // namespace foon
