#include "foon/motion/jacobian.hpp"

#include <string>

#include "foon/error.hpp"
#include "foon/motion/forward_kinematics.hpp"

namespace foon {

Eigen::Isometry3d tip_jacobian(const KinematicModel& model,
                               const Eigen::Ref<const Eigen::VectorXd>& q, Jacobian& J_base) {
  const auto n = static_cast<Eigen::Index>(model.dof());
  if (q.size() != n) {
    throw InputError("kinematic chain of robot '" + model.robot_name() + "' has " +
                     std::to_string(n) + " joints, got a configuration of size " +
                     std::to_string(q.size()));
  }
  if (J_base.cols() != n) J_base.resize(6, n);
  // First pass: joint origins and axes in the base frame (stored in J's
  // columns: top = origin, bottom = axis), then the tip pose.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (std::size_t i = 1; i < model.links().size(); ++i) {
    const KinematicLink& link = model.links()[i];
    T = T * link.T_parent_joint;
    if (link.joint_index < 0) continue;
    J_base.col(link.joint_index).head<3>() = T.translation();
    J_base.col(link.joint_index).tail<3>() = T.linear() * link.axis;
    T = T * joint_motion(link.joint_type, link.axis, q[link.joint_index]);
  }
  const Eigen::Vector3d p_tip = T.translation();
  for (std::size_t i = 1; i < model.links().size(); ++i) {
    const KinematicLink& link = model.links()[i];
    if (link.joint_index < 0) continue;
    auto col = J_base.col(link.joint_index);
    const Eigen::Vector3d z = col.tail<3>();
    if (link.joint_type == JointType::Revolute) {
      const Eigen::Vector3d p = col.head<3>();
      col.head<3>() = z.cross(p_tip - p);
    } else {
      col.head<3>() = z;
      col.tail<3>().setZero();
    }
  }
  return T;
}

}  // namespace foon
