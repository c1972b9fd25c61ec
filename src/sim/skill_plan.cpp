// plan_skill(): keypoints of the micro skills from the Bullet world's geometry.
#include "foon/sim/skill_plan.hpp"
#include "foon/sim/tcp_motion.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <algorithm>
#include <ostream>
#include <cmath>
#include <limits>
#include <map>

#include "foon/motion/inverse_kinematics.hpp"
#include "foon/sim/bullet_robot.hpp"
#include "foon/sim/bullet_world.hpp"
#include "sim/shape_extent.hpp"

namespace foon::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGripperHang_m = 0.045;    // tcp to the lowest point of the empty gripper
constexpr double kMaxOpening_m = 0.080;     // widest object the fingers close on (0.085 - margin)
constexpr double kPlaceGap_m = 0.004;       // bottom above the surface when released
constexpr double kPadReach_m = 0.019;       // pads extend this far along the tool axis from the tcp
constexpr double kTransportCap_m = 0.45;    // highest tcp above the table top
constexpr double kHighTransport_m = 0.25;   // a tcp this high above the table ...
constexpr double kHighReach_m = 0.60;
constexpr double kCutPitch_rad = 0.44;      // 25 deg: the knife's far end down while cutting
constexpr double kCutPointInset_m = 0.015;  // the cutting point of the blade, from the knife's far end
constexpr double kArmClearance_m = 0.002;      // planned arm links keep this far from everything
constexpr double kPourClearance_m = 0.01;      // a tilting source keeps this far from the receiver
constexpr double kUntiltRise_m = 0.03;         // the untilt ends this much above where the tilt began
constexpr double kCylinderYawCandidates_rad[] = {1.571, -1.571, 0.785, -0.785};  // besides 0
constexpr double kLongGraspRoll_rad = 0.44;      // a long item's grasp may lean this far about its axis
constexpr double kCutWristMargin_rad = 0.35;     // a knife grasp leaving A7 nearer its limit is swapped before a cut
constexpr double kCylinderGraspLean_rad = 0.35;  // a top grasp of an upright cylinder may lean this far
constexpr double kMaxSegmentTurn_rad = 2.4;   // a segment turning farther is split in two
constexpr double kRotateGraspPitch_rad = 0.87;  // grasp 40 deg from vertical; 40 deg below horizontal once the object stands       // ... stays this close to the base axis (horizontally)
constexpr double kMinTransportRadius_m = 0.50;  // transports keep the tcp this far from the base axis
constexpr double kArcStep_rad = 0.35;           // ... along an arc in steps of at most 20 deg
constexpr double kSideGraspPitch_rad = 0.52;  // side grasps point 30 deg down: the wrist clears the table

using Keypoint = SkillKeypoint;

Eigen::Vector3d up() { return Eigen::Vector3d::UnitZ(); }

/// R with R * a1 = b1 and R * a2 = b2 (a1 ⟂ a2, b1 ⟂ b2, unit).
Eigen::Matrix3d map_axes(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2, const Eigen::Vector3d& b1,
                         const Eigen::Vector3d& b2) {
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

bool is_tipped(const WorldObject& object, const Eigen::Isometry3d& T) {
  const bool axis_x = object.spec.shape.kind == Shape::Kind::Cylinder &&
                      object.spec.shape.axis == Shape::Axis::X;
  const double z_up = T.linear().col(2).dot(up());
  return !axis_x && std::abs(z_up) < 0.7;
}

struct Geometry {
  const BulletWorld& world;
  const BulletRobot& robot;
  const SkillPlanOptions& options;
  Eigen::Vector3d p_base;
  double table_top_z;
  /// Where the path checks count the objects they found in the way (name ->
  /// rejected samples); none: not counted.
  std::map<std::string, int>* path_blockers = nullptr;

  const WorldObject* object(const std::string& name) const { return world.object(name); }
  bool holds(const std::string& name) const { return world.held_object() == name; }
  /// The objects whose origin lies in the container's inner volume (up to
  /// 1 cm below its inner bottom), other than the container and the held
  /// object; none when `container` is not one.
  std::vector<const WorldObject*> contents_of(const std::string& container) const {
    std::vector<const WorldObject*> out;
    const WorldObject* c = object(container);
    if (!c || !c->spec.is_container()) return out;
    const InnerVolume inner = inner_volume(c->spec);
    const Eigen::Isometry3d T_container_world = T(container).inverse();
    for (const WorldObject& o : world.objects())
      if (o.spec.name != container && !holds(o.spec.name) &&
          inner.contains(T_container_world * T(o.spec.name).translation(), 0.01))
        out.push_back(&o);
    return out;
  }
  double top_z(const WorldObject& o) const { return support_point_world(*o.body, up()).z(); }
  double bottom_z(const WorldObject& o) const { return support_point_world(*o.body, -up()).z(); }
  Eigen::Isometry3d T(const std::string& name) const { return world.T_world_object(name); }
  Eigen::Vector3d radial(const Eigen::Vector3d& p) const {
    Eigen::Vector3d r = horizontal(p - p_base);
    if (r.norm() < 1e-6) r = Eigen::Vector3d::UnitX();
    return r.normalized();
  }
  /// Horizontal radius of an object's footprint (bounding circle).
  /// Radius (m) of a vertical cylinder about the object's origin that holds its
  /// footprint, from the world AABB (generous: its half diagonal).
  double footprint_radius(const WorldObject& o) const {
    const Eigen::AlignedBox3d box = world_aabb(*o.body);
    return 0.5 * std::hypot(box.sizes().x(), box.sizes().y());
  }
  /// The same, exact for an upright cylinder or box.
  double exact_footprint_radius(const WorldObject& o) const {
    const Shape& shape = o.spec.shape;
    if (T(o.spec.name).linear().col(2).z() > 0.98) {
      if (shape.kind == Shape::Kind::Cylinder && shape.axis == Shape::Axis::Z) return shape.radius_m;
      if (shape.kind == Shape::Kind::Box) return 0.5 * std::hypot(shape.box_size_m.x(), shape.box_size_m.y());
    }
    return footprint_radius(o);
  }
  /// Highest top near the straight path a -> b (xy), other than the excluded objects.
  double highest_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double corridor_m,
                      const std::vector<std::string>& exclude, bool exact_footprints = false) const {
    double highest = table_top_z;
    const Eigen::Vector2d a2 = a.head<2>(), b2 = b.head<2>();
    for (const WorldObject& o : world.objects()) {
      if (std::find(exclude.begin(), exclude.end(), o.spec.name) != exclude.end()) continue;
      if (holds(o.spec.name)) continue;
      const Eigen::Vector2d c = T(o.spec.name).translation().head<2>();
      const Eigen::Vector2d ab = b2 - a2;
      const double s = ab.squaredNorm() > 1e-12 ? std::clamp((c - a2).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      const double d = (a2 + s * ab - c).norm();
      if (d < corridor_m + (exact_footprints ? exact_footprint_radius(o) : footprint_radius(o)))
        highest = std::max(highest, top_z(o));
    }
    return highest;
  }
  double duration(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to) const {
    const double d = (to.translation() - from.translation()).norm();
    const double a = rotation_angle(from.linear(), to.linear());
    return std::max({options.min_duration_s, d / options.speed_m_s, a / options.turn_speed_rad_s});
  }
};

/// Can the arm follow the straight tcp path through `poses` (position linearly,
/// orientation by slerp), starting from an IK solution of the first pose found
/// from the current configuration (a few restarts)? Samples every 1 cm / 3 deg,
/// each solved warm-started from the previous sample; a sample whose solution
/// jumps by more than 0.08 rad in a joint counts as unreachable (the arm would
/// have to swing through another configuration). With `collisions`, every
/// sample after the first is also checked for collisions of the arm and the
/// held object (BulletRobot::collisions_at).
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

/// The IK of the plan checks: the skill posture in the null space, a few
/// restarts, 0.1 mm / 1 mrad.
IkOptions planning_ik_options(const Geometry& g) {
  IkOptions options;
  options.posture = g.options.posture.size() == static_cast<Eigen::Index>(g.robot.arm().dof()) ? g.options.posture
                                                                    : skill_posture(g.robot.arm());
  options.max_restarts = 6;
  options.max_iterations = 60;
  options.position_tolerance_m = 1e-4;
  options.orientation_tolerance_rad = 1e-3;
  return options;
}

bool path_reachable(const Geometry& g, const std::vector<Eigen::Isometry3d>& poses,
                    const PathCollisions* collisions = nullptr) {
  if (poses.empty()) return true;
  IkOptions options = planning_ik_options(g);
  IkSolver first(g.robot.arm(), options);
  const Eigen::Isometry3d T_base_world = g.robot.T_world_base().inverse();
  Eigen::VectorXd q = g.robot.arm_positions();
  g.robot.arm().clamp_to_limits(q);  // the simulated joints may stand a hair past a limit
  std::ostream* trace = g.options.trace;
  if (!first.solve(T_base_world * poses.front(), q).converged) {
    if (trace) *trace << "    path check: IK finds no solution for the first pose\n";
    return false;
  }
  options.max_restarts = 0;
  options.max_iterations = 30;
  IkSolver along(g.robot.arm(), options);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const double d = (poses[i].translation() - poses[i - 1].translation()).norm();
    const double a = rotation_angle(poses[i - 1].linear(), poses[i].linear());
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(d / 0.01, a / 0.05))));
    for (int k = 1; k <= n; ++k) {
      const Eigen::VectorXd q_before = q;
      if (!along.solve(T_base_world * interpolate_pose(poses[i - 1], poses[i], double(k) / n), q).converged)
      {
        if (trace) *trace << "    path check: IK does not converge towards pose " << i << " of " << poses.size() - 1
                          << " (sample " << k << "/" << n << ")\n";
        return false;
      }
      if ((q - q_before).cwiseAbs().maxCoeff() > 0.08) {
        if (trace) *trace << "    path check: the arm would swing to another configuration towards pose " << i
                          << " of " << poses.size() - 1 << " (sample " << k << "/" << n << ")\n";
        return false;
      }
      if (collisions && g.options.check_collisions) {
        ArmCollisionQuery query;
        if (i >= collisions->target_held_from) query.links_may_touch = collisions->target;
        query.fingers_may_touch = collisions->target;
        query.held_may_touch = collisions->held_may_touch;
        query.held_clearance_m = collisions->held_clearance_m;
        query.check_fingers = true;
        query.clearance_m = kArmClearance_m;
        if (i < collisions->finger_opening_m.size() && collisions->finger_opening_m[i] > 0)
          query.finger_opening_m = collisions->finger_opening_m[i];
        const std::vector<std::string> touching = g.robot.collisions_at(q, query);
        if (!touching.empty()) {
          if (g.path_blockers)
            for (const std::string& entry : touching)
              if (const std::string name = contact_object(entry); !name.empty()) ++(*g.path_blockers)[name];
          if (trace) *trace << "    path check: " << touching.front() << " towards pose " << i << " of "
                            << poses.size() - 1 << " (sample " << k << "/" << n << ")\n";
          return false;
        }
      }
    }
  }
  return true;
}

