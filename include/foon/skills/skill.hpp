// foon::skills::Skill: the micro skills of pddl/micro_domain.pddl, by family
// (pick, place, insert, pour, stir, cut, rotate), and which argument of an
// action its motion is relative to. Pure names: no geometry, no Bullet.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "foon/pddl/plan.hpp"

namespace foon::skills {

enum class Skill {
  PickFromCell,
  PickFromObject,
  PickFromBoard,
  Place,  ///< place-small, place-long, place-wide
  PlaceOnBoard,
  PlaceInContainer,
  Insert,
  Pour,
  Sprinkle,
  Stir,
  Slice,
  Dice,
  Chop,
  Rotate,
};

/// The skill of a micro action name; nullopt for an unknown one.
std::optional<Skill> skill_of(const std::string& action_name);

/// The argument the action's motion is relative to (see foon/skills/skill_plan.hpp);
/// "" for an unknown action or too few arguments.
std::string action_target(const pddl::PlanStep& action);

/// How many arguments the skill's actions take.
std::size_t skill_arity(Skill skill);

/// True for slice, dice and chop.
bool is_cut(Skill skill);

}  // namespace foon::skills
