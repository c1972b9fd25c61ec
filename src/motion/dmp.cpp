// Discrete (Cartesian: position + orientation) and rhythmic DMPs; see
// include/foon/motion/dmp.hpp for the equations and the contract.
#include "foon/motion/dmp.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "foon/error.hpp"

namespace foon {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Demonstrated displacements below this (metres) make a dimension
// "degenerate": its forcing is not rescaled by new start/goal pairs. Below a
// millimetre the forcing is mostly the demonstration's wobble, not its shape:
// a descent demonstrated 10 um sideways, played from a start 1 mm off, would
// scale it by 100 (the hand would swing about 1 cm sideways).
constexpr double kDegenerateAmplitude = 1e-3;

// Basis widths h_i = kWidthFactor / d_i^2 (d_i: distance to the next centre):
// neighbours cross at exp(-kWidthFactor / 4) = 0.14. Narrower than the usual
// half-height crossing because locally weighted regression with constant
// local models smooths the forcing by the basis overlap (on a 2 s pick-and-
// place path with 30 functions: 1.3 mm RMSE at half height, 0.7 mm here).
constexpr double kWidthFactor = 8.0;

bool finite(double v) { return std::isfinite(v); }

void check_gains(const DmpGains& g, bool need_alpha_x) {
  if (!(g.alpha_z > 0.0) || !(g.beta_z > 0.0) || !finite(g.alpha_z) || !finite(g.beta_z) ||
      (need_alpha_x && (!(g.alpha_x > 0.0) || !finite(g.alpha_x))))
    throw InputError("DMP: gains must be positive and finite");
}

/// Unit quaternion logarithm (vector part, |result| = half the rotation angle),
/// on the short arc (q and -q are the same rotation).
Eigen::Vector3d quat_log(const Eigen::Quaterniond& q) {
  double w = q.w();
  Eigen::Vector3d v = q.vec();
  if (w < 0.0) {
    w = -w;
    v = -v;
  }
  const double n = v.norm();
  if (n < 1e-12) return v;  // first order: log(q) ~ v near identity
  return std::atan2(n, w) * v / n;
}

/// Exponential of a pure quaternion r (a unit quaternion; rotation by 2|r|).
Eigen::Quaterniond quat_exp(const Eigen::Vector3d& r) {
  const double n = r.norm();
  if (n < 1e-12) return Eigen::Quaterniond(1.0, r.x(), r.y(), r.z()).normalized();
  const double s = std::sin(n) / n;
  return Eigen::Quaterniond(std::cos(n), s * r.x(), s * r.y(), s * r.z());
}

/// 2 log(a * conj(b)): the rotation vector (angle * axis, world frame) from b to a.
Eigen::Vector3d rotation_error(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return 2.0 * quat_log(a * b.conjugate());
}

// First and second derivatives of samples at strictly increasing, possibly
// non-uniform times: three-point (second-order) finite differences inside,
// zero first derivative at both ends (the demonstration starts and ends at
// rest) and the neighbour's second derivative there.
template <typename Vec, typename Alloc>
void derivatives(const std::vector<double>& t, const std::vector<Vec, Alloc>& y,
                 std::vector<Vec, Alloc>& yd, std::vector<Vec, Alloc>& ydd) {
  const std::size_t m = t.size();
  yd.assign(m, Vec::Zero());
  ydd.assign(m, Vec::Zero());
  for (std::size_t i = 1; i + 1 < m; ++i) {
    const double h1 = t[i] - t[i - 1], h2 = t[i + 1] - t[i];
    yd[i] = -h2 / (h1 * (h1 + h2)) * y[i - 1] + (h2 - h1) / (h1 * h2) * y[i] +
            h1 / (h2 * (h1 + h2)) * y[i + 1];
    ydd[i] = 2.0 * ((y[i + 1] - y[i]) / h2 - (y[i] - y[i - 1]) / h1) / (h1 + h2);
  }
  ydd[0] = ydd[1];
  ydd[m - 1] = ydd[m - 2];
}

using Vec3List = std::vector<Eigen::Vector3d, Eigen::aligned_allocator<Eigen::Vector3d>>;

void validate_demonstration(const CartesianTrajectory& d) {
  if (d.time_s.size() < 3)
    throw InputError("DMP: a demonstration needs at least 3 samples, got " +
                     std::to_string(d.time_s.size()));
  if (d.position_m.size() != d.time_s.size() || d.orientation.size() != d.time_s.size())
    throw InputError("DMP: demonstration sizes differ (times " + std::to_string(d.time_s.size()) +
                     ", positions " + std::to_string(d.position_m.size()) + ", orientations " +
                     std::to_string(d.orientation.size()) + ")");
  for (std::size_t i = 0; i < d.time_s.size(); ++i) {
    if (!finite(d.time_s[i]) || !d.position_m[i].allFinite() ||
        !d.orientation[i].coeffs().allFinite())
      throw InputError("DMP: demonstration sample " + std::to_string(i) + " is not finite");
    if (d.orientation[i].norm() < 1e-9)
      throw InputError("DMP: demonstration orientation " + std::to_string(i) +
                       " is not a rotation");
    if (i > 0 && !(d.time_s[i] > d.time_s[i - 1]))
      throw InputError("DMP: demonstration times must be strictly increasing (sample " +
                       std::to_string(i) + ")");
  }
}

}  // namespace

