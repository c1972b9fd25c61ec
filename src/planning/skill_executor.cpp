// The printable names of SkillFailure (the run reports' `failure_kind`).
#include "foon/skill_executor.hpp"

namespace foon {

const char* skill_failure_name(SkillFailure failure) {
  switch (failure) {
    case SkillFailure::None:
      return "none";
    case SkillFailure::UnknownAction:
      return "unknown-action";
    case SkillFailure::PreconditionFalse:
      return "precondition-false";
    case SkillFailure::NoCandidate:
      return "no-candidate";
    case SkillFailure::IkUnreachable:
      return "ik-unreachable";
    case SkillFailure::Blocked:
      return "blocked";
    case SkillFailure::GraspMissed:
      return "grasp-missed";
    case SkillFailure::Dropped:
      return "dropped";
    case SkillFailure::KnockedOff:
      return "knocked-off";
    case SkillFailure::EffectNotAchieved:
      return "effect-not-achieved";
    case SkillFailure::Interrupted:
      return "interrupted";
  }
  return "unknown";
}

}  // namespace foon
