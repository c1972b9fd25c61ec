// foon::JointTrajectory: a joint-space path through waypoints, timed within
// per-joint velocity and acceleration limits.
//
// The path comes to rest at its first and last waypoints and at those
// `rest_at` marks (empty: at every waypoint). Each piece between two rests is
// one trapezoidal profile of its path parameter, shared by every joint (the
// joints start and stop together, the path stays the polyline): the fastest
// such profile with |dq_j/dt| <= velocity_max_j and |d2q_j/dt2| <=
// acceleration_max_j along each straight part. The waypoints inside a piece
// are passed without stopping (the velocity turns there by the polyline's
// corner: meant for dense samples of a smooth path). The whole may be slowed
// to a minimum duration.
//
// Units: radians, seconds. Errors: waypoints of different sizes, limits of the
// wrong size or not positive, `rest_at` of another size than the waypoints
// throw foon::InputError.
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
                  const Eigen::VectorXd& acceleration_max, double min_duration_s = 0.0,
                  std::vector<bool> rest_at = {});

  /// Total duration (s).
  double duration_s() const { return segment_end_s_.empty() ? 0.0 : segment_end_s_.back(); }
  /// Position and velocity at time t (clamped to [0, duration_s()]).
  JointSample at(double t_s) const;
  const std::vector<Eigen::VectorXd>& waypoints_rad() const { return waypoints_; }

 private:
  /// One piece: waypoints first..last, its parameter sigma in [0, length]
  /// (seconds at full speed), sigma at each of its waypoints.
  struct Profile {
    std::size_t first = 0, last = 0;
    std::vector<double> sigma_at;    ///< sigma at waypoints first..last
    double length = 0;               ///< sigma at the last waypoint
    double v = 0, a = 0;             ///< peak dsigma/dt (1), dsigma/dt^2 (1/s)
    double ramp_s = 0, total_s = 0;  ///< accelerating phase, whole piece
  };
  std::vector<Eigen::VectorXd> waypoints_;
  std::vector<Profile> profiles_;
  std::vector<double> segment_end_s_;  ///< end time of each piece
};

}  // namespace foon