// ---- CartesianDmp -----------------------------------------------------------

CartesianDmp CartesianDmp::learn(const CartesianTrajectory& demonstration, std::size_t basis_count,
                                 DmpGains gains) {
  validate_demonstration(demonstration);
  if (basis_count == 0) throw InputError("DMP: the basis count must be positive");
  check_gains(gains, true);
  const std::size_t m = demonstration.size();
  const Eigen::Index n = static_cast<Eigen::Index>(basis_count);

  std::vector<double> t(m);
  for (std::size_t i = 0; i < m; ++i) t[i] = demonstration.time_s[i] - demonstration.time_s[0];
  const double tau = t.back();

  CartesianDmpParameters p;
  p.gains = gains;
  p.duration_s = tau;
  // Centres evenly spaced in time: c_i = x(i / (N-1) tau); widths see kWidthFactor.
  p.centres.resize(n);
  p.widths.resize(n);
  for (Eigen::Index i = 0; i < n; ++i)
    p.centres[i] =
        n == 1 ? std::exp(-0.5 * gains.alpha_x)
               : std::exp(-gains.alpha_x * static_cast<double>(i) / static_cast<double>(n - 1));
  for (Eigen::Index i = 0; i < n; ++i) {
    double d;
    if (n == 1)
      d = 1.0;
    else if (i + 1 < n)
      d = p.centres[i] - p.centres[i + 1];
    else
      d = p.centres[i - 1] - p.centres[i];
    p.widths[i] = kWidthFactor / (d * d);
  }

  // Positions: derivatives and the forcing target.
  Vec3List y(demonstration.position_m.begin(), demonstration.position_m.end()), yd, ydd;
  derivatives(t, y, yd, ydd);
  // Orientations: continuous sign, world-frame angular velocity and acceleration.
  std::vector<Eigen::Quaterniond, Eigen::aligned_allocator<Eigen::Quaterniond>> q(m);
  for (std::size_t i = 0; i < m; ++i) {
    q[i] = demonstration.orientation[i].normalized();
    if (i > 0 && q[i].coeffs().dot(q[i - 1].coeffs()) < 0.0) q[i].coeffs() = -q[i].coeffs();
  }
  Vec3List omega(m, Eigen::Vector3d::Zero()), omegad(m, Eigen::Vector3d::Zero());
  for (std::size_t i = 1; i + 1 < m; ++i) {
    // Three-point formula on the rotation vectors relative to q[i].
    const double h1 = t[i] - t[i - 1], h2 = t[i + 1] - t[i];
    const Eigen::Vector3d rm = rotation_error(q[i - 1], q[i]), rp = rotation_error(q[i + 1], q[i]);
    omega[i] = -h2 / (h1 * (h1 + h2)) * rm + h1 / (h2 * (h1 + h2)) * rp;
  }
  // Angular acceleration: the same three-point formula on omega (one-sided at the ends).
  for (std::size_t i = 1; i + 1 < m; ++i) {
    const double h1 = t[i] - t[i - 1], h2 = t[i + 1] - t[i];
    omegad[i] = -h2 / (h1 * (h1 + h2)) * omega[i - 1] + (h2 - h1) / (h1 * h2) * omega[i] +
                h1 / (h2 * (h1 + h2)) * omega[i + 1];
  }
  omegad[0] = (omega[1] - omega[0]) / (t[1] - t[0]);
  omegad[m - 1] = (omega[m - 1] - omega[m - 2]) / (t[m - 1] - t[m - 2]);

  p.start_position_m = y.front();
  p.goal_position_m = y.back();
  p.start_orientation = q.front();
  p.goal_orientation = q.back();
  const Eigen::Vector3d& g = p.goal_position_m;
  const Eigen::Quaterniond& qg = p.goal_orientation;

  // Locally weighted regression: for basis i and dimension d,
  //   w_id = sum_k x_k psi_i(x_k) f_kd / sum_k x_k^2 psi_i(x_k)
  // (the position scale s is 1 for the demonstration itself).
  const double az = gains.alpha_z, bz = gains.beta_z;
  Eigen::MatrixXd num_p = Eigen::MatrixXd::Zero(3, n), num_o = Eigen::MatrixXd::Zero(3, n);
  Eigen::VectorXd den = Eigen::VectorXd::Zero(n);
  for (std::size_t k = 0; k < m; ++k) {
    const double x = std::exp(-gains.alpha_x * t[k] / tau);
    const Eigen::Vector3d fp = tau * tau * ydd[k] - az * (bz * (g - y[k]) - tau * yd[k]);
    const Eigen::Vector3d fo =
        tau * tau * omegad[k] - az * (bz * rotation_error(qg, q[k]) - tau * omega[k]);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double dx = x - p.centres[i];
      const double psi = std::exp(std::max(-700.0, -p.widths[i] * dx * dx));  // see step()
      num_p.col(i) += x * psi * fp;
      num_o.col(i) += x * psi * fo;
      den[i] += x * x * psi;
    }
  }
  p.position_weights.resize(3, n);
  p.orientation_weights.resize(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const bool ok = den[i] > 1e-300;
    p.position_weights.col(i) =
        ok ? Eigen::Vector3d(num_p.col(i) / den[i]) : Eigen::Vector3d::Zero();
    p.orientation_weights.col(i) =
        ok ? Eigen::Vector3d(num_o.col(i) / den[i]) : Eigen::Vector3d::Zero();
  }
  return CartesianDmp(std::move(p));
}

