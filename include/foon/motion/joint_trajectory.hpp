// foon::JointTrajectory: a joint-space path through waypoints, timed within
// per-joint velocity and acceleration limits.
//
// Each straight segment between two waypoints is one trapezoidal profile of
// the path parameter s in [0, 1], shared by every joint (the joints start and
// stop together, the path stays the straight line): the fastest such profile
// with |dq_j/dt| <= velocity_max_j and |d2q_j/dt2| <= acceleration_max_j,
// starting and ending at rest. A segment may be slowed to a minimum duration.
//
// Units: radians, seconds. Errors: waypoints of different sizes, limits of the
// wrong size or not positive throw foon::InputError.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace foon {

struct JointSample {
  Eigen::VectorXd q_rad, qd_rad_s;
};

class JointTrajectory {
 public:
  /// `waypoints_rad`: at least one; each of the limits' size.
  JointTrajectory(std::vector<Eigen::VectorXd> waypoints_rad, const Eigen::VectorXd& velocity_max,
                  const Eigen::VectorXd& acceleration_max, double min_duration_s = 0.0);

  /// Total duration (s).
  double duration_s() const { return segment_end_s_.empty() ? 0.0 : segment_end_s_.back(); }
  /// Position and velocity at time t (clamped to [0, duration_s()]).
  JointSample at(double t_s) const;
  const std::vector<Eigen::VectorXd>& waypoints_rad() const { return waypoints_; }

 private:
  struct Profile {
    double v = 0, a = 0;             ///< peak ds/dt (1/s), ds/dt^2 (1/s^2)
    double ramp_s = 0, total_s = 0;  ///< accelerating phase, whole segment
  };
  std::vector<Eigen::VectorXd> waypoints_;
  std::vector<Profile> profiles_;
  std::vector<double> segment_end_s_;
};

}  // namespace foon
