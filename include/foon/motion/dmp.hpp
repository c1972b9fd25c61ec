// foon DMPs: discrete and rhythmic dynamic movement primitives.
//
// Discrete DMP (Ijspeert, Nakanishi, Hoffmann, Pastor & Schaal, "Dynamical
// Movement Primitives: Learning Attractor Models for Motor Behaviors", Neural
// Computation 2013), per dimension, with temporal scaling tau = duration_s:
//   canonical system   tau * dx/dt = -alpha_x * x,            x(0) = 1
//   transformation     tau * dz/dt = alpha_z (beta_z (g - y) - z) + f(x)
//                      tau * dy/dt = z
//   forcing term       f(x) = (sum_i psi_i(x) w_i / sum_i psi_i(x)) * x * s
//                      psi_i(x) = exp(-h_i (x - c_i)^2), c_i spaced evenly in
//                      time along the canonical system's decay (c_i =
//                      exp(-alpha_x i / (N-1))), h_i = 8 / (c_i - c_i+1)^2
//                      (neighbours cross at e^-2).
//   position scale     s = (g - y0) / (g_demo - y0_demo) per dimension (1 as
//                      demonstrated; s = 1 where the demonstration's |g - y0|
//                      < 1 mm: such a dimension's forcing, mostly the
//                      demonstration's wobble, is replayed as learned). The weights are thus in
//                      forcing units of the demonstration; with (g - y0) = s (g_demo - y0_demo) the
//                      rollout is the demonstration scaled by s around y0.
// Defaults alpha_z = 25, beta_z = alpha_z / 4 (critically damped),
// alpha_x = 4.6 (x(tau) = 0.01: the forcing has died out by the end).
//
// Orientation DMP on unit quaternions (Ude, Nemec, Petric & Morimoto,
// "Orientation in Cartesian space dynamic movement primitives", ICRA 2014):
//   tau * d eta/dt = alpha_z (beta_z 2 log(g * conj(q)) - eta) + f(x)
//   tau * dq/dt    = 1/2 eta * q          (eta = tau * omega, world-frame omega)
// integrated with q <- exp(dt/(2 tau) eta) * q, which stays unit.
//
// CartesianDmp = a 3-D position DMP + an orientation DMP sharing one canonical
// system: what a skill segment plays. Learning is locally weighted regression
// (one weighted least-squares fit per basis function) of the forcing term
// computed from the demonstration's positions, velocities and accelerations
// (numerical derivatives of the samples).
//
// Demonstration derivatives: three-point finite differences at the (possibly
// non-uniform) sample times, zero velocity at both ends (the demonstration is
// assumed to start and end at rest); angular velocity from the quaternions.
//
// Generalization: reset() with a new start, goal and duration reuses the
// learned weights (the forcing is scaled by s per position dimension, see
// above; for orientation it is applied as learned, as Ude et al. do).
//
// Rhythmic DMP (Ijspeert et al. 2013, section 2.2) for periodic motions such
// as stirring: phase tau * dphi/dt = 1 (tau = period / 2pi), von Mises basis
// psi_i = exp(h (cos(phi - c_i) - 1)), forcing f = r * sum psi_i w_i / sum psi_i
// around an anchor g (the centre of the oscillation), amplitude scale r.
// learn() takes the anchor as the samples' mean, derivatives by periodic
// central differences, N centres evenly over [0, 2pi), h = 2.5 N, and fits
// the weights of the normalized basis by (ridge-regularized) least squares
// over the whole period. The steady oscillation after reset is
// g + r (demonstration - anchor), with the demonstrated phase at phase_rad().
//
// Obstacle avoidance (CartesianDmp::set_obstacles): point obstacles add the
// steering-angle coupling term of Hoffmann et al. 2009 to the position's
// transformation system, tau dz/dt = ... + sum_o gamma R_o z phi_o exp(-beta
// phi_o), where phi_o is the angle between the velocity and the direction to
// obstacle o and R_o turns the velocity by 90 degrees about (o - y) x z, away
// from o; an obstacle counts only while it lies within influence_m and ahead
// (phi_o < pi/2). The term vanishes as the velocity does, so the goal is still
// reached. No obstacles (the default): the plain DMP.
//
// Real-time use: every step() works on pre-sized members and allocates
// nothing; integration is semi-implicit (symplectic) Euler at the caller's dt
// (first order: at 1 kHz the zero-forcing response is within 0.4 w dt |y0 - g|,
// w = alpha_z / (2 tau), of the closed form), the canonical system exactly.
//
// Units: seconds; positions in metres (or whatever the demonstration used),
// orientations as unit quaternions in the demonstration's reference frame.
// Errors: foon::InputError for a demonstration with fewer than 3 samples,
// non-increasing times, mismatched sizes, a non-positive duration, period or
// basis count, or parameters of inconsistent sizes.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "foon/motion/cartesian_trajectory.hpp"

namespace foon {

struct DmpGains {
  double alpha_z = 25.0;
  double beta_z = 6.25;
  double alpha_x = 4.6;
};

/// Everything a learned CartesianDmp is (what an action context stores).
struct CartesianDmpParameters {
  DmpGains gains;
  double duration_s = 1.0;  ///< the demonstration's duration (tau)
  /// Basis function centres (in x) and widths h_i; size N each.
  Eigen::VectorXd centres;
  Eigen::VectorXd widths;
  Eigen::MatrixXd position_weights;     ///< 3 x N
  Eigen::MatrixXd orientation_weights;  ///< 3 x N
  /// The demonstration's start and goal (in its reference frame).
  Eigen::Vector3d start_position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond start_orientation = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond goal_orientation = Eigen::Quaterniond::Identity();

