// foon::sim::BulletRobot: a URDF arm with a parallel gripper in a Bullet
// world, under joint motor control, that can grasp and release objects.
//
// Construction loads the URDF as a fixed-base multibody (UrdfMultiBody, the
// pad links kept as Bullet links of their own) at T_world_base and finds
// * the arm: the moving joints of the chain from the root link to
//   `tcp_link` (for robots/iiwa7/iiwa7.urdf: joint_a1 .. joint_a7), the same
//   chain as KinematicModel(model, "", tcp_link), whose q they use;
// * the gripper: the prismatic joints from `gripper_link` to each pad link
//   (left_finger_joint, right_finger_joint); a finger joint with <mimic>
//   follows its leader's command (multiplier · command + offset).
// Every moving joint gets a btMultiBodyJointMotor that is a velocity servo
// bounded by the joint's limits: the commanded joint velocity is
//   v = position_gain_1_s · (q_target - q) + v_target,
// clamped to ± the URDF velocity limit, and the motor's impulse per step is
// bounded by the URDF effort limit × time_step_s (torque limit for revolute
// joints, N·m; force for prismatic ones, N). Gravity is held by the motors
// within those limits. `time_step_s` must be the world's fixed step.
//
// Grasping: grasp() looks at the contact manifolds of the world's last step
// (Bullet's dispatcher). When both pad colliders touch (distance <=
// contact_distance_m) the same dynamic btRigidBody, that body is attached to
// `gripper_link` with a btMultiBodyFixedConstraint at its current relative
// pose; otherwise the result says why (GraspStatus). open_gripper() and
// release() detach it. With a BulletWorld, the held object's scene name is
// reported through BulletWorld::set_held_object for perception.
//
// Frames and units: world frame of the Bullet world; T_world_tcp etc. are link
// frames (URDF frames, read from the colliders). Metres, radians, seconds,
// newtons, N·m.
//
// Errors: URDF errors as UrdfMultiBody; a robot without the named links, or
// whose gripper has no prismatic finger joint, throws foon::InputError;
// vectors of the wrong size throw foon::InputError. Lifetime: the world must
// outlive the robot; the robot removes what it added. Not thread-safe.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "foon/motion/kinematic_model.hpp"
#include "foon/motion/robot_description.hpp"
#include "foon/sim/grasp_result.hpp"
#include "foon/sim/urdf_multibody.hpp"
#include "foon/skills/world_query.hpp"

class btMultiBodyDynamicsWorld;
class btMultiBodyFixedConstraint;
class btMultiBodyJointMotor;
class btRigidBody;

namespace foon::sim {

class BulletWorld;

struct BulletRobotOptions {
  std::string tcp_link = "tcp";
  std::string gripper_link = "gripper_base";  ///< what a grasped object is attached to
  std::string left_pad_link = "left_pad";
  std::string right_pad_link = "right_pad";
  double time_step_s = 0.001;         ///< the world's fixed step
  double position_gain_1_s = 100.0;   ///< velocity per position error (1/s)
  double grip_force_n = 40.0;         ///< default closing force per finger (N)
  double contact_distance_m = 0.001;  ///< a pad touches a body at or below this distance
  UrdfMultiBodyOptions multibody;
};

/// What BulletRobot::collisions_at checks and what it leaves out (the
/// skills' path-validity query).
using skills::ArmCollisionQuery;
/// The object an entry of BulletRobot::contacts() or collisions_at() names.
using skills::contact_object;

class BulletRobot {
 public:
  /// In a bare Bullet world.
  BulletRobot(btMultiBodyDynamicsWorld& world, const std::filesystem::path& urdf_file,
              const Eigen::Isometry3d& T_world_base, BulletRobotOptions options = {});
  /// In a BulletWorld: also reports the held object (BulletWorld::set_held_object).
  BulletRobot(BulletWorld& world, const std::filesystem::path& urdf_file,
              const Eigen::Isometry3d& T_world_base, BulletRobotOptions options = {});
  ~BulletRobot();
  BulletRobot(const BulletRobot&) = delete;
  BulletRobot& operator=(const BulletRobot&) = delete;

  UrdfMultiBody& multibody() { return *multibody_; }
  const UrdfMultiBody& multibody() const { return *multibody_; }
  /// The arm's chain from the root link to the tcp (its q is the arm's q).
  const KinematicModel& arm() const { return arm_; }
  std::size_t arm_dof() const { return arm_.dof(); }
  const BulletRobotOptions& options() const { return options_; }
  /// What the skills need beyond the URDF: robot.yaml beside the URDF
  /// (foon::robot_description_for_urdf), else the defaults.
  const RobotDescription& description() const { return description_; }

  // ---- arm --------------------------------------------------------------
  /// Joint positions (rad) and velocities (rad/s) of the arm, in arm() order.
  Eigen::VectorXd arm_positions() const;
  Eigen::VectorXd arm_velocities() const;
  /// Joint torques (N·m) the arm's motors applied in the last world step.
  Eigen::VectorXd arm_motor_torques() const;
  /// Teleports the arm (zero velocity) and holds it there.
  void set_arm_positions(const Eigen::VectorXd& q);
  /// Position control: servo to q_target (clamped into the position limits)
  /// with velocity feed-forward qd_target (rad/s; default zero).
  void set_joint_targets(const Eigen::VectorXd& q_target);
  void set_joint_targets(const Eigen::VectorXd& q_target, const Eigen::VectorXd& qd_target);
  /// Velocity control: joint velocities (rad/s, clamped to the limits).
  void set_joint_velocities(const Eigen::VectorXd& qd_target);

