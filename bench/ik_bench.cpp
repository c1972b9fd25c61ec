// Benchmarks of the kinematics of the iiwa7 model (robots/iiwa7/iiwa7.urdf):
// forward kinematics, the tip Jacobian, and inverse kinematics, both
// warm-started (a 1 kHz trajectory step: the fast path) and from a fixed home.
//
//   build/bin/foon_ik_bench
//
// Speed target: warm-started solve <= 50 us median (counter `median_us`).
// Figures are recorded in docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

#include "foon/motion/forward_kinematics.hpp"
#include "foon/motion/inverse_kinematics.hpp"
#include "foon/motion/jacobian.hpp"

namespace {

const foon::KinematicModel& iiwa7() {
  static const foon::KinematicModel model = foon::KinematicModel::from_file(
      std::filesystem::path(FOON_SOURCE_DIR) / "robots" / "iiwa7" / "iiwa7.urdf");
  return model;
}

Eigen::VectorXd home() {
  Eigen::VectorXd q(7);
  q << 0.0, 0.5, 0.0, -1.5, 0.0, 1.14, 0.0;
  return q;
}

Eigen::VectorXd random_configuration(std::mt19937& rng) {
  const auto& m = iiwa7();
  Eigen::VectorXd q(7);
  for (Eigen::Index i = 0; i < 7; ++i)
    q[i] = std::uniform_real_distribution<double>(m.position_min()[i], m.position_max()[i])(rng);
  return q;
}

void set_percentiles(benchmark::State& state, std::vector<double>& durations_us) {
  if (durations_us.empty()) return;
  std::sort(durations_us.begin(), durations_us.end());
  state.counters["median_us"] = durations_us[durations_us.size() / 2];
  state.counters["p99_us"] = durations_us[durations_us.size() * 99 / 100];
}

void BM_ForwardKinematicsAllLinks(benchmark::State& state) {
  std::mt19937 rng(1);
  const Eigen::VectorXd q = random_configuration(rng);
  std::vector<Eigen::Isometry3d> T;
  for (auto _ : state) {
    foon::forward_kinematics(iiwa7(), q, T);
    benchmark::DoNotOptimize(T.data());
  }
}
BENCHMARK(BM_ForwardKinematicsAllLinks);

void BM_TipJacobian(benchmark::State& state) {
  std::mt19937 rng(1);
  const Eigen::VectorXd q = random_configuration(rng);
  foon::Jacobian J(6, 7);
  for (auto _ : state) {
    auto T = foon::tip_jacobian(iiwa7(), q, J);
    benchmark::DoNotOptimize(T);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_TipJacobian);

// One solve per 1 ms step of a trajectory (a 10 cm circle at 0.2 m/s with a
// tilting tool), seeded with the previous solution.
void BM_IkWarmStart1kHzStep(benchmark::State& state) {
  foon::IkSolver ik(iiwa7());
  Eigen::VectorXd q = home();
  const Eigen::Isometry3d start = foon::tip_pose(iiwa7(), q);
  std::vector<double> durations_us;
  durations_us.reserve(1 << 20);
  long step = 0, converged = 0, iterations = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(++step) * 1e-3, w = 2.0;
    Eigen::Isometry3d target = start;
    target.translation() +=
        Eigen::Vector3d(0.1 * (std::cos(w * t) - 1.0), 0.1 * std::sin(w * t), 0.0);
    target.linear() =
        Eigen::AngleAxisd(0.2 * std::sin(w * t), Eigen::Vector3d::UnitX()) * start.linear();
    const auto t0 = std::chrono::steady_clock::now();
    const foon::IkResult r = ik.solve(target, q);
    const auto t1 = std::chrono::steady_clock::now();
    if (durations_us.size() < durations_us.capacity())
      durations_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    converged += r.converged;
    iterations += r.iterations;
  }
  state.counters["converged_pct"] =
      100.0 * static_cast<double>(converged) / static_cast<double>(step);
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(step);
  set_percentiles(state, durations_us);
}
BENCHMARK(BM_IkWarmStart1kHzStep)->Unit(benchmark::kMicrosecond);

// Random reachable targets (FK of random in-limit configurations) from the
// fixed home, with up to 10 random restarts.
void BM_IkFromHomeRandomTargets(benchmark::State& state) {
  foon::IkOptions options;
  options.max_restarts = static_cast<int>(state.range(0));
  foon::IkSolver ik(iiwa7(), options);
  std::mt19937 rng(20240604);
  std::vector<Eigen::Isometry3d> targets;
  for (int k = 0; k < 1000; ++k)
    targets.push_back(foon::tip_pose(iiwa7(), random_configuration(rng)));
  std::size_t next = 0;
  long solved = 0, count = 0;
  for (auto _ : state) {
    Eigen::VectorXd q = home();
    solved += ik.solve(targets[next], q).converged;
    ++count;
    next = (next + 1) % targets.size();
  }
  state.counters["converged_pct"] =
      100.0 * static_cast<double>(solved) / static_cast<double>(count);
}
BENCHMARK(BM_IkFromHomeRandomTargets)->Arg(0)->Arg(10)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
