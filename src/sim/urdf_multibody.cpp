#include "foon/sim/urdf_multibody.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btEmptyShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <set>

#include "foon/error.hpp"
#include "foon/motion/urdf_model.hpp"
#include "sim/bullet_convert.hpp"

namespace foon::sim {

namespace {

struct Inertia {
  double mass = 0.0;
  Eigen::Vector3d principal = Eigen::Vector3d::Zero();  // kg m^2 about the principal axes
  Eigen::Isometry3d T_link_inertial = Eigen::Isometry3d::Identity();
};

// Mass, centre of mass and principal axes of a rigid group of URDF links,
// each given with its frame in the group's frame H (T_H_link). The result's
// T_link_inertial is T_H_inertial.
Inertia combined_inertia(
    const std::vector<std::pair<const urdf::Link*, Eigen::Isometry3d>>& members,
    const std::string& robot) {
  Inertia out;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& [link, T_H_link] : members) {
    if (!link->inertial) continue;
    if (!(link->inertial->mass >= 0.0)) {
      throw InputError("robot '" + robot + "': link '" + link->name + "' has a negative mass");
    }
    const Eigen::Isometry3d T_H_origin = T_H_link * to_isometry(link->inertial->origin);
    out.mass += link->inertial->mass;
    moment += link->inertial->mass * T_H_origin.translation();
  }
  if (!(out.mass > 0.0)) return out;
  const Eigen::Vector3d com = moment / out.mass;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();  // about com, in H axes
  for (const auto& [link, T_H_link] : members) {
    if (!link->inertial) continue;
    const urdf::Inertial& in = *link->inertial;
    const Eigen::Isometry3d T_H_origin = T_H_link * to_isometry(in.origin);
    Eigen::Matrix3d I_own;
    I_own << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d R = T_H_origin.linear();
    const Eigen::Vector3d d = T_H_origin.translation() - com;
    I += R * I_own * R.transpose() +
         in.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  if (eig.eigenvalues().minCoeff() < -1e-12) {
    throw InputError("robot '" + robot + "': link '" + members.front().first->name +
                     "' has an inertia tensor that is not positive semi-definite");
  }
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  out.principal = eig.eigenvalues().cwiseMax(0.0);
  out.T_link_inertial.linear() = axes;
  out.T_link_inertial.translation() = com;
  return out;
}

// A joint limit that only adds its solver rows while the joint is within
// reach of a limit: |qd| over two steps plus `margin_` (rad or m). Far from
// its limits a joint cannot cross one within the step, and the rows would
// cost solver time for nothing (two per joint and step). A violent impact
// can still carry a joint past a limit for one step; the next step pushes
// it back, as Bullet's limit constraint does with any penetration.
class NearLimitConstraint final : public btMultiBodyJointLimitConstraint {
 public:
  NearLimitConstraint(btMultiBody* body, int link, double lower, double upper, double margin)
      : btMultiBodyJointLimitConstraint(body, link, lower, upper), margin_(margin) {}

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    const double q = m_bodyA->getJointPos(m_linkA);
    const double reach = 2.0 * std::abs(m_bodyA->getJointVel(m_linkA)) * info.m_timeStep + margin_;
    if (q - m_lowerBound > reach && m_upperBound - q > reach) return;
    btMultiBodyJointLimitConstraint::createConstraintRows(rows, data, info);
  }

 private:
  double margin_;
};

btQuaternion to_bt_quaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

}  // namespace

UrdfMultiBody::UrdfMultiBody(const urdf::ModelInterface& model, btMultiBodyDynamicsWorld& world,
                             const Eigen::Isometry3d& T_world_base,
                             const UrdfMultiBodyOptions& options)
    : world_(world), T_world_base_(T_world_base), robot_name_(model.getName()) {
  build(model, options);
}

UrdfMultiBody::UrdfMultiBody(const std::filesystem::path& urdf_file,
                             btMultiBodyDynamicsWorld& world, const Eigen::Isometry3d& T_world_base,
                             const UrdfMultiBodyOptions& options)
    : world_(world), T_world_base_(T_world_base) {
  const auto model = load_urdf_file(urdf_file);
  robot_name_ = model->getName();
  try {
    build(*model, options);
  } catch (const InputError& e) {
    throw InputError(urdf_file.string() + ": " + e.what());
  }
}

