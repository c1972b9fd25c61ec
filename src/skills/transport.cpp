// Transports: rising, going round the base, arriving above the goal (skill_geometry.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>

#include "skills/skill_geometry.hpp"

namespace foon::skills::detail {

/// Appends a keypoint with a duration from the previous one's pose.
void add(SkillPlan& plan, const Geometry& g, const Eigen::Isometry3d& from_if_first,
         std::string label, const Eigen::Isometry3d& T, GripperCommand gripper, double hold_s,
         SegmentCheck check, double min_duration_s) {
  const Eigen::Isometry3d& from =
      plan.keypoints.empty() ? from_if_first : plan.keypoints.back().T_world_tcp;
  // A turn near 180 deg has no well-defined direction (the path check and the
  // DMP could go opposite ways round): it is made in two halves.
  if (rotation_angle(from.linear(), T.linear()) > g.tuning().max_segment_turn_rad) {
    add(plan, g, from_if_first, label, interpolate_pose(from, T, 0.5));
    add(plan, g, from_if_first, std::move(label), T, gripper, hold_s, check, 0.5 * min_duration_s);
    return;
  }
  Keypoint k;
  k.label = std::move(label);
  k.T_world_tcp = T;
  k.duration_s = std::max(g.duration(from, T), min_duration_s);
  k.gripper_after = gripper;
  k.hold_s = hold_s;
  k.check = check;
  plan.keypoints.push_back(k);
}

/// The current pose moved to height z (tcp), keeping orientation and xy.
Eigen::Isometry3d at_height(const Eigen::Isometry3d& T, double z) {
  Eigen::Isometry3d out = T;
  out.translation().z() = z;
  return out;
}

/// Transport height for the tcp between two tcp positions: clears what lies near the path.
double transport_z(const Geometry& g, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                   const Eigen::Isometry3d& T_world_tcp_now,
                   const std::vector<std::string>& exclude) {
  double hang = g.robot.description().gripper_hang_m;
  double corridor = g.tuning().transport_corridor_m;
  if (g.world.held_object()) {
    const ObjectView* held = g.object(*g.world.held_object());
    if (held) {
      hang = std::max(hang, T_world_tcp_now.translation().z() - g.bottom_z(*held));
      corridor = std::max(corridor, g.footprint_radius(*held) + g.tuning().held_corridor_margin_m);
    }
  }
  const double highest = g.highest_near(from, to, corridor, exclude);
  return std::min(highest + g.tuning().transport_clearance_m + hang,
                  g.table_top_z + g.tuning().transport_cap_m);
}

/// The horizontal route of a transport from tcp position `a` to `b`: the points
/// between them (z left as in `a`). Straight (no points) unless the straight line
/// passes nearer than g.tuning().min_transport_radius_m to the base axis, where the arm
/// cannot follow it (the wrist cannot come near the shoulder: from one end of the
/// table to the other the straight line crosses that region). Then the route
/// follows an arc about the base axis, radius interpolated between the ends' and
/// kept at least g.tuning().min_transport_radius_m, in steps of at most g.tuning().arc_step_rad.
std::vector<Eigen::Vector3d> transport_route(const Geometry& g, const Eigen::Vector3d& a,
                                             const Eigen::Vector3d& b) {
  const Eigen::Vector2d pa = (a - g.p_base).head<2>(), pb = (b - g.p_base).head<2>();
  const Eigen::Vector2d ab = pb - pa;
  if (ab.squaredNorm() < 1e-8) return {};
  const double s = std::clamp(-pa.dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  if (s <= 0.0 || s >= 1.0 || (pa + s * ab).norm() >= g.tuning().min_transport_radius_m) return {};
  const double phi_a = std::atan2(pa.y(), pa.x());
  double turn = std::atan2(pb.y(), pb.x()) - phi_a;
  while (turn > kPi) turn -= 2 * kPi;
  while (turn < -kPi) turn += 2 * kPi;
  const int n = std::max(2, static_cast<int>(std::ceil(std::abs(turn) / g.tuning().arc_step_rad)));
  std::vector<Eigen::Vector3d> route;
  for (int k = 1; k < n; ++k) {
    const double f = double(k) / n;
    const double r =
        std::max(g.tuning().min_transport_radius_m, (1 - f) * pa.norm() + f * pb.norm());
    const double phi = phi_a + f * turn;
    route.emplace_back(g.p_base.x() + r * std::cos(phi), g.p_base.y() + r * std::sin(phi), a.z());
  }
  return route;
}

/// Opens with "rise" to the transport height and "transport" to above `goal` (same
/// orientation as goal, at the transport height), around the base where the
/// straight line would pass too near it (transport_route).
void rise_and_transport(SkillPlan& plan, const Geometry& g, const Eigen::Isometry3d& now,
                        const Eigen::Isometry3d& goal_above,
                        const std::vector<std::string>& exclude, GripperCommand after_rise,
                        double opening_m) {
  std::vector<Eigen::Vector3d> route =
      transport_route(g, now.translation(), goal_above.translation());
  if (route.empty() && g.options.turn_with_azimuth) {
    // Two vias on the straight line: each part then turns the hand by less
    // than a half turn, so that the interpolation keeps the way chosen below.
    for (const double f : {1.0 / 3.0, 2.0 / 3.0})
      route.push_back((1 - f) * now.translation() + f * goal_above.translation());
  }
  double z = std::max(now.translation().z(), goal_above.translation().z());
  {
    Eigen::Vector3d from = now.translation();
    for (std::size_t i = 0; i <= route.size(); ++i) {
      const Eigen::Vector3d to = i < route.size() ? route[i] : goal_above.translation();
      z = std::max(z, transport_z(g, from, to, now, exclude));
      from = to;
    }
  }
  // High above the table the arm reaches less far (about 0.70 m at 0.45 m up for
  // the iiwa with the tool down): a high transport from or to a far cell goes up
  // and in first, and comes down and out at the end.
  auto pulled_in = [&](const Eigen::Isometry3d& T) {
    Eigen::Isometry3d out = at_height(T, z);
    const Eigen::Vector3d radial = horizontal(T.translation() - g.p_base);
    const double r = radial.norm();
    if (z - g.table_top_z > g.tuning().high_transport_m && r > g.tuning().high_reach_m) {
      const Eigen::Vector3d p =
          T.translation() - (r - g.tuning().high_reach_m) * radial.normalized();
      out.translation().head<2>() = p.head<2>();
    }
    return out;
  };
  const Eigen::Isometry3d rise = pulled_in(now);
  const Eigen::Isometry3d arrive = pulled_in(goal_above);
  add(plan, g, now, "rise", rise, after_rise,
      after_rise == GripperCommand::Open ? g.tuning().open_while_rising_hold_s : 0.0);
  plan.keypoints.back().opening_m = opening_m;
  for (std::size_t i = 0; i < route.size(); ++i) {
    // The orientation turns with the arm about the base axis: interpolated in
    // the frame that follows the azimuth (A1 turns, the wrist keeps its pose).
    const double f = double(i + 1) / (route.size() + 1);
    const Eigen::Vector3d ra = horizontal(rise.translation() - g.p_base);
    const Eigen::Vector3d rv = horizontal(route[i] - g.p_base);
    const Eigen::Vector3d rb = horizontal(arrive.translation() - g.p_base);
    const double turn_a = std::atan2(ra.cross(rv).z(), ra.dot(rv));
    const double turn_b = std::atan2(rv.cross(rb).z(), rv.dot(rb));
    const Eigen::Matrix3d Ra = Eigen::AngleAxisd(turn_a, up()).toRotationMatrix() * rise.linear();
    const Eigen::Matrix3d Rb =
        Eigen::AngleAxisd(-turn_b, up()).toRotationMatrix() * arrive.linear();
    Eigen::Isometry3d via = interpolate_pose(pose(Ra, route[i]), pose(Rb, route[i]), f);
    add(plan, g, now, "transport", pulled_in(via));
  }
  add(plan, g, now, "transport", arrive);
  if ((arrive.translation() - at_height(goal_above, z).translation()).norm() > 1e-6)
    add(plan, g, now, "reach",
        at_height(goal_above, std::max(goal_above.translation().z(), z - g.tuning().reach_drop_m)));
}

}  // namespace foon::skills::detail
