// foon::run_bullet_trial(): one run of a recipe on the simulated robot, as
// `foon_exec --recipe NAME` does it: randomize the scene (as the symbolic
// trial does, same seed, same partial subset), build the BulletWorld and let
// it settle, load the iiwa at its mount in a home pose, plan the macro problem
// over the universal FOON of all recipes with the goal of one of them, and
// run the HierarchicalPlanner with the BulletSkillExecutor as both perceiver
// and executor, the ScriptedTeacher as the demonstrator and `library` as the
// action contexts (contexts learned in the trial are added to it when
// options.learn is set).
//
// A trial succeeds when every macro step's effects hold by perception and no
// object left the table. Outcomes are values; unreadable recipe, domain or
// URDF files throw foon::ParseError / foon::IoError, a scene that does not
// fit the recipe foon::InputError.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "foon/exec/symbolic_trial.hpp"
#include "foon/motion/action_context.hpp"
#include "foon/scene/scene.hpp"
#include "foon/sim/bullet_skill_executor.hpp"
#include "foon/skills/tuning.hpp"

namespace foon {

struct BulletTrialOptions {
  sim::SymbolicTrialOptions
      plan;  ///< recipes, goal, micro domain, randomize, partial, planner, PDDL dir, observer
  /// executor.on_sample is the per-step recording hook (every log_every_steps 1 ms steps).
  BulletSkillExecutorOptions executor;
  /// Every number that tunes the skills (foon/skills/tuning.hpp); copied into
  /// executor.skills.tuning for the executor and the scripted teacher.
  skills::SkillTuning tuning;
  /// Called once the world has settled and the arm stands at home, before
  /// planning, with the randomized scene; the world and robot live until
  /// run_bullet_trial returns (recorders keep pointers to them). May be empty.
  std::function<void(const sim::Scene& trial_scene, sim::BulletWorld& world,
                     sim::BulletRobot& robot)>
      on_world_ready;
};

struct BulletTrial {
  sim::SymbolicTrial result;  ///< seed, success, lengths, planning time, failure, steps
  std::size_t demonstrations = 0;
  std::size_t exact_matches = 0;
  std::size_t generalized_matches = 0;
  std::size_t knocked = 0;               ///< BulletExecutionCounts::knocked
  std::size_t unchecked_plays = 0;       ///< BulletExecutionCounts::unchecked_plays
  std::size_t joint_space_segments = 0;  ///< BulletExecutionCounts::joint_space_segments
  double sim_s = 0.0;                    ///< simulated seconds
  double wall_s = 0.0;                   ///< the whole trial, wall clock
};

BulletTrial run_bullet_trial(const sim::Scene& scene, const BulletTrialOptions& options,
                             std::uint64_t seed, ActionContextLibrary& library);

/// The arm configuration the trials start from: tool pointing down 0.35 m
/// above the table's centre line in front of the robot (solved by IK).
Eigen::VectorXd home_configuration(const sim::BulletRobot& robot, const sim::Scene& scene);

}  // namespace foon
