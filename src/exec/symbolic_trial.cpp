// run_symbolic_trial(): randomized scene -> symbolic world -> hierarchical plan.
#include "foon/exec/symbolic_trial.hpp"

#include <random>
#include <set>

#include "foon/error.hpp"
#include "foon/exec/symbolic_faults.hpp"
#include "foon/exec/symbolic_world.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/planning/hierarchical_planner.hpp"
#include "foon/scene/symbolic_scene.hpp"

namespace foon::sim {

std::vector<std::string> partial_left_out(const Scene& scene, std::uint64_t seed) {
  const SymbolicScene symbolic = symbolic_scene(scene);
  std::vector<std::string> ingredients = symbolic.world.ingredients();
  for (const MicroItem& item : symbolic.world.items)
    if (item.food)
      ingredients.push_back(
          MacroTranslator::sanitize(item.foon_name ? *item.foon_name : item.type));
  std::mt19937_64 generator(seed);
  std::vector<std::string> left_out;
  for (const std::string& ingredient : ingredients)
    if (generator() % 3 == 0) left_out.push_back(ingredient);
  if (!ingredients.empty() && left_out.size() == ingredients.size())
    left_out.erase(left_out.begin());
  return left_out;
}

TrialSetup prepare_trial(const Scene& scene, const SymbolicTrialOptions& options,
                         std::uint64_t seed) {
  Scene trial_scene = options.randomize ? randomized(scene, seed) : scene;
  SymbolicScene symbolic = symbolic_scene(trial_scene);
  pddl::Domain micro_domain = pddl::parse_domain_file(options.micro_domain);
  std::vector<FoonGraph> recipes;
  // Read as `foon plan` reads: irregular lines normalized, malformed units
  // left out (foon_exec reports them before any trial).
  foon::ReadReport report;
  for (const std::filesystem::path& file : options.recipe_files)
    recipes.push_back(read_foon_file(file, lenient_read_options(), report));
  const FoonGraph goal_recipe = read_foon_file(options.goal_recipe, lenient_read_options(), report);
  std::vector<std::string> left_out;
  if (options.partial) left_out = partial_left_out(trial_scene, seed);
  InstanceMap instances(symbolic.world);
  MacroTranslation macro;
  try {
    macro = scene_macro_problem(recipes, goal_recipe, instances,
                                std::set<std::string>(left_out.begin(), left_out.end()));
  } catch (const InputError& e) {
    throw InputError(options.goal_recipe.string() + ": " + e.what());
  }
  return TrialSetup{std::move(trial_scene), std::move(symbolic), std::move(micro_domain),
                    std::move(instances),   std::move(macro),    std::move(left_out)};
}

HierarchicalPlannerOptions trial_planner_options(const SymbolicTrialOptions& options,
                                                 std::uint64_t seed,
                                                 FaultInjectingExecutor& injecting,
                                                 HierarchicalObserverList& observers) {
  HierarchicalPlannerOptions hierarchical_options;
  hierarchical_options.micro_timeout_s = options.micro_timeout_s;
  if (options.problem_directory)
    hierarchical_options.problem_directory =
        *options.problem_directory / (options.problem_folder_prefix + std::to_string(seed));
  observers.add(options.observer);
  observers.add(&injecting);
  hierarchical_options.observer = &observers;
  return hierarchical_options;
}

void record_result(const HierarchicalResult& result, const FaultInjectingExecutor& injecting,
                   SymbolicTrial& trial) {
  trial.faults = injecting.faults();
  trial.fault_recovered = injecting.recovered_flags();
  trial.success = result.success;
  trial.macro_length = result.macro_plan.size();
  trial.micro_length = result.micro_length();
  trial.planning_s = result.macro_planning_s + result.micro_planning_s();
  if (!result.success) {
    trial.failure = result.failure_text();
    trial.failure_reason = result.failure_reason();
    trial.failure_kind = result.failure_kind();
    trial.failed_step = result.failed_step;
    trial.failed_macro_action = result.failed_macro_action;
  }
  trial.steps = result.steps;
  trial.macro_plan = result.macro_plan;
  trial.macro_planning_s = result.macro_planning_s;
  trial.repairs = result.repairs;
  trial.planner_calls = result.planner_calls;
}

SymbolicTrial run_symbolic_trial(const Scene& scene, const SymbolicTrialOptions& options,
                                 std::uint64_t seed) {
  const TrialSetup setup = prepare_trial(scene, options, seed);
  SymbolicTrial trial;
  trial.seed = seed;
  trial.left_out = setup.left_out;
  FastDownwardPlanner planner(options.planner);
  SymbolicWorld world(setup.micro_domain, setup.symbolic.world, setup.symbolic.initial_state);
  // Faults (when asked for) are made around the world's actions and told the steps.
  SymbolicFaults target(world);
  FaultInjectingExecutor injecting(world, target, options.faults, seed);
  HierarchicalObserverList observers;
  const HierarchicalPlanner hierarchical(
      planner, planner, MicroProblemBuilder(setup.micro_domain, setup.instances),
      trial_planner_options(options, seed, injecting, observers));
  record_result(hierarchical.run(setup.macro, world, injecting), injecting, trial);
  return trial;
}

std::size_t SymbolicTrial::recovered() const {
  std::size_t n = 0;
  for (bool r : fault_recovered) n += r ? 1 : 0;
  return n;
}

}  // namespace foon::sim
