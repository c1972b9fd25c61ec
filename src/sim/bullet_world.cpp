// BulletWorld: the scene's table, floor and objects in a Bullet multibody world.
#include "foon/sim/bullet_world.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "foon/error.hpp"
#include "sim/bullet_convert.hpp"
#include "sim/object_shape.hpp"

namespace foon::sim {
namespace {

/// Islands from touching bodies only. Bullet's own island manager unites every
/// pair whose bounding boxes overlap, so the arm's long links, whose boxes span
/// much of the table, tie every object to the never-sleeping robot and nothing
/// ever sleeps. Here two bodies share an island when their contact manifold holds
/// a point (they touch, or are within the contact breaking threshold, about
/// 2 cm), so an object at rest on the table is an island of its own; the moment
/// a finger, link or held object comes that close it joins the robot's island
/// and wakes, before the solver sees the contact.
class ContactIslandManager final : public btSimulationIslandManager {
 public:
  void updateActivationState(btCollisionWorld* world, btDispatcher* dispatcher) override {
    int index = 0;
    btCollisionObjectArray& objects = world->getCollisionObjectArray();
    for (int i = 0; i < objects.size(); ++i) {
      btCollisionObject* o = objects[i];
      if (!o->isStaticOrKinematicObject()) o->setIslandTag(index++);
      o->setCompanionId(-1);
      o->setHitFraction(1.0);
    }
    initUnionFind(index);
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      if (manifold->getNumContacts() == 0) continue;
      const btCollisionObject* a = manifold->getBody0();
      const btCollisionObject* b = manifold->getBody1();
      if (a->mergesSimulationIslands() && b->mergesSimulationIslands())
        getUnionFind().unite(a->getIslandTag(), b->getIslandTag());
    }
  }
};

/// After each step: an object at rest in an island that is awake (something
/// in it moves, or never sleeps: the robot) starts its rest time again. Bullet
/// lets such an object's rest time run up and marks it as wanting to sleep, so
/// that the step it is left alone (the hand that pressed it still goes away)
/// it sleeps at once, in whatever pose it was held: a glass leaning on nothing,
/// a tomato in the air. Now it must rest kRestAloneBeforeSleep_s on its own
/// (or with what it lies on) before it sleeps: enough for one let go in a pose
/// it cannot keep to start falling; one that moves rests the full 2 s.
void restart_rest_in_awake_islands(btDynamicsWorld* world, btScalar /*time_step_s*/) {
  const btCollisionObjectArray& objects = world->getCollisionObjectArray();
  // What keeps an island awake: a body that never sleeps, or one that moved
  // less than (2 s - kRestAloneBeforeSleep_s) ago. Not one whose rest time was
  // only restarted here: two objects touching each other would keep each
  // other awake for ever.
  const btScalar restarted_rest_s =
      std::max<btScalar>(0, gDeactivationTime - BulletWorld::kRestAloneBeforeSleep_s);
  std::vector<int> awake_islands;
  for (int i = 0; i < objects.size(); ++i) {
    const btCollisionObject* o = objects[i];
    const int state = o->getActivationState();
    if (!o->isStaticOrKinematicObject() && o->getIslandTag() >= 0 &&
        (state == DISABLE_DEACTIVATION ||
         (state == ACTIVE_TAG && o->getDeactivationTime() < restarted_rest_s)))
      awake_islands.push_back(o->getIslandTag());
  }
  if (awake_islands.empty()) return;
  std::sort(awake_islands.begin(), awake_islands.end());
  for (int i = 0; i < objects.size(); ++i) {
    btCollisionObject* o = objects[i];
    if (o->isStaticOrKinematicObject() || o->getActivationState() != WANTS_DEACTIVATION) continue;
    if (std::binary_search(awake_islands.begin(), awake_islands.end(), o->getIslandTag())) {
      o->setDeactivationTime(restarted_rest_s);
      o->setActivationState(ACTIVE_TAG);
    }
  }
}

/// The multibody world with ContactIslandManager in place of Bullet's manager.
class ContactIslandWorld final : public btMultiBodyDynamicsWorld {
 public:
  ContactIslandWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                     btMultiBodyConstraintSolver* solver, btCollisionConfiguration* config)
      : btMultiBodyDynamicsWorld(dispatcher, broadphase, solver, config) {
    if (m_ownsIslandManager) {
      m_islandManager->~btSimulationIslandManager();
      btAlignedFree(m_islandManager);
    }
    m_islandManager = new (btAlignedAlloc(sizeof(ContactIslandManager), 16)) ContactIslandManager();
    m_ownsIslandManager = true;
    setInternalTickCallback(restart_rest_in_awake_islands, nullptr, false);
  }
};

}  // namespace

