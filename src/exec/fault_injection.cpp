// FaultInjectingExecutor: faults drawn per eligible action, made by a FaultTarget.
#include "foon/exec/fault_injection.hpp"

#include <cstdlib>

#include "foon/error.hpp"

namespace foon {
namespace {

bool uses_held_item(const std::string& action) {
  return action.rfind("place-", 0) == 0 || action == "insert" || action == "pour" ||
         action == "sprinkle" || action == "stir" || action == "slice" || action == "dice" ||
         action == "chop";
}

}  // namespace

const char* to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::Slip:
      return "slip";
    case FaultKind::Knock:
      return "knock";
    case FaultKind::Block:
      return "block";
    case FaultKind::Tip:
      return "tip";
    case FaultKind::Perturb:
      return "perturb";
  }
  return "?";
}

FaultSpec parse_fault_spec(const std::string& text) {
  const std::size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  FaultSpec spec;
  if (kind == "slip")
    spec.kind = FaultKind::Slip;
  else if (kind == "knock")
    spec.kind = FaultKind::Knock;
  else if (kind == "block")
    spec.kind = FaultKind::Block;
  else if (kind == "tip")
    spec.kind = FaultKind::Tip;
  else if (kind == "perturb")
    spec.kind = FaultKind::Perturb;
  else
    throw InputError("--inject '" + text + "': unknown fault kind '" + kind +
                     "' (expected slip, knock, block, tip or perturb, optionally :RATE)");
  if (colon != std::string::npos) {
    const std::string rate = text.substr(colon + 1);
    char* end = nullptr;
    const double value = std::strtod(rate.c_str(), &end);
    if (rate.empty() || end != rate.c_str() + rate.size() || !(value > 0.0 && value <= 1.0))
      throw InputError("--inject '" + text + "': the rate '" + rate +
                       "' is not a number in (0, 1]");
    spec.rate = value;
  }
  return spec;
}

bool fault_eligible(FaultKind kind, const pddl::PlanStep& action, bool before) {
  switch (kind) {
    case FaultKind::Slip:
    case FaultKind::Perturb:
      return before && uses_held_item(action.action);
    case FaultKind::Block:
      return before && (action.action == "place-small" || action.action == "place-long" ||
                        action.action == "place-wide");
    case FaultKind::Knock:
    case FaultKind::Tip:
      return !before;
  }
  return false;
}

FaultInjectingExecutor::FaultInjectingExecutor(SkillExecutor& inner, FaultTarget& target,
                                               std::vector<FaultSpec> specs, std::uint64_t seed)
    : inner_(inner),
      target_(target),
      specs_(std::move(specs)),
      random_(seed ^ 0x9e3779b97f4a7c15ULL) {}

void FaultInjectingExecutor::maybe_inject(const pddl::PlanStep& action, bool before) {
  for (const FaultSpec& spec : specs_) {
    if (!fault_eligible(spec.kind, action, before)) continue;
    if (std::uniform_real_distribution<double>(0.0, 1.0)(random_) >= spec.rate) continue;
    bool recoverable = true;
    const std::optional<std::string> made =
        target_.make_fault(spec.kind, action, before, random_, &recoverable);
    if (!made) continue;
    faults_.push_back({spec.kind, step_, action.text(), before, *made, recoverable});
    recovered_.push_back(false);
    return;  // at most one fault per action
  }
}

SkillResult FaultInjectingExecutor::execute(const pddl::PlanStep& action) {
  return execute_in_context(action, {});
}

SkillResult FaultInjectingExecutor::execute_in_context(const pddl::PlanStep& action,
                                                       const SkillContext& context) {
  maybe_inject(action, true);
  const SkillResult result = inner_.execute_in_context(action, context);
  if (result.success) maybe_inject(action, false);
  return result;
}

void FaultInjectingExecutor::on_step_start(std::size_t step, const pddl::PlanStep&,
                                           const PredicateSet&) {
  step_ = step;
}

void FaultInjectingExecutor::on_step_end(std::size_t step, const PredicateSet&, bool success) {
  if (!success) return;
  for (std::size_t i = 0; i < faults_.size(); ++i)
    if (faults_[i].step <= step) recovered_[i] = true;
}

std::size_t FaultInjectingExecutor::recovered() const {
  std::size_t n = 0;
  for (bool r : recovered_) n += r ? 1 : 0;
  return n;
}

std::vector<bool> FaultInjectingExecutor::recovered_flags() const { return recovered_; }

}  // namespace foon
