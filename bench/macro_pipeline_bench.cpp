// Benchmarks of the macro pipeline: reading and merging FOON files, macro
// translation, and planning both recipes with Fast Downward.
//
//   build/bin/foon_macro_pipeline_bench                      (recipes only)
//   FOON_DATASET_DIR=../shared/foon-dataset build/bin/foon_macro_pipeline_bench
//
// Figures are recorded in docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "foon/graph/foon_reader.hpp"
#include "foon/graph/universal_merge.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "foon/planning/macro_translator.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> dataset_files() {
  std::vector<fs::path> files;
  const char* dir = std::getenv("FOON_DATASET_DIR");
  if (!dir) return files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".txt") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

/// Dataset files are read as `foon info` reads them: the two malformed units
/// of the public dataset are left out.
foon::FoonGraph read_dataset_file(const fs::path& path) {
  foon::ReadOptions options;
  options.skip_invalid_units = true;
  return foon::read_foon_file(path, options);
}

fs::path recipe(const std::string& name) {
  return fs::path(FOON_SOURCE_DIR) / "data" / "recipes" / (name + ".txt");
}

void BM_ReadDataset(benchmark::State& state) {
  const auto files = dataset_files();
  if (files.empty()) {
    state.SkipWithError("FOON_DATASET_DIR not set");
    return;
  }
  std::size_t units = 0;
  for (auto _ : state) {
    units = 0;
    for (const auto& f : files) units += read_dataset_file(f).units().size();
    benchmark::DoNotOptimize(units);
  }
  state.counters["files"] = static_cast<double>(files.size());
  state.counters["units"] = static_cast<double>(units);
}
BENCHMARK(BM_ReadDataset)->Unit(benchmark::kMillisecond);

void BM_ReadAndMergeDataset(benchmark::State& state) {
  const auto files = dataset_files();
  if (files.empty()) {
    state.SkipWithError("FOON_DATASET_DIR not set");
    return;
  }
  std::size_t units = 0, nodes = 0;
  for (auto _ : state) {
    std::vector<foon::FoonGraph> graphs;
    graphs.reserve(files.size());
    for (const auto& f : files) graphs.push_back(read_dataset_file(f));
    const foon::FoonGraph merged = foon::merge_universal(graphs);
    units = merged.units().size();
    nodes = merged.objects().size();
    benchmark::DoNotOptimize(units);
  }
  state.counters["merged_units"] = static_cast<double>(units);
  state.counters["merged_nodes"] = static_cast<double>(nodes);
}
BENCHMARK(BM_ReadAndMergeDataset)->Unit(benchmark::kMillisecond);

void BM_TranslateRecipe(benchmark::State& state, const std::string& name) {
  const foon::FoonGraph graph = foon::read_foon_file(recipe(name));
  const foon::MacroTranslator translator;
  std::size_t operators = 0;
  for (auto _ : state) {
    const auto t = translator.translate(graph);
    operators = t.domain.actions.size();
    benchmark::DoNotOptimize(operators);
  }
  state.counters["operators"] = static_cast<double>(operators);
}
BENCHMARK_CAPTURE(BM_TranslateRecipe, bloody_mary, std::string("bloody_mary"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TranslateRecipe, greek_salad, std::string("greek_salad"))
    ->Unit(benchmark::kMicrosecond);

void BM_PlanRecipe(benchmark::State& state, const std::string& name) {
  const foon::FoonGraph graph = foon::read_foon_file(recipe(name));
  const auto t = foon::MacroTranslator().translate(graph);
  foon::FastDownwardPlanner planner;
  std::size_t length = 0;
  for (auto _ : state) {
    const foon::PlanResult r = planner.solve(t.domain, t.problem);
    if (!r.solved()) {
      state.SkipWithError(("not solved: " + r.message).c_str());
      return;
    }
    length = r.steps.size();
  }
  state.counters["plan_length"] = static_cast<double>(length);
}
BENCHMARK_CAPTURE(BM_PlanRecipe, bloody_mary, std::string("bloody_mary"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_PlanRecipe, greek_salad, std::string("greek_salad"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

}  // namespace

BENCHMARK_MAIN();
