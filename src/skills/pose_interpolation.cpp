// Straight lines between poses (foon/skills/pose_interpolation.hpp).
#include "foon/skills/pose_interpolation.hpp"

namespace foon::skills {

Eigen::Isometry3d interpolate_pose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                   double s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = (1.0 - s) * a.translation() + s * b.translation();
  T.linear() =
      Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return T;
}

}  // namespace foon::skills
