// Tests of foon::CartesianDmp and foon::RhythmicDmp (include/foon/motion/dmp.hpp):
// reproduction of a demonstration, generalization to new start/goal, temporal
// scaling, a reference check of the integration against the closed-form
// critically damped response, quaternion invariants, the rhythmic DMP, and
// the error cases. (The no-allocation check of step() is its own executable:
// test/motion/dmp_no_malloc_check.cpp.)
#include "foon/motion/dmp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "foon/error.hpp"

namespace foon {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kDt = 0.001;  // 1 kHz

// Minimum-jerk profile s(u), u in [0, 1].
double min_jerk(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
}

// A realistic tool-centre-point path over 2 s: a minimum-jerk approach (down
// 8 cm in 0.7 s, ending at rest) then a curved transport (an arc of ~0.35 m
// with a 6 cm lift) while the tool turns 80 deg about z and tilts up to 20
// deg and back about x.
constexpr double kDemoDuration = 2.0;
constexpr double kApproachEnd = 0.7;

Eigen::Vector3d demo_position(double t) {
  const Eigen::Vector3d p0(0.45, -0.20, 0.35);
  const double a = min_jerk(t / kApproachEnd);
  const double s = min_jerk((t - kApproachEnd) / (kDemoDuration - kApproachEnd));
  Eigen::Vector3d p = p0 + a * Eigen::Vector3d(0.0, 0.0, -0.08);
  // Arc of radius 0.25 m around (0.45, 0.05) from angle -90 deg to -10 deg.
  const double angle = -kPi / 2 + s * (80.0 * kDeg);
  p.x() += 0.25 * std::cos(angle);
  p.y() += 0.25 * std::sin(angle) + 0.25;
  p.z() += 0.06 * std::sin(kPi * s);
  return p;
}

Eigen::Quaterniond demo_orientation(double t) {
  const Eigen::Quaterniond q0(
      Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()));  // tool pointing down
  const double s = min_jerk(t / kDemoDuration);
  return Eigen::Quaterniond(
             Eigen::AngleAxisd(80.0 * kDeg * s, Eigen::Vector3d::UnitZ()) *
             Eigen::AngleAxisd(20.0 * kDeg * std::sin(kPi * s), Eigen::Vector3d::UnitX())) *
         q0;
}

CartesianTrajectory demonstration(double rate_hz, bool jitter = false) {
  CartesianTrajectory d;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const int n = static_cast<int>(std::lround(kDemoDuration * rate_hz));
  for (int k = 0; k <= n; ++k) {
    double t = kDemoDuration * k / n;
    if (jitter && k > 0 && k < n) t += u(rng) / rate_hz;  // non-uniform spacing
    d.push_back(t, demo_position(t), demo_orientation(t));
  }
  return d;
}

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

// A rollout's state at time t (linear interpolation between its samples;
// slerp for orientations).
void sample_at(const CartesianTrajectory& r, double t, Eigen::Vector3d& p, Eigen::Quaterniond& q) {
  const double dt = r.time_s[1] - r.time_s[0];
  auto k = static_cast<std::size_t>(std::floor(t / dt));
  k = std::min(k, r.size() - 2);
  const double a = std::clamp((t - r.time_s[k]) / dt, 0.0, 1.0);
  p = (1 - a) * r.position_m[k] + a * r.position_m[k + 1];
  q = r.orientation[k].slerp(a, r.orientation[k + 1]);
}

struct Rmse {
  double position_m = 0.0, orientation_rad = 0.0;
};

Rmse compare(const CartesianTrajectory& rollout, const CartesianTrajectory& demo,
             double time_scale = 1.0) {
  double sp = 0.0, so = 0.0;
  for (std::size_t i = 0; i < demo.size(); ++i) {
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
    sample_at(rollout, demo.time_s[i] * time_scale, p, q);
    sp += (p - demo.position_m[i]).squaredNorm();
    so += std::pow(angle_between(q, demo.orientation[i]), 2);
  }
  const double n = static_cast<double>(demo.size());
  return {std::sqrt(sp / n), std::sqrt(so / n)};
}

