// foon::sim::UrdfMultiBody: a URDF robot (urdfdom) as a fixed-base
// btMultiBody in a btMultiBodyDynamicsWorld.
//
// What is built:
// * one Bullet link per URDF link below the root that is not "folded" (the
//   root link is Bullet's base, index -1), in depth-first order of the URDF
//   tree; revolute and continuous joints as Bullet revolute joints, prismatic
//   as prismatic. A link on a fixed joint is folded into its parent's Bullet
//   link (mass, inertia and geometry merged, its frame kept as a fixed offset)
//   unless it is named in `keep_links` (then it is a Bullet link on a fixed
//   joint): fixed links cost solver time per constraint row and step and
//   move nothing;
// * a btMultiBodyJointLimitConstraint per revolute/prismatic joint (not for
//   continuous ones) that adds its solver rows only while the joint is within
//   reach of a limit (2 steps at its velocity + 0.02 rad or 2 mm), since far
//   from the limits the rows cost solver time for nothing; a joint with
//   <mimic> is tied to its leader by a btMultiBodyGearConstraint
//   (q = multiplier · q_leader + offset, velocity level, position correction
//   `mimic_erp`);
// * masses and inertias from <inertial> (summed with parallel-axis terms
//   over folded links); the inertia tensor is diagonalised, so Bullet's link
//   frame ("inertial frame" I below) is the centre of mass with principal
//   axes. A link without <inertial> has zero mass (allowed where the links
//   moved by a joint carry mass; otherwise foon::InputError);
// * <collision> primitives (box, cylinder along z, sphere) with their origins
//   in one btCompoundShape per Bullet link (a single primitive centred on the
//   inertial frame is used as it is), with a btMultiBodyLinkCollider. A
//   Bullet link without geometry gets a collider with an empty shape that
//   collides with nothing, so that its pose can be read the same way.
//   Meshes are refused (foon::InputError): primitives only.
// The multibody does not collide with itself. The base collider is static
// (it is not tested against other static objects such as the table).
//
// Frames: T_world_base is the pose of the URDF root link's frame in the world.
// T_world_link() reads a URDF link frame (not the inertial frame) from the
// world transform of the collider that carries it, times the fixed
// T_inertial_link; Bullet keeps colliders current after every step and
// update_link_transforms() (the multibody's cached link transforms are not:
// they go stale during a step).
//
// Units: metres, kilograms, radians; joint positions in rad (revolute) or m
// (prismatic).
//
// Ownership: the UrdfMultiBody owns the multibody, its colliders, shapes and
// constraints, adds them to the world and removes them in its destructor;
// the world must outlive it. Not thread-safe.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <urdf_model/model.h>
#include <Eigen/Geometry>

#include "foon/motion/kinematic_model.hpp"

class btCollisionShape;
class btMultiBody;
class btMultiBodyConstraint;
class btMultiBodyDynamicsWorld;
class btMultiBodyLinkCollider;

namespace foon::sim {

struct UrdfMultiBodyOptions {
  double friction = 0.8;              ///< Coulomb coefficient of every collider
  double collision_margin_m = 0.001;  ///< Bullet margin of each primitive (inside its size)
  bool joint_limits = true;           ///< add btMultiBodyJointLimitConstraint per limited joint
  bool mimic_constraints = true;      ///< tie <mimic> joints to their leaders (gear constraint)
  double mimic_erp = 0.2;             ///< position error correction of a mimic tie per step (0..1)
  /// Coefficients of Bullet's velocity damping (Bullet's default is 0.04;
  /// 0 leaves damping to the joint motors).
  double linear_damping = 0.0;
  double angular_damping = 0.0;
  bool fold_fixed_links = true;         ///< merge links on fixed joints into their parents
  std::vector<std::string> keep_links;  ///< links never folded (e.g. pads whose contacts matter)
};

/// A moving joint of the multibody.
struct MultiBodyJoint {
  std::string name;
  JointType type = JointType::Revolute;  ///< Revolute or Prismatic
  int link = 0;                          ///< Bullet index of the link it moves (its child)
  JointLimits limits;                    ///< from the URDF (see foon/motion/kinematic_model.hpp)
  std::optional<JointMimic> mimic;
};

class UrdfMultiBody {
 public:
  /// Builds the robot of `model` in `world` with its root link at T_world_base.
  UrdfMultiBody(const urdf::ModelInterface& model, btMultiBodyDynamicsWorld& world,
                const Eigen::Isometry3d& T_world_base, const UrdfMultiBodyOptions& options = {});
  /// Reads `urdf_file` (errors as foon::load_urdf_file; model errors name the file).
  UrdfMultiBody(const std::filesystem::path& urdf_file, btMultiBodyDynamicsWorld& world,
                const Eigen::Isometry3d& T_world_base, const UrdfMultiBodyOptions& options = {});
  ~UrdfMultiBody();
  UrdfMultiBody(const UrdfMultiBody&) = delete;
  UrdfMultiBody& operator=(const UrdfMultiBody&) = delete;