void UrdfMultiBody::build(const urdf::ModelInterface& model, const UrdfMultiBodyOptions& options) {
  const urdf::LinkConstSharedPtr root = model.getRoot();
  if (!root) throw InputError("robot '" + robot_name_ + "' has no root link");

  // Depth-first order: parents before children, as Bullet requires.
  std::vector<const urdf::Link*> order;
  std::function<void(const urdf::Link&)> visit = [&](const urdf::Link& link) {
    order.push_back(&link);
    for (const auto& child : link.child_links) visit(*child);
  };
  visit(*root);
  std::unordered_map<std::string, std::size_t> position;
  for (std::size_t i = 0; i < order.size(); ++i) position[order[i]->name] = i;

  // Which links are folded; the carrier of each link and its frame there.
  const std::set<std::string> keep(options.keep_links.begin(), options.keep_links.end());
  std::vector<std::size_t> carrier(order.size(), 0);
  std::vector<Eigen::Isometry3d> T_carrier_link(order.size(), Eigen::Isometry3d::Identity());
  std::vector<bool> folded(order.size(), false);
  std::vector<std::size_t> bodies{0};  // order positions of the Bullet links (+ base)
  std::vector<int> bullet_of(order.size(), -1);
  for (std::size_t i = 1; i < order.size(); ++i) {
    const urdf::Joint& joint = *order[i]->parent_joint;
    const std::size_t parent = position.at(joint.parent_link_name);
    folded[i] =
        options.fold_fixed_links && joint.type == urdf::Joint::FIXED && !keep.count(order[i]->name);
    if (folded[i]) {
      carrier[i] = carrier[parent];
      T_carrier_link[i] =
          T_carrier_link[parent] * to_isometry(joint.parent_to_joint_origin_transform);
    } else {
      carrier[i] = i;
      bullet_of[i] = static_cast<int>(bodies.size()) - 1;
      bodies.push_back(i);
    }
  }
  for (std::size_t i = 0; i < order.size(); ++i) bullet_of[i] = bullet_of[carrier[i]];
  for (const std::string& name : keep) {
    if (!position.count(name))
      throw InputError("robot '" + robot_name_ + "' has no link '" + name + "' to keep");
  }

  // Inertia of every Bullet link: its own and its folded links'.
  std::vector<Inertia> inertia(bodies.size());
  std::vector<double> subtree_mass(bodies.size(), 0.0);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    std::vector<std::pair<const urdf::Link*, Eigen::Isometry3d>> members;
    for (std::size_t i = 0; i < order.size(); ++i)
      if (carrier[i] == bodies[b]) members.emplace_back(order[i], T_carrier_link[i]);
    inertia[b] = combined_inertia(members, robot_name_);
  }
  for (std::size_t b = bodies.size(); b-- > 0;) {
    subtree_mass[b] += inertia[b].mass;
    if (b > 0) {
      const std::size_t parent =
          carrier[position.at(order[bodies[b]]->parent_joint->parent_link_name)];
      subtree_mass[static_cast<std::size_t>(bullet_of[parent] + 1)] += subtree_mass[b];
    }
  }

  const int n_links = static_cast<int>(bodies.size()) - 1;
  multibody_ = std::make_unique<btMultiBody>(n_links, inertia[0].mass, to_bt(inertia[0].principal),
                                             /*fixedBase=*/true, /*canSleep=*/false);
  btMultiBody& mb = *multibody_;
  mb.setBaseWorldTransform(to_bt(T_world_base_ * inertia[0].T_link_inertial));

  for (std::size_t i = 0; i < order.size(); ++i) {
    LinkData data;
    data.bullet_index = bullet_of[i];
    data.folded = folded[i];
    data.T_inertial_link =
        inertia[static_cast<std::size_t>(bullet_of[i] + 1)].T_link_inertial.inverse() *
        T_carrier_link[i];
    link_names_.push_back(order[i]->name);
    links_[order[i]->name] = data;
  }
  bodies_.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) bodies_[b].name = order[bodies[b]]->name;

  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const int index = static_cast<int>(b) - 1;
    const urdf::Link& child = *order[bodies[b]];
    const urdf::Joint& joint = *child.parent_joint;
    const std::size_t parent = position.at(joint.parent_link_name);
    const int parent_index = bullet_of[parent];
    const Inertia& self = inertia[b];
    const Inertia& up = inertia[static_cast<std::size_t>(parent_index + 1)];
    // parent inertial frame -> joint frame; this inertial frame <- this link frame
    const Eigen::Isometry3d T_pinertial_joint = up.T_link_inertial.inverse() *
                                                T_carrier_link[parent] *
                                                to_isometry(joint.parent_to_joint_origin_transform);
    const Eigen::Isometry3d T_inertial_link = self.T_link_inertial.inverse();
    const Eigen::Matrix3d R_parent_to_this =
        T_inertial_link.linear() * T_pinertial_joint.linear().transpose();
    const btQuaternion rot_parent_to_this = to_bt_quaternion(R_parent_to_this);
    const btVector3 parent_com_to_pivot = to_bt(Eigen::Vector3d(T_pinertial_joint.translation()));
    const btVector3 pivot_to_com = to_bt(Eigen::Vector3d(-T_inertial_link.translation()));
    const btVector3 inertia_diag = to_bt(self.principal);

    const bool moving = joint.type == urdf::Joint::REVOLUTE ||
                        joint.type == urdf::Joint::CONTINUOUS ||
                        joint.type == urdf::Joint::PRISMATIC;
    if (moving) {
      if (!(subtree_mass[b] > 0.0)) {
        throw InputError("robot '" + robot_name_ + "': joint '" + joint.name +
                         "' moves links without mass (give them an <inertial>)");
      }
      Eigen::Vector3d axis = to_vector(joint.axis);
      if (axis.norm() < 1e-12) {
        throw InputError("robot '" + robot_name_ + "': joint '" + joint.name + "' has a zero axis");
      }
      axis.normalize();
      const btVector3 axis_in_inertial = to_bt(Eigen::Vector3d(T_inertial_link.linear() * axis));
      MultiBodyJoint entry;
      entry.name = joint.name;
      entry.link = index;
      if (joint.type == urdf::Joint::PRISMATIC) {
        entry.type = JointType::Prismatic;
        mb.setupPrismatic(index, self.mass, inertia_diag, parent_index, rot_parent_to_this,
                          axis_in_inertial, parent_com_to_pivot, pivot_to_com, true);
      } else {
        entry.type = JointType::Revolute;
        mb.setupRevolute(index, self.mass, inertia_diag, parent_index, rot_parent_to_this,
                         axis_in_inertial, parent_com_to_pivot, pivot_to_com, true);
      }
      if (joint.limits) {
        if (joint.type != urdf::Joint::CONTINUOUS) {
          entry.limits.position_min = joint.limits->lower;
          entry.limits.position_max = joint.limits->upper;
        }
        if (joint.limits->velocity > 0) entry.limits.velocity_max = joint.limits->velocity;
        if (joint.limits->effort > 0) entry.limits.effort_max = joint.limits->effort;
      }
      if (joint.mimic) {
        entry.mimic =
            JointMimic{joint.mimic->joint_name, joint.mimic->multiplier, joint.mimic->offset};
      }
      joints_.push_back(entry);
    } else if (joint.type == urdf::Joint::FIXED) {
      mb.setupFixed(index, self.mass, inertia_diag, parent_index, rot_parent_to_this,
                    parent_com_to_pivot, pivot_to_com, true);
    } else {
      throw InputError("robot '" + robot_name_ + "': joint '" + joint.name +
                       "' is floating or planar; revolute, continuous, prismatic and fixed joints "
                       "are supported");
    }
  }

  mb.finalizeMultiDof();
  mb.setHasSelfCollision(false);
  mb.setLinearDamping(options.linear_damping);
  mb.setAngularDamping(options.angular_damping);

  // Collision shapes: one compound per Bullet link, children in its inertial frame.
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const int index = static_cast<int>(b) - 1;
    const Eigen::Isometry3d T_inertial_carrier = inertia[b].T_link_inertial.inverse();
    auto compound = std::make_unique<btCompoundShape>(true);
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (carrier[i] != bodies[b]) continue;
      const urdf::Link& link = *order[i];
      for (const auto& collision : link.collision_array) {
        if (!collision || !collision->geometry) continue;
        std::unique_ptr<btCollisionShape> child;
        const urdf::Geometry& g = *collision->geometry;
        switch (g.type) {
          case urdf::Geometry::BOX: {
            const auto& box = static_cast<const urdf::Box&>(g);
            child = std::make_unique<btBoxShape>(
                btVector3(box.dim.x / 2, box.dim.y / 2, box.dim.z / 2));
            break;
          }
          case urdf::Geometry::CYLINDER: {
            const auto& cyl = static_cast<const urdf::Cylinder&>(g);
            child = std::make_unique<btCylinderShapeZ>(
                btVector3(cyl.radius, cyl.radius, cyl.length / 2));
            break;
          }
          case urdf::Geometry::SPHERE: {
            const auto& sphere = static_cast<const urdf::Sphere&>(g);
            child = std::make_unique<btSphereShape>(sphere.radius);
            break;
          }
          default:
            throw InputError(
                "robot '" + robot_name_ + "': link '" + link.name +
                "' has mesh collision geometry; only box, cylinder and sphere are supported");
        }
        // Sphere: the margin is its radius (Bullet keeps that); others keep their size.
        if (g.type != urdf::Geometry::SPHERE) child->setMargin(options.collision_margin_m);
        compound->addChildShape(
            to_bt(T_inertial_carrier * T_carrier_link[i] * to_isometry(collision->origin)),
            child.get());
        shapes_.push_back(std::move(child));
      }
    }
    std::unique_ptr<btCollisionShape> shape;
    if (compound->getNumChildShapes() == 1 &&
        (to_eigen(compound->getChildTransform(0)).matrix() - Eigen::Matrix4d::Identity()).norm() <
            1e-12) {
      // One primitive centred on the inertial frame: used directly (no
      // compound collision algorithm in the narrow phase).
      shape = std::move(shapes_.back());
      shapes_.pop_back();
    } else if (compound->getNumChildShapes() > 0) {
      shape = std::move(compound);
    }
    bodies_[b].has_geometry = static_cast<bool>(shape);
    if (!shape) shape = std::make_unique<btEmptyShape>();

    auto collider = std::make_unique<btMultiBodyLinkCollider>(&mb, index);
    collider->setCollisionShape(shape.get());
    collider->setFriction(options.friction);
    bodies_[b].collider = collider.get();
    if (index < 0) {
      mb.setBaseCollider(collider.get());
    } else {
      mb.getLink(index).m_collider = collider.get();
    }
    shapes_.push_back(std::move(shape));
    colliders_.push_back(std::move(collider));
  }

  if (options.joint_limits) {
    for (const MultiBodyJoint& joint : joints_) {
      if (!std::isfinite(joint.limits.position_min) || !std::isfinite(joint.limits.position_max))
        continue;
      const double margin = joint.type == JointType::Revolute ? 0.02 : 0.002;  // rad, m
      constraints_.push_back(std::make_unique<NearLimitConstraint>(
          &mb, joint.link, joint.limits.position_min, joint.limits.position_max, margin));
    }
  }
  if (options.mimic_constraints) {
    for (const MultiBodyJoint& joint : joints_) {
      if (!joint.mimic) continue;
      const auto leader = find_joint(joint.mimic->joint);
      if (!leader) {
        throw InputError("robot '" + robot_name_ + "': joint '" + joint.name + "' mimics '" +
                         joint.mimic->joint + "', which is not a moving joint of the robot");
      }
      // Bullet ties q_A + ratio * q_B = target: A = this joint, B = its leader.
      auto gear = std::make_unique<btMultiBodyGearConstraint>(
          &mb, joint.link, &mb, joints_[*leader].link, btVector3(0, 0, 0), btVector3(0, 0, 0),
          btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
      gear->setGearRatio(-joint.mimic->multiplier);
      gear->setRelativePositionTarget(joint.mimic->offset);
      gear->setErp(options.mimic_erp);
      constraints_.push_back(std::move(gear));
    }
  }

  update_link_transforms();

  world_.addMultiBody(&mb);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    btMultiBodyLinkCollider* collider = bodies_[b].collider;
    int group = btBroadphaseProxy::DefaultFilter, mask = btBroadphaseProxy::AllFilter;
    if (b == 0) {  // the fixed base
      collider->setCollisionFlags(collider->getCollisionFlags() |
                                  btCollisionObject::CF_STATIC_OBJECT);
      group = btBroadphaseProxy::StaticFilter;
      mask = btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter;
    }
    if (!bodies_[b].has_geometry) group = mask = 0;
    world_.addCollisionObject(collider, group, mask);
  }
  for (auto& constraint : constraints_) world_.addMultiBodyConstraint(constraint.get());
  in_world_ = true;
}

