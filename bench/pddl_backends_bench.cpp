// Benchmarks of the PDDL layer and of FastDownwardPlanner's two backends:
//
// * BM_PlannerCall/<backend>/<task>: latency of one planner call (astar(lmcut())),
//   25 calls (repetitions of one iteration), reported as mean / median / stddev.
// * BM_SasSpeedup/<task>: 21 calls of each backend, alternating, in one run;
//   counters sas_ms and pddl_ms are the medians, speedup = pddl_ms / sas_ms
//   (target for the micro-size task: >= 5).
// * BM_GroundMicro: grounding the 30-object pick-and-place task; per_schema
//   is the time per action schema (target: well under 1 ms).
// * BM_GroundMacro/<recipe>, BM_WriteSasMicro: grounding a recipe's macro
//   task, writing the micro task as output.sas.
// * BM_ParseHundredActionDomain: parsing a 100-action domain.
// * BM_ValidateLongPlan: replaying an 80 006-step plan.
//
//   build/bin/foon_pddl_backends_bench
//   build/bin/foon_pddl_backends_bench --benchmark_filter=Speedup
//
// The micro-size task: test/data/planning/micro_pick_place_{domain,problem}.pddl.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "foon/graph/foon_reader.hpp"
#include "foon/pddl/grounder.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/pddl/plan_validator.hpp"
#include "foon/pddl/sas_writer.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "foon/planning/macro_translator.hpp"

