// The insert skill: the held item's free end into a glass (skill_geometry.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>

#include "skills/skill_geometry.hpp"

namespace foon::skills::detail {

/// Where an insert turns the held item's free end down.
enum class InsertTurn { WhereLifted, AboveGlassHigh, AboveGlassLow };

std::optional<SkillPlan> plan_insert_towards(const pddl::PlanStep& action, const Geometry& g,
                                             const Eigen::Isometry3d& now, const Eigen::Vector3d& u,
                                             InsertTurn turn_where, std::string& why) {
  const std::string& item = action.args[0];
  const std::string& glass = action.args[1];
  const ObjectView* held = g.object(item);
  const ObjectView* c = g.object(glass);
  if (!held || !c || !g.holds(item)) {
    why = "the hand does not hold " + item + " or there is no " + glass;
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = glass;
  plan.receiver = glass;  // the held celery goes into it
  plan.T_world_target = *target_frame_with(g, glass, g.p_base);
  const Eigen::Isometry3d T_tcp_obj = g.robot.T_world_tcp().inverse() * g.T(item);
  const Eigen::Vector3d end_obj = far_end_in_object(*held, T_tcp_obj, 0.0);
  const Eigen::Vector3d e_tcp = (T_tcp_obj.linear() * end_obj.normalized()).normalized();
  const Eigen::Vector3d glass_c = g.T(glass).translation();
  // Free end down, the tool horizontal along u.
  Eigen::Vector3d e_perp = e_tcp - e_tcp.dot(Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d R = map_axes(e_perp.normalized(), Eigen::Vector3d::UnitZ(), -up(), u);
  const Eigen::Vector3d end_tcp = T_tcp_obj * end_obj;  // the free end in the tcp frame
  const double glass_top = g.top_z(*c);
  const InnerVolume inner = inner_volume(c->spec);
  const double inner_bottom = g.T(glass).translation().z() + inner.bottom_z_m;
  const double hang = -(R * end_tcp).z();
  // Turn free end down where it is, high enough that the end clears everything.
  Eigen::Vector3d p_turn = now.translation();
  p_turn.z() = std::min(
      std::max(
          g.highest_near(now.translation(), glass_c, g.tuning().insert_turn_corridor_m, {item}) +
              g.tuning().insert_turn_clearance_m + hang,
          now.translation().z()),
      g.table_top_z + g.tuning().transport_cap_m + g.tuning().insert_turn_above_cap_m);
  Eigen::Vector3d p_above = glass_c - R * end_tcp;
  p_above.z() = glass_top + g.tuning().insert_above_rim_m + hang;
  if (turn_where == InsertTurn::AboveGlassHigh) {
    // Carried as held (turned with the base azimuth), turned over the glass.
    const Eigen::Vector3d p_high(p_above.x(), p_above.y(), p_turn.z());
    const Eigen::Matrix3d R_carry = follow_azimuth(g, now.translation(), p_high) * now.linear();
    add(plan, g, now, "rise", pose(now.linear(), p_turn));
    add(plan, g, now, "transport", pose(R_carry, p_high));
    add(plan, g, now, "turn", pose(R, p_high));
  } else if (turn_where == InsertTurn::AboveGlassLow) {
    // Carried as held, only as high as the item lying in the hand needs (an
    // ordinary transport), and turned just above the glass: a glass at the far
    // edge of the reach cannot be reached 0.5 m above the table.
    const Eigen::Vector3d p_low(p_above.x(), p_above.y(),
                                p_above.z() + g.tuning().insert_carry_above_m);
    const Eigen::Matrix3d R_carry = follow_azimuth(g, now.translation(), p_low) * now.linear();
    rise_and_transport(plan, g, now, pose(R_carry, p_low), {item});
    add(plan, g, now, "turn", pose(R, plan.keypoints.back().T_world_tcp.translation()));
  } else {
    add(plan, g, now, "turn", pose(R, p_turn));
    add(plan, g, now, "transport", pose(R, Eigen::Vector3d(p_above.x(), p_above.y(), p_turn.z())));
  }
  add(plan, g, now, "above", pose(R, p_above));
  Eigen::Vector3d p_in = p_above;
  p_in.z() = inner_bottom + g.tuning().insert_above_bottom_m + hang;
  add(plan, g, now, "insert", pose(R, p_in), GripperCommand::Open, g.tuning().release_hold_s,
      SegmentCheck::None, g.tuning().insert_min_duration_s);
  plan.keypoints.back().opening_m = release_opening(g);
  Eigen::Isometry3d back = pose(R, p_in - g.tuning().insert_retreat_m * u);
  add(plan, g, now, "retreat", back);
  add(plan, g, now, "clear",
      at_height(back,
                std::max(back.translation().z(), glass_top + g.tuning().insert_clear_above_rim_m)));
  return plan;
}

/// The held item hanging from the hand, its free end `end_tcp` (tcp frame)
/// along the tool axis (a celery picked standing on an end, by its top):
/// carried so, the end over the glass, lowered into it, released, and the
/// hand goes straight up.
SkillPlan plan_insert_hanging(const pddl::PlanStep& action, const Geometry& g,
                              const Eigen::Isometry3d& now, const Eigen::Vector3d& end_tcp,
                              double yaw_rad) {
  const std::string& item = action.args[0];
  const std::string& glass = action.args[1];
  const ObjectView* c = g.object(glass);
  SkillPlan plan;
  plan.target = glass;
  plan.receiver = glass;
  plan.T_world_target = *target_frame_with(g, glass, g.p_base);
  const Eigen::Vector3d glass_c = g.T(glass).translation();
  // The end straight below the tcp: the hand's turn that makes it so, then
  // the base azimuth's turn from here to the glass and `yaw_rad` about the vertical.
  const Eigen::Vector3d end_world = (now.linear() * end_tcp).normalized();
  const Eigen::Matrix3d R_level =
      Eigen::Quaterniond::FromTwoVectors(end_world, -up()).toRotationMatrix();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_rad, up()).toRotationMatrix() *
                            follow_azimuth(g, now.translation(), glass_c) * R_level * now.linear();
  const double hang = -(R * end_tcp).z();
  const double glass_top = g.top_z(*c);
  const double inner_bottom = glass_c.z() + inner_volume(c->spec).bottom_z_m;
  Eigen::Vector3d p_above = glass_c - R * end_tcp;
  p_above.z() = glass_top + g.tuning().insert_above_rim_m + hang;
  rise_and_transport(plan, g, now,
                     pose(R, p_above + Eigen::Vector3d(0, 0, g.tuning().insert_carry_above_m)),
                     {item});
  add(plan, g, now, "above", pose(R, p_above));
  Eigen::Vector3d p_in = p_above;
  p_in.z() = inner_bottom + g.tuning().insert_above_bottom_m + hang;
  add(plan, g, now, "insert", pose(R, p_in), GripperCommand::Open, g.tuning().release_hold_s,
      SegmentCheck::None, g.tuning().insert_min_duration_s);
  plan.keypoints.back().opening_m = release_opening(g);
  add(plan, g, now, "retreat",
      pose(R, Eigen::Vector3d(p_in.x(), p_in.y(), p_in.z() + g.tuning().insert_retreat_m)));
  const double clear_z = std::max(p_in.z() + g.tuning().insert_retreat_m,
                                  glass_top + hang + g.tuning().insert_hanging_clear_m);
  add(plan, g, now, "clear", pose(R, Eigen::Vector3d(p_in.x(), p_in.y(), clear_z)));
  return plan;
}

/// For the rejections: a direction as its horizontal components.
std::string describe_direction(const Eigen::Vector3d& d) {
  return "(" + std::to_string(d.x()) + ", " + std::to_string(d.y()) + ")";
}

const char* insert_turn_name(InsertTurn turn) {
  switch (turn) {
    case InsertTurn::WhereLifted:
      return "turned where lifted";
    case InsertTurn::AboveGlassHigh:
      return "turned high above the glass";
    case InsertTurn::AboveGlassLow:
      return "turned just above the glass";
  }
  return "";
}

/// Inserts the held item's free end into the glass with the tool horizontal:
/// pointing away from the robot, else towards it, else to either side or
/// diagonally away; turned where it was lifted, else carried as held and
/// turned high over the glass, else carried lower and turned just above it;
/// the first whose whole tcp path the arm can follow.
std::optional<SkillPlan> plan_insert(const pddl::PlanStep& action, const Geometry& g,
                                     const Eigen::Isometry3d& now, std::string& why) {
  const ObjectView* c = g.object(action.args.at(1));
  if (!c) {
    why = "there is no " + action.args.at(1);
    return std::nullopt;
  }
  const ObjectView* held = g.object(action.args.at(0));
  if (held && g.holds(action.args[0])) {
    const Eigen::Isometry3d T_tcp_obj = g.robot.T_world_tcp().inverse() * g.T(action.args[0]);
    const Eigen::Vector3d end_tcp = T_tcp_obj * far_end_in_object(*held, T_tcp_obj, 0.0);
    if (std::abs(end_tcp.normalized().z()) > std::cos(g.tuning().insert_hanging_max_angle_rad)) {
      // Hanging from the hand along the tool axis: the tool cannot be turned
      // horizontal with the end down; lowered into the glass as held.
      for (const double yaw : {0.0, kPi / 2, -kPi / 2, kPi})
        if (SkillPlan plan = plan_insert_hanging(action, g, now, end_tcp, yaw);
            arm_follows(g, now, plan, "hanging, turned " + std::to_string(yaw) + " rad"))
          return plan;
      return plan_insert_hanging(action, g, now, end_tcp, 0.0);  // none checks out: the first
    }
  }
  const Eigen::Vector3d u = g.radial(g.T(action.args[1]).translation());
  const Eigen::Vector3d side = up().cross(u);
  std::optional<SkillPlan> first;
  const Eigen::Vector3d d1 = (u + side).normalized(), d2 = (u - side).normalized();
  for (const InsertTurn turn_where :
       {InsertTurn::WhereLifted, InsertTurn::AboveGlassHigh, InsertTurn::AboveGlassLow})
    for (const Eigen::Vector3d& direction :
         {u, Eigen::Vector3d(-u), side, Eigen::Vector3d(-side), d1, d2}) {
      std::optional<SkillPlan> plan =
          plan_insert_towards(action, g, now, direction, turn_where, why);
      if (!plan) return plan;
      if (arm_follows(
              g, now, *plan,
              "tool along " + describe_direction(direction) + ", " + insert_turn_name(turn_where)))
        return plan;
      if (!first) first = std::move(plan);
    }
  return first;  // none checks out: the executor reports where the arm stops
}

}  // namespace foon::skills::detail
