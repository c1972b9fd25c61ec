// foon::skills::interpolate_pose: the straight line between two poses
// (position linearly, orientation by spherical interpolation). Frames: the
// poses' common frame. Throws nothing.
#pragma once

#include <Eigen/Geometry>

namespace foon::skills {

/// The pose at s in [0, 1] on the straight line from a to b (s = 0: a, s = 1: b).
Eigen::Isometry3d interpolate_pose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                   double s);

}  // namespace foon::skills
