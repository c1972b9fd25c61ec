// Shared geometry of the skills: frames, grasp orientations, what the next action does
// (skill_geometry.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>

#include "skills/skill_geometry.hpp"

namespace foon::skills::detail {

/// R with R * a1 = b1 and R * a2 = b2 (a1 ⟂ a2, b1 ⟂ b2, unit).
Eigen::Matrix3d map_axes(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                         const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) {
  Eigen::Matrix3d A, B;
  A << a1, a2, a1.cross(a2);
  B << b1, b2, b1.cross(b2);
  return B * A.transpose();
}

Eigen::Vector3d horizontal(const Eigen::Vector3d& v) {
  Eigen::Vector3d h(v.x(), v.y(), 0.0);
  return h;
}

Eigen::Isometry3d pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}

double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

bool is_tipped(const ObjectView& object, const Eigen::Isometry3d& T, double upright_min_cos) {
  const bool axis_x =
      object.spec.shape.kind == Shape::Kind::Cylinder && object.spec.shape.axis == Shape::Axis::X;
  const double z_up = T.linear().col(2).dot(up());
  return !axis_x && std::abs(z_up) < upright_min_cos;
}

Eigen::Matrix3d tool_down(const Eigen::Vector3d& closing) {
  const Eigen::Vector3d z = -up();
  const Eigen::Vector3d y = closing.normalized();
  return (Eigen::Matrix3d() << y.cross(z), y, z).finished();
}

/// Tool along `approach` (unit, horizontal) pitched down by `pitch_rad`, closing
/// axis horizontal: a side grasp whose wrist stays above the table.
Eigen::Matrix3d tool_side(const Eigen::Vector3d& approach, double pitch_rad) {
  const Eigen::Vector3d a = approach.normalized();
  const Eigen::Vector3d z = std::cos(pitch_rad) * a - std::sin(pitch_rad) * up();
  const Eigen::Vector3d y = up().cross(a).normalized();
  return (Eigen::Matrix3d() << y.cross(z), y, z).finished();
}

/// `p` moved horizontally onto the object's upright axis (the body axis
/// nearest the world vertical, through its origin) at p's height, when that is
/// more than kLeanShift_m away: a leaning object (one resting against a
/// neighbour) is gripped about its body, not beside it: a bottle leaning
/// 10 deg is 1.8 cm off the vertical through its centre 11 cm up, more than
/// a pad's clearance (7.5 mm each side). Shifts under kLeanShift_m are left, so that an
/// upright object is grasped exactly as before.
Eigen::Vector3d onto_upright_axis(const Eigen::Isometry3d& T_world_obj, const Eigen::Vector3d& p) {
  constexpr double kLeanShift_m = 0.003;
  const Eigen::Matrix3d& R = T_world_obj.linear();
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(R(2, i)) > std::abs(R(2, k))) k = i;
  Eigen::Vector3d axis = R.col(k);
  if (axis.z() < 0) axis = -axis;
  if (axis.z() < 0.5) return p;  // lying: there is no upright axis to follow
  const Eigen::Vector3d c = T_world_obj.translation();
  const Eigen::Vector3d on_axis = c + axis * ((p.z() - c.z()) / axis.z());
  Eigen::Vector3d out = p;
  if ((on_axis - c).head<2>().norm() > kLeanShift_m) out.head<2>() += (on_axis - c).head<2>();
  return out;
}

/// True when the object's long axis (a box's x, a cylinder's axis) is within
/// 45 deg of the vertical.
bool stands_on_end(const ObjectView& o, const Eigen::Isometry3d& T_world_obj) {
  const Shape& shape = o.spec.shape;
  const int long_axis = shape.kind == Shape::Kind::Cylinder && shape.axis == Shape::Axis::Z ? 2 : 0;
  return std::abs(T_world_obj.linear().col(long_axis).z()) > std::cos(kPi / 4);
}