CartesianDmp::CartesianDmp(CartesianDmpParameters parameters) : parameters_(std::move(parameters)) {
  const auto& p = parameters_;
  check_gains(p.gains, true);
  const Eigen::Index n = p.centres.size();
  if (n == 0) throw InputError("DMP: the basis count must be positive");
  if (p.widths.size() != n || p.position_weights.rows() != 3 || p.position_weights.cols() != n ||
      p.orientation_weights.rows() != 3 || p.orientation_weights.cols() != n)
    throw InputError("DMP: inconsistent parameter sizes (" + std::to_string(n) + " centres, " +
                     std::to_string(p.widths.size()) + " widths, position weights " +
                     std::to_string(p.position_weights.rows()) + "x" +
                     std::to_string(p.position_weights.cols()) + ", orientation weights " +
                     std::to_string(p.orientation_weights.rows()) + "x" +
                     std::to_string(p.orientation_weights.cols()) + ")");
  if (!(p.duration_s > 0.0) || !finite(p.duration_s))
    throw InputError("DMP: the duration must be positive");
  if (!p.centres.allFinite() || !p.widths.allFinite() || !p.position_weights.allFinite() ||
      !p.orientation_weights.allFinite() || (p.widths.array() <= 0.0).any())
    throw InputError("DMP: centres, widths and weights must be finite (widths positive)");
  if (!p.start_position_m.allFinite() || !p.goal_position_m.allFinite() ||
      !p.start_orientation.coeffs().allFinite() || !p.goal_orientation.coeffs().allFinite() ||
      p.start_orientation.norm() < 1e-9 || p.goal_orientation.norm() < 1e-9)
    throw InputError(
        "DMP: the demonstration's start and goal must be finite (orientations rotations)");
  parameters_.start_orientation.normalize();
  parameters_.goal_orientation.normalize();
  psi_.resize(n);
  for (int d = 0; d < 3; ++d) {
    const double a = p.goal_position_m[d] - p.start_position_m[d];
    demo_amplitude_[d] = std::abs(a) < kDegenerateAmplitude ? 1.0 : a;
    degenerate_[d] = std::abs(a) < kDegenerateAmplitude;
  }
  reset();
}

