// foon::BulletSkillExecutor: micro actions carried out by the simulated robot
// in a BulletWorld, and the perception of their results.
//
// execute_in_context(a, {a_prev, a_next}):
// 1. perceive; check a's precondition on the perceived state (a refused
//    precondition is a failure naming the atom);
// 2. plan_skill(): the keypoints of the skill from the perceived poses
//    (foon/sim/skill_plan.hpp);
// 3. the action context (a_prev, a, a_next) from the ActionContextLibrary
//    (exact, else generalized); with none (or one whose segments do not fit
//    the skill), the Demonstrator demonstrates it and a context is learned
//    from the demonstration (learn_action_context) and added to the library;
// 4. each segment's CartesianDmp, started at the commanded tcp pose and
//    aimed at the segment's keypoint (both in the action's target frame),
//    is integrated every 1 ms; the pose, in the world through the target
//    frame, goes through IK (warm started) to joint position and velocity
//    targets, and the world steps once (1 kHz). Gripper commands and holds
//    follow the segments; a stir's rhythmic DMP runs after its segment;
// 5. effects that physics cannot model are decided from geometry during the
//    motion: a pour or sprinkle moves the ingredient only when the source's
//    opening is above the receiver's opening (within its rim + 1 cm, at most
//    20 cm above it) with the source tilted past
//    60 degrees for 0.5 s; a cut needs the knife's blade to pass through the
//    food lying on the board (the knife and that food do not collide during
//    the cut: the blade goes through it); a stir needs the spoon's end to
//    travel 4 cm inside the container. Those states (ingredients in
//    containers, is-sliced, is-mixed, ...) are kept in a ledger;
// 6. perceive again: every atom the action adds must hold, and no object may
//    have left the table.
// A failure is a SkillResult with the reason: "IK unreachable", "blocked" (the tcp held off its
// path with IK converging; names what the robot touches), "grasp missed", "object knocked off the
// workspace", "effect not achieved" (with details).
//
// perceive(): BulletPerceiver's atoms + the ledger + the MicroWorld's static
// and helper facts (what the micro problem builder needs).
//
// Frames: world; units: metres, radians, seconds. The executor, world, robot,
// library and demonstrator are used from one thread; the world, robot,
// library and demonstrator must outlive the executor.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "foon/demonstrator.hpp"
#include "foon/motion/action_context.hpp"
#include "foon/motion/inverse_kinematics.hpp"
#include "foon/pddl/model.hpp"
#include "foon/perceiver.hpp"
#include "foon/planning/micro_world.hpp"
#include "foon/sim/bullet_perceiver.hpp"
#include "foon/sim/bullet_robot.hpp"
#include "foon/sim/bullet_world.hpp"
#include "foon/sim/skill_plan.hpp"
#include "foon/skill_executor.hpp"

namespace foon {

struct BulletSkillExecutorOptions {
  /// Add the contexts learned from demonstrations to the library (else they
  /// are used once and forgotten).
  bool learn = true;
  std::size_t basis_count = 30;
  double settle_s = 0.15;           ///< after each segment's DMP duration
  double reach_tolerance_m = 0.01;  ///< commanded vs measured tcp at a segment's end
  /// The skills' options; skills.tuning: every number that tunes them
  /// (BulletTrialOptions::tuning is copied here by run_bullet_trial).
  sim::SkillPlanOptions skills;
  sim::PerceptionTolerances perception;
  /// Called every `log_every_steps` world steps (trajectory logs, replays).
  std::function<void(double time_s, const Eigen::Isometry3d& T_world_tcp, const Eigen::VectorXd& q,
                     double gripper_opening_m)>
      on_sample;
  int log_every_steps = 20;
  /// DMP obstacle avoidance (CartesianDmp::set_obstacles) on the segments that
  /// carry the hand between places ("rise", "transport", "reach", "clear"):
  /// the top centres of the objects the action is not about, as point
  /// obstacles, influence radius obstacle_influence_m. Off by default: the
  /// paths are already checked against the scene before they are played.
  bool avoid_obstacles = false;
  double obstacle_influence_m = 0.12;
  /// When set, one line per segment (goal, how far off the tcp ended) goes here.
  std::ostream* trace = nullptr;
};

struct BulletExecutionCounts {
  std::size_t actions = 0;
  std::size_t demonstrations = 0;
  std::size_t exact_matches = 0;
  std::size_t generalized_matches = 0;
  std::size_t ik_failures = 0;  ///< 1 ms steps whose IK did not converge
  /// Knocked objects: per action, each object it was not about (not its
  /// target, source, receiver, what it cuts through, the held object, nor what
  /// lay inside the target or receiver) that it moved by more than 2 cm.
  std::size_t knocked = 0;
  /// Actions played under the "unchecked" strategy: no candidate passed the
  /// collision checks, and the motion was played without them.
  std::size_t unchecked_plays = 0;
  /// Segments played along a path planned in joint space (SkillKeypoint::joint_path_rad).
  std::size_t joint_space_segments = 0;
};

class BulletSkillExecutor : public SkillExecutor, public Perceiver {
 public:
  /// `initial` holds the symbolic atoms perception cannot see (ingredients
  /// in containers, states such as is-sliced) in the micro vocabulary, e.g.
  /// foon::sim::symbolic_scene(scene).initial_state (the atoms of other
  /// kinds are ignored).
  BulletSkillExecutor(sim::BulletWorld& world, sim::BulletRobot& robot, pddl::Domain micro_domain,
                      MicroWorld micro_world, const PredicateSet& initial,
                      ActionContextLibrary& library, Demonstrator& demonstrator,
                      BulletSkillExecutorOptions options = {});
  ~BulletSkillExecutor() override;

