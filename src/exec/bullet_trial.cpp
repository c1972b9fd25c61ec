// run_bullet_trial(): randomized scene -> Bullet world + iiwa -> hierarchical plan and execution.
#include "foon/exec/bullet_trial.hpp"

#include <chrono>
#include <set>

#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/motion/inverse_kinematics.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/planning/hierarchical_planner.hpp"
#include "foon/sim/scripted_teacher.hpp"
#include "foon/sim/symbolic_scene.hpp"

namespace foon {

Eigen::VectorXd home_configuration(const sim::BulletRobot& robot, const sim::Scene& scene) {
  const Eigen::Vector3d base = robot.T_world_base().translation();
  Eigen::Isometry3d T_world_home = Eigen::Isometry3d::Identity();
  T_world_home.linear() << 0, 1, 0, 1, 0, 0, 0, 0, -1;  // tool down, closing along world x
  T_world_home.translation() = Eigen::Vector3d(base.x() + 0.45, base.y(), scene.table.height_m + 0.35);
  IkOptions options;
  options.max_restarts = 30;
  IkSolver ik(robot.arm(), options);
  Eigen::VectorXd q(robot.arm_dof());
  q.setZero();
  if (q.size() == 7) q << 0.0, 0.5, 0.0, -1.5, 0.0, 1.14, 0.0;
  if (!ik.solve(robot.T_world_base().inverse() * T_world_home, q).converged)
    throw InputError("the robot cannot reach its home pose above the table");
  return q;
}

BulletTrial run_bullet_trial(const sim::Scene& scene, const BulletTrialOptions& options, std::uint64_t seed,
                             ActionContextLibrary& library) {
  const auto t0 = std::chrono::steady_clock::now();
  BulletTrial trial;
  sim::SymbolicTrial& r = trial.result;
  r.seed = seed;
  const sim::SymbolicTrialOptions& plan = options.plan;
  const sim::Scene trial_scene = plan.randomize ? sim::randomized(scene, seed) : scene;
  const sim::SymbolicScene symbolic = sim::symbolic_scene(trial_scene);
  const pddl::Domain micro_domain = pddl::parse_domain_file(plan.micro_domain);
  std::vector<FoonGraph> recipes;
  for (const std::filesystem::path& file : plan.recipe_files) recipes.push_back(read_foon_file(file));
  const FoonGraph goal_recipe = read_foon_file(plan.goal_recipe);
  if (plan.partial) r.left_out = sim::partial_left_out(trial_scene, seed);
  const InstanceMap instances(symbolic.world);
  const MacroTranslation macro = scene_macro_problem(
      recipes, goal_recipe, instances, std::set<std::string>(r.left_out.begin(), r.left_out.end()));

  sim::BulletWorld world(trial_scene);
  (void)world.settle(2.0);
  const std::string urdf = sim::resolve_data_path(trial_scene, trial_scene.robot.urdf);
  sim::BulletRobot robot(world, urdf, sim::T_world_robot_base(trial_scene.robot));
  robot.set_arm_positions(home_configuration(robot, trial_scene));
  robot.open_gripper();
  world.step(300);

  ActionContextLibrary scratch = library;  // contexts of this trial when not learning
  ActionContextLibrary& contexts = options.executor.learn ? library : scratch;
  BulletSkillExecutor* executor_ptr = nullptr;
  sim::ScriptedTeacher teacher(world, robot, [&] { return executor_ptr->T_world_command(); },
                               options.executor.skills);
  BulletSkillExecutor executor(world, robot, micro_domain, symbolic.world, symbolic.initial_state, contexts,
                               teacher, options.executor);
  executor_ptr = &executor;

  FastDownwardPlanner planner(plan.planner);
  HierarchicalPlannerOptions hierarchical_options;
  if (plan.problem_directory)
    hierarchical_options.problem_directory = *plan.problem_directory / ("seed_" + std::to_string(seed));
  const HierarchicalPlanner hierarchical(planner, planner, MicroProblemBuilder(micro_domain, instances),
                                         hierarchical_options);
  const HierarchicalResult result = hierarchical.run(macro, executor, executor);
  r.success = result.success;
  r.macro_length = result.macro_plan.size();
  r.micro_length = result.micro_length();
  r.planning_s = result.macro_planning_s + result.micro_planning_s();
  if (!result.success) r.failure = result.failure_text();
  r.steps = result.steps;
  trial.demonstrations = executor.counts().demonstrations;
  trial.exact_matches = executor.counts().exact_matches;
  trial.generalized_matches = executor.counts().generalized_matches;
  trial.sim_s = executor.simulated_s();
  trial.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return trial;
}

}  // namespace foon