void CartesianDmp::reset() {
  const auto& p = parameters_;
  reset(p.start_position_m, p.start_orientation, p.goal_position_m, p.goal_orientation,
        p.duration_s);
}

void CartesianDmp::reset(const Eigen::Vector3d& start_position_m,
                         const Eigen::Quaterniond& start_orientation,
                         const Eigen::Vector3d& goal_position_m,
                         const Eigen::Quaterniond& goal_orientation, double duration_s) {
  if (!(duration_s > 0.0) || !finite(duration_s))
    throw InputError("DMP: the duration must be positive");
  if (!start_position_m.allFinite() || !goal_position_m.allFinite() ||
      !start_orientation.coeffs().allFinite() || !goal_orientation.coeffs().allFinite() ||
      start_orientation.norm() < 1e-9 || goal_orientation.norm() < 1e-9)
    throw InputError("DMP: start and goal must be finite (orientations rotations)");
  y0_ = start_position_m;
  g_ = goal_position_m;
  y_ = y0_;
  yd_.setZero();
  z_.setZero();
  q0_ = start_orientation.normalized();
  qg_ = goal_orientation.normalized();
  q_ = q0_;
  eta_.setZero();
  x_ = 1.0;
  t_ = 0.0;
  tau_ = duration_s;
  for (int d = 0; d < 3; ++d)
    scale_[d] = degenerate_[d] ? 1.0 : (g_[d] - y0_[d]) / demo_amplitude_[d];
}

double CartesianDmp::forcing_(Eigen::Index dimension_row, const Eigen::MatrixXd& weights) const {
  // psi_ holds x * psi_i(x) / sum_j psi_j(x) at the step's phase (step()).
  return weights.row(dimension_row).dot(psi_);
}

void CartesianDmp::step(double dt_s) {
  const auto& p = parameters_;
  const double az = p.gains.alpha_z, bz = p.gains.beta_z;
  const double k = dt_s / tau_;
  // Forcing at the current phase x(t). (The exponent is clamped at -700:
  // exp() of far tails underflows to subnormals on a slow path; e^-700 is as
  // good as 0 next to the nearest basis.)
  psi_ = (-p.widths.array() * (p.centres.array() - x_).square()).max(-700.0).exp();
  const double sum = psi_.sum();
  if (sum > 1e-300)
    psi_ *= x_ / sum;
  else
    psi_.setZero();
  // Obstacle coupling (Hoffmann et al. 2009), from the state before the step.
  Eigen::Vector3d coupling = Eigen::Vector3d::Zero();
  const double speed = z_.norm();
  for (const Eigen::Vector3d& o : obstacles_m_) {
    const Eigen::Vector3d to_obstacle = o - y_;
    const double distance = to_obstacle.norm();
    if (speed < 1e-9 || distance < 1e-9 || distance > obstacle_influence_m_) continue;
    const double cos_phi = std::clamp(to_obstacle.dot(z_) / (distance * speed), -1.0, 1.0);
    const double phi = std::acos(cos_phi);
    if (phi >= 0.5 * 3.14159265358979323846) continue;  // behind
    Eigen::Vector3d axis = to_obstacle.cross(z_);
    if (axis.norm() <
        1e-12) {  // heading straight at it: turn about any axis normal to the velocity
      axis = z_.unitOrthogonal();
    }
    axis.normalize();
    // R z: z turned by 90 degrees about the axis, i.e. axis x z (pointing away from o).
    coupling += obstacle_gamma_ * axis.cross(z_) * phi * std::exp(-obstacle_beta_ * phi);
  }
  // Position: semi-implicit Euler (z first, then y with the new z).
  for (Eigen::Index d = 0; d < 3; ++d) {
    const double f = forcing_(d, p.position_weights) * scale_[d];
    z_[d] += k * (az * (bz * (g_[d] - y_[d]) - z_[d]) + f + coupling[d]);
  }
  y_ += k * z_;
  yd_ = z_ / tau_;
  // Orientation (Ude et al. 2014).
  const Eigen::Vector3d err = rotation_error(qg_, q_);
  for (Eigen::Index d = 0; d < 3; ++d) {
    const double f = forcing_(d, p.orientation_weights);
    eta_[d] += k * (az * (bz * err[d] - eta_[d]) + f);
  }
  q_ = quat_exp(0.5 * k * eta_) * q_;
  q_.normalize();  // against round-off drift only
  // Canonical system, integrated exactly.
  x_ *= std::exp(-p.gains.alpha_x * k);
  t_ += dt_s;
}