  SkillResult execute(const pddl::PlanStep& action) override;
  SkillResult execute_in_context(const pddl::PlanStep& action,
                                 const SkillContext& context) override;
  PredicateSet perceive() override;

  /// The commanded tcp pose (the start of the next motion).
  const Eigen::Isometry3d& T_world_command() const { return T_world_command_; }
  const BulletExecutionCounts& counts() const { return counts_; }
  /// The non-perceivable atoms now.
  const PredicateSet& ledger() const { return ledger_; }
  /// The ingredients in `container` are gone (it fell over: they spilled);
  /// returns their names. Fault injection (foon/sim/bullet_faults.hpp) calls it.
  std::vector<std::string> spill(const std::string& container);
  /// Simulated seconds this executor has stepped the world.
  double simulated_s() const { return simulated_s_; }

 private:
  struct Monitor;
  /// One action, in steps: the expected effects (apply_ground_action on what
  /// is perceived), the skill's plan, its action context, the motion played
  /// and watched, the effect checks, the ledger, the perception of the result.
  SkillResult run(const pddl::PlanStep& action, const SkillContext& context);
  void trace_start(const pddl::PlanStep& action) const;
  /// A pour planned unchecked with something movable in the way of every
  /// checked path: the failure asking to move it first (once per object).
  std::optional<SkillResult> ask_to_clear_first(const sim::SkillPlan& plan);
  /// A plan no path of which the arm can follow (SkillPlan::arm_can_follow
  /// false): instead of playing it, the failure (IkUnreachable) asking to
  /// move the receiver, or to set the held item down on another cell, to a
  /// free cell where the skill is within reach (skills::find_workable_cell;
  /// once per object and trial); else asking to set the held item down on a
  /// free cell the arm reaches, to grasp it again (a regrasp, once per item
  /// and trial); nullopt when neither applies.
  std::optional<SkillResult> ask_to_work_elsewhere(const pddl::PlanStep& action,
                                                   const SkillContext& context,
                                                   const sim::SkillPlan& plan);
  /// What stands on each table cell now (cell -> items, every cell listed)
  /// and the cell of each item on one.
  struct Occupancy {
    std::map<std::string, std::vector<std::string>> on_cell;
    std::map<std::string, std::string> cell_of;
  };
  Occupancy occupancy();
  /// The free cells of the item's size, but `except`.
  std::vector<std::string> free_cells_for(const MicroItem& item, const Occupancy& occupied,
                                          const std::string& except) const;
  /// The tracking IK takes the posture the plan was checked with.
  void track_with_posture_of(const sim::SkillPlan& plan);
  /// The library's context for the action, else one learned from a
  /// demonstration (into `learned`, or the library when options_.learn);
  /// nullptr and `failed` when there is none that fits the plan.
  const ActionContext* action_context_for(const pddl::PlanStep& action, const SkillContext& context,
                                          const sim::SkillPlan& plan, ActionContext& learned,
                                          SkillResult& failed, std::string& why);
  /// play() with the held object passing through plan.pass_through, and the
  /// objects it knocked counted.
  bool play_watched(const ActionContext& ac, const sim::SkillPlan& plan,
                    const std::set<std::string>& about, Monitor& monitor, std::string& why);
  void count_knocked(const sim::SkillPlan& plan, const std::set<std::string>& about,
                     const std::vector<std::pair<std::string, Eigen::Vector3d>>& positions_before);
  /// The failure when the monitor saw no pour, stir or cut the skill needs.
  std::optional<SkillResult> effect_missed(const sim::SkillPlan& plan,
                                           const Monitor& monitor) const;
  /// The ledger's atoms follow the action's expected effects.
  void update_ledger(const PredicateSet& before, const PredicateSet& after_expected);
  /// The failure when something fell to the floor or an expected atom is not perceived.
  std::optional<SkillResult> perceived_wrong(const pddl::PlanStep& action,
                                             const PredicateSet& before,
                                             const PredicateSet& after_expected);
  /// Plays the plan's segments; `about`: objects_about(plan), left out of the obstacles.
  bool play(const ActionContext& ac, const sim::SkillPlan& plan, const std::set<std::string>& about,
            Monitor& monitor, std::string& why);
  /// The objects a skill is about (objects_about: see BulletExecutionCounts::knocked).
  std::set<std::string> objects_about(const sim::SkillPlan& plan) const;
  /// `failed` with SkillResult::blocked_by / clear_to set from the first of
  /// `in_the_way` that stands alone on a cell, with the free cell of its size
  /// farthest from the line between the base and the plan's receiver (a
  /// skill without one: no suggestion).
  SkillResult clear_the_way(SkillResult failed, const sim::SkillPlan& plan,
                            const std::vector<std::string>& in_the_way);
  /// The periodic part of a stir (after its segment), in the target frame.
  void play_rhythm(const RhythmicSegment& learned, const sim::SkillPlan& plan,
                   const Eigen::Isometry3d& T_world_target, const Eigen::Isometry3d& T_target_world,
                   Monitor& monitor);
  /// Traces the segment's end: how far off the tcp is, how long it took
  /// (simulated seconds), what tipped during it.
  void trace_segment(const sim::SkillKeypoint& k, double error_m, double played_s,
                     const std::vector<std::pair<std::string, Eigen::Vector3d>>& axes_before) const;
  void step_world(Monitor& monitor, const sim::SkillPlan& plan, sim::SegmentCheck check);
  /// Holds the command for `seconds`; a hold after a gripper command
  /// (`gripper`) ends once the fingers have stopped (SkillTuning::gripper_*).
  void hold(double seconds, bool gripper, Monitor& monitor, const sim::SkillPlan& plan,
            sim::SegmentCheck check);
  /// Has the arm settled on `T_world_goal`: the command and the measured tcp
  /// within settle_tolerance_m of it (orientation counted at
  /// track_lag_m_per_rad), the tcp slower than settle_speed_m_s since
  /// `p_world_tcp_before` one step ago?
  bool settled_on(const Eigen::Isometry3d& T_world_goal,
                  const Eigen::Vector3d& p_world_tcp_before) const;
  /// Plays a keypoint's joint-space path (SkillKeypoint::joint_path_rad)
  /// from the commanded configuration, timed within the joint limits times
  /// SkillTuning::joint_path_speed_fraction, at rest where
  /// SkillKeypoint::joint_path_rest says, taking at least `min_duration_s`,
  /// then settles.
  void play_joint_path(const sim::SkillKeypoint& k, double min_duration_s,
                       const sim::SkillPlan& plan, Monitor& monitor);
  /// Commands the arm towards T_world_tcp for one step; updates lag_m_.
  bool track(const Eigen::Isometry3d& T_world_tcp, double dt_s);
  /// The phase step for the next 1 ms: dt slowed while the command lags (phase stopping).
  double phase_dt(double dt_s) const;

