// Real-time factor of the simulated robot: the iiwa7 with its gripper
// tracking a moving tcp target at 1 kHz: per 1 ms step one warm-started IK
// solve, new joint motor targets, one Bullet step (double precision).
// * BM_SimRtfSceneWorld: in the Greek salad scene (data/scenes/
//   greek_salad.yaml, BulletWorld: floor plane, table, 13 objects, hollow
//   containers as compounds); extra free boxes bring the number of
//   objects to `min_objects`. BulletWorld lets objects at rest sleep, so
//   after their first 2 s at rest these cost little.
// * BM_SimRtfBoxWorld: in a plain btMultiBodyDynamicsWorld with a static
//   table box and `objects` free 4 cm boxes on it (no floor plane, no
//   compounds): the robot's own cost with ~20 awake objects.
// Argument solver_iterations: Bullet's default 10 (BulletWorld uses 20).
//
//   build/bin/foon_sim_rtf_bench
//
// Speed target: rtf >= 10 (simulated seconds per second of CPU time; Google
// Benchmark's rate counters use CPU time) with 10 solver iterations and ~20
// awake objects. Figures: docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <vector>

#include "foon/motion/forward_kinematics.hpp"
#include "foon/motion/inverse_kinematics.hpp"
#include "foon/scene/scene_loader.hpp"
#include "foon/sim/bullet_robot.hpp"
#include "foon/sim/bullet_world.hpp"

namespace {

namespace fs = std::filesystem;
using foon::sim::BulletWorld;

/// Free 4 cm boxes (0.1 kg) resting on the table beside the far row's cells
/// (which span |y| <= 0.34 m in the Greek salad scene), 7 cm apart, never
/// sleeping.
class ExtraBoxes {
 public:
  ExtraBoxes(BulletWorld& world, int count) : world_(world) {
    const Eigen::Isometry3d T_world_table = world.T_world_table();
    const auto& table = world.scene().table;
    for (int i = 0; i < count; ++i) {
      auto shape = std::make_unique<btBoxShape>(btVector3(0.02, 0.02, 0.02));
      shape->setMargin(0.001);
      btVector3 inertia;
      shape->calculateLocalInertia(0.1, inertia);
      const double side = i % 2 == 0 ? 1.0 : -1.0;
      const double y = side * std::min(0.5 * table.size_m.y() - 0.03, 0.40 + 0.07 * (i / 2));
      const Eigen::Vector3d p =
          T_world_table * Eigen::Vector3d(0.5 * table.size_m.x() - 0.08, y, 0.0205);
      btRigidBody::btRigidBodyConstructionInfo info(0.1, nullptr, shape.get(), inertia);
      info.m_startWorldTransform.setIdentity();
      info.m_startWorldTransform.setOrigin(btVector3(p.x(), p.y(), p.z()));
      info.m_friction = 0.6;
      auto body = std::make_unique<btRigidBody>(info);
      body->setActivationState(DISABLE_DEACTIVATION);
      world.dynamics().addRigidBody(body.get());
      shapes_.push_back(std::move(shape));
      bodies_.push_back(std::move(body));
    }
  }
  ~ExtraBoxes() {
    for (auto& body : bodies_) world_.dynamics().removeRigidBody(body.get());
  }

 private:
  BulletWorld& world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
};

Eigen::Isometry3d tool_down_at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  T.translation() = p;
  return T;
}

void BM_SimRtfSceneWorld(benchmark::State& state) {
  const auto scene = foon::sim::load_scene_file(
      (fs::path(FOON_SOURCE_DIR) / "data" / "scenes" / "greek_salad.yaml").string());
  BulletWorld world(scene);
  world.dynamics().getSolverInfo().m_numIterations = static_cast<int>(state.range(0));
  const int awake = static_cast<int>(state.range(1));
  ExtraBoxes extra(world, std::max(0, awake - static_cast<int>(world.objects().size())));
  const Eigen::Isometry3d T_world_base = foon::sim::T_world_robot_base(scene.robot);
  foon::sim::BulletRobot robot(world, fs::path(FOON_SOURCE_DIR) / "robots" / "iiwa7" / "iiwa7.urdf",
                               T_world_base);

  // A 10 cm circle at 0.2 m/s, 0.35 m above the table, 0.5 m in front of the base.
  const Eigen::Vector3d centre = T_world_base * Eigen::Vector3d(0.5, 0.0, 0.35);
  auto target_at = [&](double t) {
    const double w = 2.0;
    return tool_down_at(centre +
                        Eigen::Vector3d(0.1 * std::cos(w * t), 0.1 * std::sin(w * t), 0.0));
  };
  foon::IkOptions global;
  global.max_restarts = 20;
  foon::IkSolver start_ik(robot.arm(), global);
  Eigen::VectorXd q(7);
  q << 0.0, 0.5, 0.0, -1.5, 0.0, 1.14, 0.0;
  if (!start_ik.solve(T_world_base.inverse() * target_at(0.0), q).converged) {
    state.SkipWithError("no IK solution for the start of the circle");
    return;
  }
  robot.set_arm_positions(q);
  robot.open_gripper();
  world.step(200);

  foon::IkSolver ik(robot.arm());
  const Eigen::Isometry3d T_base_world = T_world_base.inverse();
  long steps = 0, ik_failures = 0;
  double ik_s = 0, worst_tracking_m = 0;
  Eigen::VectorXd q_previous = q;
  for (auto _ : state) {
    const double t = static_cast<double>(++steps) * BulletWorld::kTimeStep_s;
    const Eigen::Isometry3d target = target_at(t);
    const auto t0 = std::chrono::steady_clock::now();
    q_previous = q;
    ik_failures += !ik.solve(T_base_world * target, q).converged;
    ik_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    robot.set_joint_targets(q, (q - q_previous) / BulletWorld::kTimeStep_s);
    world.step();
    if (steps > 500)
      worst_tracking_m = std::max(
          worst_tracking_m, (robot.T_world_tcp().translation() - target.translation()).norm());
  }
  state.counters["rtf"] = benchmark::Counter(static_cast<double>(steps) * BulletWorld::kTimeStep_s,
                                             benchmark::Counter::kIsRate);
  state.counters["ik_us"] = 1e6 * ik_s / static_cast<double>(steps);
  state.counters["objects"] = static_cast<double>(world.objects().size()) +
                              std::max(0, awake - static_cast<int>(world.objects().size()));
  state.counters["ik_failures"] = static_cast<double>(ik_failures);
  state.counters["tracking_mm"] = 1e3 * worst_tracking_m;
}
BENCHMARK(BM_SimRtfSceneWorld)
    ->ArgNames({"solver_iterations", "min_objects"})
    ->Args({10, 20})
    ->Args({20, 20})
    ->Args({10, 0})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(3.0);