TEST(CartesianDmp, ReproducesDemonstrationAt100Hz) {
  const CartesianTrajectory demo = demonstration(100.0);
  CartesianDmp dmp = CartesianDmp::learn(demo, 30);
  EXPECT_NEAR(dmp.duration_s(), kDemoDuration, 1e-12);
  const CartesianTrajectory r = dmp.rollout(kDt);
  ASSERT_EQ(r.size(), 2001u);
  EXPECT_NEAR(r.time_s.back(), kDemoDuration, 1e-9);
  const Rmse e = compare(r, demo);
  EXPECT_LT(e.position_m, 1e-3);
  EXPECT_LT(e.orientation_rad, 1.0 * kDeg);
  // Ends at the goal.
  EXPECT_LT((r.position_m.back() - demo.position_m.back()).norm(), 1e-3);
  EXPECT_LT(angle_between(r.orientation.back(), demo.orientation.back()), 1.0 * kDeg);
  std::printf("  reproduction RMSE: %.4f mm, %.4f deg\n", e.position_m * 1e3,
              e.orientation_rad / kDeg);
}

TEST(CartesianDmp, ReproducesNonUniform1kHzDemonstration) {
  const CartesianTrajectory demo = demonstration(1000.0, true);
  CartesianDmp dmp = CartesianDmp::learn(demo, 30);
  const Rmse e = compare(dmp.rollout(kDt), demo);
  EXPECT_LT(e.position_m, 1e-3);
  EXPECT_LT(e.orientation_rad, 1.0 * kDeg);
}

TEST(CartesianDmp, ReachesNewStartAndGoalSmoothly) {
  const CartesianTrajectory demo = demonstration(100.0);
  CartesianDmp dmp = CartesianDmp::learn(demo, 30);
  const Eigen::Vector3d y0 = demo.position_m.front() + Eigen::Vector3d(0.04, -0.03, 0.02);
  const Eigen::Vector3d g = demo.position_m.back() + Eigen::Vector3d(-0.08, 0.06, 0.05);
  const Eigen::Quaterniond q0 =
      Eigen::Quaterniond(Eigen::AngleAxisd(15 * kDeg, Eigen::Vector3d::UnitY())) *
      demo.orientation.front();
  const Eigen::Quaterniond qg =
      Eigen::Quaterniond(Eigen::AngleAxisd(-25 * kDeg, Eigen::Vector3d(1, 1, 0).normalized())) *
      demo.orientation.back();
  dmp.reset(y0, q0, g, qg, kDemoDuration);
  EXPECT_TRUE(dmp.position_m().isApprox(y0));
  EXPECT_LT(angle_between(dmp.orientation(), q0), 1e-12);

  double max_speed = 0.0, max_angular_speed = 0.0, max_jump = 0.0, max_turn = 0.0;
  Eigen::Vector3d prev_p = dmp.position_m(), prev_v = dmp.velocity_m_s();
  Eigen::Quaterniond prev_q = dmp.orientation();
  double max_accel = 0.0;
  for (int k = 0; k < 2000; ++k) {
    dmp.step(kDt);
    max_speed = std::max(max_speed, dmp.velocity_m_s().norm());
    max_angular_speed = std::max(max_angular_speed, dmp.angular_velocity_rad_s().norm());
    max_jump = std::max(max_jump, (dmp.position_m() - prev_p).norm());
    max_turn = std::max(max_turn, angle_between(dmp.orientation(), prev_q));
    max_accel = std::max(max_accel, (dmp.velocity_m_s() - prev_v).norm() / kDt);
    prev_p = dmp.position_m();
    prev_v = dmp.velocity_m_s();
    prev_q = dmp.orientation();
    ASSERT_TRUE(dmp.position_m().allFinite());
  }
  EXPECT_NEAR(dmp.time_s(), kDemoDuration, 1e-9);
  EXPECT_LT((dmp.position_m() - g).norm(), 1e-3);
  EXPECT_LT(angle_between(dmp.orientation(), qg), 1.0 * kDeg);
  // Bounded and smooth: the demonstration peaks at ~0.45 m/s, ~1.6 m/s^2 and
  // ~1.3 rad/s; the generalized motion covers at most ~1.5x the distance.
  EXPECT_LT(max_speed, 1.0);
  EXPECT_LT(max_accel, 5.0);
  EXPECT_LT(max_angular_speed, 3.0);
  EXPECT_LT(max_jump, 1.0 * kDt);              // < 1 m/s between samples
  EXPECT_LT(max_turn, 3.0 * kDt);              // < 3 rad/s between samples
  EXPECT_LT(dmp.velocity_m_s().norm(), 0.02);  // nearly at rest at the end
}

