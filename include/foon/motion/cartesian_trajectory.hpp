// foon::CartesianTrajectory: a sampled 6-D path of a frame (a tool centre
// point, usually), as a demonstration records it and a DMP rolls it out.
//
// Samples are in time order, time_s strictly increasing and starting at 0;
// position_m in metres and orientation (unit quaternions, the frame's
// rotation) are expressed in one reference frame named by whoever makes the
// trajectory (an action context's target frame, or the world).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/StdVector>

namespace foon {

struct CartesianTrajectory {
  std::vector<double> time_s;
  std::vector<Eigen::Vector3d, Eigen::aligned_allocator<Eigen::Vector3d>> position_m;
  std::vector<Eigen::Quaterniond, Eigen::aligned_allocator<Eigen::Quaterniond>> orientation;

  std::size_t size() const { return time_s.size(); }
  bool empty() const { return time_s.empty(); }
  double duration_s() const { return time_s.empty() ? 0.0 : time_s.back() - time_s.front(); }
  void clear() {
    time_s.clear();
    position_m.clear();
    orientation.clear();
  }
  void push_back(double t_s, const Eigen::Vector3d& p_m, const Eigen::Quaterniond& q) {
    time_s.push_back(t_s);
    position_m.push_back(p_m);
    orientation.push_back(q);
  }
};

}  // namespace foon
