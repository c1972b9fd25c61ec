// The rotate skill: righting a tipped object (skill_geometry.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>

#include "skills/skill_geometry.hpp"

namespace foon::skills::detail {

std::optional<SkillPlan> plan_rotate_with(const pddl::PlanStep& action, const Geometry& g,
                                          const Eigen::Isometry3d& now, double pitch,
                                          double higher_m, double shift_m, double yaw_offset,
                                          bool flip, std::string& why) {
  const std::string& name = action.args[0];
  const ObjectView* o = g.object(name);
  if (!o) {
    why = "no object " + name + " in the world";
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = name;
  plan.T_world_target = *target_frame_with(g, name, g.p_base);
  const Eigen::Isometry3d T_obj = g.T(name);
  const Eigen::Vector3d c = T_obj.translation();
  const Eigen::Vector3d top_dir = plan.T_world_target.linear().col(0);  // where its top points
  const double bottom = g.bottom_z(*o);
  const double width = 2 * o->spec.shape.radius_m;
  if (o->spec.shape.kind == Shape::Kind::Cylinder &&
      width > g.robot.description().gripper_graspable_width_m) {
    why = name + " is too wide for the gripper to turn (" + std::to_string(width) + " m)";
    return std::nullopt;
  }
  // Grasp across the lying body at its middle, the tool pitched towards the
  // bottom end: once the object stands, the tool points down and outwards
  // (g.tuning().rotate_grasp_pitch_rad below horizontal), the wrist above the table.
  const Eigen::Vector3d o_axis = horizontal(T_obj.linear().col(2)).norm() > 1e-6
                                     ? horizontal(T_obj.linear().col(2)).normalized()
                                     : horizontal(top_dir).normalized();
  const Eigen::Vector3d closing = (flip ? -1.0 : 1.0) * up().cross(o_axis).normalized();
  const Eigen::Vector3d z_tool = -std::sin(pitch) * up() - std::cos(pitch) * o_axis;
  const Eigen::Matrix3d R_grasp =
      (Eigen::Matrix3d() << closing.cross(z_tool), closing, z_tool).finished();
  Eigen::Vector3d p = c;
  // A little above the axis, so that the tilted palm clears the body; the pads
  // still cover its widest part.
  p.z() = std::max(c.z() + g.tuning().rotate_grasp_above_axis_m,
                   bottom + g.tuning().pad_floor_clearance_m +
                       g.robot.description().gripper_pad_reach_m * std::sin(pitch)) +
          higher_m;
  // Off the middle along the body (the wrist leans over one end).
  p += shift_m * o_axis;
  const Eigen::Isometry3d T_grasp = pose(R_grasp, p);
  Eigen::Isometry3d above = T_grasp;
  above.translation() -= g.tuning().approach_backoff_m * z_tool;
  rise_and_transport(plan, g, now, above, {name}, GripperCommand::Open,
                     pregrasp_opening(g, *o, closing));
  add(plan, g, now, "approach", above);
  add(plan, g, now, "grasp", T_grasp, GripperCommand::Close, g.tuning().grasp_hold_s,
      SegmentCheck::None, g.tuning().grasp_min_duration_s);
  const double length = o->spec.shape.extents_m().z();
  Eigen::Isometry3d lifted = T_grasp;
  lifted.translation().z() += 0.5 * length + g.tuning().rotate_lift_clearance_m;
  add(plan, g, now, "lift", lifted);
  // Upright: the object's axis up; then turned about it so that the tool points
  // away from the robot.
  const Eigen::Isometry3d T_tcp_obj = T_grasp.inverse() * T_obj;  // as grasped
  const Eigen::Matrix3d R_stand = map_axes(o_axis, closing, up(), closing) * R_grasp;
  const Eigen::Vector3d h = horizontal(R_stand.col(2)).normalized();
  const Eigen::Vector3d u = g.radial(c);
  const double yaw = std::atan2(h.cross(u).z(), h.dot(u)) + yaw_offset;
  const Eigen::Matrix3d R_up = Eigen::AngleAxisd(yaw, up()).toRotationMatrix() * R_stand;
  Eigen::Vector3d c_lifted = c;
  c_lifted.z() = lifted.translation().z();
  add(plan, g, now, "turn", pose(R_up, c_lifted - R_up * T_tcp_obj.translation()),
      GripperCommand::None, 0.0, SegmentCheck::None, g.tuning().rotate_turn_min_duration_s);
  Eigen::Vector3d c_down = c;
  c_down.z() = g.table_top_z + 0.5 * length + g.tuning().place_gap_m;
  const Eigen::Vector3d p_down = c_down - R_up * T_tcp_obj.translation();
  add(plan, g, now, "lower", pose(R_up, p_down), GripperCommand::Open, g.tuning().release_hold_s,
      SegmentCheck::None, g.tuning().rotate_lower_min_duration_s);
  plan.keypoints.back().opening_m = pregrasp_opening(g, *o, closing);
  const Eigen::Isometry3d back = pose(R_up, p_down - g.tuning().approach_backoff_m * R_up.col(2));
  add(plan, g, now, "retreat", back);
  add(plan, g, now, "clear", at_height(back, back.translation().z() + g.tuning().clear_rise_m));
  // The tool pointing down again: the next skill starts from an ordinary pose.
  const Eigen::Vector3d closing_h = horizontal(R_up.col(1));
  if (closing_h.norm() > 0.3)
    add(plan, g, now, "level",
        pose(tool_down(closing_h.normalized()),
             back.translation() + Eigen::Vector3d(0, 0, g.tuning().level_rise_m)));
  return plan;
}

/// Rights a tipped object: the first of a few grasp pitches and final tool
/// directions (away from the robot, then turned up to 90 deg to either side)
/// whose whole tcp path the arm can follow from where it is. The steepest
/// pitches (70 and 80 deg below horizontal) come last: they keep the wrist
/// over an object lying at the edge of the reach (about 0.73 m from the base
/// axis for this arm), and stand it up held
/// from the side with the tool nearly horizontal.
std::optional<SkillPlan> plan_rotate(const pddl::PlanStep& action, const Geometry& g,
                                     const Eigen::Isometry3d& now, std::string& why) {
  std::optional<SkillPlan> first;
  const SkillTuning& t = g.tuning();
  for (const double pitch :
       {t.rotate_grasp_pitch_rad, t.rotate_grasp_pitch_rad + t.rotate_pitch_offset_small_rad,
        t.rotate_grasp_pitch_rad - t.rotate_pitch_offset_small_rad,
        t.rotate_grasp_pitch_rad + t.rotate_pitch_offset_medium_rad,
        t.rotate_grasp_pitch_rad + t.rotate_pitch_offset_large_rad})
    for (const double higher_m :
         {0.0, t.rotate_grasp_higher_m})  // the palm's lower edge clears the body
      for (const double shift_m : {0.0, -t.rotate_grasp_shift_m, t.rotate_grasp_shift_m})
        for (const double yaw_offset :
             {0.0, t.rotate_yaw_offset_small_rad, -t.rotate_yaw_offset_small_rad,
              t.rotate_yaw_offset_large_rad, -t.rotate_yaw_offset_large_rad})
          for (const bool flip : {false, true}) {
            std::optional<SkillPlan> plan =
                plan_rotate_with(action, g, now, pitch, higher_m, shift_m, yaw_offset, flip, why);
            if (!plan) return plan;
            if (arm_follows(g, now, *plan,
                            "pitch " + std::to_string(pitch) + " rad, " + std::to_string(higher_m) +
                                " m higher, shift " + std::to_string(shift_m) + " m, yaw " +
                                std::to_string(yaw_offset) + " rad" + (flip ? ", flipped" : "")))
              return plan;
            if (!first) first = std::move(plan);
          }
  return first;  // none checks out: the executor reports where the arm stops
}

}  // namespace foon::skills::detail
