// foon::HierarchicalPlanner: two-level planning and execution (issue 5).
//
// Macro level: a MacroTranslation (usually of a universal FOON, see
// scene_macro_problem()) is solved by the macro Planner. Micro level: for each
// macro step in order: perceive -> MicroProblemBuilder::build -> the micro
// Planner -> execute every micro action with the SkillExecutor -> perceive
// again and check that the step's grounded effects (micro_goal()) hold in the
// perceived atoms completed with the MicroWorld's static and helper atoms
// (MicroWorld::completed, as the micro problem's :init is) ->
// next step. The first failure ends the run; the result says which macro step,
// which micro action (if any) and why. Outcomes are values; the InstanceMap
// may throw foon::InputError for a scene that does not fit the recipe.
//
// scene_macro_problem(): merge every recipe into one universal FOON
// (foon::merge_universal), translate it, take the goal of the recipe named by
// `goal_recipe` (its '!' nodes' predicates), keep in :init only atoms the
// scene holds (every name an item type, an ingredient some item of that type
// contains, table or air) and drop the atoms of `missing` ingredients from
// every operator, the init and the goal, removing operators left with no add
// effect (partial recipes). Fast Downward then chooses the units.
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "foon/graph/foon_graph.hpp"
#include "foon/perceiver.hpp"
#include "foon/planning/macro_translator.hpp"
#include "foon/planning/micro_problem_builder.hpp"
#include "foon/planning/planner.hpp"
#include "foon/skill_executor.hpp"

namespace foon {

/// The macro problem of `goal_recipe` over the universal FOON of `recipes`
/// (see above). `missing`: sanitized ingredient / item names left out.
/// Throws foon::InputError when the goal recipe has no '!' node.
MacroTranslation scene_macro_problem(const std::vector<FoonGraph>& recipes,
                                     const FoonGraph& goal_recipe, const InstanceMap& instances,
                                     const std::set<std::string>& missing = {});

struct MacroStepRecord {
  std::size_t index = 0;               ///< 0-based position in the macro plan
  std::string macro_action;            ///< "pour_vodka_0"
  std::vector<pddl::Atom> micro_goal;  ///< grounded effects checked after execution
  std::vector<pddl::PlanStep> micro_plan;
  double planning_s = 0.0;
};

struct HierarchicalResult {
  bool success = false;
  std::vector<pddl::PlanStep> macro_plan;
  double macro_planning_s = 0.0;
  std::vector<MacroStepRecord> steps;  ///< the steps attempted (the last is the failing one)
  /// On failure: the macro step, the micro action (when one was refused) and why.
  std::optional<std::size_t> failed_step;
  std::string failed_macro_action;
  std::optional<pddl::PlanStep> failed_micro_action;
  std::string reason;
  std::size_t micro_length() const;
  double micro_planning_s() const;
  /// "macro step 3 (pour_ice_1), micro action (pick-from-cell cup_ice cell_0_1): REASON"; "" on
  /// success.
  std::string failure_text() const;
};

struct HierarchicalPlannerOptions {
  /// When set, every micro problem is written there as step_<k>_<macro action>.pddl
  /// and its plan as step_<k>_<macro action>.plan (k 1-based), with
  /// micro_domain.pddl, macro_domain.pddl and macro_problem.pddl.
  std::optional<std::filesystem::path> problem_directory;
};

class HierarchicalPlanner {
 public:
  /// The planners must outlive this object.
  HierarchicalPlanner(Planner& macro_planner, Planner& micro_planner, MicroProblemBuilder builder,
                      HierarchicalPlannerOptions options = {});
  HierarchicalResult run(const MacroTranslation& macro, Perceiver& perceiver,
                         SkillExecutor& executor) const;

 private:
  Planner& macro_planner_;
  Planner& micro_planner_;
  MicroProblemBuilder builder_;
  HierarchicalPlannerOptions options_;
};

}  // namespace foon