TEST(CartesianDmp, TemporalScalingDoublesTheDuration) {
  const CartesianTrajectory demo = demonstration(100.0);
  CartesianDmp dmp = CartesianDmp::learn(demo, 30);
  const CartesianTrajectory r1 = dmp.rollout(kDt);
  const auto& p = dmp.parameters();
  dmp.reset(p.start_position_m, p.start_orientation, p.goal_position_m, p.goal_orientation,
            2 * kDemoDuration);
  EXPECT_DOUBLE_EQ(dmp.duration_s(), 2 * kDemoDuration);
  const CartesianTrajectory r2 = dmp.rollout(kDt);
  ASSERT_EQ(r2.size(), 4001u);
  EXPECT_NEAR(r2.time_s.back(), 2 * kDemoDuration, 1e-9);
  EXPECT_LT((r2.position_m.back() - p.goal_position_m).norm(), 1e-3);
  EXPECT_LT(angle_between(r2.orientation.back(), p.goal_orientation), 1.0 * kDeg);
  // The same path, twice as slow: r2(2t) = r1(t) (up to the 1 ms discretization).
  double max_dp = 0.0, max_dq = 0.0;
  for (std::size_t k = 0; k < r1.size(); ++k) {
    max_dp = std::max(max_dp, (r2.position_m[2 * k] - r1.position_m[k]).norm());
    max_dq = std::max(max_dq, angle_between(r2.orientation[2 * k], r1.orientation[k]));
  }
  EXPECT_LT(max_dp, 1e-3);
  EXPECT_LT(max_dq, 0.5 * kDeg);
  // Halfway through the slow rollout it is where the fast one is at t = 1 s.
  EXPECT_LT((r2.position_m[2000] - r1.position_m[1000]).norm(), 1e-3);
}

CartesianDmpParameters zero_forcing_parameters(double tau) {
  CartesianDmpParameters p;
  p.duration_s = tau;
  const Eigen::Index n = 10;
  p.centres = Eigen::VectorXd::LinSpaced(n, 1.0, 0.01);
  p.widths = Eigen::VectorXd::Constant(n, 100.0);
  p.position_weights = Eigen::MatrixXd::Zero(3, n);
  p.orientation_weights = Eigen::MatrixXd::Zero(3, n);
  p.start_position_m = Eigen::Vector3d(0.1, -0.2, 0.3);
  p.goal_position_m = Eigen::Vector3d(0.4, 0.2, 0.1);
  p.start_orientation = Eigen::Quaterniond::Identity();
  p.goal_orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, 3).normalized()));
  return p;
}

// Reference test (STYLE.md habit 8). With f = 0 each position dimension is
// the critically damped system tau^2 y'' + alpha_z tau y' + alpha_z beta_z
// (y - g) = 0, y(0) = y0, y'(0) = 0, whose solution is
//   y(t) = g + (y0 - g)(1 + w t) e^{-w t},  w = alpha_z / (2 tau).
// Semi-implicit Euler is first order: its global error is O(w dt) relative
// to |y0 - g| (the only time scale is 1/w, so the error is a function of
// w dt alone). Measured, it peaks at 0.31 w dt |y0 - g| (w dt = 0.0125 at
// tau = 1 s: 3.9e-3 relative; 7.8e-3 at tau = 0.5 s). We require
// max |y - y_ref| <= 0.4 w dt |y0 - g| over 3 tau at every 1 kHz step, for
// tau = 1 s and 0.5 s, and that the error halves when dt halves (first-order
// convergence to the closed form, i.e. no other error source).
double max_relative_error(double tau, double dt) {
  CartesianDmp dmp(zero_forcing_parameters(tau));
  const auto& p = dmp.parameters();
  const double w = p.gains.alpha_z / (2 * tau);
  const Eigen::Vector3d y0 = p.start_position_m, g = p.goal_position_m;
  const double amplitude = (y0 - g).cwiseAbs().maxCoeff();
  double max_err = 0.0;
  const int steps = static_cast<int>(std::lround(3 * tau / dt));
  for (int k = 1; k <= steps; ++k) {
    dmp.step(dt);
    const double t = k * dt;
    const Eigen::Vector3d ref = g + (y0 - g) * (1 + w * t) * std::exp(-w * t);
    max_err = std::max(max_err, (dmp.position_m() - ref).cwiseAbs().maxCoeff());
  }
  return max_err / amplitude;
}

