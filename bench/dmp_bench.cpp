// Benchmarks of the DMPs (include/foon/motion/dmp.hpp): one 1 kHz step of a
// CartesianDmp (position + orientation, 30 basis functions) and of a 3-D
// RhythmicDmp (25 basis functions), and learning a CartesianDmp from a 2 s
// demonstration sampled at 1 kHz (2001 samples) with 30 basis functions.
//
//   build/bin/foon_dmp_bench
//
// The 1 kHz budget is 1 ms per control cycle; a DMP step should be a small
// fraction of it (a few hundred ns).
#include <benchmark/benchmark.h>

#include <cmath>

#include "foon/motion/dmp.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// A 2 s minimum-jerk transport (0.4 m, curved, 80 deg turn) at `rate_hz`.
foon::CartesianTrajectory demonstration(double rate_hz) {
  foon::CartesianTrajectory d;
  const int n = static_cast<int>(std::lround(2.0 * rate_hz));
  for (int k = 0; k <= n; ++k) {
    const double t = 2.0 * k / n, u = t / 2.0, s = u * u * u * (10 - 15 * u + 6 * u * u);
    d.push_back(
        t, Eigen::Vector3d(0.4 + 0.3 * s, 0.15 * std::sin(kPi * s), 0.3 - 0.1 * s),
        Eigen::Quaterniond(Eigen::AngleAxisd(80.0 * kPi / 180.0 * s, Eigen::Vector3d::UnitZ())));
  }
  return d;
}

void BM_CartesianDmpStep1kHz(benchmark::State& state) {
  foon::CartesianDmp dmp = foon::CartesianDmp::learn(demonstration(100.0), 30);
  dmp.reset();
  long steps = 0;
  for (auto _ : state) {
    if (dmp.time_s() >= 3.0) dmp.reset();  // restart every 3 s of motion (a few ns per 3000 steps)
    dmp.step(0.001);
    benchmark::DoNotOptimize(dmp.position_m().data());
    benchmark::DoNotOptimize(dmp.orientation().coeffs().data());
    ++steps;
  }
  state.SetItemsProcessed(steps);
}
BENCHMARK(BM_CartesianDmpStep1kHz);

void BM_CartesianDmpLearn2s1kHz30Basis(benchmark::State& state) {
  const foon::CartesianTrajectory demo = demonstration(1000.0);
  for (auto _ : state) {
    foon::CartesianDmp dmp = foon::CartesianDmp::learn(demo, 30);
    benchmark::DoNotOptimize(dmp.parameters().position_weights.data());
  }
}
BENCHMARK(BM_CartesianDmpLearn2s1kHz30Basis)->Unit(benchmark::kMicrosecond);

void BM_RhythmicDmpStep1kHz(benchmark::State& state) {
  Eigen::MatrixXd samples(200, 3);
  for (int k = 0; k < 200; ++k) {
    const double ph = 2 * kPi * k / 200;
    samples.row(k) << 0.5 + 0.03 * std::cos(ph), 0.1 + 0.03 * std::sin(ph),
        0.2 + 0.01 * std::sin(ph);
  }
  foon::RhythmicDmp dmp = foon::RhythmicDmp::learn(samples, 1.0, 25);
  const Eigen::VectorXd anchor = dmp.parameters().anchor;
  dmp.reset(anchor, anchor, 1.0, 1.0);
  long steps = 0;
  for (auto _ : state) {
    dmp.step(0.001);
    benchmark::DoNotOptimize(dmp.position().data());
    ++steps;
  }
  state.SetItemsProcessed(steps);
}
BENCHMARK(BM_RhythmicDmpStep1kHz);

}  // namespace

BENCHMARK_MAIN();
