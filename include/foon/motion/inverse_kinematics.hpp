// foon::IkSolver: inverse kinematics of a foon::KinematicModel's tip for a
// full 6-D pose target T_base_tip (position in metres, orientation; base frame).
//
// Method: weighted damped least squares (Levenberg-Marquardt with the damping
// λ² = damping + error_damping · ½|e|², after Sugihara 2011), e = [position
// error (m); rotation vector of R_target R^T (rad)] in the base frame. Joint
// limits: every step is clamped into the position limits; a joint resting at
// a limit that the step would push further out is taken out of the step
// (weight 0); inside the null space of the task, a posture term pulls q
// towards `posture` and a repulsion term pushes joints out of the margin near
// their limits. A failed attempt may be retried from random in-limit
// configurations (`max_restarts`, deterministic for a given `random_seed`).
//
// Warm start (the fast path): pass the previous solution as the seed; a
// target close to it converges in one or two iterations.
//
// The solver owns pre-sized buffers: solve() does not allocate. One solver
// is not safe to use from two threads at once.
//
// Errors: a seed of the wrong size or outside the limits by more than 1e-9,
// or options out of range (non-positive tolerances, negative counts), throw
// foon::InputError. Not reaching the target is a result (converged = false),
// not an error.
#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "foon/motion/jacobian.hpp"
#include "foon/motion/kinematic_model.hpp"

namespace foon {

struct IkOptions {
  int max_iterations = 100;                 ///< per attempt
  int max_restarts = 0;                     ///< further attempts from random configurations
  double position_tolerance_m = 1e-5;       ///< converged when |p error| <= this ...
  double orientation_tolerance_rad = 1e-4;  ///< ... and the rotation error angle <= this
  double damping = 1e-6;                    ///< constant part of λ² (m², rad²)
  double error_damping = 1.0;               ///< λ² grows by this times ½|e|²
  double max_step = 0.4;                    ///< largest |Δq_i| per iteration (rad or m)
  double posture_gain = 0.02;  ///< null-space pull towards `posture` per iteration (0..1)
  double limit_margin = 0.05;  ///< fraction of a joint's range near each limit that repels
  double limit_gain = 0.5;     ///< null-space push out of that margin per iteration (0..1)
  /// Preferred configuration of the null-space term; empty: the middle of the limits.
  Eigen::VectorXd posture;
  std::uint32_t random_seed = 1;  ///< seed of the restart configurations
};

struct IkResult {
  bool converged = false;
  int iterations = 0;                  ///< over all attempts
  int restarts = 0;                    ///< attempts after the first
  double position_error_m = 0.0;       ///< of the returned q
  double orientation_error_rad = 0.0;  ///< rotation angle between reached and target orientation
};

class IkSolver {
 public:
  explicit IkSolver(KinematicModel model, IkOptions options = {});

  /// Solves for T_base_tip_target starting from `q` (the seed, within the
  /// limits). On return `q` holds the solution, or the best configuration
  /// found (the smallest error) when not converged; it is always within the
  /// limits.
  IkResult solve(const Eigen::Isometry3d& T_base_tip_target, Eigen::Ref<Eigen::VectorXd> q);

  const KinematicModel& model() const { return model_; }
  const IkOptions& options() const { return options_; }

 private:
  /// One attempt from q; returns whether it converged. Updates best_*.
  bool attempt(const Eigen::Isometry3d& target, Eigen::Ref<Eigen::VectorXd> q, int& iterations);
  void random_configuration(Eigen::Ref<Eigen::VectorXd> q);

  KinematicModel model_;
  IkOptions options_;
  Eigen::Index n_;
  std::mt19937 rng_;
  // Pre-sized buffers (no allocation in solve()).
  Jacobian J_, JW_;
  Eigen::VectorXd weight_, gradient_, dq_, null_, posture_, range_, q_best_;
  Eigen::Matrix<double, 6, 6> A_;
  Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt_;
  double best_cost_ = 0.0, best_position_error_ = 0.0, best_orientation_error_ = 0.0;
};

}  // namespace foon