// A plain world: static table box (top at z = 0, in front of the robot at the
// origin), `count` free 4 cm boxes (0.1 kg) on it in a grid, never sleeping.
class BoxWorld {
 public:
  BoxWorld(int solver_iterations, int count)
      : dispatcher_(&config_), world_(&dispatcher_, &broadphase_, &solver_, &config_) {
    world_.setGravity(btVector3(0, 0, -9.81));
    world_.getSolverInfo().m_numIterations = solver_iterations;
    add_box(Eigen::Vector3d(0.55, 0.0, -0.05), Eigen::Vector3d(0.7, 1.4, 0.1), 0.0);
    for (int i = 0; i < count; ++i) {
      const int row = i / 5, column = i % 5;
      add_box(Eigen::Vector3d(0.35 + 0.1 * row, -0.5 + 0.1 * column + (column >= 3 ? 0.5 : 0.0),
                              0.0205),
              Eigen::Vector3d::Constant(0.04), 0.1);
    }
  }
  ~BoxWorld() {
    for (auto& body : bodies_) world_.removeRigidBody(body.get());
  }
  btMultiBodyDynamicsWorld& dynamics() { return world_; }
  void step() { world_.stepSimulation(0.001, 0, 0.001); }

 private:
  void add_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double mass) {
    auto shape = std::make_unique<btBoxShape>(btVector3(size.x() / 2, size.y() / 2, size.z() / 2));
    shape->setMargin(0.001);
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape.get(), inertia);
    info.m_startWorldTransform.setIdentity();
    info.m_startWorldTransform.setOrigin(btVector3(centre.x(), centre.y(), centre.z()));
    info.m_friction = 0.6;
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    world_.addRigidBody(body.get());
    shapes_.push_back(std::move(shape));
    bodies_.push_back(std::move(body));
  }
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btMultiBodyConstraintSolver solver_;
  btMultiBodyDynamicsWorld world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
};

void BM_SimRtfBoxWorld(benchmark::State& state) {
  BoxWorld world(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  foon::sim::BulletRobot robot(world.dynamics(),
                               fs::path(FOON_SOURCE_DIR) / "robots" / "iiwa7" / "iiwa7.urdf",
                               Eigen::Isometry3d::Identity());
  // A 10 cm circle at 0.2 m/s, 0.3 m above the table, 0.55 m in front of the base.
  auto target_at = [](double t) {
    return tool_down_at(
        Eigen::Vector3d(0.55 + 0.1 * std::cos(2.0 * t), 0.1 * std::sin(2.0 * t), 0.3));
  };
  foon::IkOptions global;
  global.max_restarts = 20;
  foon::IkSolver start_ik(robot.arm(), global);
  Eigen::VectorXd q(7);
  q << 0.0, 0.5, 0.0, -1.5, 0.0, 1.14, 0.0;
  if (!start_ik.solve(target_at(0.0), q).converged) {
    state.SkipWithError("no IK solution for the start of the circle");
    return;
  }
  robot.set_arm_positions(q);
  robot.open_gripper();
  for (int i = 0; i < 200; ++i) world.step();
  foon::IkSolver ik(robot.arm());
  long steps = 0, ik_failures = 0;
  double worst_tracking_m = 0;
  Eigen::VectorXd q_previous = q;
  for (auto _ : state) {
    const Eigen::Isometry3d target = target_at(static_cast<double>(++steps) * 0.001);
    q_previous = q;
    ik_failures += !ik.solve(target, q).converged;
    robot.set_joint_targets(q, (q - q_previous) / 0.001);
    world.step();
    if (steps > 500)
      worst_tracking_m = std::max(
          worst_tracking_m, (robot.T_world_tcp().translation() - target.translation()).norm());
  }
  state.counters["rtf"] =
      benchmark::Counter(static_cast<double>(steps) * 0.001, benchmark::Counter::kIsRate);
  state.counters["ik_failures"] = static_cast<double>(ik_failures);
  state.counters["tracking_mm"] = 1e3 * worst_tracking_m;
}
BENCHMARK(BM_SimRtfBoxWorld)
    ->ArgNames({"solver_iterations", "objects"})
    ->Args({10, 20})
    ->Args({10, 0})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
