// Recovery from injected faults (issue 8) on the two recipes: in the symbolic
// world over fixed seeds for every kind, and on the simulated robot in Bullet
// for one seed per kind. Where recovery is physically possible (nothing the
// recipe needs was spilled, nothing left the table) the run must get past
// the fault; where not, the failure names what no longer holds.
#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>

#include "foon/exec/fault_injection.hpp"
#include "foon/exec/symbolic_trial.hpp"
#include "foon/scene/scene_loader.hpp"
#include "foon/sim/bullet_trial.hpp"

namespace foon {
namespace {

const std::string kRoot = FOON_SOURCE_DIR;

sim::SymbolicTrialOptions options_for(const std::string& recipe, FaultSpec fault) {
  sim::SymbolicTrialOptions options;
  options.recipe_files = {kRoot + "/data/recipes/bloody_mary.txt",
                          kRoot + "/data/recipes/greek_salad.txt"};
  options.goal_recipe = kRoot + "/data/recipes/" + recipe + ".txt";
  options.micro_domain = kRoot + "/pddl/micro_domain.pddl";
  options.planner.timeout_s = 60.0;
  options.faults = {fault};
  return options;
}

struct Tally {
  std::size_t injected = 0, recoverable = 0, recovered_recoverable = 0;
};

/// Checks one trial and adds it to the tally.
void check(const sim::SymbolicTrial& trial, Tally& tally, const std::string& what) {
  bool all_recoverable = true;
  for (std::size_t i = 0; i < trial.faults.size(); ++i) {
    ++tally.injected;
    if (!trial.faults[i].recoverable) {
      all_recoverable = false;
      continue;
    }
    ++tally.recoverable;
    if (trial.fault_recovered[i]) ++tally.recovered_recoverable;
  }
  if (all_recoverable) {
    EXPECT_TRUE(trial.success) << what << ": " << trial.failure.value_or("");
  } else if (!trial.success) {
    // Names what is gone: a precondition that no longer holds, or a goal atom no plan can reach
    // again.
    const std::string why = trial.failure.value_or("");
    EXPECT_TRUE(why.find("no longer holds") != std::string::npos ||
                why.find("is not reachable") != std::string::npos)
        << what << ": " << why;
  }
}

class SymbolicRecipeRecovers : public ::testing::TestWithParam<FaultKind> {};

TEST_P(SymbolicRecipeRecovers, FromEveryRecoverableFault) {
  Tally tally;
  for (const std::string recipe : {"bloody_mary", "greek_salad"}) {
    const sim::Scene scene = sim::load_scene_file(kRoot + "/data/scenes/" + recipe + ".yaml");
    const sim::SymbolicTrialOptions options = options_for(recipe, {GetParam(), 0.2});
    for (std::uint64_t seed = 1; seed <= 5; ++seed)
      check(sim::run_symbolic_trial(scene, options, seed), tally,
            recipe + " seed " + std::to_string(seed));
  }
  EXPECT_GE(tally.injected, 5u) << "too few faults drawn";
  EXPECT_EQ(tally.recovered_recoverable, tally.recoverable);
}

INSTANTIATE_TEST_SUITE_P(Faults, SymbolicRecipeRecovers,
                         ::testing::Values(FaultKind::Slip, FaultKind::Knock, FaultKind::Block,
                                           FaultKind::Tip, FaultKind::Perturb),
                         [](const auto& info) { return std::string(to_string(info.param)); });

class BulletRecovers : public ::testing::TestWithParam<FaultKind> {};

// One whole Bloody Mary on the simulated robot per kind (seed 1, which the
// skills handle without faults), the fault drawn at a rate that makes a few.
TEST_P(BulletRecovers, WholeBloodyMaryWithFaults) {
  const sim::Scene scene = sim::load_scene_file(kRoot + "/data/scenes/bloody_mary.yaml");
  BulletTrialOptions options;
  // Blocks can only happen at places onto a free cell with a same-size item at hand: drawn more
  // often.
  options.plan =
      options_for("bloody_mary", {GetParam(), GetParam() == FaultKind::Block ? 0.4 : 0.1});
  ActionContextLibrary library;
  const BulletTrial trial = run_bullet_trial(scene, options, 1, library);
  Tally tally;
  check(trial.result, tally, "bloody_mary seed 1");
  for (const InjectedFault& f : trial.result.faults)
    std::cout << "  fault: " << f.action << ": " << f.description << "\n";
  EXPECT_GE(tally.injected, 1u);
  EXPECT_EQ(tally.recovered_recoverable, tally.recoverable);
}

INSTANTIATE_TEST_SUITE_P(Faults, BulletRecovers,
                         ::testing::Values(FaultKind::Slip, FaultKind::Knock, FaultKind::Block,
                                           FaultKind::Tip, FaultKind::Perturb),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace foon
