// foon::skills::plan_skill(): where the tool centre point must go, in the
// world the queries describe (foon/skills/world_query.hpp), to carry out one micro action of
// pddl/micro_domain.pddl: the keypoints (goal poses of the motion segments), what the gripper does
// after each, and the periodic part of a stir. The scripted teacher (foon/sim/scripted_teacher.hpp)
// demonstrates the motion through these keypoints; the Bullet skill executor plays DMPs towards
// them.
//
// Search: each skill generates candidates in a fixed order and keeps the
// first whose path the arm can follow free of collisions (first_feasible,
// foon/skills/search.hpp); the whole skill is tried under the strategies of
// plan_strategies() in order, the last of which ("unchecked") plans
// without the collision checks and is reported by name (SkillPlan::strategy).
// Every rejected candidate is kept (SkillPlan::rejected).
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
// path (and the held object's lowest point) by SkillTuning::transport_clearance_m.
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

#include "foon/motion/demonstration.hpp"
#include "foon/motion/kinematic_model.hpp"
#include "foon/motion/robot_description.hpp"
#include "foon/pddl/plan.hpp"
#include "foon/skill_executor.hpp"
#include "foon/skills/skill.hpp"
#include "foon/skills/tuning.hpp"
#include "foon/skills/world_query.hpp"

namespace foon::skills {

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
  /// Empty: the segment is played as a DMP towards T_world_tcp. Else the
  /// joint-space path (rad, arm order; from the start of its run of
  /// free-space segments to an IK solution of T_world_tcp) the plan checked
  /// free of collisions: the IK samples along the straight tcp path, or a
  /// path planned round what blocks it (`planned_round`). The executor plays
  /// it timed within the joint limits (foon/motion/joint_trajectory.hpp)
  /// instead of the DMP.
  std::vector<Eigen::VectorXd> joint_path_rad;
  bool planned_round = false;
  /// Per waypoint of joint_path_rad, whether the arm comes to rest there
  /// (empty: at every waypoint): the straight path's samples are passed
  /// without stopping except where the tcp path turns sharply.
  std::vector<bool> joint_path_rest;
  /// The joint-space path of a later keypoint of the same run of free-space
  /// segments goes past this pose instead: the executor plays nothing here.
  bool passed_by = false;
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
  /// The strategy (plan_strategies) the plan was made under ("checked", ...,
  /// "unchecked").
  std::string strategy;
  /// No candidate passed the collision checks: this plan was made without
  /// them (or is the first candidate, which they rejected) ...
  bool unchecked = false;
  /// False: not even ignoring collisions can the arm follow this plan's
  /// path (IK fails along it for every candidate); played, it stops short of
  /// a pose. find_workable_cell (foon/skills/workable_cell.hpp) tells where
  /// on the table the skill would be within reach.
  bool arm_can_follow = true;
  /// ... and these objects, other than the skill's own, stood in the checked
  /// candidates' way, the most often first.
  std::vector<std::string> blocked_by;
  /// The candidates the search rejected before this one, in the order tried.
  std::vector<RejectedCandidate> rejected;
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

struct SkillPlanOptions {
  /// Every number that tunes the skills (clearances, speeds, tilts, thresholds).
  SkillTuning tuning;
  /// Side grasps for the containers poured from (else top grasps near the opening).
  bool side_grasps = false;
  /// Candidate paths must also be free of collisions (RobotQuery::collisions_at;
  /// the links keep SkillTuning::arm_clearance_m away). When no candidate is,
  /// plan_skill tries the later strategies of plan_strategies().
  bool check_collisions = true;
  /// A transport that goes straight (no way round the base) turns the hand
  /// with the arm about the base axis, as one that goes round does, through
  /// two via poses: the wrist (A7) then turns by the least relative to the
  /// arm, not the hand by the least in the world. A hand whose last joint
  /// stands near a limit may reach the other grasp of the two the symmetric
  /// fingers allow only the long way round in the world.
  bool turn_with_azimuth = false;
  /// A free-space segment (is_free_space_segment) the arm cannot follow
  /// straight, free of collisions, is followed as far as it goes and then
  /// planned in joint space (foon/motion/joint_space_planner.hpp) to an IK
  /// solution of its pose; the keypoint carries the path (joint_path_rad).
  bool joint_space_transports = false;
  /// The null-space posture of the IK that checks the paths (empty:
  /// skill_posture). With the elbow swung to either side the forearm passes
  /// beside a tall object between the base and the target instead of over it.
  Eigen::VectorXd posture;
  /// When set, why candidate paths were rejected (IK, a configuration swing,
  /// a collision named as RobotQuery::collisions_at), one line each.
  std::ostream* trace = nullptr;
};

/// One named way of planning a skill: changes to the options the skill is
/// planned with. plan_strategies() lists them in the order they are tried.
struct PlanStrategy {
  std::string name;
  double more_clearance_m = 0.0;  ///< added to the transport clearance
  bool turn_with_azimuth = false;
  /// The elbow joint's entry (RobotDescription::elbow_joint) in the skill
  /// posture the paths are checked and tracked with; unset: the skill posture.
  std::optional<double> elbow_posture_rad;
  bool check_collisions = true;  ///< false: the unchecked last resort
  bool joint_space = false;      ///< SkillPlanOptions::joint_space_transports
};

/// checked, more-clearance-5cm, more-clearance-10cm, turn-with-azimuth,
/// turn-with-azimuth-more-clearance-5cm, elbow-aside-plus, elbow-aside-minus
/// (when the robot has an elbow joint in its posture), joint-space, unchecked.
std::vector<PlanStrategy> plan_strategies(const RobotDescription& robot, const KinematicModel& arm);

/// Does a segment of this label carry the hand between the skill-shaped parts
/// (rise, transport, reach, above, clear, retreat, up; not the turns of a held
/// item, whose way round matters to the grasp), so that it may go any
/// way that is free (joint-space planning), not only straight?
bool is_free_space_segment(const std::string& label);

/// The configuration the IK's null-space term prefers while skills run (and
/// while they are planned): the robot description's skill posture when it
/// has one entry per joint of `arm`; else empty (the middle of the limits).
Eigen::VectorXd skill_posture(const RobotDescription& robot, const KinematicModel& arm);

/// The keypoints of `action` from the tcp pose `T_world_tcp_now`, in the
/// world as it is now (nullopt and `why` when the action cannot be planned).
/// When `rejected` is not null it receives every rejected candidate (the
/// same list as the returned plan's `rejected`), also when no plan is found.
std::optional<SkillPlan> plan_skill(const pddl::PlanStep& action, const SkillContext& context,
                                    const WorldQuery& world, const RobotQuery& robot,
                                    const Eigen::Isometry3d& T_world_tcp_now, std::string& why,
                                    const SkillPlanOptions& options = {},
                                    std::vector<RejectedCandidate>* rejected = nullptr);

/// The target frame of an object or cell (see the file comment); nullopt for an unknown name.
std::optional<Eigen::Isometry3d> target_frame(const WorldQuery& world, const std::string& name,
                                              const Eigen::Vector3d& p_world_base,
                                              const SkillTuning& tuning = {});

}  // namespace foon::skills
