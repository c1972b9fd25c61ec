#include "foon/motion/kinematic_model.hpp"

#include <algorithm>
#include <cmath>

#include "foon/error.hpp"
#include "foon/motion/urdf_model.hpp"

namespace foon {

std::string_view to_string(JointType type) {
  switch (type) {
    case JointType::Revolute:
      return "revolute";
    case JointType::Prismatic:
      return "prismatic";
    case JointType::Fixed:
      return "fixed";
  }
  return "?";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double positive_or_infinite(double value) { return value > 0.0 ? value : kInf; }

}  // namespace

KinematicModel::KinematicModel(const urdf::ModelInterface& model, const std::string& base_link,
                               const std::string& tip_link)
    : robot_name_(model.getName()) {
  const auto root = model.getRoot();
  if (!root) throw InputError("robot '" + robot_name_ + "' has no root link");
  const std::string base = base_link.empty() ? root->name : base_link;
  if (!model.getLink(base))
    throw InputError("robot '" + robot_name_ + "' has no link '" + base + "'");
  auto tip = model.getLink(tip_link);
  if (!tip) throw InputError("robot '" + robot_name_ + "' has no link '" + tip_link + "'");

  // Walk up from the tip to the base.
  std::vector<urdf::LinkConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr link = tip; link; link = link->getParent()) {
    path.push_back(link);
    if (link->name == base) break;
  }
  if (path.back()->name != base) {
    throw InputError("robot '" + robot_name_ + "': link '" + tip_link + "' is not below link '" +
                     base + "'");
  }
  std::reverse(path.begin(), path.end());

  KinematicLink base_entry;
  base_entry.name = base;
  links_.push_back(base_entry);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const urdf::Joint& joint = *path[i]->parent_joint;
    KinematicLink link;
    link.name = path[i]->name;
    link.joint_name = joint.name;
    link.T_parent_joint = to_isometry(joint.parent_to_joint_origin_transform);
    KinematicJoint moving;
    moving.name = joint.name;
    moving.link = links_.size();
    switch (joint.type) {
      case urdf::Joint::FIXED:
        link.joint_type = JointType::Fixed;
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC: {
        const bool prismatic = joint.type == urdf::Joint::PRISMATIC;
        link.joint_type = prismatic ? JointType::Prismatic : JointType::Revolute;
        Eigen::Vector3d axis = to_vector(joint.axis);
        if (axis.norm() < 1e-12) {
          throw InputError("robot '" + robot_name_ + "': joint '" + joint.name +
                           "' has a zero axis");
        }
        axis.normalize();
        link.axis = axis;
        moving.type = link.joint_type;
        moving.axis = axis;
        if (joint.limits) {
          if (joint.type != urdf::Joint::CONTINUOUS) {
            moving.limits.position_min = joint.limits->lower;
            moving.limits.position_max = joint.limits->upper;
          }
          moving.limits.velocity_max = positive_or_infinite(joint.limits->velocity);
          moving.limits.effort_max = positive_or_infinite(joint.limits->effort);
        }
        if (moving.limits.position_min > moving.limits.position_max) {
          throw InputError("robot '" + robot_name_ + "': joint '" + joint.name +
                           "' has lower limit above upper limit");
        }
        if (joint.mimic) {
          moving.mimic =
              JointMimic{joint.mimic->joint_name, joint.mimic->multiplier, joint.mimic->offset};
        }
        link.joint_index = static_cast<int>(joints_.size());
        joints_.push_back(moving);
        break;
      }
      default:
        throw InputError("robot '" + robot_name_ + "': joint '" + joint.name +
                         "' is floating or planar; a kinematic chain takes revolute, continuous, "
                         "prismatic and fixed joints");
    }
    links_.push_back(link);
  }

  const auto n = static_cast<Eigen::Index>(joints_.size());
  position_min_.resize(n);
  position_max_.resize(n);
  velocity_max_.resize(n);
  effort_max_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const JointLimits& l = joints_[static_cast<std::size_t>(i)].limits;
    position_min_[i] = l.position_min;
    position_max_[i] = l.position_max;
    velocity_max_[i] = l.velocity_max;
    effort_max_[i] = l.effort_max;
  }
}

KinematicModel KinematicModel::from_file(const std::filesystem::path& urdf_file,
                                         const std::string& base_link,
                                         const std::string& tip_link) {
  const auto model = load_urdf_file(urdf_file);
  try {
    return KinematicModel(*model, base_link, tip_link);
  } catch (const InputError& e) {
    throw InputError(urdf_file.string() + ": " + e.what());
  }
}

std::optional<std::size_t> KinematicModel::find_link(std::string_view name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return i;
  return std::nullopt;
}

std::optional<std::size_t> KinematicModel::find_joint(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return i;
  return std::nullopt;
}

std::size_t KinematicModel::link_index(std::string_view name) const {
  if (auto i = find_link(name)) return *i;
  throw InputError("kinematic chain of robot '" + robot_name_ + "' has no link '" +
                   std::string(name) + "'");
}

std::size_t KinematicModel::joint_index(std::string_view name) const {
  if (auto i = find_joint(name)) return *i;
  throw InputError("kinematic chain of robot '" + robot_name_ + "' has no moving joint '" +
                   std::string(name) + "'");
}

bool KinematicModel::within_limits(const Eigen::Ref<const Eigen::VectorXd>& q,
                                   double tolerance) const {
  if (static_cast<std::size_t>(q.size()) != dof()) return false;
  return ((q.array() >= position_min_.array() - tolerance) &&
          (q.array() <= position_max_.array() + tolerance))
      .all();
}

void KinematicModel::clamp_to_limits(Eigen::Ref<Eigen::VectorXd> q) const {
  q = q.cwiseMax(position_min_).cwiseMin(position_max_);
}

Eigen::VectorXd KinematicModel::limits_midpoint() const {
  Eigen::VectorXd mid(static_cast<Eigen::Index>(dof()));
  for (Eigen::Index i = 0; i < mid.size(); ++i) {
    const double lo = position_min_[i], hi = position_max_[i];
    mid[i] = (std::isfinite(lo) && std::isfinite(hi)) ? 0.5 * (lo + hi) : 0.0;
  }
  return mid;
}

}  // namespace foon
