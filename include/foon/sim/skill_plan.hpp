// foon::sim::plan_skill(): where the tool centre point must go, in the Bullet
// world, to carry out one micro action of pddl/micro_domain.pddl: the
// keypoints (goal poses of the motion segments), what the gripper does after
// each, and the periodic part of a stir. The scripted teacher
// (foon/sim/scripted_teacher.hpp) demonstrates the motion through these
// keypoints; the Bullet skill executor plays DMPs towards them.
//
// Target frame of an action (T_world_target; the frame its demonstration and
// DMPs are expressed in): origin at the target's object origin (an object)
// or at the cell's centre on the table top (a cell); z up (world z); x
// horizontal: for a box lying flat or an axis-x cylinder, its long axis; for
// a tipped object, the direction its top points to; otherwise (upright
// cylinders, square cells) the direction from the robot base to the target;
// a long cell's long side. The sign of x is chosen to point away from the
// robot (non-negative radial component). The target of each action is
// action_target().
//
// Grasps (all with the gripper's closing axis horizontal):
// * top grasp: tool pointing down, fingers across the object (across a long
//   box's width at its end nearer the robot; a long food item at its far end,
//   so that it can be turned free end down for insert);
// * side grasp: tool horizontal pointing away from the robot, for a narrow
//   container that the next action pours or sprinkles from;
// * rim grasp: tool down on the near rim of a container too wide for the
//   fingers (a bowl), fingers straddling the wall.
// Transport happens at a height that clears every object near the straight
// path (and the held object's lowest point) by clearance_m.
//
// Frames: world. Units: metres, radians, seconds. Failures (a target that is
// not in the world, an object too big for the gripper) are results: nullopt
// with `why`; throws nothing for a valid world.
#pragma once

#include <iosfwd>

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/StdVector>

#include "foon/motion/action_context.hpp"
#include "foon/motion/demonstration.hpp"
#include "foon/motion/kinematic_model.hpp"
#include "foon/pddl/plan.hpp"
#include "foon/skill_executor.hpp"