UrdfMultiBody::~UrdfMultiBody() {
  if (!in_world_) return;
  for (auto& constraint : constraints_) world_.removeMultiBodyConstraint(constraint.get());
  for (auto& collider : colliders_) world_.removeCollisionObject(collider.get());
  world_.removeMultiBody(multibody_.get());
}

const UrdfMultiBody::LinkData& UrdfMultiBody::link(std::string_view name) const {
  const auto it = links_.find(std::string(name));
  if (it == links_.end())
    throw InputError("robot '" + robot_name_ + "' has no link '" + std::string(name) + "'");
  return it->second;
}

const UrdfMultiBody::BodyData& UrdfMultiBody::body(int index) const {
  if (index < -1 || index + 1 >= static_cast<int>(bodies_.size())) {
    throw InputError("robot '" + robot_name_ + "' has no Bullet link of index " +
                     std::to_string(index));
  }
  return bodies_[static_cast<std::size_t>(index + 1)];
}

std::optional<int> UrdfMultiBody::find_link(std::string_view name) const {
  const auto it = links_.find(std::string(name));
  if (it == links_.end()) return std::nullopt;
  return it->second.bullet_index;
}

int UrdfMultiBody::link_index(std::string_view name) const { return link(name).bullet_index; }
bool UrdfMultiBody::is_folded(std::string_view name) const { return link(name).folded; }
const Eigen::Isometry3d& UrdfMultiBody::T_inertial_link(std::string_view name) const {
  return link(name).T_inertial_link;
}
int UrdfMultiBody::bullet_link_count() const { return static_cast<int>(bodies_.size()) - 1; }
const std::string& UrdfMultiBody::bullet_link_name(int index) const { return body(index).name; }
btMultiBodyLinkCollider& UrdfMultiBody::collider(int index) const { return *body(index).collider; }
bool UrdfMultiBody::has_geometry(int index) const { return body(index).has_geometry; }

std::optional<std::size_t> UrdfMultiBody::find_joint(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return i;
  return std::nullopt;
}

std::size_t UrdfMultiBody::joint_index(std::string_view name) const {
  if (auto i = find_joint(name)) return *i;
  throw InputError("robot '" + robot_name_ + "' has no moving joint '" + std::string(name) + "'");
}

double UrdfMultiBody::joint_position(std::size_t i) const {
  return multibody_->getJointPos(joints_.at(i).link);
}

double UrdfMultiBody::joint_velocity(std::size_t i) const {
  return multibody_->getJointVel(joints_.at(i).link);
}

void UrdfMultiBody::set_joint_position(std::size_t i, double position) {
  const int link = joints_.at(i).link;
  multibody_->setJointPos(link, position);
  multibody_->setJointVel(link, 0.0);
}

void UrdfMultiBody::update_link_transforms() {
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  multibody_->forwardKinematics(world_to_local, local_origin);
  multibody_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

Eigen::Isometry3d UrdfMultiBody::T_world_link(std::string_view name) const {
  const LinkData& data = link(name);
  return to_eigen(body(data.bullet_index).collider->getWorldTransform()) * data.T_inertial_link;
}

}  // namespace foon::sim