/// How far (rad) the last joint (the wrist's roll, which a half turn of the
/// hand about the tool axis changes by pi) of the arm's IK solution for a tcp
/// pose (from the current configuration, a few restarts) stays from its
/// limits; nullopt when the pose is unreachable.
std::optional<double> wrist_roll_margin_at(const Geometry& g, const Eigen::Isometry3d& T_world_tcp) {
  IkSolver ik(g.robot.arm(), planning_ik_options(g));
  Eigen::VectorXd q = g.robot.arm_positions();
  g.robot.arm().clamp_to_limits(q);
  if (!ik.solve(g.robot.T_world_base().inverse() * T_world_tcp, q).converged) return std::nullopt;
  const Eigen::VectorXd& lo = g.robot.arm().position_min();
  const Eigen::VectorXd& hi = g.robot.arm().position_max();
  const Eigen::Index last = q.size() - 1;
  return std::min(q[last] - lo[last], hi[last] - q[last]);
}

/// Can the arm reach the tcp pose (IK from the current configuration, a few restarts)?
bool reachable(const Geometry& g, const Eigen::Isometry3d& T_world_tcp) { return path_reachable(g, {T_world_tcp}); }

/// Can the arm follow the plan's keypoints from the tcp pose `now` (path_reachable)?
bool arm_follows(const Geometry& g, const Eigen::Isometry3d& now, const SkillPlan& plan) {
  std::vector<Eigen::Isometry3d> path{now};
  for (const SkillKeypoint& k : plan.keypoints) path.push_back(k.T_world_tcp);
  PathCollisions collisions;
  collisions.target = {plan.target};
  collisions.held_may_touch = {plan.receiver, plan.pass_through};
  // What lies inside the receiver (food being mixed) is stirred through.
  for (const WorldObject* o : g.contents_of(plan.receiver)) collisions.held_may_touch.push_back(o->spec.name);
  for (std::size_t i = 0; i < plan.keypoints.size(); ++i)
    if (plan.keypoints[i].gripper_after == GripperCommand::Close) {
      collisions.target_held_from = i + 2;  // the pose after the grasp's (path[0] is now)
      break;
    }
  // The fingers as the plan opens them (after a close they are checked as
  // opened before it: wider than on the object, so on the safe side).
  collisions.finger_opening_m.assign(path.size(), 0.0);
  double opening = 0.0;
  for (std::size_t i = 0; i < plan.keypoints.size(); ++i) {
    collisions.finger_opening_m[i + 1] = opening;
    const SkillKeypoint& k = plan.keypoints[i];
    if (k.gripper_after == GripperCommand::Open)
      opening = k.opening_m > 0 ? k.opening_m : g.robot.max_gripper_opening_m();
  }
  return path_reachable(g, path, &collisions);
}

/// Appends a keypoint with a duration from the previous one's pose.
void add(SkillPlan& plan, const Geometry& g, const Eigen::Isometry3d& from_if_first, std::string label,
         const Eigen::Isometry3d& T, GripperCommand gripper = GripperCommand::None, double hold_s = 0.0,
         SegmentCheck check = SegmentCheck::None, double min_duration_s = 0.0) {
  const Eigen::Isometry3d& from = plan.keypoints.empty() ? from_if_first : plan.keypoints.back().T_world_tcp;
  // A turn near 180 deg has no well-defined direction (the path check and the
  // DMP could go opposite ways round): it is made in two halves.
  if (rotation_angle(from.linear(), T.linear()) > kMaxSegmentTurn_rad) {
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
                   const Eigen::Isometry3d& T_world_tcp_now, const std::vector<std::string>& exclude) {
  double hang = kGripperHang_m;
  double corridor = 0.06;
  if (g.world.held_object()) {
    const WorldObject* held = g.object(*g.world.held_object());
    if (held) {
      hang = std::max(hang, T_world_tcp_now.translation().z() - g.bottom_z(*held));
      corridor = std::max(corridor, g.footprint_radius(*held) + 0.03);
    }
  }
  const double highest = g.highest_near(from, to, corridor, exclude);
  return std::min(highest + g.options.clearance_m + hang, g.table_top_z + kTransportCap_m);
}

/// The horizontal route of a transport from tcp position `a` to `b`: the points
/// between them (z left as in `a`). Straight (no points) unless the straight line
/// passes nearer than kMinTransportRadius_m to the base axis, where the arm
/// cannot follow it (the wrist cannot come near the shoulder: from one end of the
/// table to the other the straight line crosses that region). Then the route
/// follows an arc about the base axis, radius interpolated between the ends' and
/// kept at least kMinTransportRadius_m, in steps of at most kArcStep_rad.
std::vector<Eigen::Vector3d> transport_route(const Geometry& g, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector2d pa = (a - g.p_base).head<2>(), pb = (b - g.p_base).head<2>();
  const Eigen::Vector2d ab = pb - pa;
  if (ab.squaredNorm() < 1e-8) return {};
  const double s = std::clamp(-pa.dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  if (s <= 0.0 || s >= 1.0 || (pa + s * ab).norm() >= kMinTransportRadius_m) return {};
  const double phi_a = std::atan2(pa.y(), pa.x());
  double turn = std::atan2(pb.y(), pb.x()) - phi_a;
  while (turn > kPi) turn -= 2 * kPi;
  while (turn < -kPi) turn += 2 * kPi;
  const int n = std::max(2, static_cast<int>(std::ceil(std::abs(turn) / kArcStep_rad)));
  std::vector<Eigen::Vector3d> route;
  for (int k = 1; k < n; ++k) {
    const double f = double(k) / n;
    const double r = std::max(kMinTransportRadius_m, (1 - f) * pa.norm() + f * pb.norm());
    const double phi = phi_a + f * turn;
    route.emplace_back(g.p_base.x() + r * std::cos(phi), g.p_base.y() + r * std::sin(phi), a.z());
  }
  return route;
}

/// Opens with "rise" to the transport height and "transport" to above `goal` (same
/// orientation as goal, at the transport height), around the base where the
/// straight line would pass too near it (transport_route).
void rise_and_transport(SkillPlan& plan, const Geometry& g, const Eigen::Isometry3d& now,
                        const Eigen::Isometry3d& goal_above, const std::vector<std::string>& exclude,
                        GripperCommand after_rise = GripperCommand::None, double opening_m = 0.0) {
  std::vector<Eigen::Vector3d> route = transport_route(g, now.translation(), goal_above.translation());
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
    if (z - g.table_top_z > kHighTransport_m && r > kHighReach_m) {
      const Eigen::Vector3d p = T.translation() - (r - kHighReach_m) * radial.normalized();
      out.translation().head<2>() = p.head<2>();
    }
    return out;
  };
  const Eigen::Isometry3d rise = pulled_in(now);
  const Eigen::Isometry3d arrive = pulled_in(goal_above);
  add(plan, g, now, "rise", rise, after_rise, after_rise == GripperCommand::Open ? 0.3 : 0.0);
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
    const Eigen::Matrix3d Rb = Eigen::AngleAxisd(-turn_b, up()).toRotationMatrix() * arrive.linear();
    Eigen::Isometry3d via = interpolate_pose(pose(Ra, route[i]), pose(Rb, route[i]), f);
    add(plan, g, now, "transport", pulled_in(via));
  }
  add(plan, g, now, "transport", arrive);
  if ((arrive.translation() - at_height(goal_above, z).translation()).norm() > 1e-6)
    add(plan, g, now, "reach", at_height(goal_above, std::max(goal_above.translation().z(), z - 0.10)));
}

/// Tool pointing down with the closing axis along `closing` (horizontal unit).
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
bool stands_on_end(const WorldObject& o, const Eigen::Isometry3d& T_world_obj) {
  const Shape& shape = o.spec.shape;
  const int long_axis = shape.kind == Shape::Kind::Cylinder && shape.axis == Shape::Axis::Z ? 2 : 0;
  return std::abs(T_world_obj.linear().col(long_axis).z()) > std::cos(kPi / 4);
}

enum class Grasp { Top, Side, Rim };

/// The pads' gap to open to before closing on `o` along `closing` (world unit
/// vector): the object's width along it plus 3 cm, at least 4 cm, at most the
/// fingers' reach. A pre-grasp aperture sized to the object keeps the open
/// fingers off its neighbours.
double pregrasp_opening(const Geometry& g, const WorldObject& o, const Eigen::Vector3d& closing) {
  const Eigen::Matrix3d R = g.T(o.spec.name).linear();
  const Shape& shape = o.spec.shape;
  double width = 0.0;
  if (shape.kind == Shape::Kind::Cylinder) {
    const Eigen::Vector3d axis = R.col(shape.axis == Shape::Axis::Z ? 2 : 0);
    const double along = std::abs(closing.normalized().dot(axis));
    width = 2 * shape.radius_m * std::sqrt(std::max(0.0, 1 - along * along)) + shape.length_m * along;
  } else {
    const Eigen::Vector3d e = shape.extents_m();
    for (int i = 0; i < 3; ++i) width += std::abs(closing.normalized().dot(R.col(i))) * e[i];
  }
  return std::clamp(width + 0.03, 0.04, g.robot.max_gripper_opening_m());
}

/// The pads' gap to open to when releasing what the hand holds: 3 cm wider than now.
double release_opening(const Geometry& g) {
  return std::min(g.robot.gripper_opening_m() + 0.03, g.robot.max_gripper_opening_m());
}

bool pours_next(const SkillContext& context, const std::string& item) {
  if (!context.next) return false;
  const auto next = skill_of(context.next->action);
  return next && (*next == Skill::Pour || *next == Skill::Sprinkle) && !context.next->args.empty() &&
         context.next->args[0] == item;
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
  return next && *next == Skill::Insert && !context.next->args.empty() && context.next->args[0] == item;
}

