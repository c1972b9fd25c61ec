// The pick skills: pick-from-cell, pick-from-object, pick-from-board
// (skill_geometry.hpp). Candidates, in order: the grasp chosen for the
// object's shape and the next action, the other of the two the symmetric
// fingers allow, then (top grasps) a long item at its other end or leaning
// about its axis, an upright cylinder from other sides or leaning.
#include <algorithm>
#include <cmath>

#include "skills/skill_geometry.hpp"

namespace foon::skills::detail {
namespace {

/// What a pick knows about its object before it chooses a candidate.
struct PickSubject {
  std::string name;
  const ObjectView* o = nullptr;
  Eigen::Isometry3d T_obj = Eigen::Isometry3d::Identity();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX(),
                  y = Eigen::Vector3d::UnitY();  ///< the grasp's frame axes
  double top = 0.0, bottom = 0.0;
  bool cylinder_z = false;
  Grasp grasp = Grasp::Top;
  Eigen::Vector3d long_shift = Eigen::Vector3d::Zero();  ///< a long item is grasped near one end
};

Grasp choose_grasp(const PickSubject& s, const SkillContext& context, const Geometry& g) {
  const Shape& shape = s.o->spec.shape;
  const double width = s.cylinder_z ? 2 * shape.radius_m : 0.0;
  if (s.o->spec.is_container() && s.cylinder_z &&
      width > g.robot.description().gripper_graspable_width_m)
    return Grasp::Rim;
  if (s.o->spec.is_container() && s.cylinder_z && pours_next(context, s.name) &&
      g.options.side_grasps)
    return Grasp::Side;
  return Grasp::Top;
}

/// Tool down across the object; a long item near one end (s.x, s.y and
/// s.long_shift set accordingly).
Eigen::Isometry3d top_grasp(PickSubject& s, const SkillPlan& plan, const SkillContext& context,
                            const Geometry& g) {
  const Shape& shape = s.o->spec.shape;
  Eigen::Vector3d p(s.c.x(), s.c.y(), 0.0);
  // A long item lying is grasped near one end; one standing on an end
  // (fallen against a container) at its top, like a bottle.
  const bool long_item = s.o->spec.category == SizeCategory::Long && !stands_on_end(*s.o, s.T_obj);
  if (long_item && is_tipped(*s.o, s.T_obj, g.tuning().upright_min_cos) &&
      shape.kind == Shape::Kind::Box) {
    // Lying on a side (its z horizontal): the target frame's x is that z;
    // the grasp goes along the long axis all the same, away from the base.
    s.x = horizontal(s.T_obj.linear().col(0));
    if (s.x.norm() > 1e-6) {
      s.x.normalize();
      if (s.x.dot(horizontal(s.c - g.p_base)) < 0) s.x = -s.x;
      s.y = up().cross(s.x);
    } else {
      s.x = plan.T_world_target.linear().col(0);
    }
  }
  if (long_item) {
    const double half =
        0.5 * (shape.kind == Shape::Kind::Box ? shape.box_size_m.x() : shape.length_m);
    const double along = half - g.tuning().long_grasp_end_inset_m;
    s.long_shift = (inserted_next(context, s.name) ? along : -along) * s.x;
    p += s.long_shift;
  }
  // Pads reach down to just above the support, and grip the upper part of tall objects.
  const double grip_depth = std::min(g.tuning().grip_depth_m, 0.5 * (s.top - s.bottom));
  p.z() = std::max(s.top - grip_depth, s.bottom + g.tuning().pad_floor_clearance_m +
                                           g.robot.description().gripper_pad_reach_m);
  return pose(tool_down(s.y), onto_upright_axis(s.T_obj, p));
}

/// Fingers around the body, the tool horizontal: first towards the robot's
/// centre line, then the other way, then away from the robot; the first the
/// arm reaches (else a top grasp near the opening).
Eigen::Isometry3d side_grasp(const PickSubject& s, const Geometry& g) {
  const double h = s.top - s.bottom;
  const Eigen::Vector3d r = g.radial(s.c);
  const double lateral = (s.c - g.p_base).dot(s.y) >= 0 ? -1.0 : 1.0;
  for (const Eigen::Vector3d& a :
       {Eigen::Vector3d(lateral * s.y), Eigen::Vector3d(-lateral * s.y), r}) {
    Eigen::Vector3d p = s.c - g.tuning().side_grasp_inset_m * a;
    p.z() = s.bottom + std::min(h - g.tuning().side_grasp_below_top_m,
                                std::max(g.tuning().side_grasp_min_height_m,
                                         g.tuning().side_grasp_height_ratio * h));
    const Eigen::Isometry3d candidate = pose(tool_side(a, g.tuning().side_grasp_pitch_rad), p);
    Eigen::Isometry3d back = candidate;
    back.translation() -= g.tuning().approach_backoff_m * candidate.linear().col(2);
    if (reachable(g, candidate) && reachable(g, back)) return candidate;
  }
  Eigen::Vector3d p(s.c.x(), s.c.y(), s.top - std::min(g.tuning().grip_depth_m, 0.5 * h));
  return pose(tool_down(s.y), onto_upright_axis(s.T_obj, p));
}

/// Tool down on the near rim, the fingers straddling the wall.
Eigen::Isometry3d rim_grasp(const PickSubject& s, const Geometry& g) {
  const Eigen::Vector3d r = g.radial(s.c);
  const double wall = s.o->spec.container->wall_thickness_m;
  Eigen::Vector3d p = s.c - (s.o->spec.shape.radius_m - 0.5 * wall) * r;
  p.z() = s.top - g.tuning().rim_grasp_depth_m;
  return pose(tool_down(r), p);
}

/// Of the two hand orientations the symmetric fingers allow (T_grasp and
/// T_flipped, a half turn about the tool axis), which to try first.
void order_symmetric_grasps(const PickSubject& s, const SkillContext& context, const Geometry& g,
                            const Eigen::Isometry3d& now, Eigen::Isometry3d& T_grasp,
                            Eigen::Isometry3d& T_flipped) {
  // The one nearer the hand's orientation now (less turning, A7 farther from
  // its limits) -- unless the other leaves A7 much farther from its limits
  // (a container about to be poured from: the wrist must still turn: with A7
  // 0.4 rad from its limit a source cannot be tilted over the receiver).
  if (s.grasp != Grasp::Side && rotation_angle(now.linear(), T_flipped.linear()) <
                                    rotation_angle(now.linear(), T_grasp.linear()))
    std::swap(T_grasp, T_flipped);
  // A knife about to cut: the cut turns the hand a quarter or an eighth turn
  // either way to find a free path, so a grasp leaving A7 (nearly) at a
  // limit is swapped for the other (with A7 at its limit no cut candidate
  // passes the checks). Only then: otherwise the grasp nearer the hand's
  // orientation cuts as well.
  const bool pours = pours_next(context, s.name);
  if (s.grasp != Grasp::Side && (pours || cuts_with_next(context, s.name))) {
    const std::optional<double> margin = wrist_roll_margin_at(g, T_grasp);
    const std::optional<double> margin_flipped = wrist_roll_margin_at(g, T_flipped);
    const bool near_limit = pours || !margin || *margin < g.tuning().cut_wrist_margin_rad;
    if (margin_flipped &&
        (!margin ||
         (near_limit && *margin_flipped > *margin + g.tuning().pour_wrist_margin_gain_rad)))
      std::swap(T_grasp, T_flipped);
  }
}

/// The pick's segments for the grasp pose T: open, approach, grasp, lift.
SkillPlan pick_with(const SkillPlan& plan, const PickSubject& s, const Geometry& g,
                    const Eigen::Isometry3d& now, const Eigen::Isometry3d& T) {
  SkillPlan out = plan;
  Eigen::Isometry3d above = T;
  above.translation() -=
      g.tuning().approach_backoff_m * T.linear().col(2);  // back along the approach
  const double opening =
      s.grasp == Grasp::Rim
          ? std::min(s.o->spec.container->wall_thickness_m + g.tuning().rim_pregrasp_margin_m,
                     g.robot.max_gripper_opening_m())
          : pregrasp_opening(g, *s.o, T.linear().col(1));
  rise_and_transport(out, g, now, above, {s.name}, GripperCommand::Open, opening);
  add(out, g, now, "approach", above);
  add(out, g, now, "grasp", T, GripperCommand::Close, g.tuning().grasp_hold_s, SegmentCheck::None,
      g.tuning().grasp_min_duration_s);
  // Lift until the object's bottom clears its neighbours.
  const double hang = T.translation().z() - s.bottom;
  const double neighbours =
      g.highest_near(s.c, s.c, g.footprint_radius(*s.o) + g.tuning().lift_corridor_m, {s.name});
  const double lift_z = std::max(T.translation().z() + g.tuning().lift_min_rise_m,
                                 neighbours + g.tuning().lift_clearance_m + hang);
  add(out, g, now, "lift",
      at_height(T, std::min(lift_z, g.table_top_z + g.tuning().transport_cap_m)));
  return out;
}

/// The top grasps tried after the two symmetric ones, in order.
std::vector<Candidate<Eigen::Isometry3d>> other_top_grasps(const PickSubject& s,
                                                           const SkillContext& context,
                                                           const Geometry& g,
                                                           const Eigen::Isometry3d& T_grasp) {
  std::vector<Candidate<Eigen::Isometry3d>> out;
  // A long item other than a knife about to cut may be grasped at its other
  // end (the open fingers may touch a neighbour at one end) ...
  const bool cuts_next = context.next && [&] {
    const auto next = skill_of(context.next->action);
    return next && is_cut(*next);
  }();
  if (s.long_shift.norm() > 0) {
    // ... and the hand may lean up to 25 deg to either side about the item's
    // axis, so that the palm (12 cm across) clears a tall neighbour.
    for (const double end : {0.0, -2.0}) {
      if (end != 0.0 && cuts_next) continue;
      for (const double roll :
           {0.0, g.tuning().long_grasp_roll_rad, -g.tuning().long_grasp_roll_rad}) {
        if (end == 0.0 && roll == 0.0) continue;
        Eigen::Isometry3d T = T_grasp;
        T.translation() +=
            end * s.long_shift +
            Eigen::Vector3d(0, 0, roll != 0.0 ? g.tuning().long_grasp_roll_raise_m : 0.0);
        T.linear() = Eigen::AngleAxisd(roll, s.x).toRotationMatrix() * T_grasp.linear();
        out.push_back({std::string(end == 0.0 ? "this end" : "other end") + ", roll " +
                           std::to_string(roll) + " rad",
                       T});
      }
    }
  }
  // An upright cylinder may be grasped from any side: the first closing
  // direction whose path is free of collisions and reachable; then the same
  // with the hand leaning 20 deg about the closing axis (either way), so that
  // the wrist clears a tall neighbour.
  if (!s.cylinder_z) return out;
  const double large = g.tuning().cylinder_turn_large_rad,
               small = g.tuning().cylinder_turn_small_rad;
  for (const double lean :
       {0.0, g.tuning().cylinder_grasp_lean_rad, -g.tuning().cylinder_grasp_lean_rad}) {
    for (const double yaw : {0.0, large, -large, small, -small}) {
      if (lean == 0.0 && yaw == 0.0) continue;  // tried first
      Eigen::Isometry3d T = T_grasp;
      T.linear() = Eigen::AngleAxisd(yaw, up()).toRotationMatrix() * T_grasp.linear() *
                   Eigen::AngleAxisd(lean, Eigen::Vector3d::UnitY()).toRotationMatrix();
      if (lean != 0.0)
        T.translation().z() += g.tuning().cylinder_lean_raise_m;  // the leaning pads' lower corners
      out.push_back(
          {"yaw " + std::to_string(yaw) + " rad, lean " + std::to_string(lean) + " rad", T});
    }
  }
  return out;
}

}  // namespace

std::optional<SkillPlan> plan_pick(const pddl::PlanStep& action, const SkillContext& context,
                                   const Geometry& g, const Eigen::Isometry3d& now,
                                   std::string& why) {
  PickSubject s;
  s.name = action.args[0];
  s.o = g.object(s.name);
  if (!s.o) {
    why = "no object " + s.name + " in the world";
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = s.name;
  plan.T_world_target = *target_frame_with(g, s.name, g.p_base);
  s.T_obj = g.T(s.name);
  s.c = s.T_obj.translation();
  s.x = plan.T_world_target.linear().col(0);
  s.y = plan.T_world_target.linear().col(1);
  s.top = g.top_z(*s.o);
  s.bottom = g.bottom_z(*s.o);
  const Shape& shape = s.o->spec.shape;
  s.cylinder_z = shape.kind == Shape::Kind::Cylinder && shape.axis == Shape::Axis::Z;
  s.grasp = choose_grasp(s, context, g);
  Eigen::Isometry3d T_grasp = s.grasp == Grasp::Top    ? top_grasp(s, plan, context, g)
                              : s.grasp == Grasp::Side ? side_grasp(s, g)
                                                       : rim_grasp(s, g);
  Eigen::Isometry3d T_flipped = T_grasp;
  T_flipped.linear() =
      T_grasp.linear() * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  order_symmetric_grasps(s, context, g, now, T_grasp, T_flipped);

  SkillPlan first = pick_with(plan, s, g, now, T_grasp);
  if (s.grasp == Grasp::Side || arm_follows(g, now, first, "grasp as chosen")) return first;
  std::vector<Candidate<Eigen::Isometry3d>> candidates = {{"the other symmetric grasp", T_flipped}};
  if (s.grasp == Grasp::Top)
    for (Candidate<Eigen::Isometry3d>& c : other_top_grasps(s, context, g, T_grasp))
      candidates.push_back(std::move(c));
  std::optional<SkillPlan> found =
      first_followed(g, now, candidates, [&](const Eigen::Isometry3d& T) {
        return std::optional<SkillPlan>(pick_with(plan, s, g, now, T));
      }).plan;
  return found ? found : first;
}

}  // namespace foon::skills::detail
