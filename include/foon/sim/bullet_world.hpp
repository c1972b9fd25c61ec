// foon::sim::BulletWorld: a Scene as a Bullet physics world.
//
// Owns a btMultiBodyDynamicsWorld (btMultiBodyConstraintSolver,
// btDbvtBroadphase, btDefaultCollisionConfiguration; double precision,
// bullet-float64) holding:
// * the floor: a static plane z = 0;
// * the table: a static box, the top slab of Table::thickness_m whose top face
//   is the table top;
// * every scene object as a btRigidBody: boxes and cylinders as such;
//   containers as compound shapes (a bottom plate, walls around the sides — 16
//   boxes for a cylinder, 4 for a box — and, when the opening is smaller than
//   the inside, a top plate around the opening) so that things can lie INSIDE
//   them. Mass is spread by volume over the parts; the body frame is the
//   centre of mass (axes parallel to the object frame).
// Objects start at initial_T_world_object(scene, name) (0.5 mm above their
// support) and at rest.
//
// Sleeping: an object that has moved slower than kSleepSpeed_m_s and turned
// slower than kSleepAngularSpeed_rad_s for Bullet's deactivation time (2 s),
// together with everything it touches, sleeps: it is left out of collision
// detection against static bodies and out of the solver until something
// active comes within the contact breaking threshold (~2 cm) or a constraint
// ties it to an active body (a grasp). Islands are built from contact
// manifolds that hold points, not from overlapping bounding boxes as in
// Bullet's default: the arm's link boxes overlap most of the table, which
// would keep every object awake. An object at rest in an island kept awake
// by something else (the robot never sleeps) sleeps only after it has rested
// kRestAloneBeforeSleep_s on its own, so that one held still in a pose it
// cannot keep falls when let go. The robot never sleeps. A resting object costs
// nothing per step; code that moves a body by hand (set_T_world_object, fault
// injection) wakes it.
//
// Physics: gravity 9.81 m/s^2 along world -z; a fixed step of kTimeStep_s
// (1 ms), exactly one internal Bullet step per step(). Contact coefficients:
// Bullet multiplies the two bodies' friction, restitution and rolling
// friction, so the table and the floor have 1 for each and a contact with
// them takes the object's own: Coulomb friction SceneObject::friction,
// restitution kRestitution, rolling friction kCylinderRollingFriction_m for
// cylinders (so that a glass or a cucumber lying down does not roll away), 0
// for boxes.
//
// Other code (the robot loader, grasping) adds its own bodies and multibodies
// to dynamics(); it must remove them before this world is destroyed.
//
// Not thread-safe; one world per thread.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "foon/scene/scene.hpp"

class btBroadphaseInterface;
class btCollisionConfiguration;
class btCollisionDispatcher;
class btCollisionObject;
class btCollisionShape;
class btMultiBodyConstraintSolver;
class btMultiBodyDynamicsWorld;
class btRigidBody;

namespace foon::sim {

/// A scene object in the world.
struct WorldObject {
  SceneObject spec;             ///< as in the scene
  btRigidBody* body = nullptr;  ///< owned by the world
  /// From the body frame (centre of mass) to the object frame: T_world_object
  /// = T_world_body * T_body_object. Identity for solid objects.
  Eigen::Isometry3d T_body_object = Eigen::Isometry3d::Identity();
};

/// What settle() achieved.
struct SettleResult {
  bool at_rest = false;      ///< every object came to rest
  double simulated_s = 0.0;  ///< simulated time settle() stepped
};

class BulletWorld {
 public:
  static constexpr double kTimeStep_s = 0.001;
  /// Sleeping thresholds of every object (see the file comment).
  static constexpr double kSleepSpeed_m_s = 0.01;
  static constexpr double kSleepAngularSpeed_rad_s = 0.05;
  /// An object at rest while something awake touched it (the robot pressing
  /// it still) sleeps only after resting this long on its own.
  static constexpr double kRestAloneBeforeSleep_s = 0.25;
  static constexpr double kGravity_m_s2 = 9.81;
  static constexpr double kRestitution = 0.05;
  static constexpr double kCylinderRollingFriction_m = 0.002;

  /// Builds the world. Validates the scene first (throws SceneError).
  explicit BulletWorld(const Scene& scene);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  btMultiBodyDynamicsWorld& dynamics();
  const btMultiBodyDynamicsWorld& dynamics() const;

  /// Advances `steps` fixed steps of kTimeStep_s (steps >= 0; throws
  /// std::invalid_argument when negative).
  void step(int steps = 1);
  /// Simulated time since construction, seconds (steps * kTimeStep_s).
  double time_s() const;
  std::int64_t step_count() const { return steps_; }

  /// Steps until every object except the held one has moved less than
  /// speed_tol_m_s * hold_s and turned less than angular_speed_tol_rad_s *
  /// hold_s over `hold_s` simulated seconds (mean speeds below the
  /// tolerances), or until `max_s` simulated seconds have passed. Mean, not
  /// instantaneous, speeds: a body resting on a speculative contact can fall
  /// freely for one step (9.81 mm/s) now and then without going anywhere.
  [[nodiscard]] SettleResult settle(double max_s, double speed_tol_m_s = 0.005,
                                    double angular_speed_tol_rad_s = 0.05, double hold_s = 0.1);

  /// The body of a scene object; nullptr when there is none of that name.
  btRigidBody* body(const std::string& name);
  const btRigidBody* body(const std::string& name) const;
  /// Pose of a scene object's frame in the world (see foon/scene/scene.hpp).
  /// Throws foon::InputError for an unknown name.
  Eigen::Isometry3d T_world_object(const std::string& name) const;
  /// Moves an object (its object frame) to a pose and stops it. Throws
  /// foon::InputError for an unknown name.
  void set_T_world_object(const std::string& name, const Eigen::Isometry3d& T_world_object);

  /// The objects, in the scene's order.
  const std::vector<WorldObject>& objects() const { return objects_; }
  /// nullptr when there is none of that name.
  const WorldObject* object(const std::string& name) const;
  /// The scene object a collision object belongs to; nullptr for the table,
  /// the floor and bodies added by others.
  const WorldObject* object_of(const btCollisionObject* collision_object) const;

  const btCollisionObject& table_body() const;
  const btCollisionObject& floor_body() const;
  Eigen::Isometry3d T_world_table() const;
  const Scene& scene() const { return scene_; }

  /// The object in the robot's hand (set by the grasping code; perception reads
  /// it). Throws foon::InputError for a name that is not a scene object.
  void set_held_object(std::optional<std::string> name);
  const std::optional<std::string>& held_object() const { return held_; }

 private:
  void add_table_and_floor();
  void add_object(const SceneObject& spec);

  Scene scene_;
  std::unique_ptr<btCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> bodies_;  // table, floor, objects
  btCollisionObject* table_ = nullptr;
  btCollisionObject* floor_ = nullptr;
  std::vector<WorldObject> objects_;
  std::unordered_map<const btCollisionObject*, std::size_t> index_of_;
  std::optional<std::string> held_;
  std::int64_t steps_ = 0;
};

}  // namespace foon::sim