std::optional<SkillPlan> plan_pick(const pddl::PlanStep& action, const SkillContext& context,
                                   const Geometry& g, const Eigen::Isometry3d& now, std::string& why) {
  const std::string& name = action.args[0];
  const WorldObject* o = g.object(name);
  if (!o) {
    why = "no object " + name + " in the world";
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = name;
  plan.T_world_target = *target_frame(g.world, name, g.p_base);
  const Eigen::Isometry3d T_obj = g.T(name);
  const Eigen::Vector3d c = T_obj.translation();
  Eigen::Vector3d x = plan.T_world_target.linear().col(0);
  Eigen::Vector3d y = plan.T_world_target.linear().col(1);
  const double top = g.top_z(*o), bottom = g.bottom_z(*o);
  const Shape& shape = o->spec.shape;
  const bool cylinder_z = shape.kind == Shape::Kind::Cylinder && shape.axis == Shape::Axis::Z;
  const double width = cylinder_z ? 2 * shape.radius_m : 0.0;
  Grasp grasp = Grasp::Top;
  if (o->spec.is_container() && cylinder_z && width > kMaxOpening_m) grasp = Grasp::Rim;
  else if (o->spec.is_container() && cylinder_z && pours_next(context, name) && g.options.side_grasps)
    grasp = Grasp::Side;

  Eigen::Isometry3d T_grasp = Eigen::Isometry3d::Identity();
  Eigen::Vector3d long_shift = Eigen::Vector3d::Zero();  // a long item is grasped near one end
  switch (grasp) {
    case Grasp::Top: {
      Eigen::Vector3d p(c.x(), c.y(), 0.0);
      // A long item lying is grasped near one end; one standing on an end
      // (fallen against a container) at
      // its top, like a bottle.
      const bool long_item = o->spec.category == SizeCategory::Long && !stands_on_end(*o, T_obj);
      if (long_item && is_tipped(*o, T_obj) && shape.kind == Shape::Kind::Box) {
        // Lying on a side (its z horizontal): the target frame's x is that z;
        // the grasp goes along the long axis all the same, away from the base.
        x = horizontal(T_obj.linear().col(0));
        if (x.norm() > 1e-6) {
          x.normalize();
          if (x.dot(horizontal(c - g.p_base)) < 0) x = -x;
          y = up().cross(x);
        } else {
          x = plan.T_world_target.linear().col(0);
        }
      }
      if (long_item) {
        const double half = 0.5 * (shape.kind == Shape::Kind::Box ? shape.box_size_m.x() : shape.length_m);
        const double along = half - 0.035;
        long_shift = (inserted_next(context, name) ? along : -along) * x;
        p += long_shift;
      }
      // Pads reach down to just above the support, and grip the upper part of tall objects.
      const double grip_depth = std::min(0.03, 0.5 * (top - bottom));
      p.z() = std::max(top - grip_depth, bottom + 0.002 + kPadReach_m);
      T_grasp = pose(tool_down(y), onto_upright_axis(T_obj, p));
      break;
    }
    case Grasp::Side: {
      // Fingers around the body, the tool horizontal: first towards the robot's centre
      // line, then the other way, then away from the robot; the first the arm reaches.
      const double h = top - bottom;
      const Eigen::Vector3d r = g.radial(c);
      const double lateral = (c - g.p_base).dot(y) >= 0 ? -1.0 : 1.0;
      bool found = false;
      for (const Eigen::Vector3d& a : {Eigen::Vector3d(lateral * y), Eigen::Vector3d(-lateral * y), r}) {
        Eigen::Vector3d p = c - 0.005 * a;
        p.z() = bottom + std::min(h - 0.03, std::max(0.035, 0.55 * h));
        const Eigen::Isometry3d candidate = pose(tool_side(a, kSideGraspPitch_rad), p);
        Eigen::Isometry3d back = candidate;
        back.translation() -= 0.08 * candidate.linear().col(2);
        if (reachable(g, candidate) && reachable(g, back)) {
          T_grasp = candidate;
          found = true;
          break;
        }
      }
      if (!found) {
        Eigen::Vector3d p(c.x(), c.y(), top - std::min(0.03, 0.5 * h));
        T_grasp = pose(tool_down(y), onto_upright_axis(T_obj, p));
      }
      break;
    }
    case Grasp::Rim: {
      const Eigen::Vector3d r = g.radial(c);
      const double wall = o->spec.container->wall_thickness_m;
      Eigen::Vector3d p = c - (shape.radius_m - 0.5 * wall) * r;
      p.z() = top - 0.012;
      T_grasp = pose(tool_down(r), p);
      break;
    }
  }
  // The fingers are symmetric: of the two hand orientations that close along
  // the same line, the one nearer the hand's orientation now (less turning,
  // A7 farther from its limits) -- unless the other leaves A7 much farther
  // from its limits (a container about to be poured from: the
  // wrist must still turn: with A7 0.4 rad from its limit a source cannot
  // be tilted over the receiver).
  Eigen::Isometry3d T_flipped = T_grasp;
  T_flipped.linear() = T_grasp.linear() * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  if (grasp != Grasp::Side && rotation_angle(now.linear(), T_flipped.linear()) <
                                  rotation_angle(now.linear(), T_grasp.linear()))
    std::swap(T_grasp, T_flipped);
  // A knife about to cut: the cut turns the hand a quarter or an eighth turn
  // either way to find a free path, so a grasp leaving A7 (nearly) at a
  // limit is swapped for the other (with A7 at its limit no cut candidate
  // passes the checks). Only then: otherwise the grasp nearer the hand's
  // orientation cuts as well.
  const bool pours = pours_next(context, name);
  if (grasp != Grasp::Side && (pours || cuts_with_next(context, name))) {
    const std::optional<double> margin = wrist_roll_margin_at(g, T_grasp);
    const std::optional<double> margin_flipped = wrist_roll_margin_at(g, T_flipped);
    const bool near_limit = pours || !margin || *margin < kCutWristMargin_rad;
    if (margin_flipped && (!margin || (near_limit && *margin_flipped > *margin + 0.3))) std::swap(T_grasp, T_flipped);
  }
  const auto plan_with = [&](const Eigen::Isometry3d& T) {
    SkillPlan out = plan;
    Eigen::Isometry3d above = T;
    above.translation() -= 0.08 * T.linear().col(2);  // back along the approach
    const double opening = grasp == Grasp::Rim
                               ? std::min(o->spec.container->wall_thickness_m + 0.05, g.robot.max_gripper_opening_m())
                               : pregrasp_opening(g, *o, T.linear().col(1));
    rise_and_transport(out, g, now, above, {name}, GripperCommand::Open, opening);
    add(out, g, now, "approach", above);
    add(out, g, now, "grasp", T, GripperCommand::Close, 0.6, SegmentCheck::None, 0.8);
    // Lift until the object's bottom clears its neighbours.
    const double hang = T.translation().z() - bottom;
    const double neighbours = g.highest_near(c, c, g.footprint_radius(*o) + 0.04, {name});
    const double lift_z = std::max(T.translation().z() + 0.08, neighbours + 0.03 + hang);
    add(out, g, now, "lift", at_height(T, std::min(lift_z, g.table_top_z + kTransportCap_m)));
    return out;
  };
  SkillPlan first = plan_with(T_grasp);
  if (grasp == Grasp::Side || arm_follows(g, now, first)) return first;
  if (SkillPlan other = plan_with(T_flipped); arm_follows(g, now, other)) return other;
  if (grasp != Grasp::Top) return first;
  // A long item other than a knife about to cut may be grasped at its other
  // end (the open fingers may touch a neighbour at one end).
  const bool cuts_next = context.next && [&] {
    const auto next = skill_of(context.next->action);
    return next && (*next == Skill::Slice || *next == Skill::Dice || *next == Skill::Chop);
  }();
  if (long_shift.norm() > 0) {
    // ... and the hand may lean up to 25 deg to either side about the item's
    // axis, so that the palm (12 cm across) clears a tall neighbour.
    std::vector<Eigen::Isometry3d> alternatives;
    for (const double end : {0.0, -2.0}) {
      if (end != 0.0 && cuts_next) continue;
      for (const double roll : {0.0, kLongGraspRoll_rad, -kLongGraspRoll_rad}) {
        if (end == 0.0 && roll == 0.0) continue;
        Eigen::Isometry3d T = T_grasp;
        T.translation() += end * long_shift + Eigen::Vector3d(0, 0, roll != 0.0 ? 0.006 : 0.0);
        T.linear() = Eigen::AngleAxisd(roll, x).toRotationMatrix() * T_grasp.linear();
        alternatives.push_back(T);
      }
    }
    for (const Eigen::Isometry3d& T : alternatives) {
      SkillPlan candidate = plan_with(T);
      if (arm_follows(g, now, candidate)) return candidate;
    }
  }
  // An upright cylinder may be grasped from any side: the first closing
  // direction whose path is free of collisions and reachable; then the same
  // with the hand leaning 20 deg about the closing axis (either way), so that
  // the wrist clears a tall neighbour.
  if (!cylinder_z) return first;
  for (const double lean : {0.0, kCylinderGraspLean_rad, -kCylinderGraspLean_rad}) {
    for (const double yaw : {0.0, kCylinderYawCandidates_rad[0], kCylinderYawCandidates_rad[1],
                             kCylinderYawCandidates_rad[2], kCylinderYawCandidates_rad[3]}) {
      if (lean == 0.0 && yaw == 0.0) continue;  // tried first
      Eigen::Isometry3d T = T_grasp;
      T.linear() = Eigen::AngleAxisd(yaw, up()).toRotationMatrix() * T_grasp.linear() *
                   Eigen::AngleAxisd(lean, Eigen::Vector3d::UnitY()).toRotationMatrix();
      if (lean != 0.0) T.translation().z() += 0.008;  // the leaning pads' lower corners
      SkillPlan candidate = plan_with(T);
      if (arm_follows(g, now, candidate)) return candidate;
    }
  }
  return first;
}

/// Where the tcp must be for the held object's origin to be at `p_object`, with tcp rotation R.
Eigen::Vector3d tcp_for_object(const Eigen::Isometry3d& T_tcp_obj, const Eigen::Matrix3d& R,
                               const Eigen::Vector3d& p_object) {
  return p_object - R * T_tcp_obj.translation();
}

/// Symmetric about the vertical when standing: a z-axis cylinder.
bool upright_cylinder(const WorldObject& o) {
  return o.spec.shape.kind == Shape::Kind::Cylinder && o.spec.shape.axis == Shape::Axis::Z;
}

/// Rotation about world z that aligns a held object's x axis with `direction`,
/// modulo the object's symmetry about its vertical (pi for a box, pi/2 for a box
/// with a square footprint), choosing among the equivalent turns the one nearest
/// `azimuth_turn_rad` (the arm's turn about its base axis from the object to
/// its goal): the hand then keeps nearly its pose relative to the arm, and the
/// wrist and A7 stay as far from their limits as at the grasp.
Eigen::Matrix3d align_yaw(const WorldObject& held, const Eigen::Isometry3d& T_world_obj,
                          const Eigen::Vector3d& direction, double azimuth_turn_rad = 0.0) {
  if (upright_cylinder(held) || direction.norm() < 1e-9) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d a = horizontal(T_world_obj.linear().col(0));
  if (a.norm() < 1e-6) return Eigen::Matrix3d::Identity();
  const double angle0 =
      std::atan2(a.normalized().cross(direction.normalized()).z(), a.normalized().dot(direction.normalized()));
  const Shape& shape = held.spec.shape;
  const bool square = shape.kind == Shape::Kind::Box && T_world_obj.linear().col(2).cwiseAbs().z() > 0.95 &&
                      std::abs(shape.box_size_m.x() - shape.box_size_m.y()) < 0.005;
  const double period = square ? kPi / 2 : kPi;
  const auto wrapped = [](double x) { return std::atan2(std::sin(x), std::cos(x)); };
  double best = angle0;
  for (int k = -4; k <= 4; ++k) {
    const double candidate = angle0 + k * period;
    if (std::abs(wrapped(candidate - azimuth_turn_rad)) < std::abs(wrapped(best - azimuth_turn_rad)) - 1e-9)
      best = candidate;
  }
  return Eigen::AngleAxisd(wrapped(best), up()).toRotationMatrix();
}

/// Rotation about world z by the change of azimuth about the robot's base from
/// `from` to `to`: a held upright cylinder may turn freely about its axis, so the
/// hand keeps its pose relative to the arm (as if only A1 turned) and the wrist
/// and A7 stay as far from their limits as at the grasp.
Eigen::Matrix3d follow_azimuth(const Geometry& g, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector2d a = (from - g.p_base).head<2>(), b = (to - g.p_base).head<2>();
  if (a.norm() < 1e-6 || b.norm() < 1e-6) return Eigen::Matrix3d::Identity();
  const double angle = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  return Eigen::AngleAxisd(angle, up()).toRotationMatrix();
}

/// Release at `p_object` (the held object's origin), then back off and up.
void place_at(SkillPlan& plan, const Geometry& g, const Eigen::Isometry3d& now, const Eigen::Matrix3d& R_tcp,
              const Eigen::Vector3d& p_tcp, const std::vector<std::string>& exclude, double hold_s = 0.5) {
  const Eigen::Isometry3d T_release = pose(R_tcp, p_tcp);
  Eigen::Isometry3d above = T_release;
  above.translation().z() += 0.06;
  rise_and_transport(plan, g, now, above, exclude);
  add(plan, g, now, "lower", above);
  add(plan, g, now, "release", T_release, GripperCommand::Open, hold_s, SegmentCheck::None, 0.6);
  plan.keypoints.back().opening_m = release_opening(g);
  Eigen::Isometry3d back = T_release;
  back.translation() -= 0.06 * R_tcp.col(2);
  add(plan, g, now, "retreat", back);
  Eigen::Isometry3d high = back;
  high.translation().z() = std::max(back.translation().z() + 0.05,
                                    g.highest_near(back.translation(), back.translation(), 0.06, {}) + 0.08);
  add(plan, g, now, "clear", high);
}

std::optional<SkillPlan> plan_place(const pddl::PlanStep& action, Skill skill, const Geometry& g,
                                    const Eigen::Isometry3d& now, std::string& why) {
  const std::string& item = action.args[0];
  const std::string& where = action.args[1];
  const WorldObject* held = g.object(item);
  if (!held || !g.holds(item)) {
    why = "the hand does not hold " + item;
    return std::nullopt;
  }
  const auto frame = target_frame(g.world, where, g.p_base);
  if (!frame) {
    why = "no cell or object " + where + " in the world";
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = where;
  plan.T_world_target = *frame;
  const Eigen::Isometry3d T_world_obj = g.T(item);
  const Eigen::Isometry3d T_tcp_obj = g.robot.T_world_tcp().inverse() * T_world_obj;
  const double half_below = T_world_obj.translation().z() - g.bottom_z(*held);  // origin above its lowest point
  const Eigen::Matrix3d turn = follow_azimuth(g, T_world_obj.translation(), frame->translation());
  const Eigen::Matrix3d R = (upright_cylinder(*held) && T_world_obj.linear().col(2).z() > 0.95
                                 ? turn
                                 : align_yaw(*held, T_world_obj, frame->linear().col(0),
                                             Eigen::AngleAxisd(turn).angle() * Eigen::AngleAxisd(turn).axis().z())) *
                            now.linear();
  Eigen::Vector3d p_obj = frame->translation();
  switch (skill) {
    case Skill::Place:
      p_obj.z() = g.table_top_z + half_below + kPlaceGap_m;
      break;
    case Skill::PlaceOnBoard: {
      const WorldObject* board = g.object(where);
      const double board_top = g.top_z(*board);
      // The free spot of the board farthest from what already lies on it.
      const Eigen::Vector3d bx = frame->linear().col(0), by = frame->linear().col(1);
      const Eigen::Vector3d board_size = board->spec.shape.extents_m();
      double best = -1.0;
      Eigen::Vector3d best_p = p_obj;
      for (double u : {0.0, -0.3, 0.3}) {
        for (double v : {0.0, -0.25, 0.25}) {
          const Eigen::Vector3d p = frame->translation() + u * board_size.x() * bx + v * board_size.y() * by;
          double nearest = 1.0;
          for (const WorldObject& o : g.world.objects()) {
            if (o.spec.name == item || o.spec.name == where) continue;
            const Eigen::Vector3d c = g.T(o.spec.name).translation();
            if (std::abs(c.z() - board_top) > 0.15) continue;
            nearest = std::min(nearest, (horizontal(c - p)).norm() - g.footprint_radius(o));
          }
          if (nearest > best + 1e-9) {
            best = nearest;
            best_p = p;
          }
        }
      }
      p_obj = best_p;
      p_obj.z() = board_top + half_below + kPlaceGap_m;
      break;
    }
    case Skill::PlaceInContainer: {
      const WorldObject* c = g.object(where);
      p_obj.z() = g.top_z(*c) + half_below + 0.015;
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
  if (arm_follows(g, now, first)) return first;
  std::vector<double> turns;
  if (upright_cylinder(*held) && T_world_obj.linear().col(2).z() > 0.95) {
    turns.assign(std::begin(kCylinderYawCandidates_rad), std::end(kCylinderYawCandidates_rad));
  } else if (held->spec.shape.kind == Shape::Kind::Box && T_world_obj.linear().col(2).cwiseAbs().z() > 0.95) {
    turns = {kPi};
    if (std::abs(held->spec.shape.box_size_m.x() - held->spec.shape.box_size_m.y()) < 0.005)
      turns = {kPi / 2, -kPi / 2, kPi};
  }
  for (const double yaw : turns) {
    const Eigen::Matrix3d R_turned = Eigen::AngleAxisd(yaw, up()).toRotationMatrix() * R;
    SkillPlan candidate = plan;
    place_at(candidate, g, now, R_turned, tcp_for_object(T_tcp_obj, R_turned, p_obj), {item, where});
    if (arm_follows(g, now, candidate)) return candidate;
  }
  return first;
}

/// The world point of a held object's end farther from the tcp along its long axis.
Eigen::Vector3d far_end_in_object(const WorldObject& held, const Eigen::Isometry3d& T_tcp_obj, double inset_m) {
  const Shape& s = held.spec.shape;
  const double half = 0.5 * (s.kind == Shape::Kind::Box ? s.box_size_m.x() : s.length_m);
  const Eigen::Vector3d plus(half - inset_m, 0, 0), minus(-(half - inset_m), 0, 0);
  return (T_tcp_obj * plus).norm() > (T_tcp_obj * minus).norm() ? plus : minus;
}

/// Where an insert turns the held item's free end down.
enum class InsertTurn { WhereLifted, AboveGlassHigh, AboveGlassLow };

std::optional<SkillPlan> plan_insert_towards(const pddl::PlanStep& action, const Geometry& g,
                                             const Eigen::Isometry3d& now, const Eigen::Vector3d& u,
                                             InsertTurn turn_where, std::string& why) {
  const std::string& item = action.args[0];
  const std::string& glass = action.args[1];
  const WorldObject* held = g.object(item);
  const WorldObject* c = g.object(glass);
  if (!held || !c || !g.holds(item)) {
    why = "the hand does not hold " + item + " or there is no " + glass;
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = glass;
  plan.receiver = glass;  // the held celery goes into it
  plan.T_world_target = *target_frame(g.world, glass, g.p_base);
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
  p_turn.z() = std::min(std::max(g.highest_near(now.translation(), glass_c, 0.08, {item}) + 0.04 + hang,
                                 now.translation().z()),
                        g.table_top_z + kTransportCap_m + 0.05);
  Eigen::Vector3d p_above = glass_c - R * end_tcp;
  p_above.z() = glass_top + 0.03 + hang;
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
    const Eigen::Vector3d p_low(p_above.x(), p_above.y(), p_above.z() + 0.02);
    const Eigen::Matrix3d R_carry = follow_azimuth(g, now.translation(), p_low) * now.linear();
    rise_and_transport(plan, g, now, pose(R_carry, p_low), {item});
    add(plan, g, now, "turn", pose(R, plan.keypoints.back().T_world_tcp.translation()));
  } else {
    add(plan, g, now, "turn", pose(R, p_turn));
    add(plan, g, now, "transport", pose(R, Eigen::Vector3d(p_above.x(), p_above.y(), p_turn.z())));
  }
  add(plan, g, now, "above", pose(R, p_above));
  Eigen::Vector3d p_in = p_above;
  p_in.z() = inner_bottom + 0.02 + hang;
  add(plan, g, now, "insert", pose(R, p_in), GripperCommand::Open, 0.5, SegmentCheck::None, 1.0);
  plan.keypoints.back().opening_m = release_opening(g);
  Eigen::Isometry3d back = pose(R, p_in - 0.10 * u);
  add(plan, g, now, "retreat", back);
  add(plan, g, now, "clear", at_height(back, std::max(back.translation().z(), glass_top + 0.10)));
  return plan;
}

/// The held item hanging from the hand, its free end `end_tcp` (tcp frame)
/// along the tool axis (a celery picked standing on an end, by its top):
/// carried so, the end over the glass, lowered into it, released, and the
/// hand goes straight up.
SkillPlan plan_insert_hanging(const pddl::PlanStep& action, const Geometry& g, const Eigen::Isometry3d& now,
                              const Eigen::Vector3d& end_tcp, double yaw_rad) {
  const std::string& item = action.args[0];
  const std::string& glass = action.args[1];
  const WorldObject* c = g.object(glass);
  SkillPlan plan;
  plan.target = glass;
  plan.receiver = glass;
  plan.T_world_target = *target_frame(g.world, glass, g.p_base);
  const Eigen::Vector3d glass_c = g.T(glass).translation();
  // The end straight below the tcp: the hand's turn that makes it so, then
  // the base azimuth's turn from here to the glass and `yaw_rad` about the vertical.
  const Eigen::Vector3d end_world = (now.linear() * end_tcp).normalized();
  const Eigen::Matrix3d R_level = Eigen::Quaterniond::FromTwoVectors(end_world, -up()).toRotationMatrix();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_rad, up()).toRotationMatrix() *
                            follow_azimuth(g, now.translation(), glass_c) * R_level * now.linear();
  const double hang = -(R * end_tcp).z();
  const double glass_top = g.top_z(*c);
  const double inner_bottom = glass_c.z() + inner_volume(c->spec).bottom_z_m;
  Eigen::Vector3d p_above = glass_c - R * end_tcp;
  p_above.z() = glass_top + 0.03 + hang;
  rise_and_transport(plan, g, now, pose(R, p_above + Eigen::Vector3d(0, 0, 0.02)), {item});
  add(plan, g, now, "above", pose(R, p_above));
  Eigen::Vector3d p_in = p_above;
  p_in.z() = inner_bottom + 0.02 + hang;
  add(plan, g, now, "insert", pose(R, p_in), GripperCommand::Open, 0.5, SegmentCheck::None, 1.0);
  plan.keypoints.back().opening_m = release_opening(g);
  add(plan, g, now, "retreat", pose(R, Eigen::Vector3d(p_in.x(), p_in.y(), p_in.z() + 0.10)));
  const double clear_z = std::max(p_in.z() + 0.10, glass_top + hang + 0.05);
  add(plan, g, now, "clear", pose(R, Eigen::Vector3d(p_in.x(), p_in.y(), clear_z)));
  return plan;
}

/// Inserts the held item's free end into the glass with the tool horizontal:
/// pointing away from the robot, else towards it, else to either side or
/// diagonally away; turned where it was lifted, else carried as held and
/// turned high over the glass, else carried lower and turned just above it;
/// the first whose whole tcp path the arm can follow.
std::optional<SkillPlan> plan_insert(const pddl::PlanStep& action, const Geometry& g,
                                     const Eigen::Isometry3d& now, std::string& why) {
  const WorldObject* c = g.object(action.args.at(1));
  if (!c) {
    why = "there is no " + action.args.at(1);
    return std::nullopt;
  }
  const WorldObject* held = g.object(action.args.at(0));
  if (held && g.holds(action.args[0])) {
    const Eigen::Isometry3d T_tcp_obj = g.robot.T_world_tcp().inverse() * g.T(action.args[0]);
    const Eigen::Vector3d end_tcp = T_tcp_obj * far_end_in_object(*held, T_tcp_obj, 0.0);
    if (std::abs(end_tcp.normalized().z()) > std::cos(kPi / 6)) {
      // Hanging from the hand along the tool axis: the tool cannot be turned
      // horizontal with the end down; lowered into the glass as held.
      for (const double yaw : {0.0, kPi / 2, -kPi / 2, kPi})
        if (SkillPlan plan = plan_insert_hanging(action, g, now, end_tcp, yaw); arm_follows(g, now, plan))
          return plan;
      return plan_insert_hanging(action, g, now, end_tcp, 0.0);  // none checks out: the first
    }
  }
  const Eigen::Vector3d u = g.radial(g.T(action.args[1]).translation());
  const Eigen::Vector3d side = up().cross(u);
  std::optional<SkillPlan> first;
  const Eigen::Vector3d d1 = (u + side).normalized(), d2 = (u - side).normalized();
  for (const InsertTurn turn_where : {InsertTurn::WhereLifted, InsertTurn::AboveGlassHigh, InsertTurn::AboveGlassLow})
    for (const Eigen::Vector3d& direction : {u, Eigen::Vector3d(-u), side, Eigen::Vector3d(-side), d1, d2}) {
      std::optional<SkillPlan> plan = plan_insert_towards(action, g, now, direction, turn_where, why);
      if (!plan) return plan;
      if (arm_follows(g, now, *plan)) return plan;
      if (!first) first = std::move(plan);
    }
  return first;  // none checks out: the executor reports where the arm stops
}

std::optional<SkillPlan> plan_pour(const pddl::PlanStep& action, Skill skill, const Geometry& g,
                                   const Eigen::Isometry3d& now, std::string& why) {
  const std::string& source = action.args[0];
  const std::string& receiver = action.args[1];
  const WorldObject* s = g.object(source);
  const WorldObject* t = g.object(receiver);
  if (!s || !t || !g.holds(source)) {
    why = "the hand does not hold " + source + " or there is no " + receiver;
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = receiver;
  plan.source = source;
  plan.receiver = receiver;
  plan.T_world_target = *target_frame(g.world, receiver, g.p_base);
  const Eigen::Vector3d tx = plan.T_world_target.linear().col(0);
  const Eigen::Vector3d ty = plan.T_world_target.linear().col(1);
  const Eigen::Isometry3d T_world_s = g.T(source);
  const Eigen::Isometry3d T_tcp_obj = g.robot.T_world_tcp().inverse() * T_world_s;
  const Eigen::Vector3d opening_obj(0, 0, 0.5 * s->spec.shape.extents_m().z());
  const Eigen::Vector3d t_c = g.T(receiver).translation();
  const double t_top = g.top_z(*t);
  const double s_radius = g.footprint_radius(*s);
  const double t_radius = g.footprint_radius(*t);
  const double s_below = T_world_s.translation().z() - g.bottom_z(*s);
  const Eigen::Matrix3d R_follow =
      (upright_cylinder(*s) ? follow_azimuth(g, T_world_s.translation(), t_c) : Eigen::Matrix3d::Identity()) *
      now.linear();
  const bool side_grasp = std::abs(R_follow.col(2).z()) < 0.8;  // top and rim grasps point straight down
  const double tilt = side_grasp ? g.options.pour_tilt_rad : g.options.pour_tilt_top_rad;
  // Candidate places for the source beside the receiver (unit horizontal offsets from it).
  std::vector<Eigen::Vector3d> sides;
  if (side_grasp) {
    const Eigen::Vector3d w = up().cross(R_follow.col(2)).normalized();  // the tilt moves the top along +-w
    sides = {w, -w};
  } else {
    const Eigen::Vector3d d1 = (ty - tx).normalized(), d2 = (-ty - tx).normalized();
    sides = {ty, -ty, -tx, d1, d2, tx, -d2, -d1};
  }
  const double gap = s_radius + t_radius + 0.02;
  const double reach_in_m =
      t->spec.is_container() ? std::max(0.0, 0.5 * t->spec.container->opening_m.minCoeff() - 0.05) : 0.0;
  // What lies in the receiver (food put in before) may stand above its rim:
  // the tilted source must pass above it, but not with the margin kept from
  // the neighbours (food may stand a few cm above a bowl's rim).
  std::vector<std::string> not_beneath = {source, receiver};
  double contents_top = -1e9;
  for (const WorldObject* o : g.contents_of(receiver)) {
    not_beneath.push_back(o->spec.name);
    contents_top = std::max(contents_top, g.top_z(*o));
  }
  bool found = false;
  Eigen::Isometry3d T_pre, T_tilt;
  // The opening starts a little above the receiver's rim and is raised until the
  // tilted source's body clears the neighbours it swings over (its bottom end
  // lies about the source's length away from the receiver, on the side chosen).
  const double s_length = s->spec.shape.extents_m().z();
  const Eigen::Vector3d bottom_obj(0, 0, -0.5 * s_length);
  // A held upright cylinder may also be turned about its axis (the hand with it).
  std::vector<double> turns = {0.0};
  if (upright_cylinder(*s) && !side_grasp) turns = {0.0, kCylinderYawCandidates_rad[0], kCylinderYawCandidates_rad[1]};
  Eigen::Matrix3d R_up = R_follow;
  int hand_over_rim = 0, over_neighbour = 0, unreachable = 0;
  for (const double turn : turns) {
  R_up = Eigen::AngleAxisd(turn, up()).toRotationMatrix() * R_follow;
  const Eigen::Vector3d tool_z = R_up.col(2);
  for (const double raise : {0.02, 0.05, 0.08, 0.11, 0.14}) {
  for (const Eigen::Vector3d& v : sides) {
    Eigen::Vector3d p_pre_obj = t_c + gap * v;
    // Upright beside the receiver: its top above the receiver's rim, its bottom
    // above the table and what stands there.
    const double s_above = g.top_z(*s) - T_world_s.translation().z();
    const double floor_z = std::max(g.table_top_z,
                                    g.highest_near(p_pre_obj, p_pre_obj, s_radius + 0.01, {source, receiver}));
    p_pre_obj.z() = std::max(floor_z + 0.03 + s_below, t_top + 0.03 - s_above);
    const Eigen::Vector3d axis = side_grasp ? tool_z : up().cross(-v).normalized();
    // The angle whose rotation moves the source's top towards the receiver (-v).
    const double sign = (Eigen::AngleAxisd(0.1, axis).toRotationMatrix() * up()).dot(-v) > 0 ? 1.0 : -1.0;
    const Eigen::Matrix3d R_tilt = Eigen::AngleAxisd(sign * tilt, axis).toRotationMatrix() * R_up;
    // Into a wide receiver the opening goes no farther than 5 cm inside its
    // rim on the source's side: a shorter swing, the arm farther from what
    // stands round the receiver.
    Eigen::Vector3d p_open = t_c + reach_in_m * v;
    p_open.z() = t_top + raise + std::sin(tilt) * 0.5 * s->spec.shape.extents_m().x();
    const Eigen::Isometry3d pre = pose(R_up, tcp_for_object(T_tcp_obj, R_up, p_pre_obj));
    const Eigen::Isometry3d tilted = pose(R_tilt, p_open - R_tilt * (T_tcp_obj * opening_obj));
    const Eigen::Isometry3d T_obj_tilted = tilted * T_tcp_obj;
    const Eigen::Vector3d body_end = T_obj_tilted * bottom_obj;
    const double lowest_body_z = std::min(body_end.z(), p_open.z()) - s_radius;
    // (Exact footprints: the generous ones put a bottle in the next cell beneath
    // every side of a narrow receiver.)
    const double beneath =
        g.highest_near(p_open, body_end, g.exact_footprint_radius(*s) + 0.01, not_beneath, true);
    // The hand (the gripper and the wrist behind the tcp, about 5 cm thick) must
    // stay above the receiver's rim.
    bool hand_clear = true;
    for (double back = 0.0; back <= 0.25 && hand_clear; back += 0.025) {
      const Eigen::Vector3d q = tilted.translation() - back * tilted.linear().col(2);
      const double horizontal_distance = (q - t_c).head<2>().norm();
      if (horizontal_distance < t_radius + 0.06 && q.z() - 0.05 < t_top + 0.01) hand_clear = false;
    }
    if (!hand_clear) {
      ++hand_over_rim;
      continue;
    }
    if (beneath > lowest_body_z - 0.015 || contents_top > lowest_body_z) {
      ++over_neighbour;
      continue;
    }
    // The source keeps 1 cm off the receiver while it tilts and comes back
    // (so that the source does not catch the receiver's rim on the way back).
    PathCollisions collisions;
    collisions.held_clearance_m = kPourClearance_m;
    Eigen::Isometry3d back = pre;  // the untilt ends 3 cm above where the tilt began
    back.translation().z() += kUntiltRise_m;
    if (path_reachable(g, {pre, tilted, back}, &collisions)) {
      T_pre = pre;
      T_tilt = tilted;
      found = true;
      break;
    }
    ++unreachable;
  }
  if (found) break;
  }
  if (found) break;
  }
  if (!found) {
    if (g.options.trace)
      *g.options.trace << "    pour: of the places tried beside " << receiver << ", " << hand_over_rim
                       << " put the hand over its rim, " << over_neighbour << " the tilted " << source
                       << " over a taller neighbour, " << unreachable << " the arm cannot reach\n";
    why = "IK unreachable: no place beside " + receiver + " from which the arm can tilt " + source;
    return std::nullopt;
  }
  Eigen::Isometry3d pre_above = T_pre;
  pre_above.translation().z() += kUntiltRise_m;
  // The receiver is not left out of the transport height: the way there may
  // pass over it, and a held source too low sweeps it away.
  rise_and_transport(plan, g, now, pre_above, {source});
  add(plan, g, now, "approach", T_pre);
  const double hold = skill == Skill::Sprinkle ? g.options.pour_hold_s + 0.3 : g.options.pour_hold_s;
  add(plan, g, now, "tilt", T_tilt, GripperCommand::None, hold, SegmentCheck::Pour, 1.6);
  add(plan, g, now, "untilt", pre_above, GripperCommand::None, 0.0, SegmentCheck::None, 1.2);
  return plan;
}

std::optional<SkillPlan> plan_stir_towards(const pddl::PlanStep& action, const Geometry& g,
                                           const Eigen::Isometry3d& now, const Eigen::Vector3d* heading,
                                           double tilt_change_rad, double nearer_m, std::string& why) {
  const std::string& spoon = action.args[0];
  const std::string& container = action.args[1];
  const WorldObject* s = g.object(spoon);
  const WorldObject* c = g.object(container);
  if (!s || !c || !g.holds(spoon) || !c->spec.is_container()) {
    why = "the hand does not hold " + spoon + " or " + container + " is not a container";
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = container;
  plan.receiver = container;
  plan.source = spoon;
  plan.T_world_target = *target_frame(g.world, container, g.p_base);
  const Eigen::Isometry3d T_tcp_obj = g.robot.T_world_tcp().inverse() * g.T(spoon);
  const Eigen::Vector3d tip_obj = far_end_in_object(*s, T_tcp_obj, 0.01);
  const Eigen::Vector3d tip_now = now * (T_tcp_obj * tip_obj);
  const Eigen::Vector3d d_now = (tip_now - now.translation()).normalized();
  Eigen::Vector3d h = heading ? *heading : horizontal(d_now);
  if (h.norm() < 1e-3) h = g.radial(g.T(container).translation());
  h.normalize();
  const InnerVolume inner = inner_volume(c->spec);
  const bool narrow = inner.size_m.x() < 0.12;
  const double angle = (narrow ? 75.0 * kPi / 180 : 55.0 * kPi / 180) + tilt_change_rad;
  const Eigen::Vector3d d_goal = std::cos(angle) * h - std::sin(angle) * up();
  // The hand turns about the vertical until the spoon points along h, then
  // pitches it down: the tool stays in the vertical plane through the spoon,
  // pointing away from the tip (the shortest rotation from the spoon's present
  // direction would roll the tool sideways when h is not that direction).
  const Eigen::Vector3d h_now = horizontal(d_now);
  const double yaw = h_now.norm() > 1e-3 ? std::atan2(h_now.cross(h).z(), h_now.dot(h)) : 0.0;
  const Eigen::Matrix3d R_yaw = Eigen::AngleAxisd(yaw, up()).toRotationMatrix();
  const Eigen::Matrix3d R =
      Eigen::Quaterniond::FromTwoVectors(R_yaw * d_now, d_goal).toRotationMatrix() * R_yaw * now.linear();
  const Eigen::Vector3d c_pos = g.T(container).translation();
  const double inner_bottom = c_pos.z() + inner.bottom_z_m;
  const double top = g.top_z(*c);
  // The tip in the middle, or (wide containers) nearer the robot.
  Eigen::Vector3d tip_goal = c_pos - std::min(nearer_m, std::max(0.0, 0.5 * inner.size_m.x() - 0.05)) *
                                         g.radial(c_pos);
  tip_goal.z() = inner_bottom + (narrow ? 0.05 : 0.03);
  // Food lying in the container (whole pieces put in before) is stirred from
  // just above, not pushed down into: the tip stays inside, above the contents.
  if (!narrow) {
    double contents_top = -1e9;
    for (const WorldObject* o : g.contents_of(container)) contents_top = std::max(contents_top, g.top_z(*o));
    tip_goal.z() = std::clamp(contents_top + 0.005, tip_goal.z(), top - 0.025);
  }
  const Eigen::Vector3d tip_tcp = T_tcp_obj * tip_obj;
  const Eigen::Vector3d p_dip = tip_goal - R * tip_tcp;
  Eigen::Vector3d tip_above = tip_goal;
  tip_above.z() = top + 0.05;
  const Eigen::Vector3d p_above = tip_above - R * tip_tcp;
  rise_and_transport(plan, g, now, pose(R, p_above), {spoon, container});
  add(plan, g, now, "above", pose(R, p_above));
  add(plan, g, now, "dip", pose(R, p_dip), GripperCommand::None, 0.0, SegmentCheck::Stir, 1.0);
  SkillRhythm rhythm;
  rhythm.after_segment = plan.keypoints.size() - 1;
  rhythm.period_s = 1.0;
  rhythm.duration_s = 3.0;
  const double radius = narrow ? 0.008 : 0.03;
  const int samples = 100;
  rhythm.tcp_positions_world.resize(samples, 3);
  for (int i = 0; i < samples; ++i) {
    const double phi = 2 * kPi * i / samples;
    const Eigen::Vector3d p = p_dip + radius * Eigen::Vector3d(std::cos(phi) - 1.0, std::sin(phi), 0.0);
    rhythm.tcp_positions_world.row(i) = p.transpose();
  }
  plan.rhythm = rhythm;
  add(plan, g, now, "lift", pose(R, p_above), GripperCommand::None, 0.0, SegmentCheck::None, 1.0);
  add(plan, g, now, "clear", pose(R, p_above + Eigen::Vector3d(0, 0, 0.05)));
  // Held as it was picked (turned with the azimuth), so that the next
  // transport starts from an ordinary pose; the tip swings up, out of the way.
  // Level: the spoon's axis horizontal again even if this stir began tilted
  // (a stir repeated after one that stopped part-way).
  const Eigen::Vector3d d_level = horizontal(d_now).norm() > 1e-3 ? horizontal(d_now).normalized() : h;
  const Eigen::Matrix3d R_level = Eigen::Quaterniond::FromTwoVectors(d_now, d_level).toRotationMatrix() * now.linear();
  add(plan, g, now, "level",
      pose(follow_azimuth(g, now.translation(), p_above) * R_level, p_above + Eigen::Vector3d(0, 0, 0.08)));
  return plan;
}

/// Stirs with the spoon's tip pointing (horizontally) the way it points now,
/// else away from the robot, towards it, to either side or diagonally, the spoon dipped
/// as steeply as the container needs, then 20 deg flatter, then 15 deg
/// steeper, its tip in the middle, then (wide containers) 5 cm nearer the
/// robot: the first whose whole tcp path the arm can follow.
std::optional<SkillPlan> plan_stir(const pddl::PlanStep& action, const Geometry& g, const Eigen::Isometry3d& now,
                                   std::string& why) {
  std::optional<SkillPlan> first = plan_stir_towards(action, g, now, nullptr, 0.0, 0.0, why);
  if (!first) return first;
  if (arm_follows(g, now, *first)) return first;
  const WorldObject* c = g.object(action.args.at(1));
  const Eigen::Vector3d u = g.radial(g.T(c->spec.name).translation());
  const Eigen::Vector3d side = up().cross(u);
  for (const double nearer_m : {0.0, 0.05})
  for (const double tilt_change : {0.0, -0.35, 0.26})
    for (const Eigen::Vector3d& h : {u, Eigen::Vector3d(-u), side, Eigen::Vector3d(-side), Eigen::Vector3d(u + side),
                                     Eigen::Vector3d(u - side), Eigen::Vector3d(-u + side), Eigen::Vector3d(-u - side)}) {
      std::optional<SkillPlan> plan = plan_stir_towards(action, g, now, &h, tilt_change, nearer_m, why);
      if (plan && arm_follows(g, now, *plan)) return plan;
    }
  return first;  // none checks out: the executor reports where the arm stops
}

/// A cut with the held knife turned by `yaw_rad` about the vertical from how it
/// is held now (the hand on another side of the food).
std::optional<SkillPlan> plan_cut_turned(const pddl::PlanStep& action, Skill skill, const Geometry& g,
                                         const Eigen::Isometry3d& now, double yaw_rad, std::string& why) {
  const std::string& knife = action.args[0];
  const std::string& food = action.args[1];
  const std::string& board = action.args[2];
  const WorldObject* k = g.object(knife);
  const WorldObject* f = g.object(food);
  const WorldObject* b = g.object(board);
  if (!k || !f || !b || !g.holds(knife)) {
    why = "the hand does not hold " + knife + " or there is no " + food + " / " + board;
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = food;
  plan.receiver = food;
  plan.source = board;
  plan.pass_through = food;
  plan.T_world_target = *target_frame(g.world, food, g.p_base);
  const Eigen::Isometry3d T_tcp_obj = g.robot.T_world_tcp().inverse() * g.T(knife);
  Eigen::Vector3d blade_obj = far_end_in_object(*k, T_tcp_obj, kCutPointInset_m);
  blade_obj.z() = -0.5 * k->spec.shape.extents_m().z();
  const Eigen::Vector3d blade_tcp = T_tcp_obj * blade_obj;
  // The knife lies flat in the hand, gripped near its handle end: it cuts with the
  // far end dipped kCutPitch_rad, so that the hand stays above the board and what
  // stands beside it.
  const Eigen::Matrix3d R_level = Eigen::AngleAxisd(yaw_rad, up()).toRotationMatrix() * now.linear();
  const Eigen::Vector3d reach = horizontal(R_level * blade_tcp);
  Eigen::Matrix3d R = R_level;
  if (reach.norm() > 1e-6)
    R = Eigen::AngleAxisd(kCutPitch_rad, up().cross(reach.normalized())).toRotationMatrix() * R_level;
  const Eigen::Vector3d f_c = g.T(food).translation();
  const double f_top = g.top_z(*f);
  const double b_top = g.top_z(*b);
  const Eigen::Vector3d ty = plan.T_world_target.linear().col(1);
  const Eigen::Vector3d tx = plan.T_world_target.linear().col(0);
  const int strokes = skill == Skill::Dice ? 3 : 2;
  const Eigen::Vector3d stroke_dir = f->spec.category == SizeCategory::Long ? tx : ty;
  Eigen::Vector3d blade_pre = f_c;
  blade_pre.z() = f_top + 0.03;
  const Eigen::Vector3d p_pre = blade_pre - R * blade_tcp;
  rise_and_transport(plan, g, now, pose(R, p_pre), {knife, food, board});
  add(plan, g, now, "above", pose(R, p_pre));
  for (int i = 0; i < strokes; ++i) {
    const double offset = (i - 0.5 * (strokes - 1)) * 0.015;
    Eigen::Vector3d blade_cut = f_c + offset * stroke_dir;
    // The dipped tip just above the board.
    blade_cut.z() = b_top + 0.006 + (kCutPointInset_m + 0.005) * std::sin(kCutPitch_rad);
    Eigen::Vector3d blade_up = blade_cut;
    blade_up.z() = f_top + 0.02;
    add(plan, g, now, "cut", pose(R, blade_cut - R * blade_tcp), GripperCommand::None, 0.0, SegmentCheck::Cut, 0.8);
    add(plan, g, now, "up", pose(R, blade_up - R * blade_tcp), GripperCommand::None, 0.0, SegmentCheck::None, 0.6);
  }
  // Level the knife again while rising: it is set down flat.
  const Eigen::Vector3d blade_clear = blade_pre + Eigen::Vector3d(0, 0, 0.04);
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
  if (!first || arm_follows(g, now, *first)) return first;
  for (const double yaw : {kPi / 2, -kPi / 2, kPi / 4, -kPi / 4, 3 * kPi / 4, -3 * kPi / 4}) {
    std::optional<SkillPlan> plan = plan_cut_turned(action, skill, g, now, yaw, why);
    if (plan && arm_follows(g, now, *plan)) return plan;
  }
  return first;  // none checks out: the executor reports where the arm stops
}

std::optional<SkillPlan> plan_rotate_with(const pddl::PlanStep& action, const Geometry& g,
                                          const Eigen::Isometry3d& now, double pitch, double higher_m,
                                          double shift_m, double yaw_offset, bool flip, std::string& why) {
  const std::string& name = action.args[0];
  const WorldObject* o = g.object(name);
  if (!o) {
    why = "no object " + name + " in the world";
    return std::nullopt;
  }
  SkillPlan plan;
  plan.target = name;
  plan.T_world_target = *target_frame(g.world, name, g.p_base);
  const Eigen::Isometry3d T_obj = g.T(name);
  const Eigen::Vector3d c = T_obj.translation();
  const Eigen::Vector3d top_dir = plan.T_world_target.linear().col(0);  // where its top points
  const double bottom = g.bottom_z(*o);
  const double width = 2 * o->spec.shape.radius_m;
  if (o->spec.shape.kind == Shape::Kind::Cylinder && width > kMaxOpening_m) {
    why = name + " is too wide for the gripper to turn (" + std::to_string(width) + " m)";
    return std::nullopt;
  }
  // Grasp across the lying body at its middle, the tool pitched towards the
  // bottom end: once the object stands, the tool points down and outwards
  // (kRotateGraspPitch_rad below horizontal), the wrist above the table.
  const Eigen::Vector3d o_axis = horizontal(T_obj.linear().col(2)).norm() > 1e-6
                                     ? horizontal(T_obj.linear().col(2)).normalized()
                                     : horizontal(top_dir).normalized();
  const Eigen::Vector3d closing = (flip ? -1.0 : 1.0) * up().cross(o_axis).normalized();
  const Eigen::Vector3d z_tool = -std::sin(pitch) * up() - std::cos(pitch) * o_axis;
  const Eigen::Matrix3d R_grasp = (Eigen::Matrix3d() << closing.cross(z_tool), closing, z_tool).finished();
  Eigen::Vector3d p = c;
  // A little above the axis, so that the tilted palm clears the body; the pads
  // still cover its widest part.
  p.z() = std::max(c.z() + 0.012, bottom + 0.002 + kPadReach_m * std::sin(pitch)) + higher_m;
  // Off the middle along the body (the wrist leans over one end).
  p += shift_m * o_axis;
  const Eigen::Isometry3d T_grasp = pose(R_grasp, p);
  Eigen::Isometry3d above = T_grasp;
  above.translation() -= 0.08 * z_tool;
  rise_and_transport(plan, g, now, above, {name}, GripperCommand::Open, pregrasp_opening(g, *o, closing));
  add(plan, g, now, "approach", above);
  add(plan, g, now, "grasp", T_grasp, GripperCommand::Close, 0.6, SegmentCheck::None, 0.8);
  const double length = o->spec.shape.extents_m().z();
  Eigen::Isometry3d lifted = T_grasp;
  lifted.translation().z() += 0.5 * length + 0.06;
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
  add(plan, g, now, "turn", pose(R_up, c_lifted - R_up * T_tcp_obj.translation()), GripperCommand::None, 0.0,
      SegmentCheck::None, 1.5);
  Eigen::Vector3d c_down = c;
  c_down.z() = g.table_top_z + 0.5 * length + kPlaceGap_m;
  const Eigen::Vector3d p_down = c_down - R_up * T_tcp_obj.translation();
  add(plan, g, now, "lower", pose(R_up, p_down), GripperCommand::Open, 0.5, SegmentCheck::None, 0.8);
  plan.keypoints.back().opening_m = pregrasp_opening(g, *o, closing);
  const Eigen::Isometry3d back = pose(R_up, p_down - 0.08 * R_up.col(2));
  add(plan, g, now, "retreat", back);
  add(plan, g, now, "clear", at_height(back, back.translation().z() + 0.05));
  // The tool pointing down again: the next skill starts from an ordinary pose.
  const Eigen::Vector3d closing_h = horizontal(R_up.col(1));
  if (closing_h.norm() > 0.3)
    add(plan, g, now, "level", pose(tool_down(closing_h.normalized()), back.translation() + Eigen::Vector3d(0, 0, 0.08)));
  return plan;
}

/// Rights a tipped object: the first of a few grasp pitches and final tool
/// directions (away from the robot, then turned up to 90 deg to either side)
/// whose whole tcp path the arm can follow from where it is. The steepest
/// pitches (70 and 80 deg below horizontal) come last: they keep the wrist
/// over an object lying at the edge of the reach (about 0.73 m from the base
/// axis for this arm), and stand it up held
/// from the side with the tool nearly horizontal.
std::optional<SkillPlan> plan_rotate(const pddl::PlanStep& action, const Geometry& g, const Eigen::Isometry3d& now,
                                     std::string& why) {
  std::optional<SkillPlan> first;
  for (const double pitch : {kRotateGraspPitch_rad, kRotateGraspPitch_rad + 0.17, kRotateGraspPitch_rad - 0.17,
                             kRotateGraspPitch_rad + 0.35, kRotateGraspPitch_rad + 0.52})
    for (const double higher_m : {0.0, 0.012})  // the palm's lower edge clears the body
    for (const double shift_m : {0.0, -0.025, 0.025})
    for (const double yaw_offset : {0.0, 0.785, -0.785, 1.571, -1.571})
    for (const bool flip : {false, true}) {
      std::optional<SkillPlan> plan =
          plan_rotate_with(action, g, now, pitch, higher_m, shift_m, yaw_offset, flip, why);
      if (!plan) return plan;
      if (arm_follows(g, now, *plan)) return plan;
      if (!first) first = std::move(plan);
    }
  return first;  // none checks out: the executor reports where the arm stops
}

}  // namespace

std::optional<Skill> skill_of(const std::string& name) {
  static const std::map<std::string, Skill> kSkills = {
      {"pick-from-cell", Skill::PickFromCell},     {"pick-from-object", Skill::PickFromObject},
      {"pick-from-board", Skill::PickFromBoard},   {"place-small", Skill::Place},
      {"place-long", Skill::Place},                {"place-wide", Skill::Place},
      {"place-on-board", Skill::PlaceOnBoard},     {"place-in-container", Skill::PlaceInContainer},
      {"insert", Skill::Insert},                   {"pour", Skill::Pour},
      {"sprinkle", Skill::Sprinkle},               {"stir", Skill::Stir},
      {"slice", Skill::Slice},                     {"dice", Skill::Dice},
      {"chop", Skill::Chop},                       {"rotate", Skill::Rotate}};
  const auto it = kSkills.find(name);
  if (it == kSkills.end()) return std::nullopt;
  return it->second;
}

std::string action_target(const pddl::PlanStep& action) {
  const auto skill = skill_of(action.action);
  if (!skill) return "";
  std::size_t index = 0;
  switch (*skill) {
    case Skill::PickFromCell:
    case Skill::PickFromObject:
    case Skill::PickFromBoard:
    case Skill::Rotate:
      index = 0;
      break;
    case Skill::Place:
    case Skill::PlaceOnBoard:
    case Skill::PlaceInContainer:
    case Skill::Insert:
    case Skill::Pour:
    case Skill::Sprinkle:
    case Skill::Stir:
    case Skill::Slice:
    case Skill::Dice:
    case Skill::Chop:
      index = 1;
      break;
  }
  return index < action.args.size() ? action.args[index] : "";
}

std::optional<Eigen::Isometry3d> target_frame(const BulletWorld& world, const std::string& name,
                                              const Eigen::Vector3d& p_world_base) {
  Eigen::Vector3d origin, x;
  bool keep_sign = false;
  if (const WorldObject* o = world.object(name)) {
    const Eigen::Isometry3d T = world.T_world_object(name);
    origin = T.translation();
    const Shape& s = o->spec.shape;
    const bool axis_x = s.kind == Shape::Kind::Cylinder && s.axis == Shape::Axis::X;
    if (is_tipped(*o, T)) {
      x = horizontal(T.linear().col(2));
      keep_sign = true;
    } else if (s.kind == Shape::Kind::Box || axis_x) {
      x = horizontal(T.linear().col(0));
    } else {
      x = horizontal(origin - p_world_base);
    }
  } else if (world.scene().find_cell(name)) {
    const Eigen::Isometry3d T = T_world_cell(world.scene(), name);
    origin = T.translation();
    x = horizontal(T.linear().col(0));
  } else {
    return std::nullopt;
  }
  if (x.norm() < 1e-6) x = horizontal(origin - p_world_base);
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
  x.normalize();
  if (!keep_sign && x.dot(horizontal(origin - p_world_base)) < -1e-9) x = -x;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear() << x, up().cross(x), up();
  frame.translation() = origin;
  return frame;
}

Eigen::VectorXd skill_posture(const KinematicModel& arm) {
  if (arm.dof() != 7) return {};
  Eigen::VectorXd q(7);
  q << 0.0, 0.7, 0.0, -1.4, 0.0, 0.9, 0.0;
  return q;
}

namespace {
std::optional<SkillPlan> plan_with_geometry(Skill skill, const pddl::PlanStep& action, const SkillContext& context,
                                            const Geometry& g, const Eigen::Isometry3d& T_world_tcp_now,
                                            std::string& why);
}  // namespace

std::optional<SkillPlan> plan_skill(const pddl::PlanStep& action, const SkillContext& context,
                                    const BulletWorld& world, const BulletRobot& robot,
                                    const Eigen::Isometry3d& T_world_tcp_now, std::string& why,
                                    const SkillPlanOptions& options) {
  const auto skill = skill_of(action.action);
  if (!skill) {
    why = "unknown skill " + action.action;
    return std::nullopt;
  }
  const std::size_t arity = *skill == Skill::Rotate ? 1
                            : (*skill == Skill::Pour || *skill == Skill::Sprinkle || *skill == Skill::Slice ||
                               *skill == Skill::Dice || *skill == Skill::Chop)
                                ? 3
                                : 2;
  if (action.args.size() != arity) {
    why = action.text() + ": expected " + std::to_string(arity) + " arguments";
    return std::nullopt;
  }
  std::map<std::string, int> blockers;  // what the rejected candidates would touch
  const auto geometry = [&](const SkillPlanOptions& o) {
    return Geometry{world, robot, o, robot.T_world_base().translation(), world.scene().table.height_m, &blockers};
  };
  const auto plan_with = [&](const SkillPlanOptions& o) {
    const Geometry g = geometry(o);
    std::optional<SkillPlan> plan = plan_with_geometry(*skill, action, context, g, T_world_tcp_now, why);
    if (plan) plan->skill = *skill;
    return plan;
  };
  std::optional<SkillPlan> plan = plan_with(options);
  const Geometry g = geometry(options);
  if (plan && arm_follows(g, T_world_tcp_now, *plan)) return plan;
  if (!options.check_collisions) return plan;
  // A path that would touch something is planned again with more clearance
  // above what lies near the transport (the first that is free is kept) ...
  std::string why_first = why;
  for (const double more_m : {0.05, 0.10}) {
    SkillPlanOptions higher = options;
    higher.clearance_m += more_m;
    std::optional<SkillPlan> candidate = plan_with(higher);
    if (candidate && arm_follows(g, T_world_tcp_now, *candidate)) return candidate;
  }
  // ... or with the hand turning with the arm about the base axis (A7 near a
  // limit: the other way round) ...
  for (const double more_m : {0.0, 0.05}) {
    SkillPlanOptions turning = options;
    turning.clearance_m += more_m;
    turning.turn_with_azimuth = true;
    std::optional<SkillPlan> candidate = plan_with(turning);
    if (candidate && arm_follows(g, T_world_tcp_now, *candidate)) return candidate;
  }
  // ... or with the elbow swung to either side (the forearm beside a tall
  // object instead of over it), the executor tracking with that posture ...
  if (const Eigen::VectorXd standard = skill_posture(robot.arm()); standard.size() == 7) {
    for (const double a3_rad : {0.8, -0.8}) {
      SkillPlanOptions swung = options;
      swung.posture = standard;
      swung.posture[2] = a3_rad;
      const Geometry g_swung = geometry(swung);
      std::optional<SkillPlan> candidate = plan_with(swung);
      if (candidate && arm_follows(g_swung, T_world_tcp_now, *candidate)) {
        candidate->posture = swung.posture;
        if (options.trace) *options.trace << "    path check: passes with the elbow swung (A3 " << a3_rad << " rad in the posture)\n";
        return candidate;
      }
    }
  }
  // ... else without the collision checks: a path the arm can follow, though
  // it may brush something, beats one it cannot.
  SkillPlanOptions unchecked = options;
  unchecked.check_collisions = false;
  const Geometry g_unchecked = geometry(unchecked);  // counts nothing: it checks no collisions
  std::optional<SkillPlan> candidate = plan_with(unchecked);
  std::optional<SkillPlan> chosen = plan;
  if (candidate && (!plan || arm_follows(g_unchecked, T_world_tcp_now, *candidate))) chosen = candidate;
  else why = why_first;
  if (chosen) {
    // What stood in the way of the checked candidates, most often first, other
    // than what the skill handles.
    std::vector<std::pair<int, std::string>> ranked;
    for (const auto& [name, count] : blockers)
      if (name != chosen->target && name != chosen->source && name != chosen->receiver &&
          name != chosen->pass_through && !(world.held_object() && *world.held_object() == name))
        ranked.emplace_back(-count, name);
    std::sort(ranked.begin(), ranked.end());
    for (const auto& r : ranked) chosen->blocked_by.push_back(r.second);
    chosen->unchecked = true;
  }
  return chosen;
}

namespace {

std::optional<SkillPlan> plan_with_geometry(Skill skill, const pddl::PlanStep& action, const SkillContext& context,
                                            const Geometry& g, const Eigen::Isometry3d& T_world_tcp_now,
                                            std::string& why) {
  std::optional<SkillPlan> plan;
  switch (skill) {
    case Skill::PickFromCell:
    case Skill::PickFromObject:
    case Skill::PickFromBoard:
      plan = plan_pick(action, context, g, T_world_tcp_now, why);
      break;
    case Skill::Place:
    case Skill::PlaceOnBoard:
    case Skill::PlaceInContainer:
      plan = plan_place(action, skill, g, T_world_tcp_now, why);
      break;
    case Skill::Insert:
      plan = plan_insert(action, g, T_world_tcp_now, why);
      break;
    case Skill::Pour:
    case Skill::Sprinkle:
      plan = plan_pour(action, skill, g, T_world_tcp_now, why);
      break;
    case Skill::Stir:
      plan = plan_stir(action, g, T_world_tcp_now, why);
      break;
    case Skill::Slice:
    case Skill::Dice:
    case Skill::Chop:
      plan = plan_cut(action, skill, g, T_world_tcp_now, why);
      break;
    case Skill::Rotate:
      plan = plan_rotate(action, g, T_world_tcp_now, why);
      break;
  }
  return plan;
}

}  // namespace

std::optional<GridCell> BulletContextGeometry::cell_of(const std::string& name) const {
  const Scene& scene = world_.scene();
  if (const Cell* cell = scene.find_cell(name)) return GridCell{cell->row, cell->col};
  if (!world_.object(name)) return std::nullopt;
  const Eigen::Vector3d p = world_.T_world_object(name).translation();
  const Eigen::Isometry3d T_table_world = T_world_table(scene.table).inverse();
  const Eigen::Vector2d p_table = (T_table_world * p).head<2>();
  const Cell* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const Cell& cell : scene.cells) {
    const double d = (cell.centre_table_m - p_table).norm();
    if (d < best) {
      best = d;
      nearest = &cell;
    }
  }
  if (!nearest) return std::nullopt;
  return GridCell{nearest->row, nearest->col};
}

std::string BulletContextGeometry::class_of(const std::string& name) const {
  if (const Cell* cell = world_.scene().find_cell(name)) return std::string("cell-") + to_string(cell->category);
  if (const WorldObject* o = world_.object(name)) return to_string(o->spec.category);
  return "ingredient";
}

}  // namespace foon::sim