void CartesianDmp::set_obstacles(std::vector<Eigen::Vector3d> obstacles_m, double gamma,
                                 double beta, double influence_m) {
  for (const Eigen::Vector3d& o : obstacles_m)
    if (!o.allFinite()) throw InputError("DMP: an obstacle position is not finite");
  if (!(gamma > 0.0) || !(beta > 0.0) || !(influence_m > 0.0) || !finite(gamma) || !finite(beta) ||
      !finite(influence_m))
    throw InputError("DMP: the obstacle gains and influence radius must be positive");
  obstacles_m_ = std::move(obstacles_m);
  obstacle_gamma_ = gamma;
  obstacle_beta_ = beta;
  obstacle_influence_m_ = influence_m;
}

Eigen::Vector3d CartesianDmp::angular_velocity_rad_s() const { return eta_ / tau_; }

CartesianTrajectory CartesianDmp::rollout(double dt_s, double time_factor) {
  if (!(dt_s > 0.0) || !finite(dt_s)) throw InputError("DMP: the rollout step must be positive");
  if (!(time_factor > 0.0) || !finite(time_factor))
    throw InputError("DMP: the rollout time factor must be positive");
  reset(y0_, q0_, g_, qg_, tau_);
  const double end = tau_ * time_factor;
  const auto steps = static_cast<std::size_t>(std::llround(std::ceil(end / dt_s - 1e-9)));
  CartesianTrajectory out;
  out.time_s.reserve(steps + 1);
  out.position_m.reserve(steps + 1);
  out.orientation.reserve(steps + 1);
  out.push_back(0.0, y_, q_);
  for (std::size_t s = 1; s <= steps; ++s) {
    step(dt_s);
    out.push_back(static_cast<double>(s) * dt_s, y_, q_);
  }
  return out;
}

// ---- RhythmicDmp ------------------------------------------------------------

RhythmicDmp RhythmicDmp::learn(const Eigen::MatrixXd& samples, double period_s,
                               std::size_t basis_count, DmpGains gains) {
  if (samples.rows() < 3)
    throw InputError("rhythmic DMP: one period needs at least 3 samples, got " +
                     std::to_string(samples.rows()));
  if (samples.cols() < 1) throw InputError("rhythmic DMP: the samples have no dimension");
  if (!samples.allFinite()) throw InputError("rhythmic DMP: samples must be finite");
  if (!(period_s > 0.0) || !finite(period_s))
    throw InputError("rhythmic DMP: the period must be positive");
  if (basis_count == 0) throw InputError("rhythmic DMP: the basis count must be positive");
  check_gains(gains, false);
  const Eigen::Index m = samples.rows(), dims = samples.cols(),
                     n = static_cast<Eigen::Index>(basis_count);
  const double tau = period_s / (2.0 * kPi), dt = period_s / static_cast<double>(m);

  RhythmicDmpParameters p;
  p.gains = gains;
  p.period_s = period_s;
  p.width = 2.5 * static_cast<double>(n);
  p.centres.resize(n);
  for (Eigen::Index i = 0; i < n; ++i)
    p.centres[i] = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(n);
  p.anchor = samples.colwise().mean().transpose();

  // Periodic central differences and the forcing target (amplitude 1).
  Eigen::MatrixXd f(m, dims);
  for (Eigen::Index k = 0; k < m; ++k) {
    const Eigen::Index prev = (k + m - 1) % m, next = (k + 1) % m;
    for (Eigen::Index d = 0; d < dims; ++d) {
      const double y = samples(k, d);
      const double yd = (samples(next, d) - samples(prev, d)) / (2.0 * dt);
      const double ydd = (samples(next, d) - 2.0 * y + samples(prev, d)) / (dt * dt);
      f(k, d) = tau * tau * ydd - gains.alpha_z * (gains.beta_z * (p.anchor[d] - y) - tau * yd);
    }
  }
  // Regression of the normalized basis onto the target over the whole period
  // (least squares with a tiny ridge; the basis overlaps, so fitting all
  // weights together reproduces the period instead of smoothing it).
  Eigen::MatrixXd phi(m, n);
  for (Eigen::Index k = 0; k < m; ++k) {
    const double ph = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(m);
    for (Eigen::Index i = 0; i < n; ++i)
      phi(k, i) = std::exp(p.width * (std::cos(ph - p.centres[i]) - 1.0));
    phi.row(k) /= phi.row(k).sum();
  }
  Eigen::MatrixXd a = phi.transpose() * phi;
  a.diagonal().array() += 1e-10 * a.trace() / static_cast<double>(n) + 1e-300;
  p.weights = a.ldlt().solve(phi.transpose() * f).transpose();
  return RhythmicDmp(std::move(p));
}

