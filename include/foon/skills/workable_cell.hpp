// foon::skills::find_workable_cell(): where on the table a skill would work
// that the arm cannot do where its object stands now.
//
// The object that may move (relocatable_object):
// * pour, sprinkle, stir, insert, put into a container: the receiver (the
//   glass a far transport with a long spoon cannot reach is moved nearer);
// * place-small, place-long, place-wide: the held item, set down on another
//   cell than the one the micro plan chose.
// Pick, cut and rotate have none (their object cannot be carried first).
//
// Each candidate cell (the caller's: free, of the object's size) is tried by
// planning the skill with the object there (for a receiver, in the world as
// it is with that object shifted onto the cell, upright as it stands) with
// the path checked for reachability only: IK along the tcp path, no
// collisions (the robot's collision test sees objects where they are, not
// where they would be). The executor checks the collisions again when it
// plays the skill at the new place. Cells are tried nearest first to the
// middle of the robot's reach annulus (RobotMount::min_reach_m, reach_m),
// where the most of a skill's poses lie within reach.
//
// Frames: world; metres. Throws nothing for a valid world.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "foon/pddl/plan.hpp"
#include "foon/skill_executor.hpp"
#include "foon/skills/skill_plan.hpp"
#include "foon/skills/world_query.hpp"

namespace foon::skills {

/// The object find_workable_cell would move for `action`; "" when none may move.
std::string relocatable_object(const pddl::PlanStep& action);

struct WorkableCell {
  std::string object;  ///< relocatable_object(action)
  std::string cell;    ///< where the skill's path is within the arm's reach
  std::size_t cells_tried = 0;
};

/// The first of `free_cells` (in the order above) where the skill of `action`
/// plans with a path the arm can follow (SkillPlan::arm_can_follow);
/// nullopt when none does, or the action has no relocatable object, or that
/// object is not in the world. Unknown cell names are skipped.
std::optional<WorkableCell> find_workable_cell(const pddl::PlanStep& action,
                                               const SkillContext& context, const WorldQuery& world,
                                               const RobotQuery& robot,
                                               const Eigen::Isometry3d& T_world_tcp_now,
                                               const std::vector<std::string>& free_cells,
                                               const SkillPlanOptions& options = {});

}  // namespace foon::skills
