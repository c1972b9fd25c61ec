// The micro skills by name (foon/skills/skill.hpp).
#include "foon/skills/skill.hpp"

#include <map>

namespace foon::skills {

std::optional<Skill> skill_of(const std::string& name) {
  static const std::map<std::string, Skill> kSkills = {
      {"pick-from-cell", Skill::PickFromCell},
      {"pick-from-object", Skill::PickFromObject},
      {"pick-from-board", Skill::PickFromBoard},
      {"place-small", Skill::Place},
      {"place-long", Skill::Place},
      {"place-wide", Skill::Place},
      {"place-on-board", Skill::PlaceOnBoard},
      {"place-in-container", Skill::PlaceInContainer},
      {"insert", Skill::Insert},
      {"pour", Skill::Pour},
      {"sprinkle", Skill::Sprinkle},
      {"stir", Skill::Stir},
      {"slice", Skill::Slice},
      {"dice", Skill::Dice},
      {"chop", Skill::Chop},
      {"rotate", Skill::Rotate}};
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

std::size_t skill_arity(Skill skill) {
  if (skill == Skill::Rotate) return 1;
  if (skill == Skill::Pour || skill == Skill::Sprinkle || is_cut(skill)) return 3;
  return 2;
}

bool is_cut(Skill skill) {
  return skill == Skill::Slice || skill == Skill::Dice || skill == Skill::Chop;
}

}  // namespace foon::skills
