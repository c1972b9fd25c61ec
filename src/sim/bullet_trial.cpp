// run_bullet_trial(): randomized scene -> Bullet world + iiwa -> hierarchical plan and execution.
#include "foon/sim/bullet_trial.hpp"

#include <chrono>

#include "foon/error.hpp"
#include "foon/exec/fault_injection.hpp"
#include "foon/motion/inverse_kinematics.hpp"
#include "foon/planning/hierarchical_planner.hpp"
#include "foon/sim/bullet_faults.hpp"
#include "foon/sim/scripted_teacher.hpp"
#include "foon/sim/skill_plan.hpp"

namespace foon {

Eigen::VectorXd home_configuration(const sim::BulletRobot& robot, const sim::Scene& scene) {
  const Eigen::Vector3d base = robot.T_world_base().translation();
  Eigen::Isometry3d T_world_home = Eigen::Isometry3d::Identity();
  T_world_home.linear() << 0, 1, 0, 1, 0, 0, 0, 0, -1;  // tool down, closing along world x
  const RobotDescription& description = robot.description();
  T_world_home.translation() =
      Eigen::Vector3d(base.x() + description.home_reach_m, base.y(),
                      scene.table.height_m + description.home_above_table_m);
  IkOptions options;
  options.max_restarts = 30;
  IkSolver ik(robot.arm(), options);
  // The IK starts from the skill posture (off the singularities), else from zero.
  Eigen::VectorXd q = sim::skill_posture(robot);
  if (q.size() != static_cast<Eigen::Index>(robot.arm_dof()))
    q = Eigen::VectorXd::Zero(robot.arm_dof());
  if (!ik.solve(robot.T_world_base().inverse() * T_world_home, q).converged)
    throw InputError("the robot cannot reach its home pose above the table");
  return q;
}

BulletTrial run_bullet_trial(const sim::Scene& scene, const BulletTrialOptions& options,
                             std::uint64_t seed, ActionContextLibrary& library) {
  const auto t0 = std::chrono::steady_clock::now();
  BulletTrial trial;
  sim::SymbolicTrial& r = trial.result;
  r.seed = seed;
  const sim::TrialSetup setup = sim::prepare_trial(scene, options.plan, seed);
  r.left_out = setup.left_out;
  const sim::Scene& trial_scene = setup.scene;

  sim::BulletWorld world(trial_scene);
  (void)world.settle(2.0);
  const std::string urdf = sim::resolve_data_path(trial_scene, trial_scene.robot.urdf);
  sim::BulletRobot robot(world, urdf, sim::T_world_robot_base(trial_scene.robot));
  robot.set_arm_positions(home_configuration(robot, trial_scene));
  robot.open_gripper();
  world.step(300);
  if (options.on_world_ready) options.on_world_ready(trial_scene, world, robot);

  BulletSkillExecutorOptions executor_options = options.executor;
  executor_options.skills.tuning = options.tuning;
  BulletSkillExecutor* executor_ptr = nullptr;
  sim::ScriptedTeacher teacher(
      world, robot, [&] { return executor_ptr->T_world_command(); }, executor_options.skills);
  BulletSkillExecutor executor(world, robot, setup.micro_domain, setup.symbolic.world,
                               setup.symbolic.initial_state, library, teacher, executor_options);
  executor_ptr = &executor;

  FastDownwardPlanner planner(options.plan.planner);
  // Faults (when asked for) are made around the executor's actions and told the steps.
  BulletFaults fault_target(world, robot, executor);
  FaultInjectingExecutor injecting(executor, fault_target, options.plan.faults, seed);
  HierarchicalObserverList observers;
  const HierarchicalPlanner hierarchical(
      planner, planner, MicroProblemBuilder(setup.micro_domain, setup.instances),
      sim::trial_planner_options(options.plan, seed, injecting, observers));
  sim::record_result(hierarchical.run(setup.macro, executor, injecting), injecting, r);
  trial.demonstrations = executor.counts().demonstrations;
  trial.exact_matches = executor.counts().exact_matches;
  trial.generalized_matches = executor.counts().generalized_matches;
  trial.knocked = executor.counts().knocked;
  trial.unchecked_plays = executor.counts().unchecked_plays;
  trial.joint_space_segments = executor.counts().joint_space_segments;
  trial.sim_s = executor.simulated_s();
  trial.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return trial;
}

}  // namespace foon
