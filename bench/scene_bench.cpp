// Benchmarks of the Bullet scene worlds (no robot, every object awake):
// * Settle/<scene>: build the world and let it come to rest (settle(5 s)) —
//   the scene as written and randomized with seeds 1..25 in turn;
// * Step/<scene>: one simulated second (1000 steps of 1 ms) of the settled world;
// * Perceive/<scene>: one perception of the settled world.
// Counters: simulated_s (simulated time per iteration) and
// wall_s_per_simulated_s (the inverse real-time factor: below 1 is faster
// than real time).
//
//   build/bin/foon_scene_bench
//
// Figures are recorded in docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "foon/scene/scene_loader.hpp"
#include "foon/sim/bullet_perceiver.hpp"
#include "foon/sim/bullet_world.hpp"

namespace {

namespace fs = std::filesystem;
using foon::sim::BulletPerceiver;
using foon::sim::BulletWorld;
using foon::sim::Scene;

Scene load(const std::string& name) {
  return foon::sim::load_scene_file(
      (fs::path(FOON_SOURCE_DIR) / "data/scenes" / (name + ".yaml")).string());
}

void report(benchmark::State& state, double simulated_s, double wall_s) {
  const auto n = static_cast<double>(state.iterations());
  state.counters["simulated_s"] = simulated_s / n;
  state.counters["wall_s_per_simulated_s"] = simulated_s > 0 ? wall_s / simulated_s : 0.0;
}

void BM_Settle(benchmark::State& state, const std::string& name) {
  const Scene base = load(name);
  double simulated_s = 0.0;
  double wall_s = 0.0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    const Scene scene = seed == 0 ? base : foon::sim::randomized(base, seed);
    seed = (seed + 1) % 26;
    BulletWorld world(scene);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = world.settle(5.0);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    simulated_s += r.simulated_s;
    if (!r.at_rest) {
      state.SkipWithError("the scene did not come to rest");
      break;
    }
  }
  report(state, simulated_s, wall_s);
}

void BM_Step(benchmark::State& state, const std::string& name) {
  BulletWorld world(load(name));
  if (!world.settle(5.0).at_rest) state.SkipWithError("the scene did not come to rest");
  double simulated_s = 0.0;
  double wall_s = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    world.step(1000);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    simulated_s += 1.0;
  }
  report(state, simulated_s, wall_s);
}

void BM_Perceive(benchmark::State& state, const std::string& name) {
  BulletWorld world(load(name));
  if (!world.settle(5.0).at_rest) state.SkipWithError("the scene did not come to rest");
  BulletPerceiver perceiver(world);
  for (auto _ : state) benchmark::DoNotOptimize(perceiver.perceive());
}

}  // namespace

BENCHMARK_CAPTURE(BM_Settle, bloody_mary, std::string("bloody_mary"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Settle, greek_salad, std::string("greek_salad"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Step, bloody_mary, std::string("bloody_mary"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Step, greek_salad, std::string("greek_salad"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Perceive, bloody_mary, std::string("bloody_mary"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Perceive, greek_salad, std::string("greek_salad"))
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
