// The skill planner's shared parts (private to src/skills): the world and
// robot queries with the options in one Geometry, frames and grasp
// orientations, the path check, transports, and the planner of each skill
// family (one file each: pick.cpp, place.cpp, insert.cpp, pour.cpp, stir.cpp,
// cut.cpp, rotate.cpp). Frames: world. Units: metres, radians, seconds.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "foon/motion/inverse_kinematics.hpp"
#include "foon/skills/pose_interpolation.hpp"
#include "foon/skills/search.hpp"
#include "foon/skills/skill_plan.hpp"

namespace foon::skills::detail {

using sim::inner_volume;
using sim::InnerVolume;
using sim::Shape;
using sim::SizeCategory;
using Keypoint = SkillKeypoint;

constexpr double kPi = 3.14159265358979323846;

inline Eigen::Vector3d up() { return Eigen::Vector3d::UnitZ(); }

Eigen::Vector3d horizontal(const Eigen::Vector3d& v);
/// R with R * a1 = b1 and R * a2 = b2 (a1 ⟂ a2, b1 ⟂ b2, unit).
Eigen::Matrix3d map_axes(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                         const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);
Eigen::Isometry3d pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p);
double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);
/// Lying on a side: the z axis makes a cosine below `upright_min_cos` with world z
/// (an axis-x cylinder is never tipped).
bool is_tipped(const ObjectView& object, const Eigen::Isometry3d& T, double upright_min_cos);

struct Geometry {
  const WorldQuery& world;
  const RobotQuery& robot;
  const SkillPlanOptions& options;
  Eigen::Vector3d p_base;
  double table_top_z;
  /// Where the path checks count the objects they found in the way (name ->
  /// rejected samples); none: not counted.
  std::map<std::string, int>* path_blockers = nullptr;
  /// Where arm_follows records the candidates it rejects, under `strategy`;
  /// none: not recorded.
  std::vector<RejectedCandidate>* rejected = nullptr;
  std::string strategy;

  const SkillTuning& tuning() const { return options.tuning; }

  const ObjectView* object(const std::string& name) const { return world.object(name); }
  bool holds(const std::string& name) const { return world.held_object() == name; }
  /// The objects whose origin lies in the container's inner volume (up to
  /// 1 cm below its inner bottom), other than the container and the held
  /// object; none when `container` is not one.
  std::vector<const ObjectView*> contents_of(const std::string& container) const {
    std::vector<const ObjectView*> out;
    const ObjectView* c = object(container);
    if (!c || !c->spec.is_container()) return out;
    const InnerVolume inner = inner_volume(c->spec);
    const Eigen::Isometry3d T_container_world = T(container).inverse();
    for (const ObjectView& o : world.objects())
      if (o.spec.name != container && !holds(o.spec.name) &&
          inner.contains(T_container_world * T(o.spec.name).translation(), 0.01))
        out.push_back(&o);
    return out;
  }
  double top_z(const ObjectView& o) const { return world.top_z(o.spec.name); }
  double bottom_z(const ObjectView& o) const { return world.bottom_z(o.spec.name); }
  Eigen::Isometry3d T(const std::string& name) const { return world.T_world_object(name); }
  Eigen::Vector3d radial(const Eigen::Vector3d& p) const {
    Eigen::Vector3d r = horizontal(p - p_base);
    if (r.norm() < 1e-6) r = Eigen::Vector3d::UnitX();
    return r.normalized();
  }
  /// Horizontal radius of an object's footprint (bounding circle).
  /// Radius (m) of a vertical cylinder about the object's origin that holds its
  /// footprint, from the world AABB (generous: its half diagonal).
  double footprint_radius(const ObjectView& o) const {
    const Eigen::AlignedBox3d box = world.world_aabb(o.spec.name);
    return 0.5 * std::hypot(box.sizes().x(), box.sizes().y());
  }
  /// The same, exact for an upright cylinder or box.
  double exact_footprint_radius(const ObjectView& o) const {
    const Shape& shape = o.spec.shape;
    if (T(o.spec.name).linear().col(2).z() > options.tuning.footprint_upright_min_cos) {
      if (shape.kind == Shape::Kind::Cylinder && shape.axis == Shape::Axis::Z)
        return shape.radius_m;
      if (shape.kind == Shape::Kind::Box)
        return 0.5 * std::hypot(shape.box_size_m.x(), shape.box_size_m.y());
    }
    return footprint_radius(o);
  }
  /// Highest top near the straight path a -> b (xy), other than the excluded objects.
  double highest_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double corridor_m,
                      const std::vector<std::string>& exclude,
                      bool exact_footprints = false) const {
    double highest = table_top_z;
    const Eigen::Vector2d a2 = a.head<2>(), b2 = b.head<2>();
    for (const ObjectView& o : world.objects()) {
      if (std::find(exclude.begin(), exclude.end(), o.spec.name) != exclude.end()) continue;
      if (holds(o.spec.name)) continue;
      const Eigen::Vector2d c = T(o.spec.name).translation().head<2>();
      const Eigen::Vector2d ab = b2 - a2;
      const double s = ab.squaredNorm() > 1e-12
                           ? std::clamp((c - a2).dot(ab) / ab.squaredNorm(), 0.0, 1.0)
                           : 0.0;
      const double d = (a2 + s * ab - c).norm();
      if (d < corridor_m + (exact_footprints ? exact_footprint_radius(o) : footprint_radius(o)))
        highest = std::max(highest, top_z(o));
    }
    return highest;
  }
  double duration(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to) const {
    const double d = (to.translation() - from.translation()).norm();
    const double a = rotation_angle(from.linear(), to.linear());
    return std::max({options.tuning.segment_min_duration_s, d / options.tuning.segment_speed_m_s,
                     a / options.tuning.segment_turn_speed_rad_s});
  }
};