TEST(CartesianDmp, ZeroForcingMatchesClosedFormCriticallyDampedResponse) {
  for (double tau : {1.0, 0.5}) {
    const double w = 25.0 / (2 * tau);
    const double e1 = max_relative_error(tau, kDt);
    const double e2 = max_relative_error(tau, kDt / 2);
    std::printf("  tau %.1f s: max relative error %.2e at 1 kHz, %.2e at 2 kHz (w dt = %.4f)\n",
                tau, e1, e2, w * kDt);
    EXPECT_LT(e1, 0.4 * w * kDt) << "tau " << tau;
    EXPECT_NEAR(e1 / e2, 2.0, 0.2) << "first-order convergence, tau " << tau;
  }
}

// The obstacle coupling term (Hoffmann et al. 2009): a straight transport
// past a point 2 cm off its line keeps farther from it and still ends at the
// goal; with no obstacles the rollout is the plain DMP's.
TEST(CartesianDmp, AnObstacleNearThePathIsAvoidedAndTheGoalStillReached) {
  CartesianTrajectory line;
  const Eigen::Quaterniond down(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()));
  for (int k = 0; k <= 200; ++k) {
    const double t = 2.0 * k / 200;
    line.push_back(t, Eigen::Vector3d(0.2 + 0.4 * min_jerk(t / 2.0), 0.0, 0.3), down);
  }
  CartesianDmp plain = CartesianDmp::learn(line);
  CartesianDmp avoiding = CartesianDmp::learn(line);
  const Eigen::Vector3d obstacle(0.4, 0.02, 0.3);
  avoiding.set_obstacles({obstacle});
  const CartesianTrajectory a = plain.rollout(kDt, 1.5);
  const CartesianTrajectory b = avoiding.rollout(kDt, 1.5);
  const auto closest = [&](const CartesianTrajectory& r) {
    double d = 1e9;
    for (const Eigen::Vector3d& p : r.position_m) d = std::min(d, (p - obstacle).norm());
    return d;
  };
  std::printf("  closest approach: %.4f m plain, %.4f m with the coupling term\n", closest(a),
              closest(b));
  EXPECT_LT(closest(a), 0.021);
  EXPECT_GT(closest(b), 0.04);
  EXPECT_LT((b.position_m.back() - Eigen::Vector3d(0.6, 0.0, 0.3)).norm(), 0.002);
  // It turns away from the obstacle (to -y), not through it.
  double min_y = 0.0;
  for (const Eigen::Vector3d& p : b.position_m) min_y = std::min(min_y, p.y());
  EXPECT_LT(min_y, -0.01);

  // An obstacle beyond the influence radius changes nothing.
  CartesianDmp far_away = CartesianDmp::learn(line);
  far_away.set_obstacles({Eigen::Vector3d(0.4, 0.5, 0.3)});
  const CartesianTrajectory c = far_away.rollout(kDt, 1.5);
  ASSERT_EQ(c.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(c.position_m[i], a.position_m[i]);

  EXPECT_THROW(avoiding.set_obstacles({Eigen::Vector3d(NAN, 0, 0)}), InputError);
  EXPECT_THROW(avoiding.set_obstacles({obstacle}, -1.0), InputError);
}