  std::size_t basis_count() const { return static_cast<std::size_t>(centres.size()); }
};

class CartesianDmp {
 public:
  /// Learns from a demonstration (>= 3 samples) with `basis_count` basis functions.
  static CartesianDmp learn(const CartesianTrajectory& demonstration, std::size_t basis_count = 30,
                            DmpGains gains = {});
  /// From stored parameters (validated: throws foon::InputError on inconsistent sizes).
  explicit CartesianDmp(CartesianDmpParameters parameters);

  const CartesianDmpParameters& parameters() const { return parameters_; }

  /// Starts a rollout: at rest at (start_position, start_orientation), converging to
  /// the goal, over duration_s (tau). reset() with no arguments uses the demonstration's.
  /// Throws foon::InputError for duration_s <= 0 or non-finite values.
  void reset();
  void reset(const Eigen::Vector3d& start_position_m, const Eigen::Quaterniond& start_orientation,
             const Eigen::Vector3d& goal_position_m, const Eigen::Quaterniond& goal_orientation,
             double duration_s);
  /// Integrates one step of dt_s seconds (no allocation).
  void step(double dt_s);

  /// Point obstacles for the coupling term above (same frame and units as
  /// the positions); kept across reset(). gamma (1/s), beta (1/rad), influence
  /// radius (m). Allocates (call before the loop). Throws foon::InputError
  /// for non-finite positions or non-positive gains or radius.
  void set_obstacles(std::vector<Eigen::Vector3d> obstacles_m, double gamma = 1000.0,
                     double beta = 20.0 / 3.14159265358979323846, double influence_m = 0.15);

  const Eigen::Vector3d& position_m() const { return y_; }
  const Eigen::Vector3d& velocity_m_s() const { return yd_; }
  const Eigen::Quaterniond& orientation() const { return q_; }
  /// World-frame angular velocity (rad/s).
  Eigen::Vector3d angular_velocity_rad_s() const;
  /// Canonical phase x in (0, 1], 1 at the start.
  double phase() const { return x_; }
  /// Time since reset().
  double time_s() const { return t_; }
  double duration_s() const { return tau_; }

  /// The whole rollout from the last reset() (it restarts from that reset's
  /// start, goal and duration; the constructor resets to the demonstration's):
  /// samples at t = 0, dt_s, 2 dt_s, ... until `duration_s * time_factor`
  /// (ceil(duration_s * time_factor / dt_s) steps). Allocates (not for the 1 kHz loop);
  /// leaves the DMP at the last sample. Throws foon::InputError for dt_s or
  /// time_factor <= 0.
  CartesianTrajectory rollout(double dt_s, double time_factor = 1.0);

 private:
  double forcing_(Eigen::Index dimension_row, const Eigen::MatrixXd& weights) const;
  CartesianDmpParameters parameters_;
  Eigen::VectorXd psi_;  // pre-sized basis activations
  Eigen::Vector3d y0_, g_, y_, yd_, z_;
  Eigen::Quaterniond q0_, qg_, q_;
  Eigen::Vector3d eta_;
  Eigen::Vector3d demo_amplitude_ =
      Eigen::Vector3d::Ones();                       // g_demo - y0_demo (1 where degenerate)
  Eigen::Vector3d scale_ = Eigen::Vector3d::Ones();  // s per position dimension
  bool degenerate_[3] = {false, false, false};
  double x_ = 1.0, t_ = 0.0, tau_ = 1.0;
  std::vector<Eigen::Vector3d> obstacles_m_;
  double obstacle_gamma_ = 1000.0, obstacle_beta_ = 20.0 / 3.14159265358979323846,
         obstacle_influence_m_ = 0.15;
};

/// Samples of a periodic motion in n dimensions (rows = samples, one period,
/// evenly spaced over period_s; the last sample need not repeat the first).
struct RhythmicDmpParameters {
  DmpGains gains;  ///< alpha_z, beta_z used; alpha_x unused
  double period_s = 1.0;
  double width = 2.5;       ///< h of the von Mises basis (learn() sets 2.5 * N)
  Eigen::VectorXd centres;  ///< N phases in [0, 2pi)
  Eigen::MatrixXd weights;  ///< dims x N
  Eigen::VectorXd anchor;   ///< the demonstration's centre of oscillation (dims)
};

class RhythmicDmp {
 public:
  /// Learns one period: `samples` is M x dims (M >= 3), spread evenly over `period_s`.
  static RhythmicDmp learn(const Eigen::MatrixXd& samples, double period_s,
                           std::size_t basis_count = 25, DmpGains gains = {});
  /// From stored parameters (validated: throws foon::InputError on inconsistent
  /// sizes or a non-positive period/width). Starts at rest at the anchor,
  /// amplitude 1, the parameters' period; call reset() to place it.
  explicit RhythmicDmp(RhythmicDmpParameters parameters);

  const RhythmicDmpParameters& parameters() const { return parameters_; }
  std::size_t dimensions() const { return static_cast<std::size_t>(parameters_.anchor.size()); }

  /// Starts at rest at `start` oscillating around `anchor` with amplitude scale
  /// `amplitude` (1: as demonstrated) and the given period, phase 0. Throws
  /// foon::InputError on a size mismatch or a non-positive period.
  void reset(const Eigen::VectorXd& start, const Eigen::VectorXd& anchor, double amplitude,
             double period_s);
  void step(double dt_s);  ///< no allocation

  const Eigen::VectorXd& position() const { return y_; }
  const Eigen::VectorXd& velocity() const { return yd_; }
  double phase_rad() const { return phi_; }

 private:
  RhythmicDmpParameters parameters_;
  Eigen::VectorXd psi_, y_, yd_, z_, g_, f_;
  double r_ = 1.0, tau_ = 1.0, phi_ = 0.0;
};

}  // namespace foon