RhythmicDmp::RhythmicDmp(RhythmicDmpParameters parameters) : parameters_(std::move(parameters)) {
  const auto& p = parameters_;
  check_gains(p.gains, false);
  const Eigen::Index n = p.centres.size(), dims = p.anchor.size();
  if (n == 0) throw InputError("rhythmic DMP: the basis count must be positive");
  if (dims == 0) throw InputError("rhythmic DMP: the anchor has no dimension");
  if (p.weights.rows() != dims || p.weights.cols() != n)
    throw InputError("rhythmic DMP: inconsistent parameter sizes (" + std::to_string(n) +
                     " centres, anchor " + std::to_string(dims) + ", weights " +
                     std::to_string(p.weights.rows()) + "x" + std::to_string(p.weights.cols()) +
                     ")");
  if (!(p.period_s > 0.0) || !finite(p.period_s))
    throw InputError("rhythmic DMP: the period must be positive");
  if (!(p.width > 0.0) || !finite(p.width) || !p.centres.allFinite() || !p.weights.allFinite() ||
      !p.anchor.allFinite())
    throw InputError(
        "rhythmic DMP: width, centres, weights and anchor must be finite (width positive)");
  psi_.resize(n);
  y_ = p.anchor;
  yd_ = Eigen::VectorXd::Zero(dims);
  z_ = Eigen::VectorXd::Zero(dims);
  g_ = p.anchor;
  f_ = Eigen::VectorXd::Zero(dims);
  tau_ = p.period_s / (2.0 * kPi);
}

void RhythmicDmp::reset(const Eigen::VectorXd& start, const Eigen::VectorXd& anchor,
                        double amplitude, double period_s) {
  const Eigen::Index dims = parameters_.anchor.size();
  if (start.size() != dims || anchor.size() != dims)
    throw InputError("rhythmic DMP: reset with " + std::to_string(start.size()) + "-D start and " +
                     std::to_string(anchor.size()) + "-D anchor for a " + std::to_string(dims) +
                     "-D DMP");
  if (!(period_s > 0.0) || !finite(period_s))
    throw InputError("rhythmic DMP: the period must be positive");
  if (!finite(amplitude) || !start.allFinite() || !anchor.allFinite())
    throw InputError("rhythmic DMP: start, anchor and amplitude must be finite");
  y_ = start;
  g_ = anchor;
  yd_.setZero();
  z_.setZero();
  r_ = amplitude;
  tau_ = period_s / (2.0 * kPi);
  phi_ = 0.0;
}

void RhythmicDmp::step(double dt_s) {
  const auto& p = parameters_;
  psi_ = (p.width * ((phi_ - p.centres.array()).cos() - 1.0)).exp();
  const double sum = psi_.sum();
  f_.noalias() = p.weights * psi_;
  f_ *= sum > 1e-300 ? r_ / sum : 0.0;
  const double k = dt_s / tau_;
  z_ += k * (p.gains.alpha_z * (p.gains.beta_z * (g_ - y_) - z_) + f_);
  y_ += k * z_;
  yd_ = z_ / tau_;
  phi_ = std::fmod(phi_ + k, 2.0 * kPi);
}

}  // namespace foon
