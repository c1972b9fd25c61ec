// The pour and sprinkle skills (skill_geometry.hpp). Candidates, in order:
// the source turned about its axis (an upright cylinder held from the top),
// the opening raised above the receiver's rim, the side of the receiver the
// source stands on; the first whose tilt keeps the hand above the rim, the
// tilted body above the neighbours, and whose path the arm can follow.
#include <algorithm>
#include <cmath>
#include <ostream>

#include "skills/skill_geometry.hpp"

namespace foon::skills::detail {
namespace {

/// What every place beside the receiver shares.
struct PourSetup {
  std::string source, receiver;
  const ObjectView* s = nullptr;
  const ObjectView* t = nullptr;
  Eigen::Isometry3d T_world_s = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_tcp_obj = Eigen::Isometry3d::Identity();
  Eigen::Vector3d opening_obj = Eigen::Vector3d::Zero(), bottom_obj = Eigen::Vector3d::Zero();
  Eigen::Vector3d t_c = Eigen::Vector3d::Zero();
  double t_top = 0.0, s_radius = 0.0, t_radius = 0.0, s_below = 0.0;
  Eigen::Matrix3d R_follow = Eigen::Matrix3d::Identity();
  bool side_grasp = false;
  double tilt = 0.0, gap = 0.0, reach_in_m = 0.0;
  std::vector<std::string> not_beneath;
  double contents_top = -1e9;
};

/// One place beside the receiver.
struct PourPlace {
  double turn = 0.0, raise = 0.0;
  Eigen::Vector3d side = Eigen::Vector3d::Zero();
};

PourSetup pour_setup(const std::string& source, const std::string& receiver, const Geometry& g,
                     const Eigen::Isometry3d& now) {
  PourSetup p;
  p.source = source;
  p.receiver = receiver;
  p.s = g.object(source);
  p.t = g.object(receiver);
  p.T_world_s = g.T(source);
  p.T_tcp_obj = g.robot.T_world_tcp().inverse() * p.T_world_s;
  p.opening_obj = Eigen::Vector3d(0, 0, 0.5 * p.s->spec.shape.extents_m().z());
  p.t_c = g.T(receiver).translation();
  p.t_top = g.top_z(*p.t);
  p.s_radius = g.footprint_radius(*p.s);
  p.t_radius = g.footprint_radius(*p.t);
  p.s_below = p.T_world_s.translation().z() - g.bottom_z(*p.s);
  p.R_follow = (upright_cylinder(*p.s) ? follow_azimuth(g, p.T_world_s.translation(), p.t_c)
                                       : Eigen::Matrix3d::Identity()) *
               now.linear();
  p.side_grasp = std::abs(p.R_follow.col(2).z()) <
                 g.tuning().pour_side_grasp_max_cos;  // top and rim grasps point straight down
  p.tilt = p.side_grasp ? g.tuning().pour_tilt_side_grasp_rad : g.tuning().pour_tilt_top_grasp_rad;
  p.gap = p.s_radius + p.t_radius + g.tuning().pour_gap_m;
  p.reach_in_m = p.t->spec.is_container()
                     ? std::max(0.0, 0.5 * p.t->spec.container->opening_m.minCoeff() -
                                         g.tuning().pour_reach_in_m)
                     : 0.0;
  // What lies in the receiver (food put in before) may stand above its rim:
  // the tilted source must pass above it, but not with the margin kept from
  // the neighbours (food may stand a few cm above a bowl's rim).
  p.not_beneath = {source, receiver};
  for (const ObjectView* o : g.contents_of(receiver)) {
    p.not_beneath.push_back(o->spec.name);
    p.contents_top = std::max(p.contents_top, g.top_z(*o));
  }
  // The opening starts a little above the receiver's rim and is raised until the
  // tilted source's body clears the neighbours it swings over (its bottom end
  // lies about the source's length away from the receiver, on the side chosen).
  p.bottom_obj = Eigen::Vector3d(0, 0, -0.5 * p.s->spec.shape.extents_m().z());
  return p;
}

/// The places beside the receiver, in the order they are tried.
std::vector<Candidate<PourPlace>> pour_places(const PourSetup& p, const SkillPlan& plan,
                                              const Geometry& g) {
  const Eigen::Vector3d tx = plan.T_world_target.linear().col(0);
  const Eigen::Vector3d ty = plan.T_world_target.linear().col(1);
  // A held upright cylinder may also be turned about its axis (the hand with it).
  std::vector<double> turns = {0.0};
  if (upright_cylinder(*p.s) && !p.side_grasp)
    turns = {0.0, g.tuning().cylinder_turn_large_rad, -g.tuning().cylinder_turn_large_rad};
  // Candidate places for the source beside the receiver (unit horizontal offsets from it).
  std::vector<Eigen::Vector3d> sides;
  if (p.side_grasp) {
    const Eigen::Vector3d w =
        up().cross(p.R_follow.col(2)).normalized();  // the tilt moves the top along +-w
    sides = {w, -w};
  } else {
    const Eigen::Vector3d d1 = (ty - tx).normalized(), d2 = (-ty - tx).normalized();
    sides = {ty, -ty, -tx, d1, d2, tx, -d2, -d1};
  }
  std::vector<Candidate<PourPlace>> out;
  for (const double turn : turns) {
    for (const double raise : {0.02, 0.05, 0.08, 0.11, 0.14})
      for (std::size_t i = 0; i < sides.size(); ++i)
        out.push_back({"turn " + std::to_string(turn) + " rad, opening " + std::to_string(raise) +
                           " m above the rim, side " + std::to_string(i),
                       PourPlace{turn, raise, sides[i]}});
  }
  return out;
}

/// Where the source stands upright beside the receiver (`pre`) and tilted over it.
struct PourPoses {
  Eigen::Isometry3d pre = Eigen::Isometry3d::Identity(), tilted = Eigen::Isometry3d::Identity();
};

/// Why the place was rejected ("" when the arm can pour from it).
std::string pour_verdict(const PourSetup& p, const PourPlace& place, const Geometry& g,
                         PourPoses& poses, std::string& blocking) {
  const Eigen::Matrix3d R_up = Eigen::AngleAxisd(place.turn, up()).toRotationMatrix() * p.R_follow;
  const Eigen::Vector3d& v = place.side;
  Eigen::Vector3d p_pre_obj = p.t_c + p.gap * v;
  // Upright beside the receiver: its top above the receiver's rim, its bottom
  // above the table and what stands there.
  const double s_above = g.top_z(*p.s) - p.T_world_s.translation().z();
  const double floor_z =
      std::max(g.table_top_z,
               g.highest_near(p_pre_obj, p_pre_obj, p.s_radius + g.tuning().pour_neighbour_margin_m,
                              {p.source, p.receiver}));
  p_pre_obj.z() = std::max(floor_z + g.tuning().pour_above_floor_m + p.s_below,
                           p.t_top + g.tuning().pour_above_rim_m - s_above);
  const Eigen::Vector3d axis =
      p.side_grasp ? Eigen::Vector3d(R_up.col(2)) : up().cross(-v).normalized();
  // The angle whose rotation moves the source's top towards the receiver (-v).
  const double sign =
      (Eigen::AngleAxisd(0.1, axis).toRotationMatrix() * up()).dot(-v) > 0 ? 1.0 : -1.0;
  const Eigen::Matrix3d R_tilt = Eigen::AngleAxisd(sign * p.tilt, axis).toRotationMatrix() * R_up;
  // Into a wide receiver the opening goes no farther than 5 cm inside its
  // rim on the source's side: a shorter swing, the arm farther from what
  // stands round the receiver.
  Eigen::Vector3d p_open = p.t_c + p.reach_in_m * v;
  p_open.z() = p.t_top + place.raise + std::sin(p.tilt) * 0.5 * p.s->spec.shape.extents_m().x();
  const Eigen::Isometry3d pre = pose(R_up, tcp_for_object(p.T_tcp_obj, R_up, p_pre_obj));
  const Eigen::Isometry3d tilted = pose(R_tilt, p_open - R_tilt * (p.T_tcp_obj * p.opening_obj));
  const Eigen::Vector3d body_end = (tilted * p.T_tcp_obj) * p.bottom_obj;
  const double lowest_body_z = std::min(body_end.z(), p_open.z()) - p.s_radius;
  // (Exact footprints: the generous ones put a bottle in the next cell beneath
  // every side of a narrow receiver.)
  const double beneath = g.highest_near(
      p_open, body_end, g.exact_footprint_radius(*p.s) + g.tuning().pour_neighbour_margin_m,
      p.not_beneath, true);
  // The hand (the gripper and the wrist behind the tcp, about 5 cm thick) must
  // stay above the receiver's rim.
  for (double back = 0.0; back <= g.tuning().pour_hand_length_m;
       back += g.tuning().pour_hand_sample_step_m) {
    const Eigen::Vector3d q = tilted.translation() - back * tilted.linear().col(2);
    const double horizontal_distance = (q - p.t_c).head<2>().norm();
    if (horizontal_distance < p.t_radius + g.tuning().pour_hand_rim_margin_m &&
        q.z() - g.tuning().pour_hand_thickness_m < p.t_top + g.tuning().pour_hand_above_rim_m)
      return "hand over rim";
  }
  if (beneath > lowest_body_z - g.tuning().pour_body_clearance_m || p.contents_top > lowest_body_z)
    return "over neighbour";
  // The source keeps pour_clearance_m off the receiver while it tilts and
  // comes back (so that the source does not catch the receiver's rim on the
  // way back).
  PathCollisions collisions;
  collisions.held_clearance_m = g.tuning().pour_clearance_m;
  Eigen::Isometry3d back = pre;  // the untilt ends untilt_rise_m above where the tilt began
  back.translation().z() += g.tuning().untilt_rise_m;
  PathVerdict path;
  if (!path_reachable(g, {pre, tilted, back}, &collisions, &path)) {
    blocking = path.blocking_object;
    return "unreachable: " + path.reason;
  }
  poses = PourPoses{pre, tilted};
  return "";
}

}  // namespace

std::optional<SkillPlan> plan_pour(const pddl::PlanStep& action, Skill skill, const Geometry& g,
                                   const Eigen::Isometry3d& now, std::string& why) {
  const std::string& source = action.args[0];
  const std::string& receiver = action.args[1];
  if (!g.object(source) || !g.object(receiver) || !g.holds(source)) {
    why = "the hand does not hold " + source + " or there is no " + receiver;
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = receiver;
  plan.source = source;
  plan.receiver = receiver;
  plan.T_world_target = *target_frame_with(g, receiver, g.p_base);
  const PourSetup setup = pour_setup(source, receiver, g, now);
  int hand_over_rim = 0, over_neighbour = 0, unreachable = 0;
  PourPoses chosen;
  const SearchOutcome outcome = first_feasible(
      pour_places(setup, plan, g), g.strategy,
      [&](const PourPlace& place) {
        std::string blocking;
        const std::string reason = pour_verdict(setup, place, g, chosen, blocking);
        if (reason.empty()) return Verdict::feasible();
        ++(reason == "hand over rim"    ? hand_over_rim
           : reason == "over neighbour" ? over_neighbour
                                        : unreachable);
        return Verdict::rejected(reason, blocking);
      },
      g.rejected);
  if (!outcome.chosen) {
    if (g.options.trace)
      *g.options.trace << "    pour: of the places tried beside " << receiver << ", "
                       << hand_over_rim << " put the hand over its rim, " << over_neighbour
                       << " the tilted " << source << " over a taller neighbour, " << unreachable
                       << " the arm cannot reach\n";
    why = "IK unreachable: no place beside " + receiver + " from which the arm can tilt " + source;
    return std::nullopt;
  }
  Eigen::Isometry3d pre_above = chosen.pre;
  pre_above.translation().z() += g.tuning().untilt_rise_m;
  // The receiver is not left out of the transport height: the way there may
  // pass over it, and a held source too low sweeps it away.
  rise_and_transport(plan, g, now, pre_above, {source});
  add(plan, g, now, "approach", chosen.pre);
  const double hold =
      g.tuning().pour_hold_s + (skill == Skill::Sprinkle ? g.tuning().sprinkle_extra_hold_s : 0.0);
  add(plan, g, now, "tilt", chosen.tilted, GripperCommand::None, hold, SegmentCheck::Pour,
      g.tuning().pour_tilt_min_duration_s);
  add(plan, g, now, "untilt", pre_above, GripperCommand::None, 0.0, SegmentCheck::None,
      g.tuning().pour_untilt_min_duration_s);
  return plan;
}

}  // namespace foon::skills::detail