namespace foon::sim {

class BulletWorld;
class BulletRobot;

enum class Skill {
  PickFromCell,
  PickFromObject,
  PickFromBoard,
  Place,  ///< place-small, place-long, place-wide
  PlaceOnBoard,
  PlaceInContainer,
  Insert,
  Pour,
  Sprinkle,
  Stir,
  Slice,
  Dice,
  Chop,
  Rotate,
};
/// The skill of a micro action name; nullopt for an unknown one.
std::optional<Skill> skill_of(const std::string& action_name);
/// The argument the action's motion is relative to (see the file comment);
/// "" for an unknown action or too few arguments.
std::string action_target(const pddl::PlanStep& action);

/// What to check while a segment runs (the geometric effect tests).
enum class SegmentCheck { None, Pour, Stir, Cut };

struct SkillKeypoint {
  std::string label;
  Eigen::Isometry3d T_world_tcp = Eigen::Isometry3d::Identity();
  double duration_s = 1.0;
  GripperCommand gripper_after = GripperCommand::None;
  /// Open: the gap between the pads to open to (m), sized to the object
  /// grasped or released; 0: as wide as the fingers go.
  double opening_m = 0.0;
  double hold_s = 0.0;
  SegmentCheck check = SegmentCheck::None;  ///< during the motion and the hold
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

struct SkillRhythm {
  std::size_t after_segment = 0;
  Eigen::MatrixXd tcp_positions_world;  ///< one period, M x 3
  double period_s = 1.0;
  double duration_s = 3.0;
};

struct SkillPlan {
  Skill skill = Skill::PickFromCell;
  std::string target;
  Eigen::Isometry3d T_world_target = Eigen::Isometry3d::Identity();
  std::vector<SkillKeypoint, Eigen::aligned_allocator<SkillKeypoint>> keypoints;
  std::optional<SkillRhythm> rhythm;
  /// Pour/sprinkle: the source and target containers; cut: the food and board; stir: the container.
  std::string source, receiver;
  /// Cut: the food item whose collisions with the held knife are off during the skill.
  std::string pass_through;
  /// The IK's null-space posture the path was checked with, for the
  /// executor to track it with (empty: skill_posture).
  Eigen::VectorXd posture;
  /// No candidate passed the collision checks: this plan was made without
  /// them (or is the first candidate, which they rejected) ...
  bool unchecked = false;
  /// ... and these objects, other than the skill's own, stood in the checked
  /// candidates' way, the most often first.
  std::vector<std::string> blocked_by;
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

struct SkillPlanOptions {
  double clearance_m = 0.05;        ///< transport height above what lies near the path
  double speed_m_s = 0.30;          ///< segment durations from distance ...
  double turn_speed_rad_s = 1.2;    ///< ... and rotation
  double min_duration_s = 0.5;
  double pour_tilt_rad = 2.0;       ///< 115 deg about the tool axis of a side grasp (pitched 30 deg down: the source tilts about 88 deg)
  double pour_tilt_top_rad = 1.31;  ///< 75 deg, a top or rim grasp
  double pour_hold_s = 1.2;
  /// Side grasps for the containers poured from (else top grasps near the opening).
  bool side_grasps = false;
  /// Candidate paths must also be free of collisions (BulletRobot::collisions_at;
  /// the links keep 2 mm away). When no candidate is, plan_skill retries with
  /// 5 and 10 cm more transport clearance, then with turn_with_azimuth, then
  /// with the elbow swung aside (posture), then without this check.
  bool check_collisions = true;
  /// A transport that goes straight (no way round the base) turns the hand
  /// with the arm about the base axis, as one that goes round does, through
  /// two via poses: the wrist (A7) then turns by the least relative to the
  /// arm, not the hand by the least in the world. plan_skill retries with this
  /// when no candidate passes the checks: a hand whose A7 stands near a
  /// limit may reach the other grasp of the two the symmetric fingers allow
  /// only the long way round in the world.
  bool turn_with_azimuth = false;
  /// The null-space posture of the IK that checks the paths (empty:
  /// skill_posture). plan_skill retries with the elbow swung to either side
  /// (A3 +-0.8 rad) when no candidate passes the checks: the forearm then
  /// passes beside a tall object between the base and the target instead of
  /// over it (Bloody Mary: the vodka bottle beside the glass).
  Eigen::VectorXd posture;
  /// When set, why candidate paths were rejected (IK, a configuration swing,
  /// a collision named as BulletRobot::collisions_at), one line each.
  std::ostream* trace = nullptr;
};

/// The configuration the IK's null-space term prefers while skills run (and
/// while they are planned): for a 7-joint arm like the iiwa, A2 and A6 bent
/// and A4 at -1.4 rad, which keeps the shoulder (A2 = 0) and the wrist (A6 = 0)
/// off their singularities; empty (the middle of the limits) for other arms.
Eigen::VectorXd skill_posture(const KinematicModel& arm);

/// The keypoints of `action` from the tcp pose `T_world_tcp_now`, in the
/// world as it is now (nullopt and `why` when the action cannot be planned).
std::optional<SkillPlan> plan_skill(const pddl::PlanStep& action, const SkillContext& context,
                                    const BulletWorld& world, const BulletRobot& robot,
                                    const Eigen::Isometry3d& T_world_tcp_now, std::string& why,
                                    const SkillPlanOptions& options = {});

/// The target frame of an object or cell (see the file comment); nullopt for an unknown name.
std::optional<Eigen::Isometry3d> target_frame(const BulletWorld& world, const std::string& name,
                                              const Eigen::Vector3d& p_world_base);

/// The world's names for action contexts: cells and objects by cell (an
/// object's cell: the cell nearest its centre), classes "small" / "long" /
/// "wide" for items, "cell-small" ... for cells, "ingredient" otherwise.
class BulletContextGeometry : public ContextGeometry {
 public:
  explicit BulletContextGeometry(const BulletWorld& world) : world_(world) {}
  std::string target_of(const pddl::PlanStep& action) const override { return action_target(action); }
  std::optional<GridCell> cell_of(const std::string& name) const override;
  std::string class_of(const std::string& name) const override;

 private:
  const BulletWorld& world_;
};

}  // namespace foon::sim
