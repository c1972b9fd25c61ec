// demonstrate_plan(): minimum-jerk demonstrations through the skill keypoints
// (foon/skills/plan_demonstration.hpp).
#include "foon/skills/plan_demonstration.hpp"

#include <algorithm>
#include <cmath>

namespace foon::skills {

Demonstration demonstrate_plan(const SkillPlan& plan, const Eigen::Isometry3d& T_world_tcp_start,
                               double sample_period_s) {
  Demonstration demo;
  demo.target = plan.target;
  const Eigen::Isometry3d T_target_world = plan.T_world_target.inverse();
  Eigen::Isometry3d from = T_target_world * T_world_tcp_start;
  for (const SkillKeypoint& k : plan.keypoints) {
    const Eigen::Isometry3d to = T_target_world * k.T_world_tcp;
    DemonstratedSegment segment;
    segment.label = k.label;
    segment.gripper_after = k.gripper_after;
    segment.hold_s = k.hold_s;
    const Eigen::Quaterniond q0(from.linear()), q1_raw(to.linear());
    const Eigen::Quaterniond q1 =
        q0.dot(q1_raw) < 0 ? Eigen::Quaterniond(-q1_raw.coeffs()) : q1_raw;
    const int n = std::max(3, static_cast<int>(std::ceil(k.duration_s / sample_period_s)) + 1);
    for (int i = 0; i < n; ++i) {
      const double tau = static_cast<double>(i) / (n - 1);
      const double s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);  // minimum jerk
      const Eigen::Vector3d p = from.translation() + s * (to.translation() - from.translation());
      segment.trajectory.push_back(tau * k.duration_s, p, q0.slerp(s, q1).normalized());
    }
    demo.segments.push_back(std::move(segment));
    from = to;
  }
  if (plan.rhythm) {
    RhythmicDemonstration rhythm;
    rhythm.period_s = plan.rhythm->period_s;
    rhythm.duration_s = plan.rhythm->duration_s;
    rhythm.after_segment = plan.rhythm->after_segment;
    rhythm.samples.resize(plan.rhythm->tcp_positions_world.rows(), 3);
    for (Eigen::Index i = 0; i < rhythm.samples.rows(); ++i)
      rhythm.samples.row(i) =
          (T_target_world * Eigen::Vector3d(plan.rhythm->tcp_positions_world.row(i).transpose()))
              .transpose();
    demo.rhythm = rhythm;
  }
  return demo;
}

}  // namespace foon::skills
