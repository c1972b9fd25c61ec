// Action contexts: signatures, lookup and learning (foon/motion/action_context.hpp).
// The YAML storage is in action_context_yaml.cpp.
#include "foon/motion/action_context.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <string>
#include <utility>

#include "foon/error.hpp"

namespace foon {
namespace {

ActionSignature signature_of(const pddl::PlanStep& step, const ContextGeometry& geometry) {
  ActionSignature signature;
  signature.name = step.action;
  signature.classes.reserve(step.args.size());
  for (const std::string& arg : step.args) signature.classes.push_back(geometry.class_of(arg));
  return signature;
}

std::optional<ActionSignature> neighbour_signature(const std::optional<pddl::PlanStep>& step,
                                                   const std::optional<GridCell>& current_cell,
                                                   const ContextGeometry& geometry) {
  if (!step) return std::nullopt;
  ActionSignature signature = signature_of(*step, geometry);
  if (current_cell) {
    if (const std::optional<GridCell> cell = geometry.cell_of(geometry.target_of(*step))) {
      signature.offset = GridCell{cell->row - current_cell->row, cell->col - current_cell->col};
    }
  }
  return signature;
}

int clamp_unit(int v) { return std::clamp(v, -1, 1); }

/// The 3 x 3 neighbourhood direction of an offset (none stays none).
std::optional<GridCell> direction_of(const std::optional<GridCell>& offset) {
  if (!offset) return std::nullopt;
  return GridCell{clamp_unit(offset->row), clamp_unit(offset->col)};
}

/// Whether a stored neighbour (a_prev or a_next) signature matches the query's
/// in the generalized sense; adds the L1 distance of the exact offsets to `distance`.
bool neighbour_matches(const std::optional<ActionSignature>& stored,
                       const std::optional<ActionSignature>& query, long& distance) {
  if (!stored && !query) return true;
  if (!stored || !query) return false;
  if (stored->name != query->name || stored->classes != query->classes) return false;
  if (direction_of(stored->offset) != direction_of(query->offset)) return false;
  if (stored->offset && query->offset) {
    distance += std::labs(static_cast<long>(stored->offset->row) - query->offset->row) +
                std::labs(static_cast<long>(stored->offset->col) - query->offset->col);
  }
  return true;
}

}  // namespace

bool ActionSignature::operator==(const ActionSignature& other) const {
  return name == other.name && classes == other.classes && offset == other.offset;
}

ContextSignature context_signature(const std::optional<pddl::PlanStep>& previous,
                                   const pddl::PlanStep& current,
                                   const std::optional<pddl::PlanStep>& next,
                                   const ContextGeometry& geometry) {
  ContextSignature signature;
  signature.current = signature_of(current, geometry);
  const std::optional<GridCell> current_cell = geometry.cell_of(geometry.target_of(current));
  signature.previous = neighbour_signature(previous, current_cell, geometry);
  signature.next = neighbour_signature(next, current_cell, geometry);
  return signature;
}

ActionContext learn_action_context(const std::optional<pddl::PlanStep>& previous,
                                   const pddl::PlanStep& current,
                                   const std::optional<pddl::PlanStep>& next,
                                   const Demonstration& demonstration,
                                   const ContextGeometry& geometry, std::size_t basis_count) {
  if (demonstration.segments.empty()) {
    throw InputError("demonstration of " + current.text() + " has no segments");
  }
  ActionContext context;
  context.previous = previous;
  context.current = current;
  context.next = next;
  context.signature = context_signature(previous, current, next, geometry);
  context.target = demonstration.target;
  context.segments.reserve(demonstration.segments.size());
  for (const DemonstratedSegment& demo : demonstration.segments) {
    SkillSegment segment;
    segment.label = demo.label;
    segment.dmp = CartesianDmp::learn(demo.trajectory, basis_count).parameters();
    segment.gripper_after = demo.gripper_after;
    segment.hold_s = demo.hold_s;
    context.segments.push_back(std::move(segment));
  }
  if (demonstration.rhythm) {
    const RhythmicDemonstration& demo = *demonstration.rhythm;
    if (demo.samples.cols() != 3) {
      throw InputError("rhythmic demonstration of " + current.text() +
                       ": samples must be M x 3 tcp positions, got " +
                       std::to_string(demo.samples.rows()) + " x " +
                       std::to_string(demo.samples.cols()));
    }
    if (demo.after_segment >= demonstration.segments.size()) {
      throw InputError("rhythmic demonstration of " + current.text() + ": after_segment " +
                       std::to_string(demo.after_segment) + " is not one of the " +
                       std::to_string(demonstration.segments.size()) + " segments");
    }
    if (!(demo.duration_s > 0.0)) {
      throw InputError("rhythmic demonstration of " + current.text() +
                       ": duration_s must be positive");
    }
    RhythmicSegment rhythm;
    rhythm.after_segment = demo.after_segment;
    rhythm.duration_s = demo.duration_s;
    rhythm.dmp = RhythmicDmp::learn(demo.samples, demo.period_s, 25).parameters();
    context.rhythm = std::move(rhythm);
  }
  return context;
}

const char* to_string(ContextMatch match) {
  switch (match) {
    case ContextMatch::Exact:
      return "exact";
    case ContextMatch::Generalized:
      return "generalized";
  }
  return "exact";
}

void ActionContextLibrary::add(ActionContext context) { contexts_.push_back(std::move(context)); }

std::optional<ContextLookup> ActionContextLibrary::lookup(
    const std::optional<pddl::PlanStep>& previous, const pddl::PlanStep& current,
    const std::optional<pddl::PlanStep>& next, const ContextGeometry& geometry) const {
  for (const ActionContext& context : contexts_) {
    if (context.current == current && context.previous == previous && context.next == next) {
      return ContextLookup{&context, ContextMatch::Exact};
    }
  }
  const ContextSignature query = context_signature(previous, current, next, geometry);
  const ActionContext* best = nullptr;
  long best_distance = std::numeric_limits<long>::max();
  for (const ActionContext& context : contexts_) {
    const ContextSignature& stored = context.signature;
    if (stored.current.name != query.current.name ||
        stored.current.classes != query.current.classes) {
      continue;
    }
    long distance = 0;
    if (!neighbour_matches(stored.previous, query.previous, distance)) continue;
    if (!neighbour_matches(stored.next, query.next, distance)) continue;
    if (distance < best_distance) {  // strict: the earliest stored wins a tie
      best = &context;
      best_distance = distance;
    }
  }
  if (!best) return std::nullopt;
  return ContextLookup{best, ContextMatch::Generalized};
}

}  // namespace foon
