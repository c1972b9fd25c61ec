#include "foon/sim/bullet_robot.hpp"

#include <BulletCollision/BroadphaseCollision/btBroadphaseInterface.h>
#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "foon/error.hpp"
#include "foon/motion/urdf_model.hpp"
#include "foon/sim/bullet_world.hpp"
#include "sim/bullet_convert.hpp"

namespace foon::sim {

std::string_view to_string(GraspStatus status) {
  switch (status) {
    case GraspStatus::Grasped:
      return "grasped";
    case GraspStatus::NoContact:
      return "no-contact";
    case GraspStatus::OnePadOnly:
      return "one-pad-only";
    case GraspStatus::NotMovable:
      return "not-movable";
    case GraspStatus::AlreadyHolding:
      return "already-holding";
  }
  return "?";
}

namespace {

KinematicModel chain(const urdf::ModelInterface& model, const std::filesystem::path& file,
                     const std::string& base, const std::string& tip) {
  try {
    return KinematicModel(model, base, tip);
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

void check_size(const Eigen::VectorXd& v, std::size_t n, const char* what) {
  if (static_cast<std::size_t>(v.size()) != n) {
    throw InputError(std::string("BulletRobot: ") + what + " has " + std::to_string(v.size()) +
                     " entries, the arm has " + std::to_string(n) + " joints");
  }
}

}  // namespace

BulletRobot::BulletRobot(btMultiBodyDynamicsWorld& world, const std::filesystem::path& urdf_file,
                         const Eigen::Isometry3d& T_world_base, BulletRobotOptions options)
    : BulletRobot(world, nullptr, load_urdf_file(urdf_file), urdf_file, T_world_base,
                  std::move(options)) {}

BulletRobot::BulletRobot(BulletWorld& world, const std::filesystem::path& urdf_file,
                         const Eigen::Isometry3d& T_world_base, BulletRobotOptions options)
    : BulletRobot(world.dynamics(), &world, load_urdf_file(urdf_file), urdf_file, T_world_base,
                  std::move(options)) {}

BulletRobot::BulletRobot(btMultiBodyDynamicsWorld& world, BulletWorld* scene_world,
                         std::shared_ptr<urdf::ModelInterface> model,
                         const std::filesystem::path& urdf_file,
                         const Eigen::Isometry3d& T_world_base, BulletRobotOptions options)
    : world_(world),
      scene_world_(scene_world),
      options_(std::move(options)),
      arm_(chain(*model, urdf_file, "", options_.tcp_link)),
      description_(robot_description_for_urdf(urdf_file)) {
  if (!(options_.time_step_s > 0) || !(options_.position_gain_1_s > 0) ||
      !(options_.grip_force_n > 0) || !(options_.contact_distance_m >= 0)) {
    throw InputError(
        "BulletRobotOptions out of range (time step, gain and grip force > 0, contact distance >= "
        "0)");
  }
  // Finger joints: the prismatic joints between the gripper link and the pads.
  std::vector<KinematicJoint> fingers;
  for (const std::string& pad : {options_.left_pad_link, options_.right_pad_link}) {
    const KinematicModel finger_chain = chain(*model, urdf_file, options_.gripper_link, pad);
    for (const KinematicJoint& joint : finger_chain.joints()) {
      if (joint.type != JointType::Prismatic) {
        throw InputError(urdf_file.string() + ": joint '" + joint.name + "' between '" +
                         options_.gripper_link + "' and '" + pad +
                         "' is not prismatic; the gripper needs prismatic fingers");
      }
      fingers.push_back(joint);
    }
  }
  if (fingers.empty()) {
    throw InputError(urdf_file.string() + ": no finger joint between '" + options_.gripper_link +
                     "' and the pads");
  }

  // The pads stay Bullet links of their own: grasping looks at their contacts.
  UrdfMultiBodyOptions multibody_options = options_.multibody;
  multibody_options.keep_links.push_back(options_.left_pad_link);
  multibody_options.keep_links.push_back(options_.right_pad_link);
  multibody_ = std::make_unique<UrdfMultiBody>(*model, world_, T_world_base, multibody_options);
  gripper_link_ = multibody_->link_index(options_.gripper_link);
  left_pad_ = multibody_->link_index(options_.left_pad_link);
  right_pad_ = multibody_->link_index(options_.right_pad_link);
  if (gripper_link_ < 0)
    throw InputError(urdf_file.string() + ": the gripper link cannot be on the root link");

  btMultiBody& mb = multibody_->multibody();
  auto make_motor = [&](const std::string& joint_name) {
    Motor m;
    m.joint = multibody_->joint_index(joint_name);
    const MultiBodyJoint& joint = multibody_->joints()[m.joint];
    m.velocity_max = joint.limits.velocity_max;
    m.effort_max = joint.limits.effort_max;
    if (!std::isfinite(m.effort_max)) {
      throw InputError(urdf_file.string() + ": joint '" + joint_name +
                       "' needs an effort limit for its motor");
    }
    auto motor = std::make_unique<btMultiBodyJointMotor>(&mb, joint.link, 0, 0.0,
                                                         m.effort_max * options_.time_step_s);
    motor->setErp(1.0);
    m.motor = motor.get();
    world_.addMultiBodyConstraint(motor.get());
    motors_.push_back(std::move(motor));
    return m;
  };
  for (const KinematicJoint& joint : arm_.joints()) arm_motors_.push_back(make_motor(joint.name));
  std::set<std::string> finger_names;
  for (const KinematicJoint& joint : fingers) finger_names.insert(joint.name);
  for (const KinematicJoint& joint : fingers) {
    FingerMotor f;
    f.motor = make_motor(joint.name);
    if (joint.mimic && finger_names.count(joint.mimic->joint)) {
      f.multiplier = joint.mimic->multiplier;
      f.offset = joint.mimic->offset;
    }
    finger_motors_.push_back(f);
    hand_links_.push_back(multibody_->joints()[f.motor.joint].link);
  }
  hand_links_.push_back(left_pad_);
  hand_links_.push_back(right_pad_);
  {
    const MultiBodyJoint& leader = multibody_->joints()[finger_motors_.front().motor.joint];
    opening_min_m_ = opening_at(leader.limits.position_min);
    opening_max_m_ = opening_at(leader.limits.position_max);
  }
  // Hold the current configuration.
  for (Motor& m : arm_motors_)
    command(m, multibody_->joint_position(m.joint), options_.position_gain_1_s, 0.0, m.effort_max);
  for (FingerMotor& f : finger_motors_)
    command(f.motor, multibody_->joint_position(f.motor.joint), options_.position_gain_1_s, 0.0,
            std::min(options_.grip_force_n, f.motor.effort_max));
}

BulletRobot::~BulletRobot() {
  release();
  for (auto& motor : motors_) world_.removeMultiBodyConstraint(motor.get());
}

void BulletRobot::command(Motor& m, double q_target, double position_gain_1_s, double qd_target,
                          double effort) {
  const MultiBodyJoint& joint = multibody_->joints()[m.joint];
  q_target = std::clamp(q_target, joint.limits.position_min, joint.limits.position_max);
  qd_target = std::clamp(qd_target, -m.velocity_max, m.velocity_max);
  // Bullet's motor asks for the joint velocity
  //   kp * erp * (q_target - q) / dt + kd * (qd_target - qd) + qd
  // (erp = 1, kd = 1): position_gain * (q_target - q) + qd_target, clamped.
  m.motor->setPositionTarget(q_target, position_gain_1_s * options_.time_step_s);
  m.motor->setVelocityTarget(qd_target, 1.0);
  m.motor->setRhsClamp(m.velocity_max);
  m.motor->setMaxAppliedImpulse(std::min(effort, m.effort_max) * options_.time_step_s);
}

Eigen::VectorXd BulletRobot::arm_positions() const {
  Eigen::VectorXd q(static_cast<Eigen::Index>(arm_motors_.size()));
  for (std::size_t i = 0; i < arm_motors_.size(); ++i)
    q[static_cast<Eigen::Index>(i)] = multibody_->joint_position(arm_motors_[i].joint);
  return q;
}

Eigen::VectorXd BulletRobot::arm_velocities() const {
  Eigen::VectorXd qd(static_cast<Eigen::Index>(arm_motors_.size()));
  for (std::size_t i = 0; i < arm_motors_.size(); ++i)
    qd[static_cast<Eigen::Index>(i)] = multibody_->joint_velocity(arm_motors_[i].joint);
  return qd;
}

Eigen::VectorXd BulletRobot::arm_motor_torques() const {
  Eigen::VectorXd tau(static_cast<Eigen::Index>(arm_motors_.size()));
  for (std::size_t i = 0; i < arm_motors_.size(); ++i)
    tau[static_cast<Eigen::Index>(i)] =
        arm_motors_[i].motor->getAppliedImpulse(0) / options_.time_step_s;
  return tau;
}

void BulletRobot::set_arm_positions(const Eigen::VectorXd& q) {
  check_size(q, arm_motors_.size(), "set_arm_positions: q");
  for (std::size_t i = 0; i < arm_motors_.size(); ++i) {
    const MultiBodyJoint& joint = multibody_->joints()[arm_motors_[i].joint];
    multibody_->set_joint_position(
        arm_motors_[i].joint, std::clamp(q[static_cast<Eigen::Index>(i)], joint.limits.position_min,
                                         joint.limits.position_max));
  }
  multibody_->update_link_transforms();
  set_joint_targets(q);
}

void BulletRobot::set_joint_targets(const Eigen::VectorXd& q_target) {
  check_size(q_target, arm_motors_.size(), "set_joint_targets: q_target");
  for (std::size_t i = 0; i < arm_motors_.size(); ++i)
    command(arm_motors_[i], q_target[static_cast<Eigen::Index>(i)], options_.position_gain_1_s, 0.0,
            arm_motors_[i].effort_max);
}

void BulletRobot::set_joint_targets(const Eigen::VectorXd& q_target,
                                    const Eigen::VectorXd& qd_target) {
  check_size(q_target, arm_motors_.size(), "set_joint_targets: q_target");
  check_size(qd_target, arm_motors_.size(), "set_joint_targets: qd_target");
  for (std::size_t i = 0; i < arm_motors_.size(); ++i)
    command(arm_motors_[i], q_target[static_cast<Eigen::Index>(i)], options_.position_gain_1_s,
            qd_target[static_cast<Eigen::Index>(i)], arm_motors_[i].effort_max);
}

void BulletRobot::set_joint_velocities(const Eigen::VectorXd& qd_target) {
  check_size(qd_target, arm_motors_.size(), "set_joint_velocities: qd_target");
  for (std::size_t i = 0; i < arm_motors_.size(); ++i)
    command(arm_motors_[i], 0.0, 0.0, qd_target[static_cast<Eigen::Index>(i)],
            arm_motors_[i].effort_max);
}

Eigen::Isometry3d BulletRobot::T_world_tcp() const {
  return multibody_->T_world_link(options_.tcp_link);
}

Eigen::Isometry3d BulletRobot::T_base_tcp() const {
  return T_world_base().inverse() * T_world_tcp();
}

void BulletRobot::command_gripper(double q_target, double force_n) {
  for (FingerMotor& f : finger_motors_)
    command(f.motor, f.multiplier * q_target + f.offset, options_.position_gain_1_s, 0.0, force_n);
}

void BulletRobot::open_gripper() {
  release();
  const MultiBodyJoint& leader = multibody_->joints()[finger_motors_.front().motor.joint];
  command_gripper(leader.limits.position_max, options_.grip_force_n);
}

void BulletRobot::open_gripper(double opening_m) {
  release();
  command_gripper(leader_for_opening(opening_m), options_.grip_force_n);
}

void BulletRobot::pose_fingers(double q_leader) const {
  btMultiBody& mb = const_cast<UrdfMultiBody&>(*multibody_).multibody();
  for (const FingerMotor& f : finger_motors_) {
    const MultiBodyJoint& joint = multibody_->joints()[f.motor.joint];
    mb.setJointPos(joint.link, std::clamp(f.multiplier * q_leader + f.offset,
                                          joint.limits.position_min, joint.limits.position_max));
  }
  const_cast<UrdfMultiBody&>(*multibody_).update_link_transforms();
}

double BulletRobot::opening_at(double q_leader) const {
  btMultiBody& mb = const_cast<UrdfMultiBody&>(*multibody_).multibody();
  std::vector<std::pair<double, double>> saved;
  for (const FingerMotor& f : finger_motors_) {
    const int link = multibody_->joints()[f.motor.joint].link;
    saved.emplace_back(mb.getJointPos(link), mb.getJointVel(link));
  }
  pose_fingers(q_leader);
  const double opening = gripper_opening_m();
  for (std::size_t i = 0; i < finger_motors_.size(); ++i) {
    const int link = multibody_->joints()[finger_motors_[i].motor.joint].link;
    mb.setJointPos(link, saved[i].first);
    mb.setJointVel(link, saved[i].second);
  }
  const_cast<UrdfMultiBody&>(*multibody_).update_link_transforms();
  return opening;
}

double BulletRobot::leader_for_opening(double opening_m) const {
  const MultiBodyJoint& leader = multibody_->joints()[finger_motors_.front().motor.joint];
  const double lo = leader.limits.position_min, hi = leader.limits.position_max;
  if (!(std::abs(opening_max_m_ - opening_min_m_) > 1e-9)) return hi;
  const double f =
      std::clamp((opening_m - opening_min_m_) / (opening_max_m_ - opening_min_m_), 0.0, 1.0);
  return lo + f * (hi - lo);
}

void BulletRobot::close_gripper() { close_gripper(options_.grip_force_n); }

void BulletRobot::close_gripper(double force_n) {
  if (!(force_n > 0)) throw InputError("BulletRobot::close_gripper: the force must be > 0 N");
  if (held_body_) return;  // holding: the fingers stay on the held object
  const MultiBodyJoint& leader = multibody_->joints()[finger_motors_.front().motor.joint];
  command_gripper(leader.limits.position_min, force_n);
}

double BulletRobot::gripper_opening_m() const {
  return (multibody_->T_world_link(options_.left_pad_link).translation() -
          multibody_->T_world_link(options_.right_pad_link).translation())
      .norm();
}

double BulletRobot::finger_speed_m_s() const {
  double fastest = 0;
  for (const FingerMotor& f : finger_motors_)
    fastest = std::max(fastest, std::abs(multibody_->joint_velocity(f.motor.joint)));
  return fastest;
}

GraspResult BulletRobot::grasp() {
  GraspResult result;
  if (held_body_) {
    result.status = GraspStatus::AlreadyHolding;
    result.object = held_body_;
    result.message = "the gripper already holds an object; release it first";
    if (scene_world_) {
      if (const WorldObject* o = scene_world_->object_of(held_body_))
        result.object_name = o->spec.name;
    }
    return result;
  }
  const btCollisionObject* left = &multibody_->collider(left_pad_);
  const btCollisionObject* right = &multibody_->collider(right_pad_);
  std::set<const btCollisionObject*> touch_left, touch_right;
  btDispatcher* dispatcher = world_.getDispatcher();
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    std::set<const btCollisionObject*>* side = nullptr;
    const btCollisionObject* other = nullptr;
    if (a == left || b == left) {
      side = &touch_left;
      other = a == left ? b : a;
    } else if (a == right || b == right) {
      side = &touch_right;
      other = a == right ? b : a;
    } else {
      continue;
    }
    for (int j = 0; j < manifold->getNumContacts(); ++j) {
      if (manifold->getContactPoint(j).getDistance() <= options_.contact_distance_m) {
        side->insert(other);
        break;
      }
    }
  }
  auto name_of = [&](const btCollisionObject* object) -> std::string {
    if (scene_world_) {
      if (const WorldObject* o = scene_world_->object_of(object)) return o->spec.name;
    }
    return {};
  };
  auto describe = [&](const btCollisionObject* object) {
    const std::string name = name_of(object);
    return name.empty() ? std::string("a body") : "'" + name + "'";
  };
  // A dynamic rigid body touching both pads?
  const btCollisionObject* not_movable = nullptr;
  for (const btCollisionObject* object : touch_left) {
    if (!touch_right.count(object)) continue;
    btRigidBody* body = const_cast<btRigidBody*>(btRigidBody::upcast(object));
    if (!body || body->isStaticOrKinematicObject() || body->getInvMass() == 0) {
      not_movable = object;
      continue;
    }
    // Attach at the current relative pose.
    btMultiBody& mb = multibody_->multibody();
    const btTransform T_world_gripper = multibody_->collider(gripper_link_).getWorldTransform();
    const btTransform T_world_body = body->getCenterOfMassTransform();
    const btTransform T_gripper_body = T_world_gripper.inverse() * T_world_body;
    grasp_constraint_ = std::make_unique<btMultiBodyFixedConstraint>(
        &mb, gripper_link_, body, T_gripper_body.getOrigin(), btVector3(0, 0, 0),
        T_gripper_body.getBasis(), btMatrix3x3::getIdentity());
    world_.addMultiBodyConstraint(grasp_constraint_.get());
    body->activate(true);
    held_body_ = body;
    // The constraint holds it: the held object no longer collides with the robot,
    // and the fingers stay where they touched it (else they would close through it
    // and be inside it when it is released); they back off 1.5 mm so that the
    // pads, which pressed into it, do not kick it when it is released.
    for (int link = -1; link < multibody_->bullet_link_count(); ++link)
      body->setIgnoreCollisionCheck(&multibody_->collider(link), true);
    // Drop the pairs (and their contact manifolds) the body already has: a stale
    // manifold would keep pushing the fingers and the arm.
    world_.getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(
        body->getBroadphaseHandle(), world_.getDispatcher());
    const MultiBodyJoint& leader = multibody_->joints()[finger_motors_.front().motor.joint];
    const double q_leader =
        std::min(multibody_->joint_position(finger_motors_.front().motor.joint) + 0.0015,
                 leader.limits.position_max);
    command_gripper(q_leader, options_.grip_force_n);
    result.status = GraspStatus::Grasped;
    result.object = body;
    result.object_name = name_of(object);
    result.message = "grasped " + describe(object);
    if (scene_world_ && !result.object_name.empty())
      scene_world_->set_held_object(result.object_name);
    return result;
  }
  if (not_movable) {
    result.status = GraspStatus::NotMovable;
    result.message = "both pads touch " + describe(not_movable) + ", which is static or kinematic";
    return result;
  }
  if (!touch_left.empty() || !touch_right.empty()) {
    const bool left_side = !touch_left.empty();
    const btCollisionObject* object = left_side ? *touch_left.begin() : *touch_right.begin();
    result.status = GraspStatus::OnePadOnly;
    result.object = const_cast<btRigidBody*>(btRigidBody::upcast(object));
    result.object_name = name_of(object);
    result.message = std::string("only the ") + (left_side ? "left" : "right") + " pad touches " +
                     describe(object) + "; the " + (left_side ? "right" : "left") +
                     " pad touches nothing graspable";
    return result;
  }
  result.status = GraspStatus::NoContact;
  result.message = "neither finger pad touches an object";
  return result;
}

void BulletRobot::release() {
  if (!held_body_) return;
  world_.removeMultiBodyConstraint(grasp_constraint_.get());
  grasp_constraint_.reset();
  for (int link = -1; link < multibody_->bullet_link_count(); ++link)
    held_body_->setIgnoreCollisionCheck(&multibody_->collider(link), false);
  held_body_->activate(true);
  held_body_ = nullptr;
  if (scene_world_) scene_world_->set_held_object(std::nullopt);
}

std::vector<std::string> BulletRobot::contacts() const {
  std::vector<std::string> out;
  btDispatcher* dispatcher = const_cast<btMultiBodyDynamicsWorld&>(world_).getDispatcher();
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
    bool touching = false;
    for (int j = 0; j < manifold->getNumContacts() && !touching; ++j)
      touching = manifold->getContactPoint(j).getDistance() <= options_.contact_distance_m;
    if (!touching) continue;
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const auto* link_a = btMultiBodyLinkCollider::upcast(a);
    const auto* link_b = btMultiBodyLinkCollider::upcast(b);
    const bool a_ours = link_a && link_a->m_multiBody == &multibody_->multibody();
    const bool b_ours = link_b && link_b->m_multiBody == &multibody_->multibody();
    if (a_ours == b_ours) continue;
    const auto* link = a_ours ? link_a : link_b;
    const btCollisionObject* other = a_ours ? b : a;
    if (other == held_body_) continue;
    std::string what = "a body";
    if (scene_world_) {
      if (const WorldObject* o = scene_world_->object_of(other))
        what = "'" + o->spec.name + "'";
      else if (other == &scene_world_->table_body())
        what = "the table";
      else if (other == &scene_world_->floor_body())
        what = "the floor";
    }
    out.push_back(multibody_->bullet_link_name(link->m_link) + " touches " + what);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

/// Collects the bodies a test object touches closer than a threshold. The
/// bodies `skip` says yes to are left out before the narrow phase: the arm's
/// own links (which overlap at their joints), the held object, the objects
/// allowed to touch. Their contact points would be computed (a penetration
/// depth each, the most expensive query Bullet has) only to be dropped.
struct TouchCollector : btCollisionWorld::ContactResultCallback {
  const btCollisionObject* self = nullptr;
  double below_m = 0.0;
  std::function<bool(const btCollisionObject*)> skip;
  std::vector<const btCollisionObject*> touched;
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    if (skip && skip(static_cast<const btCollisionObject*>(proxy->m_clientObject))) return false;
    return ContactResultCallback::needsCollision(proxy);
  }
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override {
    if (cp.getDistance() >= below_m) return 0;
    const btCollisionObject* other =
        a->getCollisionObject() == self ? b->getCollisionObject() : a->getCollisionObject();
    if (std::find(touched.begin(), touched.end(), other) == touched.end()) touched.push_back(other);
    return 0;
  }
};

}  // namespace

std::vector<std::string> BulletRobot::collisions_at(const Eigen::VectorXd& q_arm,
                                                    const ArmCollisionQuery& query) const {
  check_size(q_arm, arm_motors_.size(), "collisions_at: q_arm");
  btMultiBody& mb = const_cast<UrdfMultiBody&>(*multibody_).multibody();
  btCollisionWorld& world = const_cast<btMultiBodyDynamicsWorld&>(world_);
  // Pose the arm (saving the exact state), keeping the held object's pose
  // relative to the gripper.
  std::vector<std::pair<double, double>> saved;
  for (const Motor& m : arm_motors_) {
    const int link = multibody_->joints()[m.joint].link;
    saved.emplace_back(mb.getJointPos(link), mb.getJointVel(link));
  }
  const btTransform T_world_gripper_now = multibody_->collider(gripper_link_).getWorldTransform();
  btTransform T_world_held_now;
  if (held_body_) T_world_held_now = held_body_->getWorldTransform();
  std::vector<std::pair<double, double>> saved_fingers;
  for (const FingerMotor& f : finger_motors_) {
    const int link = multibody_->joints()[f.motor.joint].link;
    saved_fingers.emplace_back(mb.getJointPos(link), mb.getJointVel(link));
  }
  for (std::size_t i = 0; i < arm_motors_.size(); ++i) {
    const MultiBodyJoint& joint = multibody_->joints()[arm_motors_[i].joint];
    mb.setJointPos(joint.link, std::clamp(q_arm[static_cast<Eigen::Index>(i)],
                                          joint.limits.position_min, joint.limits.position_max));
  }
  if (query.finger_opening_m) pose_fingers(leader_for_opening(*query.finger_opening_m));
  const_cast<UrdfMultiBody&>(*multibody_).update_link_transforms();

  auto ours = [&](const btCollisionObject* o) {
    const auto* link = btMultiBodyLinkCollider::upcast(o);
    return link && link->m_multiBody == &mb;
  };
  auto allowed = [&](const btCollisionObject* o, const std::vector<std::string>& names) {
    const WorldObject* w = scene_world_ ? scene_world_->object_of(o) : nullptr;
    return w && std::find(names.begin(), names.end(), w->spec.name) != names.end();
  };
  auto name_of = [&](const btCollisionObject* o) -> std::string {
    if (scene_world_) {
      if (const WorldObject* w = scene_world_->object_of(o)) return "'" + w->spec.name + "'";
      if (o == &scene_world_->table_body()) return "the table";
      if (o == &scene_world_->floor_body()) return "the floor";
    }
    return "a body";
  };
  std::vector<std::string> out;
  for (int link = 0; link < multibody_->bullet_link_count(); ++link) {
    const bool finger =
        std::find(hand_links_.begin(), hand_links_.end(), link) != hand_links_.end();
    if ((finger && !query.check_fingers) || !multibody_->has_geometry(link)) continue;
    const std::vector<std::string>& may_touch =
        finger ? query.fingers_may_touch : query.links_may_touch;
    TouchCollector collector;
    collector.self = &multibody_->collider(link);
    collector.below_m = finger ? 0.0 : query.clearance_m;
    collector.m_closestDistanceThreshold = static_cast<btScalar>(collector.below_m);
    collector.skip = [&](const btCollisionObject* o) {
      return ours(o) || o == held_body_ || allowed(o, may_touch);
    };
    world.contactTest(&multibody_->collider(link), collector);
    for (const btCollisionObject* o : collector.touched)
      out.push_back(multibody_->bullet_link_name(link) + " touches " + name_of(o));
  }
  if (held_body_) {
    const btTransform T_world_gripper = multibody_->collider(gripper_link_).getWorldTransform();
    held_body_->setWorldTransform(T_world_gripper * T_world_gripper_now.inverse() *
                                  T_world_held_now);
    TouchCollector collector;
    collector.self = held_body_;
    collector.below_m = query.held_clearance_m;
    collector.m_closestDistanceThreshold =
        static_cast<btScalar>(std::max(0.0, query.held_clearance_m));
    collector.skip = [&](const btCollisionObject* o) {
      return ours(o) || allowed(o, query.held_may_touch);
    };
    world.contactTest(held_body_, collector);
    held_body_->setWorldTransform(T_world_held_now);
    const std::string held = name_of(held_body_);
    for (const btCollisionObject* o : collector.touched)
      out.push_back("held " + held + " touches " + name_of(o));
  }
  // Restore the arm and the fingers exactly.
  for (std::size_t i = 0; i < arm_motors_.size(); ++i) {
    const int link = multibody_->joints()[arm_motors_[i].joint].link;
    mb.setJointPos(link, saved[i].first);
    mb.setJointVel(link, saved[i].second);
  }
  for (std::size_t i = 0; i < finger_motors_.size(); ++i) {
    const int link = multibody_->joints()[finger_motors_[i].motor.joint].link;
    mb.setJointPos(link, saved_fingers[i].first);
    mb.setJointVel(link, saved_fingers[i].second);
  }
  const_cast<UrdfMultiBody&>(*multibody_).update_link_transforms();
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace foon::sim