TEST(CartesianDmp, OrientationStaysUnitAndConvergesToGoal) {
  CartesianDmp dmp(zero_forcing_parameters(1.0));
  const Eigen::Quaterniond qg = dmp.parameters().goal_orientation;
  double prev_error = angle_between(dmp.orientation(), qg);
  EXPECT_NEAR(prev_error, 2.0, 1e-9);
  for (int k = 0; k < 3000; ++k) {
    dmp.step(kDt);
    ASSERT_NEAR(dmp.orientation().norm(), 1.0, 1e-12) << "step " << k;
    const double e = angle_between(dmp.orientation(), qg);
    ASSERT_LE(e, prev_error + 1e-12) << "monotone convergence without forcing, step " << k;
    prev_error = e;
  }
  EXPECT_LT(prev_error, 1e-3 * kDeg);
  // The rotation is about the fixed error axis (no forcing): the rotation
  // from start to now stays on that axis.
  const Eigen::AngleAxisd moved(dmp.orientation());
  EXPECT_TRUE(moved.axis().isApprox(Eigen::Vector3d(1, 2, 3).normalized(), 1e-6));

  // With a learned (non-zero) orientation forcing, too.
  CartesianDmp learned = CartesianDmp::learn(demonstration(100.0), 30);
  for (int k = 0; k < 3000; ++k) {
    learned.step(kDt);
    ASSERT_NEAR(learned.orientation().norm(), 1.0, 1e-12);
  }
  EXPECT_LT(angle_between(learned.orientation(), learned.parameters().goal_orientation),
            0.1 * kDeg);
}

TEST(CartesianDmp, ParametersRoundTripThroughTheConstructor) {
  CartesianDmp a = CartesianDmp::learn(demonstration(100.0), 20);
  EXPECT_EQ(a.parameters().basis_count(), 20u);
  CartesianDmp b(a.parameters());
  const CartesianTrajectory ra = a.rollout(kDt), rb = b.rollout(kDt);
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t k = 0; k < ra.size(); ++k) ASSERT_EQ(ra.position_m[k], rb.position_m[k]);
  // The phase decays to 0.01 at t = tau (alpha_x = 4.6).
  EXPECT_NEAR(b.phase(), std::exp(-4.6), 1e-9);
}

// A dimension whose demonstration returns to its start (a lift over an
// obstacle) cannot be scaled by g - y0; its forcing is replayed as learned.
TEST(CartesianDmp, DegenerateDimensionIsReplayedAsLearned) {
  CartesianTrajectory demo;
  for (int k = 0; k <= 150; ++k) {
    const double t = 0.01 * k, s = min_jerk(t / 1.5);
    demo.push_back(t, Eigen::Vector3d(0.3 + 0.3 * s, 0.1 * s, 0.2 + 0.05 * std::sin(kPi * s)),
                   Eigen::Quaterniond::Identity());
  }
  CartesianDmp dmp = CartesianDmp::learn(demo, 30);
  EXPECT_LT(compare(dmp.rollout(kDt), demo).position_m, 1e-3);
  const Eigen::Vector3d g = demo.position_m.back() + Eigen::Vector3d(0.05, 0.0, 0.03);
  dmp.reset(demo.position_m.front(), Eigen::Quaterniond::Identity(), g,
            Eigen::Quaterniond::Identity(), 1.5);
  const CartesianTrajectory r = dmp.rollout(kDt);
  EXPECT_LT((r.position_m.back() - g).norm(), 1e-3);
  double max_z = 0.0;
  for (const auto& p : r.position_m) max_z = std::max(max_z, p.z());
  EXPECT_GT(max_z, 0.2 + 0.045);  // still lifts (about 5 cm above the line)
  EXPECT_LT(max_z, 0.2 + 0.03 + 0.06);
}

