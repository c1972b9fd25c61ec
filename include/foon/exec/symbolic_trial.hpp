// foon::sim::run_symbolic_trial(): one run of a recipe in a symbolic world
// built from a scene file, as `foon_exec --symbolic` does it: randomize the
// scene (Scene::randomization, foon::sim::randomized), turn it into a
// SymbolicWorld (symbolic_scene()), plan the macro problem over the universal
// FOON of the recipe files (one file: that recipe alone) with the goal of one
// of them (scene_macro_problem: its '!' nodes, else its last unit's outputs),
// and execute it with the HierarchicalPlanner.
//
// Partial recipes: a random subset of the scene's ingredients (the contents of
// its containers and its food items, as macro names) is left out (each with
// probability 1/3, at least one kept), at the PDDL level (scene_macro_problem's
// `missing`). Draws come from std::mt19937_64 seeded with the trial's seed,
// whose output the C++ standard fixes (so the subset is the same everywhere).
//
// Outcomes are values; an unreadable recipe or micro domain file throws
// foon::ParseError / foon::IoError, a scene that does not fit the recipe
// foon::InputError.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "foon/exec/fault_injection.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "foon/planning/hierarchical_planner.hpp"
#include "foon/scene/scene.hpp"
#include "foon/scene/symbolic_scene.hpp"

namespace foon::sim {

struct SymbolicTrialOptions {
  /// Every recipe merged into the universal FOON (foon_exec: data/recipes/*.txt
  /// for a bundled recipe or --universal, else the goal recipe alone).
  std::vector<std::filesystem::path> recipe_files;
  /// The recipe whose goal ('!' nodes, else its last unit's outputs) is planned for.
  std::filesystem::path goal_recipe;
  /// pddl/micro_domain.pddl
  std::filesystem::path micro_domain;
  bool randomize = true;
  bool partial = false;
  FastDownwardOptions planner;
  /// Wall-clock limit of each micro planner call, seconds
  /// (HierarchicalPlannerOptions::micro_timeout_s; planner.timeout_s applies too).
  double micro_timeout_s = kMicroTimeoutDefaultS;
  /// When set, the macro and micro PDDL of each trial go to
  /// <dir>/<problem_folder_prefix><S>/ (HierarchicalPlannerOptions::problem_directory).
  std::optional<std::filesystem::path> problem_directory;
  std::string problem_folder_prefix = "seed_";
  /// Told of each trial's progress (HierarchicalPlannerOptions::observer); not
  /// owned, may be null, must outlive the trial.
  HierarchicalObserver* observer = nullptr;
  /// Faults to inject (foon/exec/fault_injection.hpp), drawn from the trial's seed.
  std::vector<FaultSpec> faults;
};

struct SymbolicTrial {
  std::uint64_t seed = 0;
  bool success = false;
  std::size_t macro_length = 0;
  std::size_t micro_length = 0;
  double planning_s = 0.0;  ///< macro + all micro planner calls, wall clock
  std::optional<std::string> failure;
  /// On failure, from the HierarchicalResult's fields: failure_reason(),
  /// failure_kind(), the failed macro step (0-based; none: macro planning) and its action.
  std::optional<std::string> failure_reason;
  std::string failure_kind;
  std::optional<std::size_t> failed_step;
  std::string failed_macro_action;
  std::vector<std::string> left_out;  ///< ingredients left out (partial)
  /// Each attempted macro step with its micro plan (the last is the failing one).
  std::vector<MacroStepRecord> steps;
  /// The macro plan in force at the end (after macro repairs); empty when none was found.
  std::vector<pddl::PlanStep> macro_plan;
  double macro_planning_s = 0.0;      ///< every macro planner call, wall clock
  std::vector<RepairRecord> repairs;  ///< in order
  /// Every planner call of the trial (HierarchicalResult::planner_calls), in order.
  std::vector<PlannerCallRecord> planner_calls;
  std::vector<InjectedFault> faults;  ///< the faults injected, in order
  std::vector<bool> fault_recovered;  ///< per fault: the run got past it
  std::size_t injected() const { return faults.size(); }
  std::size_t recovered() const;
};

SymbolicTrial run_symbolic_trial(const Scene& scene, const SymbolicTrialOptions& options,
                                 std::uint64_t seed);

/// What a trial with this seed plans with (shared by the symbolic and the
/// Bullet trials): the randomized scene, its symbolic form, the micro domain,
/// the instance map, the macro problem and the ingredients left out.
struct TrialSetup {
  Scene scene;
  SymbolicScene symbolic;
  pddl::Domain micro_domain;
  InstanceMap instances;
  MacroTranslation macro;
  std::vector<std::string> left_out;
};
TrialSetup prepare_trial(const Scene& scene, const SymbolicTrialOptions& options,
                         std::uint64_t seed);
/// The HierarchicalPlanner's options of a trial: its PDDL directory, and as
/// observer `observers`, to which the trial's observer and `injecting` (the
/// trial's fault injection) are added; both must outlive the run.
HierarchicalPlannerOptions trial_planner_options(const SymbolicTrialOptions& options,
                                                 std::uint64_t seed,
                                                 FaultInjectingExecutor& injecting,
                                                 HierarchicalObserverList& observers);
/// Copies the outcome of a hierarchical run, and the faults `injecting` made,
/// into the trial's record.
void record_result(const HierarchicalResult& result, const FaultInjectingExecutor& injecting,
                   SymbolicTrial& trial);

/// The ingredients (macro names) a partial trial with this seed leaves out of `scene`.
std::vector<std::string> partial_left_out(const Scene& scene, std::uint64_t seed);

}  // namespace foon::sim