/// The pads' gap to open to before closing on `o` along `closing` (world unit
/// vector): the object's width along it plus 3 cm, at least 4 cm, at most the
/// fingers' reach. A pre-grasp aperture sized to the object keeps the open
/// fingers off its neighbours.
double pregrasp_opening(const Geometry& g, const ObjectView& o, const Eigen::Vector3d& closing) {
  const Eigen::Matrix3d R = g.T(o.spec.name).linear();
  const Shape& shape = o.spec.shape;
  double width = 0.0;
  if (shape.kind == Shape::Kind::Cylinder) {
    const Eigen::Vector3d axis = R.col(shape.axis == Shape::Axis::Z ? 2 : 0);
    const double along = std::abs(closing.normalized().dot(axis));
    width =
        2 * shape.radius_m * std::sqrt(std::max(0.0, 1 - along * along)) + shape.length_m * along;
  } else {
    const Eigen::Vector3d e = shape.extents_m();
    for (int i = 0; i < 3; ++i) width += std::abs(closing.normalized().dot(R.col(i))) * e[i];
  }
  return std::clamp(width + g.tuning().pregrasp_margin_m, g.tuning().pregrasp_min_opening_m,
                    g.robot.max_gripper_opening_m());
}

/// The pads' gap to open to when releasing what the hand holds: 3 cm wider than now.
double release_opening(const Geometry& g) {
  return std::min(g.robot.gripper_opening_m() + g.tuning().release_margin_m,
                  g.robot.max_gripper_opening_m());
}

bool pours_next(const SkillContext& context, const std::string& item) {
  if (!context.next) return false;
  const auto next = skill_of(context.next->action);
  return next && (*next == Skill::Pour || *next == Skill::Sprinkle) &&
         !context.next->args.empty() && context.next->args[0] == item;
}

/// Is the next action a cut with `item` (the knife)?
bool cuts_with_next(const SkillContext& context, const std::string& item) {
  if (!context.next) return false;
  const auto next = skill_of(context.next->action);
  return next && (*next == Skill::Slice || *next == Skill::Dice || *next == Skill::Chop) &&
         !context.next->args.empty() && context.next->args[0] == item;
}

bool inserted_next(const SkillContext& context, const std::string& item) {
  if (!context.next) return false;
  const auto next = skill_of(context.next->action);
  return next && *next == Skill::Insert && !context.next->args.empty() &&
         context.next->args[0] == item;
}

Eigen::Vector3d tcp_for_object(const Eigen::Isometry3d& T_tcp_obj, const Eigen::Matrix3d& R,
                               const Eigen::Vector3d& p_object) {
  return p_object - R * T_tcp_obj.translation();
}

/// Symmetric about the vertical when standing: a z-axis cylinder.
bool upright_cylinder(const ObjectView& o) {
  return o.spec.shape.kind == Shape::Kind::Cylinder && o.spec.shape.axis == Shape::Axis::Z;
}

/// Rotation about world z that aligns a held object's x axis with `direction`,
/// modulo the object's symmetry about its vertical (pi for a box, pi/2 for a box
/// with a square footprint), choosing among the equivalent turns the one nearest
/// `azimuth_turn_rad` (the arm's turn about its base axis from the object to
/// its goal): the hand then keeps nearly its pose relative to the arm, and the
/// wrist and A7 stay as far from their limits as at the grasp.
Eigen::Matrix3d align_yaw(const ObjectView& held, const Eigen::Isometry3d& T_world_obj,
                          double stands_upright_min_cos, const Eigen::Vector3d& direction,
                          double azimuth_turn_rad) {
  if (upright_cylinder(held) || direction.norm() < 1e-9) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d a = horizontal(T_world_obj.linear().col(0));
  if (a.norm() < 1e-6) return Eigen::Matrix3d::Identity();
  const double angle0 = std::atan2(a.normalized().cross(direction.normalized()).z(),
                                   a.normalized().dot(direction.normalized()));
  const Shape& shape = held.spec.shape;
  const bool square = shape.kind == Shape::Kind::Box &&
                      T_world_obj.linear().col(2).cwiseAbs().z() > stands_upright_min_cos &&
                      std::abs(shape.box_size_m.x() - shape.box_size_m.y()) < 0.005;
  const double period = square ? kPi / 2 : kPi;
  const auto wrapped = [](double x) { return std::atan2(std::sin(x), std::cos(x)); };
  double best = angle0;
  for (int k = -4; k <= 4; ++k) {
    const double candidate = angle0 + k * period;
    if (std::abs(wrapped(candidate - azimuth_turn_rad)) <
        std::abs(wrapped(best - azimuth_turn_rad)) - 1e-9)
      best = candidate;
  }
  return Eigen::AngleAxisd(wrapped(best), up()).toRotationMatrix();
}

