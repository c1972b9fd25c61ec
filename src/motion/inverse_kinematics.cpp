#include "foon/motion/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "foon/error.hpp"

namespace foon {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Rotation vector (axis * angle, rad) of R: the log map, robust near 0 and pi.
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace

IkSolver::IkSolver(KinematicModel model, IkOptions options)
    : model_(std::move(model)),
      options_(std::move(options)),
      n_(static_cast<Eigen::Index>(model_.dof())),
      rng_(options_.random_seed) {
  if (options_.max_iterations < 1 || options_.max_restarts < 0 ||
      !(options_.position_tolerance_m > 0) || !(options_.orientation_tolerance_rad > 0) ||
      !(options_.damping >= 0) || !(options_.error_damping >= 0) || !(options_.max_step > 0) ||
      !(options_.posture_gain >= 0 && options_.posture_gain <= 1) ||
      !(options_.limit_margin >= 0 && options_.limit_margin < 0.5) ||
      !(options_.limit_gain >= 0 && options_.limit_gain <= 1)) {
    throw InputError(
        "IkOptions out of range (iterations >= 1, restarts >= 0, tolerances > 0, "
        "damping >= 0, max_step > 0, gains in [0, 1], limit_margin in [0, 0.5))");
  }
  if (n_ == 0)
    throw InputError("IkSolver: the kinematic chain of robot '" + model_.robot_name() +
                     "' has no moving joint");
  if (options_.posture.size() == 0) {
    posture_ = model_.limits_midpoint();
  } else if (options_.posture.size() != n_) {
    throw InputError("IkOptions::posture has " + std::to_string(options_.posture.size()) +
                     " entries, the chain has " + std::to_string(n_) + " joints");
  } else {
    posture_ = options_.posture;
    model_.clamp_to_limits(posture_);
  }
  J_.resize(6, n_);
  JW_.resize(6, n_);
  weight_.resize(n_);
  gradient_.resize(n_);
  dq_.resize(n_);
  null_.resize(n_);
  q_best_.resize(n_);
  range_.resize(n_);
  for (Eigen::Index i = 0; i < n_; ++i) {
    const double r = model_.position_max()[i] - model_.position_min()[i];
    range_[i] = std::isfinite(r) ? r : 0.0;  // 0: no limit repulsion
  }
}

void IkSolver::random_configuration(Eigen::Ref<Eigen::VectorXd> q) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Eigen::Index i = 0; i < n_; ++i) {
    double lo = model_.position_min()[i], hi = model_.position_max()[i];
    if (!std::isfinite(lo)) lo = -kPi;
    if (!std::isfinite(hi)) hi = kPi;
    q[i] = lo + (hi - lo) * unit(rng_);
  }
}

bool IkSolver::attempt(const Eigen::Isometry3d& target, Eigen::Ref<Eigen::VectorXd> q,
                       int& iterations) {
  const auto& q_min = model_.position_min();
  const auto& q_max = model_.position_max();
  Eigen::Matrix<double, 6, 1> e, y;
  for (int it = 0; it <= options_.max_iterations; ++it) {
    const Eigen::Isometry3d T = tip_jacobian(model_, q, J_);
    e.head<3>() = target.translation() - T.translation();
    e.tail<3>() = rotation_vector(target.linear() * T.linear().transpose());
    const double position_error = e.head<3>().norm();
    const double orientation_error = e.tail<3>().norm();
    const double cost = 0.5 * e.squaredNorm();
    if (cost < best_cost_) {
      best_cost_ = cost;
      best_position_error_ = position_error;
      best_orientation_error_ = orientation_error;
      q_best_ = q;
    }
    if (position_error <= options_.position_tolerance_m &&
        orientation_error <= options_.orientation_tolerance_rad) {
      best_cost_ = cost;
      best_position_error_ = position_error;
      best_orientation_error_ = orientation_error;
      q_best_ = q;
      return true;
    }
    if (it == options_.max_iterations) break;
    ++iterations;

    // A joint at a limit that the descent direction pushes outwards stays put.
    gradient_.noalias() = J_.transpose() * e;
    for (Eigen::Index i = 0; i < n_; ++i) {
      const bool at_min = q[i] <= q_min[i] + 1e-12 && gradient_[i] < 0;
      const bool at_max = q[i] >= q_max[i] - 1e-12 && gradient_[i] > 0;
      weight_[i] = (at_min || at_max) ? 0.0 : 1.0;
    }
    JW_.noalias() = J_ * weight_.asDiagonal();
    A_.noalias() = JW_ * J_.transpose();
    A_.diagonal().array() += options_.damping + options_.error_damping * cost;
    llt_.compute(A_);
    y = llt_.solve(e);
    dq_.noalias() = JW_.transpose() * y;

    // Null space: posture and limit repulsion, projected with the same
    // weighted damped pseudo-inverse.
    for (Eigen::Index i = 0; i < n_; ++i) {
      double z = options_.posture_gain * (posture_[i] - q[i]);
      if (range_[i] > 0) {
        const double margin = options_.limit_margin * range_[i];
        const double below = q_min[i] + margin - q[i];
        const double above = q[i] - (q_max[i] - margin);
        if (below > 0) z += options_.limit_gain * below;
        if (above > 0) z -= options_.limit_gain * above;
      }
      null_[i] = weight_[i] * z;
    }
    y.noalias() = J_ * null_;
    y = llt_.solve(y);
    null_.noalias() -= JW_.transpose() * y;
    dq_ += null_;

    const double largest = dq_.cwiseAbs().maxCoeff();
    if (largest > options_.max_step) dq_ *= options_.max_step / largest;
    q += dq_;
    model_.clamp_to_limits(q);
  }
  return false;
}

IkResult IkSolver::solve(const Eigen::Isometry3d& T_base_tip_target,
                         Eigen::Ref<Eigen::VectorXd> q) {
  if (q.size() != n_) {
    throw InputError("IkSolver::solve: seed has " + std::to_string(q.size()) +
                     " entries, the chain has " + std::to_string(n_) + " joints");
  }
  if (!model_.within_limits(q, 1e-9))
    throw InputError("IkSolver::solve: seed outside the joint limits");
  model_.clamp_to_limits(q);
  IkResult result;
  best_cost_ = std::numeric_limits<double>::infinity();
  q_best_ = q;
  for (int attempt_index = 0; attempt_index <= options_.max_restarts; ++attempt_index) {
    if (attempt_index > 0) {
      random_configuration(q);
      result.restarts = attempt_index;
    }
    if (attempt(T_base_tip_target, q, result.iterations)) {
      result.converged = true;
      break;
    }
  }
  q = q_best_;
  result.position_error_m = best_position_error_;
  result.orientation_error_rad = best_orientation_error_;
  return result;
}

}  // namespace foon
