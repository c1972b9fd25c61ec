// JointTrajectory: trapezoidal timing of a joint-space path
// (foon/motion/joint_trajectory.hpp).
#include "foon/motion/joint_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "foon/error.hpp"

namespace foon {

JointTrajectory::JointTrajectory(std::vector<Eigen::VectorXd> waypoints_rad,
                                 const Eigen::VectorXd& velocity_max,
                                 const Eigen::VectorXd& acceleration_max, double min_duration_s,
                                 std::vector<bool> rest_at)
    : waypoints_(std::move(waypoints_rad)) {
  if (waypoints_.empty()) throw InputError("JointTrajectory: no waypoints");
  const Eigen::Index n = waypoints_.front().size();
  if (velocity_max.size() != n || acceleration_max.size() != n)
    throw InputError("JointTrajectory: the limits need one entry per joint");
  if (!(velocity_max.array() > 0).all() || !(acceleration_max.array() > 0).all())
    throw InputError("JointTrajectory: the limits must be positive");
  for (const Eigen::VectorXd& w : waypoints_)
    if (w.size() != n) throw InputError("JointTrajectory: waypoints of different sizes");
  if (!rest_at.empty() && rest_at.size() != waypoints_.size())
    throw InputError("JointTrajectory: rest_at needs one entry per waypoint");
  // Each straight part: its time at full speed (the slowest joint's).
  const std::size_t parts = waypoints_.size() - 1;
  std::vector<double> cost(parts, 0.0);
  for (std::size_t i = 0; i < parts; ++i)
    cost[i] = (waypoints_[i + 1] - waypoints_[i]).cwiseQuotient(velocity_max).cwiseAbs().maxCoeff();
  const auto rests_at = [&](std::size_t w) { return rest_at.empty() || rest_at[w]; };
  double total = 0.0;
  std::size_t first = 0;
  for (std::size_t w = 1; w <= parts; ++w) {
    if (w < parts && !rests_at(w)) continue;
    Profile p;
    p.first = first;
    p.last = w;
    p.sigma_at.push_back(0.0);
    // dsigma/dt <= 1 keeps every joint within its speed; the acceleration
    // along the piece within each joint's limit on its steepest part.
    double a = std::numeric_limits<double>::infinity();
    for (std::size_t i = first; i < w; ++i) {
      p.sigma_at.push_back(p.sigma_at.back() + cost[i]);
      if (cost[i] <= 1e-12) continue;
      for (Eigen::Index j = 0; j < n; ++j) {
        const double rate = std::abs(waypoints_[i + 1][j] - waypoints_[i][j]) / cost[i];
        if (rate > 1e-12) a = std::min(a, acceleration_max[j] / rate);
      }
    }
    p.length = p.sigma_at.back();
    if (p.length > 1e-12 && std::isfinite(a)) {
      if (1.0 / a <= p.length) {  // reaches full speed: ramp, cruise, ramp
        p.v = 1.0;
        p.a = a;
        p.ramp_s = 1.0 / a;
        p.total_s = p.length + 1.0 / a;
      } else {  // triangular: up to half way, down again
        p.a = a;
        p.ramp_s = std::sqrt(p.length / a);
        p.v = a * p.ramp_s;
        p.total_s = 2.0 * p.ramp_s;
      }
    }
    profiles_.push_back(std::move(p));
    total += profiles_.back().total_s;
    first = w;
  }
  // Slowed to the minimum duration: time stretched by k (speeds / k, accelerations / k^2).
  if (total > 0 && min_duration_s > total) {
    const double k = min_duration_s / total;
    for (Profile& p : profiles_) {
      p.v /= k;
      p.a /= k * k;
      p.ramp_s *= k;
      p.total_s *= k;
    }
  }
  double end = 0.0;
  for (const Profile& p : profiles_) segment_end_s_.push_back(end += p.total_s);
}

JointSample JointTrajectory::at(double t_s) const {
  if (profiles_.empty() || t_s >= duration_s())
    return {waypoints_.back(), Eigen::VectorXd::Zero(waypoints_.back().size())};
  t_s = std::max(0.0, t_s);
  std::size_t i = 0;
  while (i + 1 < segment_end_s_.size() && t_s >= segment_end_s_[i]) ++i;
  const Profile& p = profiles_[i];
  const double t = t_s - (segment_end_s_[i] - p.total_s);
  double sigma = 0, dsigma = 0;
  if (p.total_s <= 0) {
    sigma = p.length;
  } else if (t < p.ramp_s) {
    sigma = 0.5 * p.a * t * t;
    dsigma = p.a * t;
  } else if (t < p.total_s - p.ramp_s) {
    sigma = 0.5 * p.a * p.ramp_s * p.ramp_s + p.v * (t - p.ramp_s);
    dsigma = p.v;
  } else {
    const double r = p.total_s - t;
    sigma = p.length - 0.5 * p.a * r * r;
    dsigma = p.a * r;
  }
  sigma = std::clamp(sigma, 0.0, p.length);
  // The straight part of the piece that sigma lies on.
  const std::size_t parts = p.last - p.first;
  const auto above = std::upper_bound(p.sigma_at.begin() + 1, p.sigma_at.end() - 1, sigma);
  std::size_t k = static_cast<std::size_t>(above - p.sigma_at.begin()) - 1;  // in [0, parts - 1]
  // (a part of zero length is stepped over)
  while (k + 1 < parts && p.sigma_at[k + 1] - p.sigma_at[k] <= 1e-12) ++k;
  const double part = p.sigma_at[k + 1] - p.sigma_at[k];
  const Eigen::VectorXd& from = waypoints_[p.first + k];
  const Eigen::VectorXd delta = waypoints_[p.first + k + 1] - from;
  if (part <= 1e-12) return {waypoints_[p.first + k + 1], Eigen::VectorXd::Zero(from.size())};
  const double u = std::clamp((sigma - p.sigma_at[k]) / part, 0.0, 1.0);
  return {from + u * delta, (dsigma / part) * delta};
}

}  // namespace foon