// Greek salad seeds 11 and 18: a grasp's straight descent, demonstrated from
// where the previous segment ended, moved 10 um sideways; played from a start
// 1 mm off (where the arm's command stood), that dimension's forcing was
// scaled by 100 and the hand swung a centimetre into the mixing bowl. A
// dimension the demonstration moves less than 1 mm in is not rescaled.
TEST(CartesianDmp, ADimensionTheDemonstrationHardlyMovesInIsNotAmplified) {
  CartesianTrajectory demo;
  const Eigen::Vector3d p0(0.4, -0.1, 0.85);
  for (int k = 0; k <= 800; ++k) {
    const double t = 0.001 * k, s = min_jerk(t / 0.8);
    // 8 cm down; sideways 10 um net with a 0.1 mm wobble (an arm's tracking).
    demo.push_back(t, p0 + Eigen::Vector3d(1e-5 * s + 1e-4 * std::sin(kPi * s), 0.0, -0.08 * s),
                   Eigen::Quaterniond::Identity());
  }
  CartesianDmp dmp = CartesianDmp::learn(demo, 30);
  const Eigen::Vector3d start = p0 + Eigen::Vector3d(-1e-3, 0.0, 0.0);
  const Eigen::Vector3d goal = demo.position_m.back();
  dmp.reset(start, Eigen::Quaterniond::Identity(), goal, Eigen::Quaterniond::Identity(), 0.8);
  const CartesianTrajectory r = dmp.rollout(kDt);
  EXPECT_LT((r.position_m.back() - goal).norm(), 1e-3);
  double sideways_m = 0.0;  // beyond the start-goal interval in x
  for (const auto& p : r.position_m)
    sideways_m = std::max(
        {sideways_m, p.x() - std::max(start.x(), goal.x()), std::min(start.x(), goal.x()) - p.x()});
  EXPECT_LT(sideways_m, 5e-4);
}

// ---- rhythmic DMP -------------------------------------------------------

// A tilted 3-D circle of radius 3 cm (stirring), period 1 s.
const Eigen::Vector3d kCentre(0.5, 0.1, 0.2);
Eigen::Vector3d circle(double phase) {
  return kCentre +
         Eigen::Vector3d(0.03 * std::cos(phase), 0.03 * std::sin(phase), 0.01 * std::sin(phase));
}

Eigen::MatrixXd circle_samples(int m) {
  Eigen::MatrixXd s(m, 3);
  for (int k = 0; k < m; ++k) s.row(k) = circle(2 * kPi * k / m).transpose();
  return s;
}

// RMSE between the rollout and anchor + amplitude (circle - centre) over the
// third period.
double third_period_rmse(RhythmicDmp& dmp, const Eigen::Vector3d& anchor, double amplitude,
                         double period) {
  const int per_period = static_cast<int>(std::lround(period / kDt));
  double s = 0.0;
  for (int k = 1; k <= 3 * per_period; ++k) {
    dmp.step(kDt);
    EXPECT_TRUE(dmp.position().allFinite());
    if (k > 2 * per_period) {
      const Eigen::Vector3d ref =
          anchor + amplitude * (circle(2 * kPi * k * kDt / period) - kCentre);
      s += (dmp.position() - ref).squaredNorm();
    }
  }
  return std::sqrt(s / per_period);
}

TEST(RhythmicDmp, ReproducesCircleAfterTransient) {
  RhythmicDmp dmp = RhythmicDmp::learn(circle_samples(200), 1.0, 25);
  ASSERT_EQ(dmp.dimensions(), 3u);
  EXPECT_TRUE(dmp.parameters().anchor.isApprox(kCentre, 1e-12));
  dmp.reset(kCentre, kCentre, 1.0, 1.0);  // starts at rest at the centre
  const double e = third_period_rmse(dmp, kCentre, 1.0, 1.0);
  std::printf("  rhythmic reproduction RMSE (3rd period): %.4f mm\n", e * 1e3);
  EXPECT_LT(e, 1e-3);
}

TEST(RhythmicDmp, ResetShiftsAndScales) {
  RhythmicDmp dmp = RhythmicDmp::learn(circle_samples(200), 1.0, 25);
  const Eigen::Vector3d anchor = kCentre + Eigen::Vector3d(0.1, -0.05, 0.02);
  dmp.reset(kCentre, anchor, 2.0, 1.0);  // starts away from the new anchor
  EXPECT_LT(third_period_rmse(dmp, anchor, 2.0, 1.0), 2e-3);
  // Half the amplitude, twice as slow (the error scales with the forcing).
  dmp.reset(anchor, anchor, 0.5, 2.0);
  EXPECT_LT(third_period_rmse(dmp, anchor, 0.5, 2.0), 0.5e-3);
  // Amplitude 0: rests at the anchor.
  dmp.reset(kCentre, anchor, 0.0, 1.0);
  for (int k = 0; k < 2000; ++k) dmp.step(kDt);
  EXPECT_LT((dmp.position() - anchor).norm(), 1e-6);
}

// ---- error cases --------------------------------------------------------

