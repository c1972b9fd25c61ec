// Geometric Jacobian of a foon::KinematicModel's tip.
//
// J (6 x dof) maps joint velocities q̇ (rad/s, m/s) to the tip's twist in the
// base frame: rows 0-2 the linear velocity of the tip frame's origin (m/s),
// rows 3-5 the angular velocity (rad/s), both expressed in the base frame.
// Column i of a revolute joint is [z_i x (p_tip - p_i); z_i], of a prismatic
// joint [z_i; 0], with z_i the joint axis and p_i the joint origin in the base
// frame. A q of the wrong size throws foon::InputError.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "foon/motion/kinematic_model.hpp"

namespace foon {

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Fills `J_base` (resized to 6 x dof() when needed, which allocates; otherwise
/// allocation-free) and returns T_base_tip, computed on the way.
Eigen::Isometry3d tip_jacobian(const KinematicModel& model,
                               const Eigen::Ref<const Eigen::VectorXd>& q, Jacobian& J_base);

}  // namespace foon
