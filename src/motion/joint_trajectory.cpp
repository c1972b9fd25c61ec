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
                                 const Eigen::VectorXd& acceleration_max, double min_duration_s)
    : waypoints_(std::move(waypoints_rad)) {
  if (waypoints_.empty()) throw InputError("JointTrajectory: no waypoints");
  const Eigen::Index n = waypoints_.front().size();
  if (velocity_max.size() != n || acceleration_max.size() != n)
    throw InputError("JointTrajectory: the limits need one entry per joint");
  if (!(velocity_max.array() > 0).all() || !(acceleration_max.array() > 0).all())
    throw InputError("JointTrajectory: the limits must be positive");
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < waypoints_.size(); ++i) {
    if (waypoints_[i + 1].size() != n)
      throw InputError("JointTrajectory: waypoints of different sizes");
    const Eigen::VectorXd delta = (waypoints_[i + 1] - waypoints_[i]).cwiseAbs();
    Profile p;
    double v = std::numeric_limits<double>::infinity(), a = v;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (delta[j] < 1e-12) continue;
      v = std::min(v, velocity_max[j] / delta[j]);
      a = std::min(a, acceleration_max[j] / delta[j]);
    }
    if (std::isfinite(v)) {
      if (v * v / a <= 1.0) {  // reaches the peak speed: ramp, cruise, ramp
        p.v = v;
        p.a = a;
        p.ramp_s = v / a;
        p.total_s = 1.0 / v + v / a;
      } else {  // triangular: up to half way, down again
        p.a = a;
        p.ramp_s = std::sqrt(1.0 / a);
        p.v = a * p.ramp_s;
        p.total_s = 2.0 * p.ramp_s;
      }
    }
    profiles_.push_back(p);
    total += p.total_s;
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
  double s = 0, ds = 0;
  if (p.total_s <= 0) {
    s = 1;
  } else if (t < p.ramp_s) {
    s = 0.5 * p.a * t * t;
    ds = p.a * t;
  } else if (t < p.total_s - p.ramp_s) {
    s = 0.5 * p.a * p.ramp_s * p.ramp_s + p.v * (t - p.ramp_s);
    ds = p.v;
  } else {
    const double r = p.total_s - t;
    s = 1.0 - 0.5 * p.a * r * r;
    ds = p.a * r;
  }
  const Eigen::VectorXd delta = waypoints_[i + 1] - waypoints_[i];
  return {waypoints_[i] + std::clamp(s, 0.0, 1.0) * delta, ds * delta};
}

}  // namespace foon