namespace {

namespace fs = std::filesystem;
using Backend = foon::FastDownwardOptions::Backend;

struct Task {
  foon::pddl::Domain domain;
  foon::pddl::Problem problem;
};

const fs::path kSource = fs::path(FOON_SOURCE_DIR);

Task macro_task(const std::string& recipe) {
  const foon::MacroTranslation m = foon::MacroTranslator().translate(
      foon::read_foon_file(kSource / "data" / "recipes" / (recipe + ".txt")));
  return Task{m.domain, m.problem};
}

Task micro_task() {
  const fs::path dir = kSource / "test" / "data" / "planning";
  Task t;
  t.domain = foon::pddl::parse_domain_file(dir / "micro_pick_place_domain.pddl");
  t.problem = foon::pddl::parse_problem_file(dir / "micro_pick_place_problem.pddl", t.domain);
  return t;
}

/// Tasks by benchmark argument: 0 micro, 1 bloody_mary, 2 greek_salad.
const Task& task(int index) {
  static const std::vector<Task> tasks = {micro_task(), macro_task("bloody_mary"),
                                          macro_task("greek_salad")};
  return tasks.at(static_cast<std::size_t>(index));
}
const char* task_name(int index) {
  static const char* names[] = {"micro", "bloody_mary", "greek_salad"};
  return names[index];
}

foon::PlanResult call(Backend backend, const Task& t) {
  foon::FastDownwardOptions options;
  options.backend = backend;
  options.search = "astar(lmcut())";
  options.validate_plans = false;  // the planner call alone
  options.timeout_s = 120;
  return foon::FastDownwardPlanner(options).solve(t.domain, t.problem);
}

void BM_PlannerCall(benchmark::State& state, Backend backend, int task_index) {
  const Task& t = task(task_index);
  for (auto _ : state) {
    const foon::PlanResult r = call(backend, t);
    if (!r.solved()) {
      state.SkipWithError(("not solved: " + r.message).c_str());
      break;
    }
    benchmark::DoNotOptimize(r.steps.data());
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void BM_SasSpeedup(benchmark::State& state) {
  const int index = static_cast<int>(state.range(0));
  const Task& t = task(index);
  constexpr int kCalls = 21;
  double sas_ms = 0, pddl_ms = 0;
  for (auto _ : state) {
    std::vector<double> sas, pddl;
    for (int i = 0; i < kCalls; ++i) {
      for (Backend b : {Backend::Sas, Backend::Pddl}) {
        const foon::PlanResult r = call(b, t);
        if (!r.solved()) {
          state.SkipWithError(("not solved: " + r.message).c_str());
          return;
        }
        (b == Backend::Sas ? sas : pddl).push_back(r.wall_time_s * 1e3);
      }
    }
    sas_ms = median(sas);
    pddl_ms = median(pddl);
  }
  state.SetLabel(task_name(index));
  state.counters["calls"] = kCalls;
  state.counters["sas_ms"] = sas_ms;
  state.counters["pddl_ms"] = pddl_ms;
  state.counters["speedup"] = pddl_ms / sas_ms;
}

void BM_GroundMicro(benchmark::State& state) {
  const Task& t = task(0);
  std::size_t actions = 0;
  for (auto _ : state) {
    const foon::pddl::GroundTask g = foon::pddl::ground(t.domain, t.problem);
    actions = g.actions.size();
    benchmark::DoNotOptimize(g.atoms.data());
  }
  state.counters["objects"] =
      static_cast<double>(t.problem.objects.size() + t.domain.constants.size());
  state.counters["schemas"] = static_cast<double>(t.domain.actions.size());
  state.counters["ground_actions"] = static_cast<double>(actions);
  // seconds per schema (benchmark prints it with an SI prefix: 100u = 100 us)
  state.counters["per_schema"] = benchmark::Counter(
      static_cast<double>(t.domain.actions.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_GroundMacro(benchmark::State& state) {
  const int index = static_cast<int>(state.range(0));
  const Task& t = task(index);
  for (auto _ : state) {
    const foon::pddl::GroundTask g = foon::pddl::ground(t.domain, t.problem);
    benchmark::DoNotOptimize(g.actions.data());
  }
  state.SetLabel(task_name(index));
}

void BM_WriteSasMicro(benchmark::State& state) {
  const foon::pddl::GroundTask g = foon::pddl::ground(task(0).domain, task(0).problem);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = foon::pddl::write_sas(g);
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}

std::string hundred_action_domain() {
  std::string text =
      "(define (domain big) (:requirements :strips :typing :negative-preconditions)\n"
      " (:types block place - object table - place)\n (:predicates";
  for (int i = 0; i < 20; ++i) text += " (p" + std::to_string(i) + " ?x - block ?y - place)";
  text += ")\n";
  for (int i = 0; i < 100; ++i) {
    const std::string a = std::to_string(i % 20), b = std::to_string((i + 7) % 20);
    text += " (:action act" + std::to_string(i) +
            " :parameters (?x - block ?y - place ?z - table)\n"
            "  :precondition (and (p" +
            a + " ?x ?y) (not (p" + b + " ?x ?z)) (p" + b + " ?x ?y))\n  :effect (and (p" + b +
            " ?x ?z) (not (p" + a + " ?x ?y))))\n";
  }
  return text + ")";
}

void BM_ParseHundredActionDomain(benchmark::State& state) {
  const std::string text = hundred_action_domain();
  for (auto _ : state) {
    const foon::pddl::Domain d = foon::pddl::parse_domain(text);
    if (d.actions.size() != 100) throw std::logic_error("expected 100 actions");
    benchmark::DoNotOptimize(d.actions.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BM_ValidateLongPlan(benchmark::State& state) {
  const fs::path dir = kSource / "test" / "data" / "pddl" / "parser";
  const foon::pddl::Domain d = foon::pddl::parse_domain_file(dir / "blocksworld_typed_domain.pddl");
  const foon::pddl::Problem p =
      foon::pddl::parse_problem_file(dir / "blocksworld_typed_problem.pddl", d);
  std::vector<foon::pddl::PlanStep> steps;
  for (int i = 0; i < 40000; ++i) {
    steps.push_back({"pick-up", {"a"}});
    steps.push_back({"put-down", {"a"}});
  }
  for (const auto& [a, b] :
       std::vector<std::pair<std::string, std::string>>{{"c", "d"}, {"b", "c"}, {"a", "b"}}) {
    steps.push_back({"pick-up", {a}});
    steps.push_back({"stack", {a, b}});
  }
  const foon::pddl::PlanValidator v(d, p);
  for (auto _ : state) {
    const foon::pddl::PlanValidation r = v.validate(steps);
    if (!r.valid) throw std::logic_error(r.message);
    benchmark::DoNotOptimize(r.step);
  }
  state.counters["steps"] = static_cast<double>(steps.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * steps.size()));
}

const int kRegistered = [] {
  for (int index = 0; index < 3; ++index) {
    for (Backend b : {Backend::Sas, Backend::Pddl}) {
      const std::string name =
          std::string("BM_PlannerCall/") + std::string(foon::to_string(b)) + "/" + task_name(index);
      benchmark::RegisterBenchmark(name.c_str(), BM_PlannerCall, b, index)
          ->Iterations(1)
          ->Repetitions(25)
          ->ReportAggregatesOnly(true)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  return 0;
}();

BENCHMARK(BM_SasSpeedup)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_GroundMicro)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GroundMacro)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WriteSasMicro)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ParseHundredActionDomain)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ValidateLongPlan)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
