// BulletSkillExecutor: action context -> DMPs at 1 kHz -> IK -> Bullet.
#include "foon/sim/bullet_skill_executor.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <ostream>
#include <set>

#include "foon/error.hpp"
#include "foon/motion/forward_kinematics.hpp"
#include "foon/motion/joint_trajectory.hpp"
#include "foon/pddl/plan_validator.hpp"
#include "foon/planning/ground_action.hpp"
#include "foon/sim/bullet_world_query.hpp"
#include "foon/skills/workable_cell.hpp"
#include "sim/shape_extent.hpp"

namespace foon {
namespace {

/// Whether `name` stands alone on a cell (not stacked, nothing on it), by the
/// maps of BulletSkillExecutor::occupancy().
bool alone_on_a_cell(const std::map<std::string, std::vector<std::string>>& on_cell,
                     const std::map<std::string, std::string>& cell_of, const std::string& name) {
  const auto cell = cell_of.find(name);
  return cell != cell_of.end() && on_cell.at(cell->second).size() == 1;
}

constexpr double kPi = 3.14159265358979323846;
// The thresholds of the effect checks and of the tracking are skill tuning
// (foon/skills/tuning.hpp: pour_*, stir_needed_m, target_follow_max_m,
// knocked_min_move_m, ik_*, track_lag_*, max_phase_stretch).

/// Is the atom one perception cannot see (a state of matter or mixing, an ingredient's place)?
bool ledger_atom(const pddl::Atom& atom, const std::set<std::string>& ingredients) {
  static const std::set<std::string> kStates = {"is-mixed", "is-sliced", "is-diced", "is-chopped"};
  if (kStates.count(atom.predicate)) return true;
  if ((atom.predicate == "in" || atom.predicate == "under") && atom.args.size() == 2)
    for (const std::string& arg : atom.args)
      if (ingredients.count(arg)) return true;
  return false;
}

/// Is a world point inside a container's inner volume?
bool inside(const sim::BulletWorld& world, const std::string& container,
            const Eigen::Vector3d& p_world, double tolerance_m) {
  const sim::WorldObject* c = world.object(container);
  if (!c || !c->spec.is_container()) return false;
  return sim::inner_volume(c->spec).contains(world.T_world_object(container).inverse() * p_world,
                                             tolerance_m);
}

/// Is a world point inside an object's outer shape?
bool inside_shape(const sim::BulletWorld& world, const std::string& name,
                  const Eigen::Vector3d& p_world) {
  const sim::WorldObject* o = world.object(name);
  if (!o) return false;
  const Eigen::Vector3d p = world.T_world_object(name).inverse() * p_world;
  const sim::Shape& s = o->spec.shape;
  if (s.kind == sim::Shape::Kind::Box) return (p.cwiseAbs() - 0.5 * s.box_size_m).maxCoeff() <= 0.0;
  if (s.axis == sim::Shape::Axis::Z)
    return std::abs(p.z()) <= 0.5 * s.length_m && p.head<2>().norm() <= s.radius_m;
  return std::abs(p.x()) <= 0.5 * s.length_m && p.tail<2>().norm() <= s.radius_m;
}

}  // namespace

struct BulletSkillExecutor::Monitor {
  double pour_s = 0.0;
  double pour_max_tilt_rad = 0.0;
  double pour_beside_m = 1e9,
         pour_above_m = 0.0;  // the opening, nearest while tilted past the threshold
  double stir_m = 0.0;
  std::optional<Eigen::Vector3d> last_tip;
  int cuts = 0;
  bool in_cut = false;
};

BulletSkillExecutor::BulletSkillExecutor(sim::BulletWorld& world, sim::BulletRobot& robot,
                                         pddl::Domain micro_domain, MicroWorld micro_world,
                                         const PredicateSet& initial, ActionContextLibrary& library,
                                         Demonstrator& demonstrator,
                                         BulletSkillExecutorOptions options)
    : world_(world),
      robot_(robot),
      domain_(std::move(micro_domain)),
      micro_world_(std::move(micro_world)),
      objects_(micro_world_.pddl_objects()),
      ingredients_([this] {
        const std::vector<std::string> names = micro_world_.ingredients();
        return std::set<std::string>(names.begin(), names.end());
      }()),
      library_(library),
      demonstrator_(demonstrator),
      options_(std::move(options)),
      perceiver_(world, options_.perception),
      geometry_(world),
      ik_(robot.arm(), [this, &robot] {
        IkOptions o;
        o.posture = sim::skill_posture(robot);
        o.max_iterations = 20;
        // Small steps per iteration: from the (possibly lagging) command the
        // solution moves continuously and cannot jump to another configuration.
        o.max_step = options_.skills.tuning.ik_step_per_iteration_rad;
        o.position_tolerance_m = 1e-4;
        o.orientation_tolerance_rad = 1e-3;
        return o;
      }()) {
  for (const pddl::Atom& atom : initial)
    if (ledger_atom(atom, ingredients_)) ledger_.insert(atom);
  q_command_ = robot_.arm_positions();
  robot_.arm().clamp_to_limits(q_command_);  // the simulated joints may stand a hair past a limit
  q_previous_ = q_command_;
  T_world_command_ = robot_.T_world_base() * tip_pose(robot_.arm(), q_command_);
}

BulletSkillExecutor::~BulletSkillExecutor() = default;

PredicateSet BulletSkillExecutor::perceive() {
  PredicateSet state = perceiver_.perceive();
  for (const pddl::Atom& atom : ledger_) state.insert(atom);
  return micro_world_.completed(state);
}

SkillResult BulletSkillExecutor::execute(const pddl::PlanStep& action) {
  return execute_in_context(action, {});
}

SkillResult BulletSkillExecutor::execute_in_context(const pddl::PlanStep& action,
                                                    const SkillContext& context) {
  planned_strategy_.clear();
  planned_rejected_.clear();
  SkillResult result = run(action, context);
  result.strategy = planned_strategy_;
  result.rejected = planned_rejected_;
  return result;
}

bool BulletSkillExecutor::track(const Eigen::Isometry3d& T_world_tcp, double dt_s) {
  const Eigen::VectorXd q_before = q_command_;
  const IkResult r = ik_.solve(robot_.T_world_base().inverse() * T_world_tcp, q_command_);
  // The command moves at most the robot's max_joint_speed_rad_s times the step
  // per joint (the arm lags
  // near singularities and catches up); a solution in another configuration
  // (a jump of more than ik_max_joint_jump_rad) is not followed and counts as a failure.
  const double step = (q_command_ - q_before).cwiseAbs().maxCoeff();
  const bool jumped = step > options_.skills.tuning.ik_max_joint_jump_rad;
  const double max_step_rad = robot_.description().max_joint_speed_rad_s * dt_s;
  if (jumped)
    q_command_ = q_before;
  else if (step > max_step_rad)
    q_command_ = q_before + (q_command_ - q_before) * (max_step_rad / step);
  if (!r.converged || jumped) ++counts_.ik_failures;
  robot_.set_joint_targets(q_command_, (q_command_ - q_previous_) / dt_s);
  q_previous_ = q_command_;
  T_world_command_ = T_world_tcp;
  const Eigen::Isometry3d T_world_commanded =
      robot_.T_world_base() * tip_pose(robot_.arm(), q_command_);
  const double angle =
      Eigen::AngleAxisd(T_world_commanded.linear().transpose() * T_world_tcp.linear()).angle();
  lag_m_ = (T_world_commanded.translation() - T_world_tcp.translation()).norm() +
           options_.skills.tuning.track_lag_m_per_rad * angle;
  return r.converged && !jumped;
}

void BulletSkillExecutor::play_joint_path(const sim::SkillKeypoint& k, double min_duration_s,
                                          const sim::SkillPlan& plan, Monitor& monitor) {
  const double dt = sim::BulletWorld::kTimeStep_s;
  const double fraction = options_.skills.tuning.joint_path_speed_fraction;
  const KinematicModel& arm = robot_.arm();
  // The path starts where the plan expected the arm; from the commanded
  // configuration the arm first joins it (a few hundredths of a radian).
  std::vector<Eigen::VectorXd> path = k.joint_path_rad;
  std::vector<bool> rest = k.joint_path_rest;
  if ((path.front() - q_command_).cwiseAbs().maxCoeff() > 1e-9) {
    path.insert(path.begin(), q_command_);
    if (!rest.empty()) rest.insert(rest.begin(), true);
  }
  const JointTrajectory trajectory(
      std::move(path),
      fraction * arm.velocity_max().cwiseMin(robot_.description().max_joint_speed_rad_s),
      Eigen::VectorXd::Constant(static_cast<Eigen::Index>(arm.dof()),
                                fraction * robot_.description().max_joint_acceleration_rad_s2),
      min_duration_s, std::move(rest));
  const int n = static_cast<int>(std::ceil((trajectory.duration_s() + options_.settle_s) / dt));
  if (options_.trace)
    *options_.trace << "  " << action_text_ << " [" << k.label << "] joint-space path, "
                    << k.joint_path_rad.size() << " waypoints, " << trajectory.duration_s()
                    << " s\n";
  const Eigen::Isometry3d T_world_end =
      robot_.T_world_base() * tip_pose(arm, trajectory.waypoints_rad().back());
  const bool settles_early = options_.skills.tuning.settle_tolerance_m > 0;
  for (int s = 1; s <= n; ++s) {
    const JointSample sample = trajectory.at(s * dt);
    q_command_ = sample.q_rad;
    robot_.set_joint_targets(q_command_, sample.qd_rad_s);
    q_previous_ = q_command_;
    const bool settling = settles_early && s * dt >= trajectory.duration_s();
    const Eigen::Vector3d p_before =
        settling ? Eigen::Vector3d(robot_.T_world_tcp().translation()) : Eigen::Vector3d::Zero();
    step_world(monitor, plan, k.check);
    if (settling) {
      T_world_command_ = T_world_end;
      if (settled_on(T_world_end, p_before)) break;  // the settling ends early
    }
  }
  T_world_command_ = robot_.T_world_base() * tip_pose(arm, q_command_);
  lag_m_ = 0.0;
}

double BulletSkillExecutor::phase_dt(double dt_s) const {
  // Phase stopping (Ijspeert et al. 2013): while the arm's command lags the
  // trajectory (joint speed limits, a slow IK convergence), time runs slower
  // for the DMP, so the arm follows the path instead of cutting across it.
  const double r = lag_m_ / options_.skills.tuning.track_lag_scale_m;
  return dt_s / (1.0 + r * r);
}

void BulletSkillExecutor::step_world(Monitor& monitor, const sim::SkillPlan& plan,
                                     sim::SegmentCheck check) {
  world_.step();
  simulated_s_ += sim::BulletWorld::kTimeStep_s;
  ++steps_;
  if (options_.on_sample && steps_ % std::max(1, options_.log_every_steps) == 0)
    options_.on_sample(world_.time_s(), robot_.T_world_tcp(), robot_.arm_positions(),
                       robot_.gripper_opening_m());
  const double dt = sim::BulletWorld::kTimeStep_s;
  switch (check) {
    case sim::SegmentCheck::None:
      break;
    case sim::SegmentCheck::Pour: {
      const sim::WorldObject* s = world_.object(plan.source);
      const sim::WorldObject* t = world_.object(plan.receiver);
      if (!s || !t || !t->spec.is_container()) break;
      const Eigen::Isometry3d T_s = world_.T_world_object(plan.source);
      const Eigen::Isometry3d T_t = world_.T_world_object(plan.receiver);
      const double tilt = std::acos(std::clamp(T_s.linear().col(2).z(), -1.0, 1.0));
      const Eigen::Vector3d opening =
          T_s * Eigen::Vector3d(0, 0, 0.5 * s->spec.shape.extents_m().z());
      const Eigen::Vector3d t_open =
          T_t * Eigen::Vector3d(0, 0, 0.5 * t->spec.shape.extents_m().z());
      const double radius = 0.5 * t->spec.container->opening_m.x();
      const double horizontal = (opening - t_open).head<2>().norm();
      const double above = opening.z() - t_open.z();
      const skills::SkillTuning& tuning = options_.skills.tuning;
      if (tilt > tuning.pour_min_tilt_rad &&
          horizontal < radius + tuning.pour_over_opening_margin_m &&
          above > -tuning.pour_below_opening_m && above < tuning.pour_max_height_m)
        monitor.pour_s += dt;
      monitor.pour_max_tilt_rad = std::max(monitor.pour_max_tilt_rad, tilt);
      if (tilt > tuning.pour_min_tilt_rad && horizontal < monitor.pour_beside_m) {
        monitor.pour_beside_m = horizontal;
        monitor.pour_above_m = above;
      }
      break;
    }
    case sim::SegmentCheck::Stir: {
      const sim::WorldObject* s = world_.object(plan.source);
      if (!s) break;
      const Eigen::Isometry3d T_s = world_.T_world_object(plan.source);
      const double half = 0.5 * s->spec.shape.extents_m().x();
      const double inset = options_.skills.tuning.stir_tip_inset_m;
      for (const double end : {half - inset, -(half - inset)}) {
        const Eigen::Vector3d tip = T_s * Eigen::Vector3d(end, 0, 0);
        if (!inside(world_, plan.receiver, tip,
                    options_.skills.tuning.container_inside_tolerance_m))
          continue;
        if (monitor.last_tip) monitor.stir_m += (tip - *monitor.last_tip).norm();
        monitor.last_tip = tip;
        return;
      }
      monitor.last_tip.reset();
      break;
    }
    case sim::SegmentCheck::Cut: {
      const std::string knife = world_.held_object().value_or("");
      const sim::WorldObject* k = world_.object(knife);
      if (!k) break;
      const Eigen::Isometry3d T_k = world_.T_world_object(knife);
      const Eigen::Vector3d e = k->spec.shape.extents_m();
      const Eigen::Vector3d food_c = world_.T_world_object(plan.receiver).translation();
      bool through = false;
      for (int i = 0; i <= 10 && !through; ++i) {
        const double x = -0.5 * e.x() + e.x() * i / 10.0;
        const Eigen::Vector3d p = T_k * Eigen::Vector3d(x, 0, -0.5 * e.z());
        through = inside_shape(world_, plan.receiver, p) && p.z() < food_c.z();
      }
      if (through && !monitor.in_cut) ++monitor.cuts;
      monitor.in_cut = through;
      break;
    }
  }
}

void BulletSkillExecutor::hold(double seconds, bool gripper, Monitor& monitor,
                               const sim::SkillPlan& plan, sim::SegmentCheck check) {
  const double dt = sim::BulletWorld::kTimeStep_s;
  const skills::SkillTuning& tuning = options_.skills.tuning;
  const int n = static_cast<int>(std::lround(seconds / dt));
  const int at_least = static_cast<int>(std::lround(tuning.gripper_hold_min_s / dt));
  const int still_needed = std::max(1, static_cast<int>(std::lround(tuning.gripper_still_s / dt)));
  int still = 0;
  const bool ends_early = gripper && tuning.gripper_still_speed_m_s > 0;
  for (int i = 0; i < n; ++i) {
    track(T_world_command_, dt);
    step_world(monitor, plan, check);
    if (!ends_early) continue;
    still = robot_.finger_speed_m_s() < tuning.gripper_still_speed_m_s ? still + 1 : 0;
    if (i + 1 >= at_least && still >= still_needed) break;
  }
}

bool BulletSkillExecutor::settled_on(const Eigen::Isometry3d& T_world_goal,
                                     const Eigen::Vector3d& p_world_tcp_before) const {
  const skills::SkillTuning& tuning = options_.skills.tuning;
  const auto off = [&](const Eigen::Isometry3d& T) {
    const double angle = Eigen::AngleAxisd(T.linear().transpose() * T_world_goal.linear()).angle();
    return (T.translation() - T_world_goal.translation()).norm() +
           tuning.track_lag_m_per_rad * angle;
  };
  const Eigen::Isometry3d T_world_tcp = robot_.T_world_tcp();
  const double speed_m_s =
      (T_world_tcp.translation() - p_world_tcp_before).norm() / sim::BulletWorld::kTimeStep_s;
  return off(T_world_command_) < tuning.settle_tolerance_m &&
         off(T_world_tcp) < tuning.settle_tolerance_m && speed_m_s < tuning.settle_speed_m_s;
}

void BulletSkillExecutor::play_rhythm(const RhythmicSegment& learned, const sim::SkillPlan& plan,
                                      const Eigen::Isometry3d& T_world_target,
                                      const Eigen::Isometry3d& T_target_world, Monitor& monitor) {
  const double dt = sim::BulletWorld::kTimeStep_s;
  RhythmicDmp rhythm(learned.dmp);
  const Eigen::MatrixXd& samples_world = plan.rhythm->tcp_positions_world;
  Eigen::Vector3d anchor_world = samples_world.colwise().mean().transpose();
  const Eigen::Vector3d anchor = T_target_world * anchor_world;
  const Eigen::Vector3d begin = T_target_world * T_world_command_.translation();
  rhythm.reset(begin, anchor, 1.0, plan.rhythm->period_s);
  const int m = static_cast<int>(
      std::ceil(options_.skills.tuning.max_phase_stretch * plan.rhythm->duration_s / dt));
  Eigen::Isometry3d T = T_target_world * T_world_command_;
  lag_m_ = 0.0;
  double phase_s = 0.0;
  for (int s = 0; s < m && phase_s < plan.rhythm->duration_s; ++s) {
    const double dt_phase = phase_dt(dt);
    phase_s += dt_phase;
    rhythm.step(dt_phase);
    T.translation() = rhythm.position();
    track(T_world_target * T, dt);
    step_world(monitor, plan, sim::SegmentCheck::Stir);
  }
}

void BulletSkillExecutor::trace_segment(
    const sim::SkillKeypoint& k, double error_m, double played_s,
    const std::vector<std::pair<std::string, Eigen::Vector3d>>& axes_before) const {
  if (!options_.trace) return;
  *options_.trace << "  " << action_text_ << " [" << k.label << "] goal "
                  << k.T_world_tcp.translation().transpose() << " in " << played_s
                  << " s simulated (then holds " << k.hold_s << " s), tcp off by " << error_m
                  << " m, " << counts_.ik_failures << " IK failures so far, gripper "
                  << robot_.gripper_opening_m() << " m\n";
  // An object that tipped (more than 5 deg) in this segment, other than the held one.
  for (const auto& [name, axis] : axes_before) {
    if (world_.held_object() == name) continue;
    const double turned_rad =
        std::acos(std::clamp(axis.dot(world_.T_world_object(name).linear().col(2)), -1.0, 1.0));
    if (turned_rad > 5.0 * kPi / 180.0)
      *options_.trace << "    " << name << " tipped by " << turned_rad * 180.0 / kPi << " deg\n";
  }
}

bool BulletSkillExecutor::play(const ActionContext& ac, const sim::SkillPlan& plan,
                               const std::set<std::string>& about, Monitor& monitor,
                               std::string& why) {
  const double dt = sim::BulletWorld::kTimeStep_s;
  const bool settles_early = options_.skills.tuning.settle_tolerance_m > 0;
  Eigen::Isometry3d T_world_target = plan.T_world_target;
  Eigen::Isometry3d T_target_world = T_world_target.inverse();
  const Eigen::Isometry3d T_plan_world = T_target_world;  // the frame the keypoints were planned in
  const bool follows_target =
      (plan.skill == sim::Skill::PickFromCell || plan.skill == sim::Skill::PickFromObject ||
       plan.skill == sim::Skill::PickFromBoard) &&
      world_.object(plan.target) != nullptr;
  bool target_grasped = false;
  std::vector<Eigen::Vector3d> obstacles_target;  // top centres, in the target frame
  if (options_.avoid_obstacles) {
    for (const sim::WorldObject& o : world_.objects()) {
      if (about.count(o.spec.name)) continue;
      const Eigen::AlignedBox3d box = sim::world_aabb(*o.body);
      const Eigen::Vector3d top(box.center().x(), box.center().y(), box.max().z());
      obstacles_target.push_back(T_target_world * top);
    }
  }
  for (std::size_t i = 0; i < plan.keypoints.size(); ++i) {
    const sim::SkillKeypoint& k = plan.keypoints[i];
    if (k.passed_by) continue;  // a later keypoint's joint-space path goes past it
    if (follows_target && !target_grasped) {
      const Eigen::Vector3d shift =
          world_.T_world_object(plan.target).translation() - plan.T_world_target.translation();
      if (shift.norm() <= options_.skills.tuning.target_follow_max_m) {
        T_world_target.translation() = plan.T_world_target.translation() + shift;
        T_target_world = T_world_target.inverse();
      }
    }
    const Eigen::Isometry3d T_world_goal = T_world_target * T_plan_world * k.T_world_tcp;
    const std::size_t ik_failures_before = counts_.ik_failures;
    const double segment_start_s = simulated_s_;
    std::vector<std::pair<std::string, Eigen::Vector3d>> axes_before;
    if (options_.trace)
      for (const sim::WorldObject& o : world_.objects())
        axes_before.emplace_back(o.spec.name, world_.T_world_object(o.spec.name).linear().col(2));
    if (!k.joint_path_rad.empty()) {
      // A path planned round what blocks the straight one runs no faster
      // than the segments it stands for would have been played.
      double planned_s = 0.0;
      if (k.planned_round) {
        planned_s = k.duration_s;
        for (std::size_t p = i; p-- > 0 && plan.keypoints[p].passed_by;)
          planned_s += plan.keypoints[p].duration_s;
      }
      play_joint_path(k, planned_s, plan, monitor);
    } else {
      CartesianDmp dmp(ac.segments[i].dmp);
      if (!obstacles_target.empty() &&
          (k.label == "rise" || k.label == "transport" || k.label == "reach" || k.label == "clear"))
        dmp.set_obstacles(obstacles_target, 1000.0, 20.0 / kPi, options_.obstacle_influence_m);
      const Eigen::Isometry3d start = T_target_world * T_world_command_;
      const Eigen::Isometry3d goal = T_plan_world * k.T_world_tcp;
      Eigen::Quaterniond q_goal(goal.linear());
      const Eigen::Quaterniond q_start(start.linear());
      if (q_start.dot(q_goal) < 0) q_goal.coeffs() = -q_goal.coeffs();
      dmp.reset(start.translation(), q_start, goal.translation(), q_goal, k.duration_s);
      const double phase_end_s = k.duration_s + options_.settle_s;
      const int n =
          static_cast<int>(std::ceil(options_.skills.tuning.max_phase_stretch * phase_end_s / dt));
      Eigen::Isometry3d T_target_tcp = Eigen::Isometry3d::Identity();
      lag_m_ = 0.0;
      double phase_s = 0.0;
      for (int s = 0; s < n && phase_s < phase_end_s; ++s) {
        const double dt_phase = phase_dt(dt);
        phase_s += dt_phase;
        dmp.step(dt_phase);
        T_target_tcp.linear() = dmp.orientation().normalized().toRotationMatrix();
        T_target_tcp.translation() = dmp.position_m();
        track(T_world_target * T_target_tcp, dt);
        const bool settling = settles_early && phase_s >= k.duration_s;
        const Eigen::Vector3d p_before = settling
                                             ? Eigen::Vector3d(robot_.T_world_tcp().translation())
                                             : Eigen::Vector3d::Zero();
        step_world(monitor, plan, k.check);
        // The settling after the DMP's duration ends once the arm is there.
        if (settling && settled_on(T_world_target * goal, p_before)) break;
      }
    }
    // A planned joint path ends where it was planned to (the segment after it
    // follows a target that has moved).
    const Eigen::Vector3d p_goal =
        k.joint_path_rad.empty() ? T_world_goal.translation() : k.T_world_tcp.translation();
    const double error = (robot_.T_world_tcp().translation() - p_goal).norm();
    trace_segment(k, error, simulated_s_ - segment_start_s, axes_before);
    if (error > options_.reach_tolerance_m) {
      const bool ik_failed = counts_.ik_failures > ik_failures_before;
      why = (ik_failed ? "IK unreachable: the tcp is " : "blocked: the tcp is ") +
            std::to_string(error) + " m off the '" + k.label + "' pose";
      const std::vector<std::string> touching = robot_.contacts();
      play_failure_ =
          SkillResult(ik_failed ? SkillFailure::IkUnreachable : SkillFailure::Blocked, "");
      if (!touching.empty()) {
        play_failure_.blocking_object = sim::contact_object(touching.front());
        play_failure_.blocking_link = skills::contact_link(touching.front());
      }
      for (std::size_t c = 0; c < touching.size(); ++c) why += (c == 0 ? "; " : ", ") + touching[c];
      return false;
    }
    switch (k.gripper_after) {
      case GripperCommand::None:
        break;
      case GripperCommand::Open:
        if (k.opening_m > 0)
          robot_.open_gripper(k.opening_m);
        else
          robot_.open_gripper();
        break;
      case GripperCommand::Close:
        robot_.close_gripper();
        target_grasped = true;
        break;
    }
    hold(k.hold_s, k.gripper_after != GripperCommand::None, monitor, plan, k.check);
    if (k.gripper_after == GripperCommand::Close) {
      const sim::GraspResult grasp = robot_.grasp();
      if (!grasp.grasped() || grasp.object_name != plan.target) {
        why = "grasp missed: " +
              (grasp.grasped() ? "grasped " + grasp.object_name + " instead" : grasp.message);
        play_failure_ = SkillResult(SkillFailure::GraspMissed, "");
        robot_.open_gripper();
        return false;
      }
    }
    if (ac.rhythm && ac.rhythm->after_segment == i && plan.rhythm)
      play_rhythm(*ac.rhythm, plan, T_world_target, T_target_world, monitor);
  }
  return true;
}

std::set<std::string> BulletSkillExecutor::objects_about(const sim::SkillPlan& plan) const {
  std::set<std::string> about = {plan.target, plan.source, plan.receiver, plan.pass_through};
  if (const std::optional<std::string> held = world_.held_object()) about.insert(*held);
  for (const std::string& c : {plan.target, plan.receiver})
    for (const sim::WorldObject& o : world_.objects())
      if (o.spec.name != c && inside(world_, c, world_.T_world_object(o.spec.name).translation(),
                                     options_.skills.tuning.container_inside_tolerance_m))
        about.insert(o.spec.name);
  return about;
}

SkillResult BulletSkillExecutor::clear_the_way(SkillResult failed, const sim::SkillPlan& plan,
                                               const std::vector<std::string>& in_the_way) {
  // Only for a skill into a receiver (pour, sprinkle, stir, insert, cut): the
  // object then goes off the line from the base to where the recipe's actions
  // gather. Moved out of a pick's or a place's way, it could land in that line.
  if (in_the_way.empty() || !world_.object(plan.receiver)) return failed;
  const Occupancy occupied = occupancy();
  const Eigen::Vector2d base = robot_.T_world_base().translation().head<2>();
  const Eigen::Vector2d target = world_.T_world_object(plan.receiver).translation().head<2>();
  // Horizontal distance (m) of a point from the segment base-target.
  const auto off_the_way = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = target - base;
    const double t =
        d.squaredNorm() > 1e-12 ? std::clamp((p - base).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return (p - (base + t * d)).norm();
  };
  for (const std::string& name : in_the_way) {
    const MicroItem* item = micro_world_.find_item(name);
    if (!item || !alone_on_a_cell(occupied.on_cell, occupied.cell_of, name)) continue;
    std::string best;
    double best_m = -1.0;
    for (const std::string& c : free_cells_for(*item, occupied, "")) {
      const std::optional<Eigen::Isometry3d> T =
          sim::target_frame(world_, c, robot_.T_world_base().translation());
      if (!T) continue;
      const double m = off_the_way(T->translation().head<2>());
      if (m > best_m) {
        best_m = m;
        best = c;
      }
    }
    if (best.empty()) continue;
    failed.blocked_by = name;
    failed.clear_to = best;
    if (options_.trace)
      *options_.trace << "  " << action_text_ << ": " << name
                      << " is in the way; suggested: move it to " << best << "\n";
    return failed;
  }
  return failed;
}

BulletSkillExecutor::Occupancy BulletSkillExecutor::occupancy() {
  Occupancy out;
  for (const MicroCell& c : micro_world_.cells) out.on_cell[c.name];
  for (const pddl::Atom& atom : perceive())
    if (atom.predicate == "on" && atom.args.size() == 2 && out.on_cell.count(atom.args[0]) &&
        atom.args[1] != "air") {
      out.on_cell[atom.args[0]].push_back(atom.args[1]);
      out.cell_of[atom.args[1]] = atom.args[0];
    }
  return out;
}

std::vector<std::string> BulletSkillExecutor::free_cells_for(const MicroItem& item,
                                                             const Occupancy& occupied,
                                                             const std::string& except) const {
  std::vector<std::string> out;
  for (const MicroCell& c : micro_world_.cells)
    if (c.size == item.size && occupied.on_cell.at(c.name).empty() && c.name != except)
      out.push_back(c.name);
  return out;
}

std::optional<SkillResult> BulletSkillExecutor::ask_to_work_elsewhere(const pddl::PlanStep& action,
                                                                      const SkillContext& context,
                                                                      const sim::SkillPlan& plan) {
  if (plan.arm_can_follow) return std::nullopt;
  const Occupancy occupied = occupancy();
  const sim::BulletWorldQuery world_query(world_);
  const sim::BulletRobotQuery robot_query(robot_);
  const auto ask = [&](const skills::WorkableCell& elsewhere, const std::string& what,
                       bool regrasp) {
    asked_to_move_.insert(elsewhere.object);
    SkillResult failed(SkillFailure::IkUnreachable,
                       "no path of " + action.text() +
                           " is within the arm's reach here, even ignoring collisions; " + what);
    failed.blocked_by = elsewhere.object;
    failed.clear_to = elsewhere.cell;
    failed.regrasp = regrasp;
    if (options_.trace)
      *options_.trace << "  " << action_text_ << ": out of reach; suggested: move "
                      << elsewhere.object << " to " << elsewhere.cell << " ("
                      << elsewhere.cells_tried << " cells tried)\n";
    return failed;
  };
  // The receiver moved (or, for a place, the held item put on another cell) ...
  const std::string object = skills::relocatable_object(action);
  const MicroItem* item = micro_world_.find_item(object);
  const bool held = world_.held_object() == object;
  // (a receiver only when it stands alone on a cell: not stacked, nothing on it)
  if (item && !asked_to_move_.count(object) &&
      (held || alone_on_a_cell(occupied.on_cell, occupied.cell_of, object))) {
    const std::string except = held && action.args.size() > 1 ? action.args[1] : "";
    if (const std::optional<skills::WorkableCell> elsewhere =
            skills::find_workable_cell(action, context, world_query, robot_query, T_world_command_,
                                       free_cells_for(*item, occupied, except), options_.skills))
      return ask(*elsewhere, "with " + object + " on " + elsewhere->cell + " it is", false);
  }
  // ... else the held item set down where the arm reaches and grasped again,
  // the grasp then planned for the skill from where it stands.
  const std::optional<std::string>& in_hand = world_.held_object();
  const MicroItem* held_item = in_hand ? micro_world_.find_item(*in_hand) : nullptr;
  if (!held_item || asked_to_move_.count(*in_hand)) return std::nullopt;
  const pddl::PlanStep set_down{std::string("place-") + to_string(held_item->size), {*in_hand, ""}};
  if (const std::optional<skills::WorkableCell> down =
          skills::find_workable_cell(set_down, {}, world_query, robot_query, T_world_command_,
                                     free_cells_for(*held_item, occupied, ""), options_.skills))
    return ask(*down,
               "the held " + *in_hand + " is set down on " + down->cell + " to be grasped again",
               true);
  return std::nullopt;
}

void BulletSkillExecutor::trace_start(const pddl::PlanStep& action) const {
  if (!options_.trace) return;
  *options_.trace << "  " << action_text_ << " starts at q = " << robot_.arm_positions().transpose()
                  << " rad\n";
  for (const std::string& argument : action.args)
    if (world_.object(argument))
      *options_.trace << "    " << argument << " at "
                      << world_.T_world_object(argument).translation().transpose()
                      << " m, its z axis "
                      << world_.T_world_object(argument).linear().col(2).transpose() << "\n";
}

std::optional<SkillResult> BulletSkillExecutor::ask_to_clear_first(const sim::SkillPlan& plan) {
  // A pour with no checked path, something movable in the way of all of
  // them: it is moved first (once per object and trial) rather than brushed
  // past by an unchecked path (which can sweep a neighbour into the next
  // cell). The held source is
  // an upright container, set down and taken again as it stood.
  if (!plan.unchecked || plan.blocked_by.empty() ||
      (plan.skill != sim::Skill::Pour && plan.skill != sim::Skill::Sprinkle))
    return std::nullopt;
  std::vector<std::string> not_asked;
  for (const std::string& name : plan.blocked_by)
    if (!asked_to_move_.count(name)) not_asked.push_back(name);
  SkillResult in_the_way(SkillFailure::Blocked, "no collision-free path: " +
                                                    plan.blocked_by.front() + " stands in the way");
  in_the_way.blocking_object = plan.blocked_by.front();
  SkillResult blocked = clear_the_way(in_the_way, plan, not_asked);
  if (blocked.blocked_by.empty()) return std::nullopt;
  asked_to_move_.insert(blocked.blocked_by);
  return blocked;
}

void BulletSkillExecutor::track_with_posture_of(const sim::SkillPlan& plan) {
  // Tracked with the posture the path was checked with.
  IkOptions o = ik_.options();
  const bool planned_posture = plan.posture.size() == static_cast<Eigen::Index>(robot_.arm().dof());
  o.posture = planned_posture ? plan.posture : sim::skill_posture(robot_);
  const Eigen::VectorXd& now = ik_.options().posture;
  if (o.posture.size() != now.size() ||
      (now.size() > 0 && (o.posture - now).cwiseAbs().maxCoeff() > 0))
    ik_ = IkSolver(robot_.arm(), o);
}

const ActionContext* BulletSkillExecutor::action_context_for(
    const pddl::PlanStep& action, const SkillContext& context, const sim::SkillPlan& plan,
    ActionContext& learned, SkillResult& failed, std::string& why) {
  const auto fits = [&](const ActionContext& c) {
    return c.segments.size() == plan.keypoints.size() &&
           c.rhythm.has_value() == plan.rhythm.has_value();
  };
  if (const auto found = library_.lookup(context.previous, action, context.next, geometry_);
      found && fits(*found->context)) {
    ++(found->match == ContextMatch::Exact ? counts_.exact_matches : counts_.generalized_matches);
    return found->context;
  }
  const std::optional<Demonstration> demo = demonstrator_.demonstrate(action, context, why);
  if (!demo) {
    failed = {SkillFailure::NoCandidate, "no demonstration: " + why};
    return nullptr;
  }
  ++counts_.demonstrations;
  learned = learn_action_context(context.previous, action, context.next, *demo, geometry_,
                                 options_.basis_count);
  if (!fits(learned)) {
    failed = {SkillFailure::NoCandidate, "the demonstration does not fit the skill's segments"};
    return nullptr;
  }
  if (!options_.learn) return &learned;
  library_.add(learned);
  return &library_.contexts().back();
}

bool BulletSkillExecutor::play_watched(const ActionContext& ac, const sim::SkillPlan& plan,
                                       const std::set<std::string>& about, Monitor& monitor,
                                       std::string& why) {
  // The held knife passes through the food it cuts.
  btRigidBody* pass_a = nullptr;
  btRigidBody* pass_b = nullptr;
  if (!plan.pass_through.empty() && world_.held_object()) {
    pass_a = world_.body(*world_.held_object());
    pass_b = world_.body(plan.pass_through);
    if (pass_a && pass_b) {
      pass_a->setIgnoreCollisionCheck(pass_b, true);
      pass_b->setIgnoreCollisionCheck(pass_a, true);
    }
  }
  std::vector<std::pair<std::string, Eigen::Vector3d>> positions_before;
  for (const sim::WorldObject& o : world_.objects())
    positions_before.emplace_back(o.spec.name, world_.T_world_object(o.spec.name).translation());
  play_failure_ = SkillResult(SkillFailure::Blocked, "");
  const bool played = play(ac, plan, about, monitor, why);
  count_knocked(plan, about, positions_before);
  if (pass_a && pass_b) {
    pass_a->setIgnoreCollisionCheck(pass_b, false);
    pass_b->setIgnoreCollisionCheck(pass_a, false);
  }
  return played;
}

void BulletSkillExecutor::count_knocked(
    const sim::SkillPlan& plan, const std::set<std::string>& about,
    const std::vector<std::pair<std::string, Eigen::Vector3d>>& positions_before) {
  for (const auto& [name, p] : positions_before) {
    const double moved = (world_.T_world_object(name).translation() - p).norm();
    if (moved > options_.skills.tuning.knocked_min_move_m && !about.count(name) &&
        world_.held_object() != name)
      ++counts_.knocked;
    if (options_.trace && moved > 0.01 && name != plan.target && name != plan.source &&
        world_.held_object() != name)
      *options_.trace << "  " << action_text_ << " moved " << name << " by " << moved << " m\n";
  }
  if (options_.trace && plan.skill == sim::Skill::Rotate && world_.object(plan.target)) {
    const Eigen::Isometry3d T = world_.T_world_object(plan.target);
    *options_.trace << "  " << action_text_ << " leaves " << plan.target << " at "
                    << T.translation().transpose() << ", its axis "
                    << std::acos(std::clamp(T.linear().col(2).z(), -1.0, 1.0)) * 180.0 / kPi
                    << " deg from vertical\n";
  }
}

std::optional<SkillResult> BulletSkillExecutor::effect_missed(const sim::SkillPlan& plan,
                                                              const Monitor& monitor) const {
  const skills::SkillTuning& t = options_.skills.tuning;
  switch (plan.skill) {
    case sim::Skill::Pour:
    case sim::Skill::Sprinkle:
      if (monitor.pour_s < t.pour_needed_s)
        return SkillResult(
            SkillFailure::EffectNotAchieved,
            "effect not achieved: the opening of " + plan.source + " was above " + plan.receiver +
                " and tilted for " + std::to_string(monitor.pour_s) + " s (needs " +
                std::to_string(t.pour_needed_s) + " s); tilted at most " +
                std::to_string(monitor.pour_max_tilt_rad * 180.0 / kPi) + " deg" +
                (monitor.pour_beside_m < 1e8
                     ? ", the opening at best " + std::to_string(monitor.pour_beside_m) +
                           " m from the receiver's axis, " + std::to_string(monitor.pour_above_m) +
                           " m above its opening"
                     : std::string()));
      break;
    case sim::Skill::Stir:
      if (monitor.stir_m < t.stir_needed_m)
        return SkillResult(SkillFailure::EffectNotAchieved,
                           "effect not achieved: the spoon moved " +
                               std::to_string(monitor.stir_m) + " m inside " + plan.receiver);
      break;
    case sim::Skill::Slice:
    case sim::Skill::Dice:
    case sim::Skill::Chop:
      if (monitor.cuts < 1)
        return SkillResult(SkillFailure::EffectNotAchieved,
                           "effect not achieved: the blade did not pass through " + plan.receiver);
      break;
    default:
      break;
  }
  return std::nullopt;
}

void BulletSkillExecutor::update_ledger(const PredicateSet& before,
                                        const PredicateSet& after_expected) {
  // The states physics does not model follow the action's effects.
  for (const pddl::Atom& atom : before)
    if (ledger_atom(atom, ingredients_) && !after_expected.count(atom)) ledger_.erase(atom);
  for (const pddl::Atom& atom : after_expected)
    if (ledger_atom(atom, ingredients_)) ledger_.insert(atom);
}

std::optional<SkillResult> BulletSkillExecutor::perceived_wrong(
    const pddl::PlanStep& action, const PredicateSet& before, const PredicateSet& after_expected) {
  const PredicateSet after = perceive();
  for (const sim::ObjectPercept& p : perceiver_.last_percepts())
    if (p.support == sim::ObjectPercept::Support::Floor)
      return SkillResult(SkillFailure::KnockedOff,
                         "object knocked off the workspace: " + p.name + " fell to the floor");
  for (const pddl::Atom& atom : after_expected) {
    if (before.count(atom) || after.count(atom)) continue;
    // Name what is perceived instead about the atom's first argument (a cell: what stands on it).
    std::string instead;
    for (const pddl::Atom& seen : after)
      if (seen.predicate == atom.predicate && !seen.args.empty() && !atom.args.empty() &&
          seen.args.front() == atom.args.front())
        instead += (instead.empty() ? "; perceived instead: " : ", ") + to_string(seen);
    SkillResult failed(SkillFailure::EffectNotAchieved, "effect not achieved: " + to_string(atom) +
                                                            " is not perceived after " +
                                                            action.text() + instead);
    failed.missing_atom = to_string(atom);
    return failed;
  }
  return std::nullopt;
}

SkillResult BulletSkillExecutor::run(const pddl::PlanStep& action, const SkillContext& context) {
  ++counts_.actions;
  action_text_ = action.text();
  // 1. The precondition on what is perceived, and the atoms the action adds.
  const PredicateSet before = perceive();
  const pddl::PlanValidation expected = apply_ground_action(domain_, objects_, before, action);
  if (!expected.valid) {
    SkillResult failed(SkillFailure::PreconditionFalse, "perceived state: " + expected.message);
    failed.missing_atom = expected.failed_condition;
    return failed;
  }
  const PredicateSet after_expected(expected.final_state.begin(), expected.final_state.end());

  // 2. Keypoints.
  trace_start(action);
  std::string why;
  const std::optional<sim::SkillPlan> plan = skills::plan_skill(
      action, context, sim::BulletWorldQuery(world_), sim::BulletRobotQuery(robot_),
      T_world_command_, why, options_.skills, &planned_rejected_);
  if (!plan)
    return {
        skills::skill_of(action.action) ? SkillFailure::NoCandidate : SkillFailure::UnknownAction,
        why};
  planned_strategy_ = plan->strategy;
  if (std::optional<SkillResult> blocked = ask_to_clear_first(*plan)) return *blocked;
  if (std::optional<SkillResult> elsewhere = ask_to_work_elsewhere(action, context, *plan))
    return *elsewhere;
  track_with_posture_of(*plan);

  // 3. The action context, or a demonstration.
  ActionContext learned;
  SkillResult no_context;
  const ActionContext* ac = action_context_for(action, context, *plan, learned, no_context, why);
  if (!ac) return no_context;

  // 4. and 5. Play it, checking the geometric effects.
  Monitor monitor;
  const std::set<std::string> about = objects_about(*plan);
  if (plan->unchecked) ++counts_.unchecked_plays;
  for (const sim::SkillKeypoint& k : plan->keypoints)
    if (!k.joint_path_rad.empty() && k.planned_round) ++counts_.joint_space_segments;
  const bool played = play_watched(*ac, *plan, about, monitor, why);
  // What the arm is pressed against when the motion failed, for a suggestion to clear the way.
  std::vector<std::string> in_the_way;
  if (!played)
    for (const std::string& entry : robot_.contacts()) {
      const std::string name = sim::contact_object(entry);
      if (!name.empty() && !about.count(name)) in_the_way.push_back(name);
    }
  if (plan->unchecked)
    in_the_way.insert(in_the_way.end(), plan->blocked_by.begin(), plan->blocked_by.end());
  if (!played) {
    SkillResult failed = play_failure_;
    failed.reason = why;
    return clear_the_way(failed, *plan, in_the_way);
  }
  if (std::optional<SkillResult> missed = effect_missed(*plan, monitor))
    return clear_the_way(*missed, *plan, in_the_way);
  update_ledger(before, after_expected);

  // 6. Perceive the result.
  if (std::optional<SkillResult> wrong = perceived_wrong(action, before, after_expected))
    return clear_the_way(*wrong, *plan, in_the_way);
  return {true, ""};
}

std::vector<std::string> BulletSkillExecutor::spill(const std::string& container) {
  std::vector<std::string> spilled;
  for (auto it = ledger_.begin(); it != ledger_.end();) {
    const pddl::Atom& atom = *it;
    const bool in_it = atom.predicate == "in" && atom.args.size() == 2 &&
                       atom.args[0] == container && ingredients_.count(atom.args[1]);
    const bool under_it = atom.predicate == "under" && atom.args.size() == 2 &&
                          atom.args[1] == container && ingredients_.count(atom.args[0]);
    if (in_it) spilled.push_back(atom.args[1]);
    it = in_it || under_it ? ledger_.erase(it) : std::next(it);
  }
  return spilled;
}

}  // namespace foon