TEST(CartesianDmp, RejectsBadDemonstrationsAndParameters) {
  CartesianTrajectory two;
  two.push_back(0.0, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  two.push_back(1.0, Eigen::Vector3d::Ones(), Eigen::Quaterniond::Identity());
  EXPECT_THROW(CartesianDmp::learn(two), InputError);
  EXPECT_THROW(CartesianDmp::learn(CartesianTrajectory{}), InputError);

  CartesianTrajectory repeated = demonstration(100.0);
  repeated.time_s[5] = repeated.time_s[4];
  EXPECT_THROW(CartesianDmp::learn(repeated), InputError);
  CartesianTrajectory decreasing = demonstration(100.0);
  decreasing.time_s[5] = decreasing.time_s[3];
  EXPECT_THROW(CartesianDmp::learn(decreasing), InputError);

  CartesianTrajectory mismatch = demonstration(100.0);
  mismatch.position_m.pop_back();
  EXPECT_THROW(CartesianDmp::learn(mismatch), InputError);
  mismatch = demonstration(100.0);
  mismatch.orientation.push_back(Eigen::Quaterniond::Identity());
  EXPECT_THROW(CartesianDmp::learn(mismatch), InputError);

  EXPECT_THROW(CartesianDmp::learn(demonstration(100.0), 0), InputError);

  CartesianDmp dmp = CartesianDmp::learn(demonstration(100.0), 10);
  const auto& p = dmp.parameters();
  EXPECT_THROW(dmp.reset(p.start_position_m, p.start_orientation, p.goal_position_m,
                         p.goal_orientation, 0.0),
               InputError);
  EXPECT_THROW(dmp.reset(p.start_position_m, p.start_orientation, p.goal_position_m,
                         p.goal_orientation, -1.0),
               InputError);
  EXPECT_THROW(dmp.rollout(0.0), InputError);

  auto bad = p;
  bad.widths.resize(9);
  EXPECT_THROW(CartesianDmp{bad}, InputError);
  bad = p;
  bad.position_weights.resize(2, 10);
  EXPECT_THROW(CartesianDmp{bad}, InputError);
  bad = p;
  bad.orientation_weights.resize(3, 11);
  EXPECT_THROW(CartesianDmp{bad}, InputError);
  bad = p;
  bad.centres.resize(0);
  bad.widths.resize(0);
  bad.position_weights.resize(3, 0);
  bad.orientation_weights.resize(3, 0);
  EXPECT_THROW(CartesianDmp{bad}, InputError);
  bad = p;
  bad.duration_s = 0.0;
  EXPECT_THROW(CartesianDmp{bad}, InputError);
  EXPECT_NO_THROW(CartesianDmp{p});
}

TEST(RhythmicDmp, RejectsBadInput) {
  EXPECT_THROW(RhythmicDmp::learn(circle_samples(2), 1.0), InputError);
  EXPECT_THROW(RhythmicDmp::learn(circle_samples(100), 0.0), InputError);
  EXPECT_THROW(RhythmicDmp::learn(circle_samples(100), -1.0), InputError);
  EXPECT_THROW(RhythmicDmp::learn(circle_samples(100), 1.0, 0), InputError);
  RhythmicDmp dmp = RhythmicDmp::learn(circle_samples(100), 1.0, 10);
  EXPECT_THROW(dmp.reset(Eigen::Vector2d::Zero(), kCentre, 1.0, 1.0), InputError);
  EXPECT_THROW(dmp.reset(kCentre, Eigen::VectorXd::Zero(4), 1.0, 1.0), InputError);
  EXPECT_THROW(dmp.reset(kCentre, kCentre, 1.0, 0.0), InputError);
  auto bad = dmp.parameters();
  bad.weights.resize(3, 9);
  EXPECT_THROW(RhythmicDmp{bad}, InputError);
  bad = dmp.parameters();
  bad.anchor.resize(2);
  EXPECT_THROW(RhythmicDmp{bad}, InputError);
  bad = dmp.parameters();
  bad.period_s = 0.0;
  EXPECT_THROW(RhythmicDmp{bad}, InputError);
  EXPECT_NO_THROW(RhythmicDmp{dmp.parameters()});
}

}  // namespace
}  // namespace foon