/// Rotation about world z by the change of azimuth about the robot's base from
/// `from` to `to`: a held upright cylinder may turn freely about its axis, so the
/// hand keeps its pose relative to the arm (as if only A1 turned) and the wrist
/// and A7 stay as far from their limits as at the grasp.
Eigen::Matrix3d follow_azimuth(const Geometry& g, const Eigen::Vector3d& from,
                               const Eigen::Vector3d& to) {
  const Eigen::Vector2d a = (from - g.p_base).head<2>(), b = (to - g.p_base).head<2>();
  if (a.norm() < 1e-6 || b.norm() < 1e-6) return Eigen::Matrix3d::Identity();
  const double angle = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  return Eigen::AngleAxisd(angle, up()).toRotationMatrix();
}

/// The world point of a held object's end farther from the tcp along its long axis.
Eigen::Vector3d far_end_in_object(const ObjectView& held, const Eigen::Isometry3d& T_tcp_obj,
                                  double inset_m) {
  const Shape& s = held.spec.shape;
  const double half = 0.5 * (s.kind == Shape::Kind::Box ? s.box_size_m.x() : s.length_m);
  const Eigen::Vector3d plus(half - inset_m, 0, 0), minus(-(half - inset_m), 0, 0);
  return (T_tcp_obj * plus).norm() > (T_tcp_obj * minus).norm() ? plus : minus;
}

std::optional<Eigen::Isometry3d> target_frame_with(const Geometry& g, const std::string& name,
                                                   const Eigen::Vector3d& p_world_base) {
  return target_frame(g.world, name, p_world_base, g.tuning());
}

}  // namespace foon::skills::detail

namespace foon::skills {

using sim::Shape;

std::optional<Eigen::Isometry3d> target_frame(const WorldQuery& world, const std::string& name,
                                              const Eigen::Vector3d& p_world_base,
                                              const SkillTuning& tuning) {
  Eigen::Vector3d origin, x;
  bool keep_sign = false;
  if (const ObjectView* o = world.object(name)) {
    const Eigen::Isometry3d T = world.T_world_object(name);
    origin = T.translation();
    const Shape& s = o->spec.shape;
    const bool axis_x = s.kind == Shape::Kind::Cylinder && s.axis == Shape::Axis::X;
    if (detail::is_tipped(*o, T, tuning.upright_min_cos)) {
      x = detail::horizontal(T.linear().col(2));
      keep_sign = true;
    } else if (s.kind == Shape::Kind::Box || axis_x) {
      x = detail::horizontal(T.linear().col(0));
    } else {
      x = detail::horizontal(origin - p_world_base);
    }
  } else if (world.scene().find_cell(name)) {
    const Eigen::Isometry3d T = sim::T_world_cell(world.scene(), name);
    origin = T.translation();
    x = detail::horizontal(T.linear().col(0));
  } else {
    return std::nullopt;
  }
  if (x.norm() < 1e-6) x = detail::horizontal(origin - p_world_base);
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
  x.normalize();
  if (!keep_sign && x.dot(detail::horizontal(origin - p_world_base)) < -1e-9) x = -x;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear() << x, detail::up().cross(x), detail::up();
  frame.translation() = origin;
  return frame;
}

}  // namespace foon::skills