  sim::BulletWorld& world_;
  sim::BulletRobot& robot_;
  pddl::Domain domain_;
  MicroWorld micro_world_;
  std::vector<pddl::TypedName> objects_;
  std::set<std::string> ingredients_;  // sanitized names, for the ledger
  ActionContextLibrary& library_;
  Demonstrator& demonstrator_;
  BulletSkillExecutorOptions options_;
  sim::BulletPerceiver perceiver_;
  sim::BulletContextGeometry geometry_;
  IkSolver ik_;
  PredicateSet ledger_;
  Eigen::VectorXd q_command_, q_previous_;
  Eigen::Isometry3d T_world_command_ = Eigen::Isometry3d::Identity();
  double lag_m_ = 0.0;  // commanded configuration's tcp to the trajectory's pose (m, + 0.1 m/rad)
  BulletExecutionCounts counts_;
  double simulated_s_ = 0.0;
  std::int64_t steps_ = 0;
  std::string action_text_;
  /// The failure kind and detail of the last play() that failed.
  SkillResult play_failure_;
  /// The strategy and the rejected candidates of the plan of the action running.
  std::string planned_strategy_;
  std::vector<RejectedCandidate> planned_rejected_;
  std::set<std::string> asked_to_move_;  // objects a skill asked to move before it ran
};

}  // namespace foon