/// target_frame() with the geometry's world, base and tuning.
std::optional<Eigen::Isometry3d> target_frame_with(const Geometry& g, const std::string& name,
                                                   const Eigen::Vector3d& p_world_base);

/// What a path may touch: the target once the plan has grasped it (from pose
/// `target_held_from` on), and what the held object may touch.
struct PathCollisions {
  std::vector<std::string> target;
  std::size_t target_held_from = std::numeric_limits<std::size_t>::max();
  std::vector<std::string> held_may_touch;
  /// How near the held object may come to what it may not touch (m; ArmCollisionQuery).
  double held_clearance_m = -0.003;
  /// Per pose of the path: the pads' gap (m) on the way to it; 0: as now.
  std::vector<double> finger_opening_m;
};

/// Why a path check failed: the text of the trace line and the object in the way.
struct PathVerdict {
  std::string reason;
  std::string blocking_object;
};

IkOptions planning_ik_options(const Geometry& g);
/// Can the arm follow the straight tcp path through `poses` (see path_check.cpp)?
/// When not and `verdict` is set, why.
bool path_reachable(const Geometry& g, const std::vector<Eigen::Isometry3d>& poses,
                    const PathCollisions* collisions = nullptr, PathVerdict* verdict = nullptr);
std::optional<double> wrist_roll_margin_at(const Geometry& g, const Eigen::Isometry3d& T_world_tcp);
/// Can the arm reach the tcp pose (IK from the current configuration, a few restarts)?
bool reachable(const Geometry& g, const Eigen::Isometry3d& T_world_tcp);
/// Can the arm follow the plan's keypoints from the tcp pose `now`
/// (path_reachable)? A plan it cannot follow is recorded in g.rejected as
/// `candidate` (a name; "" for the skill's first candidate).
bool arm_follows(const Geometry& g, const Eigen::Isometry3d& now, const SkillPlan& plan,
                 const std::string& candidate = "");
/// arm_follows as a search verdict (first_feasible), recording nothing itself.
Verdict follow_verdict(const Geometry& g, const Eigen::Isometry3d& now, const SkillPlan& plan);
/// follow_verdict, and when it is feasible and collisions are checked, the
/// joint-space paths of the plan's runs of free-space segments on their last
/// keypoints (joint_path_rad; the run's other keypoints passed_by): the IK
/// samples checked along a run that goes straight, or, with
/// g.options.joint_space_transports, the path planned round what blocks it.
Verdict follow_and_attach_joint_paths(const Geometry& g, const Eigen::Isometry3d& now,
                                      SkillPlan& plan);

/// The first candidate plan the arm can follow (first_feasible over
/// `make(value) -> std::optional<SkillPlan>`); the rejected ones are recorded
/// in g.rejected under g.strategy. A candidate that cannot be planned at all
/// (nullopt) is rejected, or, with `stop_when_unplannable`, ends the search
/// (Followed::stopped).
struct Followed {
  std::optional<SkillPlan> plan;
  bool stopped = false;
};

template <class Value, class Make>
Followed first_followed(const Geometry& g, const Eigen::Isometry3d& now,
                        const std::vector<Candidate<Value>>& candidates, Make&& make,
                        bool stop_when_unplannable = false) {
  Followed out;
  const SearchOutcome outcome = first_feasible(
      candidates, g.strategy,
      [&](const Value& value) {
        std::optional<SkillPlan> plan = make(value);
        if (!plan)
          return stop_when_unplannable ? Verdict::stop("cannot be planned")
                                       : Verdict::rejected("cannot be planned");
        Verdict verdict = follow_verdict(g, now, *plan);
        if (verdict.kind == Verdict::Kind::Feasible) out.plan = std::move(plan);
        return verdict;
      },
      g.rejected);
  out.stopped = outcome.stopped;
  return out;
}