BulletWorld::BulletWorld(const Scene& scene) : scene_(scene) {
  validate_scene(scene_);
  collision_config_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btMultiBodyConstraintSolver>();
  world_ = std::make_unique<ContactIslandWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                collision_config_.get());
  world_->setGravity(btVector3(0, 0, -kGravity_m_s2));
  // Bullet's default: enough for the table-top stacks of the scenes (the recipe
  // scenes' 25-seed settle tests pass with it) and ~25 % cheaper per step than 20.
  world_->getSolverInfo().m_numIterations = 10;
  add_table_and_floor();
  objects_.reserve(scene_.objects.size());
  for (const SceneObject& o : scene_.objects) add_object(o);
}

BulletWorld::~BulletWorld() {
  for (auto it = bodies_.rbegin(); it != bodies_.rend(); ++it) {
    if (auto* rb = btRigidBody::upcast(it->get()))
      world_->removeRigidBody(rb);
    else
      world_->removeCollisionObject(it->get());
  }
}

void BulletWorld::add_table_and_floor() {
  const Table& t = scene_.table;
  auto table_shape = std::make_unique<btBoxShape>(
      btVector3(t.size_m.x() / 2, t.size_m.y() / 2, t.thickness_m / 2));
  table_shape->setMargin(collision_margin_m(t.thickness_m / 2));
  Eigen::Isometry3d T_world_slab = sim::T_world_table(t);
  T_world_slab.translate(Eigen::Vector3d(0, 0, -t.thickness_m / 2));
  btRigidBody::btRigidBodyConstructionInfo table_info(0.0, nullptr, table_shape.get());
  table_info.m_startWorldTransform = to_bt(T_world_slab);
  auto table = std::make_unique<btRigidBody>(table_info);
  // The floor is a finite slab (top at z = 0), not an infinite plane: a plane's
  // bounding box overlaps every object and costs a collision pair per object per step.
  constexpr double kFloorHalfSize_m = 20.0;
  constexpr double kFloorHalfThickness_m = 0.05;
  auto floor_shape = std::make_unique<btBoxShape>(
      btVector3(kFloorHalfSize_m, kFloorHalfSize_m, kFloorHalfThickness_m));
  btRigidBody::btRigidBodyConstructionInfo floor_info(0.0, nullptr, floor_shape.get());
  floor_info.m_startWorldTransform.setOrigin(btVector3(0, 0, -kFloorHalfThickness_m));
  auto floor = std::make_unique<btRigidBody>(floor_info);
  // Bullet multiplies the two bodies' coefficients: 1 lets the object's own apply.
  for (btRigidBody* b : {table.get(), floor.get()}) {
    b->setFriction(1.0);
    b->setRestitution(1.0);
    b->setRollingFriction(1.0);
    b->setSpinningFriction(1.0);
    world_->addRigidBody(b);
  }
  table_ = table.get();
  floor_ = floor.get();
  shapes_.push_back(std::move(table_shape));
  shapes_.push_back(std::move(floor_shape));
  bodies_.push_back(std::move(table));
  bodies_.push_back(std::move(floor));
}

void BulletWorld::add_object(const SceneObject& spec) {
  ObjectShape shape = build_object_shape(spec);
  const Eigen::Isometry3d T_world_object = initial_T_world_object(scene_, spec.name);
  btRigidBody::btRigidBodyConstructionInfo info(spec.mass_kg, nullptr, shape.root,
                                                to_bt(shape.inertia_kg_m2));
  info.m_startWorldTransform = to_bt(T_world_object * shape.T_body_object.inverse());
  info.m_friction = spec.friction;
  info.m_restitution = kRestitution;
  const bool cylinder = spec.shape.kind == Shape::Kind::Cylinder;
  info.m_rollingFriction = cylinder ? kCylinderRollingFriction_m : 0.0;
  info.m_spinningFriction = cylinder ? kCylinderRollingFriction_m : 0.0;
  auto body = std::make_unique<btRigidBody>(info);
  body->setSleepingThresholds(kSleepSpeed_m_s, kSleepAngularSpeed_rad_s);
  world_->addRigidBody(body.get());

  WorldObject wo;
  wo.spec = spec;
  wo.body = body.get();
  wo.T_body_object = shape.T_body_object;
  index_of_[body.get()] = objects_.size();
  objects_.push_back(wo);
  for (auto& s : shape.owned) shapes_.push_back(std::move(s));
  bodies_.push_back(std::move(body));
}

btMultiBodyDynamicsWorld& BulletWorld::dynamics() { return *world_; }
const btMultiBodyDynamicsWorld& BulletWorld::dynamics() const { return *world_; }