  btMultiBody& multibody() { return *multibody_; }
  const btMultiBody& multibody() const { return *multibody_; }
  btMultiBodyDynamicsWorld& world() { return world_; }
  const std::string& robot_name() const { return robot_name_; }

  /// Every URDF link, depth first from the root.
  const std::vector<std::string>& link_names() const { return link_names_; }
  /// Bullet index of the link that carries URDF link `name` (-1: the base):
  /// its own, or for a folded link its nearest unfolded ancestor's.
  /// Unknown names: std::nullopt.
  std::optional<int> find_link(std::string_view name) const;
  /// Like find_link; an unknown name throws foon::InputError.
  int link_index(std::string_view name) const;
  /// Whether URDF link `name` was folded into an ancestor's Bullet link.
  bool is_folded(std::string_view name) const;
  /// The URDF link frame relative to the inertial (Bullet) frame of the
  /// Bullet link that carries it.
  const Eigen::Isometry3d& T_inertial_link(std::string_view name) const;

  /// Number of Bullet links (without the base).
  int bullet_link_count() const;
  /// The URDF name of Bullet link `index` (-1: the base).
  const std::string& bullet_link_name(int index) const;
  /// The collider of Bullet link `index` (never null; -1 is the base).
  btMultiBodyLinkCollider& collider(int index) const;
  /// Whether Bullet link `index` has collision geometry (otherwise its
  /// collider collides with nothing).
  bool has_geometry(int index) const;

  /// The moving joints (revolute, continuous, prismatic) in Bullet link order.
  const std::vector<MultiBodyJoint>& joints() const { return joints_; }
  std::optional<std::size_t> find_joint(std::string_view name) const;
  /// Like find_joint; an unknown name throws foon::InputError.
  std::size_t joint_index(std::string_view name) const;

  /// Joint position (rad or m) and velocity (rad/s or m/s) of joints()[i].
  double joint_position(std::size_t i) const;
  double joint_velocity(std::size_t i) const;
  /// Teleports joints()[i] to `position` with zero velocity; call
  /// update_link_transforms() after setting several.
  void set_joint_position(std::size_t i, double position);
  /// Recomputes the link transforms and colliders after set_joint_position.
  void update_link_transforms();

  /// The world pose of URDF link `name`'s frame, read from its collider.
  /// Unknown names throw foon::InputError.
  Eigen::Isometry3d T_world_link(std::string_view name) const;
  const Eigen::Isometry3d& T_world_base() const { return T_world_base_; }

 private:
  struct LinkData {  // a URDF link
    int bullet_index = -1;
    bool folded = false;
    Eigen::Isometry3d T_inertial_link = Eigen::Isometry3d::Identity();
  };
  struct BodyData {  // a Bullet link (by index + 1)
    std::string name;
    btMultiBodyLinkCollider* collider = nullptr;
    bool has_geometry = false;
  };
  void build(const urdf::ModelInterface& model, const UrdfMultiBodyOptions& options);
  const LinkData& link(std::string_view name) const;
  const BodyData& body(int index) const;

  btMultiBodyDynamicsWorld& world_;
  Eigen::Isometry3d T_world_base_;
  std::string robot_name_;
  std::unique_ptr<btMultiBody> multibody_;
  std::vector<std::string> link_names_;
  std::unordered_map<std::string, LinkData> links_;
  std::vector<BodyData> bodies_;  // by Bullet index + 1
  std::vector<MultiBodyJoint> joints_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints_;
  bool in_world_ = false;
};

}  // namespace foon::sim
