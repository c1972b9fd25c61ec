// foon::skills::demonstrate_plan(): the scripted teacher's path synthesis, a
// demonstration through the keypoints of a planned skill (no simulation).
//
// Each segment goes from the previous keypoint (the first from
// `T_world_tcp_start`) to its own along a straight line with minimum-jerk
// timing s = 10t³ - 15t⁴ + 6t⁵ (position linear in s, orientation slerped by
// s), sampled every `sample_period_s` (at least 3 samples) over the
// keypoint's duration. Samples are in the plan's target frame
// (SkillPlan::T_world_target), as the action contexts learn them; a
// stir's periodic tcp positions are carried over into that frame too.
//
// Units: metres, seconds. Throws nothing.
#pragma once

#include <Eigen/Geometry>

#include "foon/motion/demonstration.hpp"
#include "foon/skills/skill_plan.hpp"

namespace foon::skills {

Demonstration demonstrate_plan(const SkillPlan& plan, const Eigen::Isometry3d& T_world_tcp_start,
                               double sample_period_s);

}  // namespace foon::skills
