#include "foon/motion/forward_kinematics.hpp"

#include <string>

#include "foon/error.hpp"

namespace foon {

namespace {

void check_size(const KinematicModel& model, Eigen::Index size) {
  if (static_cast<std::size_t>(size) != model.dof()) {
    throw InputError("kinematic chain of robot '" + model.robot_name() + "' has " +
                     std::to_string(model.dof()) + " joints, got a configuration of size " +
                     std::to_string(size));
  }
}

}  // namespace

Eigen::Isometry3d joint_motion(JointType type, const Eigen::Vector3d& axis, double q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  switch (type) {
    case JointType::Revolute:
      T.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix();
      break;
    case JointType::Prismatic:
      T.translation() = q * axis;
      break;
    case JointType::Fixed:
      break;
  }
  return T;
}

void forward_kinematics(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        std::vector<Eigen::Isometry3d>& T_base_link) {
  check_size(model, q.size());
  const auto& links = model.links();
  T_base_link.resize(links.size());
  T_base_link[0].setIdentity();
  for (std::size_t i = 1; i < links.size(); ++i) {
    const KinematicLink& link = links[i];
    T_base_link[i] = T_base_link[i - 1] * link.T_parent_joint;
    if (link.joint_index >= 0)
      T_base_link[i] =
          T_base_link[i] * joint_motion(link.joint_type, link.axis, q[link.joint_index]);
  }
}

Eigen::Isometry3d tip_pose(const KinematicModel& model,
                           const Eigen::Ref<const Eigen::VectorXd>& q) {
  check_size(model, q.size());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (std::size_t i = 1; i < model.links().size(); ++i) {
    const KinematicLink& link = model.links()[i];
    T = T * link.T_parent_joint;
    if (link.joint_index >= 0)
      T = T * joint_motion(link.joint_type, link.axis, q[link.joint_index]);
  }
  return T;
}

}  // namespace foon
