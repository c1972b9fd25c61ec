// The place skills: place-small/long/wide, place-on-board, place-in-container (skill_geometry.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>

#include "skills/skill_geometry.hpp"

namespace foon::skills::detail {

/// Release at `p_object` (the held object's origin), then back off and up.
void place_at(SkillPlan& plan, const Geometry& g, const Eigen::Isometry3d& now,
              const Eigen::Matrix3d& R_tcp, const Eigen::Vector3d& p_tcp,
              const std::vector<std::string>& exclude) {
  const Eigen::Isometry3d T_release = pose(R_tcp, p_tcp);
  Eigen::Isometry3d above = T_release;
  above.translation().z() += g.tuning().place_above_m;
  rise_and_transport(plan, g, now, above, exclude);
  add(plan, g, now, "lower", above);
  add(plan, g, now, "release", T_release, GripperCommand::Open, g.tuning().release_hold_s,
      SegmentCheck::None, g.tuning().release_min_duration_s);
  plan.keypoints.back().opening_m = release_opening(g);
  Eigen::Isometry3d back = T_release;
  back.translation() -= g.tuning().release_retreat_m * R_tcp.col(2);
  add(plan, g, now, "retreat", back);
  Eigen::Isometry3d high = back;
  high.translation().z() = std::max(back.translation().z() + g.tuning().clear_rise_m,
                                    g.highest_near(back.translation(), back.translation(),
                                                   g.tuning().place_clear_corridor_m, {}) +
                                        g.tuning().place_clear_above_m);
  add(plan, g, now, "clear", high);
}

std::optional<SkillPlan> plan_place(const pddl::PlanStep& action, Skill skill, const Geometry& g,
                                    const Eigen::Isometry3d& now, std::string& why) {
  const std::string& item = action.args[0];
  const std::string& where = action.args[1];
  const ObjectView* held = g.object(item);
  if (!held || !g.holds(item)) {
    why = "the hand does not hold " + item;
    return std::nullopt;
  }
  const auto frame = target_frame_with(g, where, g.p_base);
  if (!frame) {
    why = "no cell or object " + where + " in the world";
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = where;
  plan.T_world_target = *frame;
  const Eigen::Isometry3d T_world_obj = g.T(item);
  const Eigen::Isometry3d T_tcp_obj = g.robot.T_world_tcp().inverse() * T_world_obj;
  const double half_below =
      T_world_obj.translation().z() - g.bottom_z(*held);  // origin above its lowest point
  const Eigen::Matrix3d turn = follow_azimuth(g, T_world_obj.translation(), frame->translation());
  const Eigen::Matrix3d R =
      (upright_cylinder(*held) &&
               T_world_obj.linear().col(2).z() > g.tuning().stands_upright_min_cos
           ? turn
           : align_yaw(*held, T_world_obj, g.tuning().stands_upright_min_cos,
                       frame->linear().col(0),
                       Eigen::AngleAxisd(turn).angle() * Eigen::AngleAxisd(turn).axis().z())) *
      now.linear();
  Eigen::Vector3d p_obj = frame->translation();
  switch (skill) {
    case Skill::Place:
      p_obj.z() = g.table_top_z + half_below + g.tuning().place_gap_m;
      break;
    case Skill::PlaceOnBoard: {
      const ObjectView* board = g.object(where);
      const double board_top = g.top_z(*board);
      // The free spot of the board farthest from what already lies on it.
      const Eigen::Vector3d bx = frame->linear().col(0), by = frame->linear().col(1);
      const Eigen::Vector3d board_size = board->spec.shape.extents_m();
      double best = -1.0;
      Eigen::Vector3d best_p = p_obj;
      for (double u : {0.0, -g.tuning().board_spot_x_ratio, g.tuning().board_spot_x_ratio}) {
        for (double v : {0.0, -g.tuning().board_spot_y_ratio, g.tuning().board_spot_y_ratio}) {
          const Eigen::Vector3d p =
              frame->translation() + u * board_size.x() * bx + v * board_size.y() * by;
          double nearest = 1.0;
          for (const ObjectView& o : g.world.objects()) {
            if (o.spec.name == item || o.spec.name == where) continue;
            const Eigen::Vector3d c = g.T(o.spec.name).translation();
            if (std::abs(c.z() - board_top) > g.tuning().board_neighbour_height_m) continue;
            nearest = std::min(nearest, (horizontal(c - p)).norm() - g.footprint_radius(o));
          }
          if (nearest > best + 1e-9) {
            best = nearest;
            best_p = p;
          }
        }
      }
      p_obj = best_p;
      p_obj.z() = board_top + half_below + g.tuning().place_gap_m;
      break;
    }
    case Skill::PlaceInContainer: {
      const ObjectView* c = g.object(where);
      p_obj.z() = g.top_z(*c) + half_below + g.tuning().place_in_container_gap_m;
      break;
    }
    default:
      break;
  }
  SkillPlan first = plan;
  place_at(first, g, now, R, tcp_for_object(T_tcp_obj, R, p_obj), {item, where});
  // A held upright cylinder may be set down turned about its axis, a box by its
  // symmetry (a half turn, a quarter turn when its footprint is square): the
  // first turn whose path is free of collisions and reachable.
  if (arm_follows(g, now, first, "set down as held")) return first;
  std::vector<double> turns;
  if (upright_cylinder(*held) &&
      T_world_obj.linear().col(2).z() > g.tuning().stands_upright_min_cos) {
    turns = {g.tuning().cylinder_turn_large_rad, -g.tuning().cylinder_turn_large_rad,
             g.tuning().cylinder_turn_small_rad, -g.tuning().cylinder_turn_small_rad};
  } else if (held->spec.shape.kind == Shape::Kind::Box &&
             T_world_obj.linear().col(2).cwiseAbs().z() > g.tuning().stands_upright_min_cos) {
    turns = {kPi};
    if (std::abs(held->spec.shape.box_size_m.x() - held->spec.shape.box_size_m.y()) <
        g.tuning().square_footprint_tolerance_m)
      turns = {kPi / 2, -kPi / 2, kPi};
  }
  for (const double yaw : turns) {
    const Eigen::Matrix3d R_turned = Eigen::AngleAxisd(yaw, up()).toRotationMatrix() * R;
    SkillPlan candidate = plan;
    place_at(candidate, g, now, R_turned, tcp_for_object(T_tcp_obj, R_turned, p_obj),
             {item, where});
    if (arm_follows(g, now, candidate, "turned " + std::to_string(yaw) + " rad")) return candidate;
  }
  return first;
}

}  // namespace foon::skills::detail