  Eigen::Isometry3d T_world_base() const { return multibody_->T_world_base(); }
  /// The tcp link frame in the world.
  Eigen::Isometry3d T_world_tcp() const;
  /// The tcp pose in the base frame, i.e. the arm chain's T_base_tip.
  Eigen::Isometry3d T_base_tcp() const;

  // ---- gripper ------------------------------------------------------------
  /// Releases a held object, then opens the fingers to their upper limit.
  void open_gripper();
  /// Releases a held object, then opens the fingers until the pads are
  /// `opening_m` apart (m; clamped to what the fingers allow): a pre-grasp
  /// aperture sized to the object keeps the fingers off its neighbours.
  void open_gripper(double opening_m);
  /// The widest and narrowest gap between the pads (m) the finger joints allow.
  double max_gripper_opening_m() const { return opening_max_m_; }
  double min_gripper_opening_m() const { return opening_min_m_; }
  /// Closes the fingers with at most `force_n` per finger (default options().grip_force_n;
  /// capped at the URDF effort limit). While an object is held (grasp()), the
  /// fingers stay where they touched it and this does nothing.
  void close_gripper();
  void close_gripper(double force_n);
  /// Distance between the two pad link frames (m); for iiwa7.urdf the gap
  /// between the pads' inner faces.
  double gripper_opening_m() const;
  /// Finger joint speed (m/s) of the fastest finger.
  double finger_speed_m_s() const;

  /// Attaches the dynamic body that touches both pads (see the file comment).
  GraspResult grasp();
  /// Detaches the held object (no-op when nothing is held).
  void release();
  /// What the robot touches after the world's last step, one entry per pair,
  /// e.g. "left_pad touches 'bottle_vodka'" or "link_6 touches the table"
  /// (the held object is left out). For failure reports.
  std::vector<std::string> contacts() const;
  // ---- planning checks -------------------------------------------------
  /// What the arm's links and the held object would touch with the arm at
  /// q_arm (arm() order, rad), everything else as it is now; entries as
  /// contacts(), e.g. "link_6 touches 'bottle_vodka'", "held 'celery'
  /// touches the table". A link touches below query.clearance_m (m, >= 0);
  /// the fingers and pads only with query.check_fingers, at distance < 0; the
  /// held object only when it would sink more than 3 mm into a body (it may
  /// rest on its support). Objects named in the query's lists are left out
  /// for the links (e.g. an object the plan has grasped by then), the fingers
  /// (the object they close on) and the held object (the container it goes
  /// into). The simulation is left exactly as it was (positions, velocities,
  /// colliders).
  std::vector<std::string> collisions_at(const Eigen::VectorXd& q_arm,
                                         const ArmCollisionQuery& query = {}) const;

  btRigidBody* held_body() const { return held_body_; }
  bool holding() const { return held_body_ != nullptr; }

 private:
  BulletRobot(btMultiBodyDynamicsWorld& world, BulletWorld* scene_world,
              std::shared_ptr<urdf::ModelInterface> model, const std::filesystem::path& urdf_file,
              const Eigen::Isometry3d& T_world_base, BulletRobotOptions options);
  struct Motor {
    std::size_t joint = 0;  // index into multibody().joints()
    btMultiBodyJointMotor* motor = nullptr;
    double velocity_max = 0, effort_max = 0;
  };
  void command(Motor& motor, double q_target, double position_gain_1_s, double qd_target,
               double effort);
  void command_gripper(double q_target, double force_n);
  /// The pads' gap (m) with the leading finger joint at q (the others by their
  /// mimic rules), everything else as it is; the state is restored exactly.
  double opening_at(double q_leader) const;
  /// The leading finger joint's position for a pads' gap (the gap is linear in
  /// it: prismatic pads moving along one line).
  double leader_for_opening(double opening_m) const;
  /// Poses the finger joints (no dynamics) for a leading joint position.
  void pose_fingers(double q_leader) const;

  btMultiBodyDynamicsWorld& world_;
  BulletWorld* scene_world_ = nullptr;
  BulletRobotOptions options_;
  std::unique_ptr<UrdfMultiBody> multibody_;
  KinematicModel arm_;
  std::vector<Motor> arm_motors_;
  struct FingerMotor {
    Motor motor;
    double multiplier = 1.0, offset = 0.0;  // of the gripper command
  };
  std::vector<FingerMotor> finger_motors_;
  RobotDescription description_;
  double opening_min_m_ = 0.0, opening_max_m_ = 0.0;  // at the leading finger joint's limits
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors_;
  int gripper_link_ = 0, left_pad_ = 0, right_pad_ = 0;  // Bullet link indices
  std::vector<int> hand_links_;                          // the fingers' and pads' Bullet links
  btRigidBody* held_body_ = nullptr;
  std::unique_ptr<btMultiBodyFixedConstraint> grasp_constraint_;
};

}  // namespace foon::sim