void BulletWorld::step(int steps) {
  if (steps < 0) throw std::invalid_argument("BulletWorld::step: negative step count");
  for (int i = 0; i < steps; ++i) {
    // maxSubSteps 0: exactly one internal step of kTimeStep_s.
    world_->stepSimulation(kTimeStep_s, 0);
    ++steps_;
  }
}

double BulletWorld::time_s() const { return static_cast<double>(steps_) * kTimeStep_s; }

SettleResult BulletWorld::settle(double max_s, double speed_tol_m_s, double angular_speed_tol_rad_s,
                                 double hold_s) {
  const auto max_steps = static_cast<std::int64_t>(std::ceil(max_s / kTimeStep_s - 1e-9));
  const auto hold_steps =
      std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(hold_s / kTimeStep_s - 1e-9)));
  const double max_move_m = speed_tol_m_s * static_cast<double>(hold_steps) * kTimeStep_s;
  const double max_turn_rad =
      angular_speed_tol_rad_s * static_cast<double>(hold_steps) * kTimeStep_s;
  // Mean speeds over a window rather than the speed of one step: a body resting
  // on a speculative contact may fall freely for a single step (g * dt) now
  // and then without moving to speak of.
  std::vector<btTransform> window_start(objects_.size());
  auto start_window = [&] {
    for (std::size_t i = 0; i < objects_.size(); ++i)
      window_start[i] = objects_[i].body->getWorldTransform();
  };
  start_window();
  std::int64_t calm = 0;
  SettleResult result;
  for (std::int64_t i = 0; i < max_steps; ++i) {
    step();
    result.simulated_s += kTimeStep_s;
    bool moved = false;
    for (std::size_t k = 0; k < objects_.size() && !moved; ++k) {
      const WorldObject& o = objects_[k];
      if (held_ && *held_ == o.spec.name) continue;
      const btTransform& now = o.body->getWorldTransform();
      const btTransform& then = window_start[k];
      const double turn = (then.getRotation().inverse() * now.getRotation()).getAngleShortestPath();
      moved = (now.getOrigin() - then.getOrigin()).length() > max_move_m || turn > max_turn_rad;
    }
    if (moved) {
      start_window();
      calm = 0;
      continue;
    }
    if (++calm >= hold_steps) {
      result.at_rest = true;
      return result;
    }
  }
  return result;
}

const WorldObject* BulletWorld::object(const std::string& name) const {
  for (const WorldObject& o : objects_)
    if (o.spec.name == name) return &o;
  return nullptr;
}

btRigidBody* BulletWorld::body(const std::string& name) {
  const WorldObject* o = object(name);
  return o == nullptr ? nullptr : o->body;
}

const btRigidBody* BulletWorld::body(const std::string& name) const {
  const WorldObject* o = object(name);
  return o == nullptr ? nullptr : o->body;
}

Eigen::Isometry3d BulletWorld::T_world_object(const std::string& name) const {
  const WorldObject* o = object(name);
  if (o == nullptr)
    throw InputError("the world of scene '" + scene_.name + "' has no object '" + name + "'");
  return to_eigen(o->body->getWorldTransform()) * o->T_body_object;
}

void BulletWorld::set_T_world_object(const std::string& name, const Eigen::Isometry3d& T) {
  const WorldObject* o = object(name);
  if (o == nullptr)
    throw InputError("the world of scene '" + scene_.name + "' has no object '" + name + "'");
  const btTransform T_world_body = to_bt(T * o->T_body_object.inverse());
  o->body->setWorldTransform(T_world_body);
  o->body->setInterpolationWorldTransform(T_world_body);
  o->body->setLinearVelocity(btVector3(0, 0, 0));
  o->body->setAngularVelocity(btVector3(0, 0, 0));
  o->body->clearForces();
  o->body->activate(true);
  world_->updateSingleAabb(o->body);
}

const WorldObject* BulletWorld::object_of(const btCollisionObject* collision_object) const {
  auto it = index_of_.find(collision_object);
  return it == index_of_.end() ? nullptr : &objects_[it->second];
}

const btCollisionObject& BulletWorld::table_body() const { return *table_; }
const btCollisionObject& BulletWorld::floor_body() const { return *floor_; }
Eigen::Isometry3d BulletWorld::T_world_table() const { return sim::T_world_table(scene_.table); }

void BulletWorld::set_held_object(std::optional<std::string> name) {
  if (name && object(*name) == nullptr)
    throw InputError("cannot hold '" + *name + "': the scene '" + scene_.name +
                     "' has no such object");
  held_ = std::move(name);
}

}  // namespace foon::sim
