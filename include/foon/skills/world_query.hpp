// foon::skills::WorldQuery and RobotQuery: what the skill planner asks of the
// world it plans in. The Bullet world implements them
// (src/sim/bullet_world_query.hpp); a symbolic world or another robot may
// implement them too. The planner reads, never changes, the world; every
// query leaves the world as it was.
//
// Frames: world (z up, the table top horizontal). Units: metres, radians.
// Unknown names are results (nullptr, nullopt), never exceptions.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "foon/motion/kinematic_model.hpp"
#include "foon/motion/robot_description.hpp"
#include "foon/scene/scene.hpp"

namespace foon::skills {

/// One object of the world as the planner sees it: its scene description
/// (name, category, shape, container) -- the pose comes from T_world_object.
struct ObjectView {
  sim::SceneObject spec;
};

class WorldQuery {
 public:
  virtual ~WorldQuery() = default;
  /// The scene the world was built from (table, cells).
  virtual const sim::Scene& scene() const = 0;
  /// Every object, in a stable order.
  virtual const std::vector<ObjectView>& objects() const = 0;
  /// The object of that name; nullptr for none.
  virtual const ObjectView* object(const std::string& name) const = 0;
  /// The object's pose now. Precondition: object(name) is not null.
  virtual Eigen::Isometry3d T_world_object(const std::string& name) const = 0;
  /// The held object's name; nullopt when the hand holds nothing.
  virtual const std::optional<std::string>& held_object() const = 0;
  /// Highest and lowest z (m) of the object's collision shape, margin included.
  virtual double top_z(const std::string& name) const = 0;
  virtual double bottom_z(const std::string& name) const = 0;
  /// The object's axis-aligned bounding box in the world, margin included.
  virtual Eigen::AlignedBox3d world_aabb(const std::string& name) const = 0;
  /// z (m) of the table top.
  double table_top_z() const { return scene().table.height_m; }
};

/// What RobotQuery::collisions_at checks and what it leaves out.
struct ArmCollisionQuery {
  std::vector<std::string> links_may_touch, fingers_may_touch, held_may_touch;
  bool check_fingers = false;
  double clearance_m = 0.0;
  /// The held object touches a body nearer than this (m); negative: only when
  /// it sinks that deep into it (the default tolerates 3 mm of contact).
  double held_clearance_m = -0.003;
  /// The fingers opened to this gap between the pads (m) for the check; unset:
  /// as they stand now.
  std::optional<double> finger_opening_m;
};

/// The object an entry of RobotQuery::collisions_at names
/// ("link_5 touches 'bottle_vodka'" -> "bottle_vodka"); empty for the table,
/// the floor or an unnamed body.
std::string contact_object(const std::string& entry);

/// The link an entry names ("link_5 touches 'bottle_vodka'" -> "link_5"); the
/// whole entry when it has no " touches '".
std::string contact_link(const std::string& entry);

class RobotQuery {
 public:
  virtual ~RobotQuery() = default;
  /// The arm's kinematics, base to tcp.
  virtual const KinematicModel& arm() const = 0;
  /// The robot's description (gripper geometry, elbow joint, skill posture).
  virtual const RobotDescription& description() const = 0;
  /// Joint positions now (rad), in arm() order.
  virtual Eigen::VectorXd arm_positions() const = 0;
  virtual Eigen::Isometry3d T_world_base() const = 0;
  virtual Eigen::Isometry3d T_world_tcp() const = 0;
  /// The pads' gap now and at the widest (m).
  virtual double gripper_opening_m() const = 0;
  virtual double max_gripper_opening_m() const = 0;
  /// The path-validity check: what the arm, the fingers and the held object
  /// would touch with the arm at q_arm (arm() order), everything else as it
  /// is now; one entry each ("link_5 touches 'bottle_vodka'"); empty: free.
  virtual std::vector<std::string> collisions_at(const Eigen::VectorXd& q_arm,
                                                 const ArmCollisionQuery& query) const = 0;
};

}  // namespace foon::skills
