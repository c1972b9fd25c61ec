// The stir skill (skill_geometry.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>

#include "skills/skill_geometry.hpp"

namespace foon::skills::detail {

std::optional<SkillPlan> plan_stir_towards(const pddl::PlanStep& action, const Geometry& g,
                                           const Eigen::Isometry3d& now,
                                           const Eigen::Vector3d* heading, double tilt_change_rad,
                                           double nearer_m, std::string& why) {
  const std::string& spoon = action.args[0];
  const std::string& container = action.args[1];
  const ObjectView* s = g.object(spoon);
  const ObjectView* c = g.object(container);
  if (!s || !c || !g.holds(spoon) || !c->spec.is_container()) {
    why = "the hand does not hold " + spoon + " or " + container + " is not a container";
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = container;
  plan.receiver = container;
  plan.source = spoon;
  plan.T_world_target = *target_frame_with(g, container, g.p_base);
  const Eigen::Isometry3d T_tcp_obj = g.robot.T_world_tcp().inverse() * g.T(spoon);
  const Eigen::Vector3d tip_obj = far_end_in_object(*s, T_tcp_obj, g.tuning().stir_tip_inset_m);
  const Eigen::Vector3d tip_now = now * (T_tcp_obj * tip_obj);
  const Eigen::Vector3d d_now = (tip_now - now.translation()).normalized();
  Eigen::Vector3d h = heading ? *heading : horizontal(d_now);
  if (h.norm() < 1e-3) h = g.radial(g.T(container).translation());
  h.normalize();
  const InnerVolume inner = inner_volume(c->spec);
  const bool narrow = inner.size_m.x() < g.tuning().stir_narrow_width_m;
  const double angle =
      (narrow ? g.tuning().stir_dip_narrow_rad : g.tuning().stir_dip_wide_rad) + tilt_change_rad;
  const Eigen::Vector3d d_goal = std::cos(angle) * h - std::sin(angle) * up();
  // The hand turns about the vertical until the spoon points along h, then
  // pitches it down: the tool stays in the vertical plane through the spoon,
  // pointing away from the tip (the shortest rotation from the spoon's present
  // direction would roll the tool sideways when h is not that direction).
  const Eigen::Vector3d h_now = horizontal(d_now);
  const double yaw = h_now.norm() > 1e-3 ? std::atan2(h_now.cross(h).z(), h_now.dot(h)) : 0.0;
  const Eigen::Matrix3d R_yaw = Eigen::AngleAxisd(yaw, up()).toRotationMatrix();
  const Eigen::Matrix3d R =
      Eigen::Quaterniond::FromTwoVectors(R_yaw * d_now, d_goal).toRotationMatrix() * R_yaw *
      now.linear();
  const Eigen::Vector3d c_pos = g.T(container).translation();
  const double inner_bottom = c_pos.z() + inner.bottom_z_m;
  const double top = g.top_z(*c);
  // The tip in the middle, or (wide containers) nearer the robot.
  Eigen::Vector3d tip_goal =
      c_pos -
      std::min(nearer_m, std::max(0.0, 0.5 * inner.size_m.x() - g.tuning().stir_wall_margin_m)) *
          g.radial(c_pos);
  tip_goal.z() = inner_bottom + (narrow ? g.tuning().stir_tip_above_bottom_narrow_m
                                        : g.tuning().stir_tip_above_bottom_wide_m);
  // Food lying in the container (whole pieces put in before) is stirred from
  // just above, not pushed down into: the tip stays inside, above the contents.
  if (!narrow) {
    double contents_top = -1e9;
    for (const ObjectView* o : g.contents_of(container))
      contents_top = std::max(contents_top, g.top_z(*o));
    tip_goal.z() = std::clamp(contents_top + g.tuning().stir_above_contents_m, tip_goal.z(),
                              top - g.tuning().stir_below_rim_m);
  }
  const Eigen::Vector3d tip_tcp = T_tcp_obj * tip_obj;
  const Eigen::Vector3d p_dip = tip_goal - R * tip_tcp;
  Eigen::Vector3d tip_above = tip_goal;
  tip_above.z() = top + g.tuning().stir_above_rim_m;
  const Eigen::Vector3d p_above = tip_above - R * tip_tcp;
  rise_and_transport(plan, g, now, pose(R, p_above), {spoon, container});
  add(plan, g, now, "above", pose(R, p_above));
  add(plan, g, now, "dip", pose(R, p_dip), GripperCommand::None, 0.0, SegmentCheck::Stir,
      g.tuning().stir_dip_min_duration_s);
  SkillRhythm rhythm;
  rhythm.after_segment = plan.keypoints.size() - 1;
  rhythm.period_s = g.tuning().stir_period_s;
  rhythm.duration_s = g.tuning().stir_duration_s;
  const double radius = narrow ? g.tuning().stir_radius_narrow_m : g.tuning().stir_radius_wide_m;
  const int samples = 100;
  rhythm.tcp_positions_world.resize(samples, 3);
  for (int i = 0; i < samples; ++i) {
    const double phi = 2 * kPi * i / samples;
    const Eigen::Vector3d p =
        p_dip + radius * Eigen::Vector3d(std::cos(phi) - 1.0, std::sin(phi), 0.0);
    rhythm.tcp_positions_world.row(i) = p.transpose();
  }
  plan.rhythm = rhythm;
  add(plan, g, now, "lift", pose(R, p_above), GripperCommand::None, 0.0, SegmentCheck::None,
      g.tuning().stir_lift_min_duration_s);
  add(plan, g, now, "clear", pose(R, p_above + Eigen::Vector3d(0, 0, g.tuning().clear_rise_m)));
  // Held as it was picked (turned with the azimuth), so that the next
  // transport starts from an ordinary pose; the tip swings up, out of the way.
  // Level: the spoon's axis horizontal again even if this stir began tilted
  // (a stir repeated after one that stopped part-way).
  const Eigen::Vector3d d_level =
      horizontal(d_now).norm() > 1e-3 ? horizontal(d_now).normalized() : h;
  const Eigen::Matrix3d R_level =
      Eigen::Quaterniond::FromTwoVectors(d_now, d_level).toRotationMatrix() * now.linear();
  add(plan, g, now, "level",
      pose(follow_azimuth(g, now.translation(), p_above) * R_level,
           p_above + Eigen::Vector3d(0, 0, g.tuning().level_rise_m)));
  return plan;
}

/// Stirs with the spoon's tip pointing (horizontally) the way it points now,
/// else away from the robot, towards it, to either side or diagonally, the spoon dipped
/// as steeply as the container needs, then 20 deg flatter, then 15 deg
/// steeper, its tip in the middle, then (wide containers) 5 cm nearer the
/// robot: the first whose whole tcp path the arm can follow.
std::optional<SkillPlan> plan_stir(const pddl::PlanStep& action, const Geometry& g,
                                   const Eigen::Isometry3d& now, std::string& why) {
  std::optional<SkillPlan> first = plan_stir_towards(action, g, now, nullptr, 0.0, 0.0, why);
  if (!first) return first;
  if (arm_follows(g, now, *first, "the spoon's heading now")) return first;
  const ObjectView* c = g.object(action.args.at(1));
  const Eigen::Vector3d u = g.radial(g.T(c->spec.name).translation());
  const Eigen::Vector3d side = up().cross(u);
  for (const double nearer_m : {0.0, g.tuning().stir_nearer_m})
    for (const double tilt_change :
         {0.0, -g.tuning().stir_flatter_rad, g.tuning().stir_steeper_rad})
      for (const Eigen::Vector3d& h :
           {u, Eigen::Vector3d(-u), side, Eigen::Vector3d(-side), Eigen::Vector3d(u + side),
            Eigen::Vector3d(u - side), Eigen::Vector3d(-u + side), Eigen::Vector3d(-u - side)}) {
        std::optional<SkillPlan> plan =
            plan_stir_towards(action, g, now, &h, tilt_change, nearer_m, why);
        if (plan && arm_follows(g, now, *plan,
                                "heading (" + std::to_string(h.x()) + ", " + std::to_string(h.y()) +
                                    "), tilt " + std::to_string(tilt_change) + " rad, " +
                                    std::to_string(nearer_m) + " m nearer"))
          return plan;
      }
  return first;  // none checks out: the executor reports where the arm stops
}

}  // namespace foon::skills::detail
