// A small Bullet world for the robot tests: btMultiBodyDynamicsWorld with the
// multibody constraint solver, gravity 9.81 m/s^2 along -z and, optionally, a
// static floor (plane z = 0) and table (a box whose top is at `table_top_z_m`).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include <Eigen/Geometry>

namespace foon::test {

class RobotTestWorld {
 public:
  RobotTestWorld() : dispatcher_(&config_), world_(&dispatcher_, &broadphase_, &solver_, &config_) {
    world_.setGravity(btVector3(0, 0, -9.81));
  }
  ~RobotTestWorld() {
    for (auto& body : bodies_) world_.removeRigidBody(body.get());
  }

  btMultiBodyDynamicsWorld& dynamics() { return world_; }
  void step(int steps = 1) {
    for (int i = 0; i < steps; ++i) world_.stepSimulation(kTimeStep_s, 0, kTimeStep_s);
  }

  /// A static box with its top face at z = top_z_m, centred at (x, y).
  btRigidBody& add_table(double x_m, double y_m, double top_z_m, const Eigen::Vector3d& size_m) {
    return add_box(Eigen::Vector3d(x_m, y_m, top_z_m - size_m.z() / 2), size_m, 0.0, 1.0);
  }

  /// A box (centre at `centre_m`, axes along the world's) of `mass_kg` (0: static).
  btRigidBody& add_box(const Eigen::Vector3d& centre_m, const Eigen::Vector3d& size_m,
                       double mass_kg, double friction) {
    auto shape =
        std::make_unique<btBoxShape>(btVector3(size_m.x() / 2, size_m.y() / 2, size_m.z() / 2));
    shape->setMargin(0.001);
    btVector3 inertia(0, 0, 0);
    if (mass_kg > 0) shape->calculateLocalInertia(mass_kg, inertia);
    btTransform T;
    T.setIdentity();
    T.setOrigin(btVector3(centre_m.x(), centre_m.y(), centre_m.z()));
    btRigidBody::btRigidBodyConstructionInfo info(mass_kg, nullptr, shape.get(), inertia);
    info.m_startWorldTransform = T;
    info.m_friction = friction;
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    world_.addRigidBody(body.get());
    shapes_.push_back(std::move(shape));
    bodies_.push_back(std::move(body));
    return *bodies_.back();
  }

  static constexpr double kTimeStep_s = 0.001;

 private:
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btMultiBodyConstraintSolver solver_;
  btMultiBodyDynamicsWorld world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
};

}  // namespace foon::test
