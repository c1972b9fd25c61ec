// The cut skills: slice, dice, chop (skill_geometry.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>

#include "skills/skill_geometry.hpp"

namespace foon::skills::detail {

/// A cut with the held knife turned by `yaw_rad` about the vertical from how it
/// is held now (the hand on another side of the food).
std::optional<SkillPlan> plan_cut_turned(const pddl::PlanStep& action, Skill skill,
                                         const Geometry& g, const Eigen::Isometry3d& now,
                                         double yaw_rad, std::string& why) {
  const std::string& knife = action.args[0];
  const std::string& food = action.args[1];
  const std::string& board = action.args[2];
  const ObjectView* k = g.object(knife);
  const ObjectView* f = g.object(food);
  const ObjectView* b = g.object(board);
  if (!k || !f || !b || !g.holds(knife)) {
    why = "the hand does not hold " + knife + " or there is no " + food + " / " + board;
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = food;
  plan.receiver = food;
  plan.source = board;
  plan.pass_through = food;
  plan.T_world_target = *target_frame_with(g, food, g.p_base);
  const Eigen::Isometry3d T_tcp_obj = g.robot.T_world_tcp().inverse() * g.T(knife);
  Eigen::Vector3d blade_obj = far_end_in_object(*k, T_tcp_obj, g.tuning().cut_point_inset_m);
  blade_obj.z() = -0.5 * k->spec.shape.extents_m().z();
  const Eigen::Vector3d blade_tcp = T_tcp_obj * blade_obj;
  // The knife lies flat in the hand, gripped near its handle end: it cuts with the
  // far end dipped g.tuning().cut_pitch_rad, so that the hand stays above the board and what
  // stands beside it.
  const Eigen::Matrix3d R_level =
      Eigen::AngleAxisd(yaw_rad, up()).toRotationMatrix() * now.linear();
  const Eigen::Vector3d reach = horizontal(R_level * blade_tcp);
  Eigen::Matrix3d R = R_level;
  if (reach.norm() > 1e-6)
    R = Eigen::AngleAxisd(g.tuning().cut_pitch_rad, up().cross(reach.normalized()))
            .toRotationMatrix() *
        R_level;
  const Eigen::Vector3d f_c = g.T(food).translation();
  const double f_top = g.top_z(*f);
  const double b_top = g.top_z(*b);
  const Eigen::Vector3d ty = plan.T_world_target.linear().col(1);
  const Eigen::Vector3d tx = plan.T_world_target.linear().col(0);
  const int strokes = skill == Skill::Dice ? 3 : 2;
  const Eigen::Vector3d stroke_dir = f->spec.category == SizeCategory::Long ? tx : ty;
  Eigen::Vector3d blade_pre = f_c;
  blade_pre.z() = f_top + g.tuning().cut_above_food_m;
  const Eigen::Vector3d p_pre = blade_pre - R * blade_tcp;
  rise_and_transport(plan, g, now, pose(R, p_pre), {knife, food, board});
  add(plan, g, now, "above", pose(R, p_pre));
  for (int i = 0; i < strokes; ++i) {
    const double offset = (i - 0.5 * (strokes - 1)) * g.tuning().cut_stroke_spacing_m;
    Eigen::Vector3d blade_cut = f_c + offset * stroke_dir;
    // The dipped tip just above the board.
    blade_cut.z() = b_top + g.tuning().cut_above_board_m +
                    (g.tuning().cut_point_inset_m + g.tuning().cut_tip_beyond_point_m) *
                        std::sin(g.tuning().cut_pitch_rad);
    Eigen::Vector3d blade_up = blade_cut;
    blade_up.z() = f_top + g.tuning().cut_stroke_rise_m;
    add(plan, g, now, "cut", pose(R, blade_cut - R * blade_tcp), GripperCommand::None, 0.0,
        SegmentCheck::Cut, g.tuning().cut_stroke_min_duration_s);
    add(plan, g, now, "up", pose(R, blade_up - R * blade_tcp), GripperCommand::None, 0.0,
        SegmentCheck::None, g.tuning().cut_up_min_duration_s);
  }
  // Level the knife again while rising: it is set down flat.
  const Eigen::Vector3d blade_clear =
      blade_pre + Eigen::Vector3d(0, 0, g.tuning().cut_clear_rise_m);
  add(plan, g, now, "clear", pose(R_level, blade_clear - R_level * blade_tcp));
  return plan;
}

/// Cuts with the knife as it is held, else turned a quarter turn either way,
/// an eighth, or half a turn about the food (the hand and the knife's body on
/// another side of it, clear of a tall neighbour): the first whose whole tcp
/// path the arm can follow without touching anything (a knife held towards
/// the robot can sweep what stands in front of the board).
std::optional<SkillPlan> plan_cut(const pddl::PlanStep& action, Skill skill, const Geometry& g,
                                  const Eigen::Isometry3d& now, std::string& why) {
  std::optional<SkillPlan> first = plan_cut_turned(action, skill, g, now, 0.0, why);
  if (!first || arm_follows(g, now, *first, "the knife as held")) return first;
  for (const double yaw : {kPi / 2, -kPi / 2, kPi / 4, -kPi / 4, 3 * kPi / 4, -3 * kPi / 4}) {
    std::optional<SkillPlan> plan = plan_cut_turned(action, skill, g, now, yaw, why);
    if (plan && arm_follows(g, now, *plan, "the knife turned " + std::to_string(yaw) + " rad"))
      return plan;
  }
  return first;  // none checks out: the executor reports where the arm stops
}

}  // namespace foon::skills::detail