/// Appends a keypoint with a duration from the previous one's pose.
void add(SkillPlan& plan, const Geometry& g, const Eigen::Isometry3d& from_if_first,
         std::string label, const Eigen::Isometry3d& T,
         GripperCommand gripper = GripperCommand::None, double hold_s = 0.0,
         SegmentCheck check = SegmentCheck::None, double min_duration_s = 0.0);
/// The pose moved to height z (tcp), keeping orientation and xy.
Eigen::Isometry3d at_height(const Eigen::Isometry3d& T, double z);
double transport_z(const Geometry& g, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                   const Eigen::Isometry3d& T_world_tcp_now,
                   const std::vector<std::string>& exclude);
std::vector<Eigen::Vector3d> transport_route(const Geometry& g, const Eigen::Vector3d& a,
                                             const Eigen::Vector3d& b);
/// Opens with "rise" to the transport height and "transport" to above the goal (transport.cpp).
void rise_and_transport(SkillPlan& plan, const Geometry& g, const Eigen::Isometry3d& now,
                        const Eigen::Isometry3d& goal_above,
                        const std::vector<std::string>& exclude,
                        GripperCommand after_rise = GripperCommand::None, double opening_m = 0.0);

/// Tool pointing down with the closing axis along `closing` (horizontal unit).
Eigen::Matrix3d tool_down(const Eigen::Vector3d& closing);
/// Tool along `approach` pitched down by `pitch_rad`, closing axis horizontal.
Eigen::Matrix3d tool_side(const Eigen::Vector3d& approach, double pitch_rad);
Eigen::Vector3d onto_upright_axis(const Eigen::Isometry3d& T_world_obj, const Eigen::Vector3d& p);
bool stands_on_end(const ObjectView& o, const Eigen::Isometry3d& T_world_obj);

enum class Grasp { Top, Side, Rim };

double pregrasp_opening(const Geometry& g, const ObjectView& o, const Eigen::Vector3d& closing);
double release_opening(const Geometry& g);
/// Is the next action a pour or sprinkle from `item`?
bool pours_next(const SkillContext& context, const std::string& item);
/// Is the next action a cut with `item` (the knife)?
bool cuts_with_next(const SkillContext& context, const std::string& item);
/// Is the next action an insert of `item`?
bool inserted_next(const SkillContext& context, const std::string& item);
/// Where the tcp must be for the held object's origin to be at `p_object`, with tcp rotation R.
Eigen::Vector3d tcp_for_object(const Eigen::Isometry3d& T_tcp_obj, const Eigen::Matrix3d& R,
                               const Eigen::Vector3d& p_object);
/// Symmetric about the vertical when standing: a z-axis cylinder.
bool upright_cylinder(const ObjectView& o);
Eigen::Matrix3d align_yaw(const ObjectView& held, const Eigen::Isometry3d& T_world_obj,
                          double stands_upright_min_cos, const Eigen::Vector3d& direction,
                          double azimuth_turn_rad = 0.0);
Eigen::Matrix3d follow_azimuth(const Geometry& g, const Eigen::Vector3d& from,
                               const Eigen::Vector3d& to);
/// The point of a held object's end farther from the tcp along its long axis (object frame).
Eigen::Vector3d far_end_in_object(const ObjectView& held, const Eigen::Isometry3d& T_tcp_obj,
                                  double inset_m);

// The skill families (one file each).
std::optional<SkillPlan> plan_pick(const pddl::PlanStep& action, const SkillContext& context,
                                   const Geometry& g, const Eigen::Isometry3d& now,
                                   std::string& why);
std::optional<SkillPlan> plan_place(const pddl::PlanStep& action, Skill skill, const Geometry& g,
                                    const Eigen::Isometry3d& now, std::string& why);
std::optional<SkillPlan> plan_insert(const pddl::PlanStep& action, const Geometry& g,
                                     const Eigen::Isometry3d& now, std::string& why);
std::optional<SkillPlan> plan_pour(const pddl::PlanStep& action, Skill skill, const Geometry& g,
                                   const Eigen::Isometry3d& now, std::string& why);
std::optional<SkillPlan> plan_stir(const pddl::PlanStep& action, const Geometry& g,
                                   const Eigen::Isometry3d& now, std::string& why);
std::optional<SkillPlan> plan_cut(const pddl::PlanStep& action, Skill skill, const Geometry& g,
                                  const Eigen::Isometry3d& now, std::string& why);
std::optional<SkillPlan> plan_rotate(const pddl::PlanStep& action, const Geometry& g,
                                     const Eigen::Isometry3d& now, std::string& why);

}  // namespace foon::skills::detail
