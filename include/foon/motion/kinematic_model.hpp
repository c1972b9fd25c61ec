// foon::KinematicModel: the serial chain of a robot from a base link to a tip
// link, read from a URDF (urdfdom), with the limits of its moving joints.
//
// Frames: every link has the frame its URDF defines; "base" is the chain's
// base link (by default the URDF root), "tip" its last link (by default
// `tcp`). A link's frame follows its parent's by the joint origin
// (T_parent_joint) and then the joint's motion about/along `axis`, which is
// given in the joint frame (= the child link frame).
//
// Units: revolute joint positions in radians (velocity rad/s, effort N·m),
// prismatic in metres (m/s, N). Continuous joints are revolute joints with
// infinite position limits; a limit the URDF leaves at 0 (velocity, effort)
// is taken as unlimited (infinity).
//
// Mimic joints on the chain are independent entries of q here (their
// `mimic` is reported for the caller to honour).
//
// Errors: unknown base or tip link, a tip that is not below the base, or a
// floating/planar joint on the chain throw foon::InputError (from_file
// prefixes the file name); reading errors are those of load_urdf_file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <urdf_model/model.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace foon {

enum class JointType { Revolute, Prismatic, Fixed };

/// "revolute", "prismatic", "fixed".
std::string_view to_string(JointType type);

/// Limits of one joint, in the joint's units (see the file comment).
struct JointLimits {
  double position_min = -std::numeric_limits<double>::infinity();
  double position_max = std::numeric_limits<double>::infinity();
  double velocity_max = std::numeric_limits<double>::infinity();  ///< > 0
  double effort_max = std::numeric_limits<double>::infinity();    ///< > 0
};

/// q_this = multiplier * q_joint + offset (URDF <mimic>).
struct JointMimic {
  std::string joint;
  double multiplier = 1.0;
  double offset = 0.0;
};

/// A moving joint of the chain: one entry of the configuration vector q.
struct KinematicJoint {
  std::string name;
  JointType type = JointType::Revolute;             ///< Revolute or Prismatic
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, in the joint (child link) frame
  JointLimits limits;
  std::size_t link = 0;  ///< index in KinematicModel::links() of the link it moves
  std::optional<JointMimic> mimic;
};

/// A link frame of the chain, in order from the base (index 0) to the tip.
struct KinematicLink {
  std::string name;
  std::string joint_name;                   ///< joint from the previous link; empty for the base
  JointType joint_type = JointType::Fixed;  ///< Fixed for the base link
  Eigen::Isometry3d T_parent_joint =
      Eigen::Isometry3d::Identity();  ///< in the previous link's frame
  Eigen::Vector3d axis =
      Eigen::Vector3d::Zero();  ///< joint axis in this link's frame (zero if fixed)
  int joint_index = -1;         ///< index into q; -1 for a fixed joint and the base
};

class KinematicModel {
 public:
  /// The chain of `model` from `base_link` (empty: the URDF root link) to `tip_link`.
  explicit KinematicModel(const urdf::ModelInterface& model, const std::string& base_link = {},
                          const std::string& tip_link = "tcp");

  /// Reads `urdf_file` with load_urdf_file and builds the chain; every error names the file.
  static KinematicModel from_file(const std::filesystem::path& urdf_file,
                                  const std::string& base_link = {},
                                  const std::string& tip_link = "tcp");

  const std::string& robot_name() const { return robot_name_; }
  const std::string& base_link() const { return links_.front().name; }
  const std::string& tip_link() const { return links_.back().name; }

  /// Number of moving joints (the size of q).
  std::size_t dof() const { return joints_.size(); }
  const std::vector<KinematicJoint>& joints() const { return joints_; }
  const std::vector<KinematicLink>& links() const { return links_; }

  std::optional<std::size_t> find_link(std::string_view name) const;
  std::optional<std::size_t> find_joint(std::string_view name) const;
  /// Like find_link, but an unknown name throws foon::InputError.
  std::size_t link_index(std::string_view name) const;
  /// Like find_joint, but an unknown name throws foon::InputError.
  std::size_t joint_index(std::string_view name) const;

  /// Per-joint limits as vectors of size dof().
  const Eigen::VectorXd& position_min() const { return position_min_; }
  const Eigen::VectorXd& position_max() const { return position_max_; }
  const Eigen::VectorXd& velocity_max() const { return velocity_max_; }
  const Eigen::VectorXd& effort_max() const { return effort_max_; }

  /// Whether every q_i lies in [min - tolerance, max + tolerance]; q must have dof() entries.
  bool within_limits(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance = 0.0) const;
  /// Clamps every q_i into its position limits.
  void clamp_to_limits(Eigen::Ref<Eigen::VectorXd> q) const;
  /// Middle of the position limits (0 for an unlimited joint).
  Eigen::VectorXd limits_midpoint() const;

 private:
  std::string robot_name_;
  std::vector<KinematicJoint> joints_;
  std::vector<KinematicLink> links_;
  Eigen::VectorXd position_min_, position_max_, velocity_max_, effort_max_;
};

}  // namespace foon
