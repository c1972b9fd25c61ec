// Fault injection in the symbolic world, and recovery by the
// HierarchicalPlanner's monitoring and repair: for each kind, over fixed
// seeds, every fault that can be recovered is, and a spill ends the run with
// a report naming what no longer holds.
#include "foon/exec/fault_injection.hpp"

#include <gtest/gtest.h>

#include "drinks_world.hpp"
#include "foon/error.hpp"
#include "foon/exec/symbolic_faults.hpp"

namespace foon {
namespace {

TEST(FaultSpec, ParsesKindAndRate) {
  EXPECT_EQ(parse_fault_spec("knock").kind, FaultKind::Knock);
  EXPECT_DOUBLE_EQ(parse_fault_spec("knock").rate, 0.1);
  const FaultSpec slip = parse_fault_spec("slip:0.5");
  EXPECT_EQ(slip.kind, FaultKind::Slip);
  EXPECT_DOUBLE_EQ(slip.rate, 0.5);
  EXPECT_EQ(parse_fault_spec("tip:1").kind, FaultKind::Tip);
  EXPECT_EQ(parse_fault_spec("block").kind, FaultKind::Block);
  EXPECT_EQ(parse_fault_spec("perturb:0.2").kind, FaultKind::Perturb);
  for (const char* bad : {"wobble", "knock:0", "knock:1.5", "knock:x", "knock:", ":0.5", ""}) {
    try {
      parse_fault_spec(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--inject"), std::string::npos) << e.what();
    }
  }
}

TEST(FaultEligibility, FollowsTheKindsRules) {
  const pddl::PlanStep pick{"pick-from-cell", {"cup", "cell_0_1"}};
  const pddl::PlanStep place{"place-small", {"cup", "cell_0_2"}};
  const pddl::PlanStep pour{"pour", {"jug", "glass", "water"}};
  EXPECT_FALSE(fault_eligible(FaultKind::Slip, pick, true));
  EXPECT_TRUE(fault_eligible(FaultKind::Slip, pour, true));
  EXPECT_FALSE(fault_eligible(FaultKind::Slip, pour, false));
  EXPECT_TRUE(fault_eligible(FaultKind::Block, place, true));
  EXPECT_FALSE(fault_eligible(FaultKind::Block, pour, true));
  EXPECT_TRUE(fault_eligible(FaultKind::Knock, pick, false));
  EXPECT_FALSE(fault_eligible(FaultKind::Knock, pick, true));
  EXPECT_TRUE(fault_eligible(FaultKind::Tip, pour, false));
  EXPECT_TRUE(fault_eligible(FaultKind::Perturb, place, true));
}

struct FaultRun {
  HierarchicalResult result;
  std::vector<InjectedFault> faults;
  std::vector<bool> recovered;
};

FaultRun run_with(FaultKind kind, double rate, std::uint64_t seed) {
  test::DrinksTable table(test::drinks_with_an_obstacle());
  SymbolicFaults target(table.world);
  FaultInjectingExecutor injecting(table.world, target, {{kind, rate}}, seed);
  HierarchicalPlannerOptions options;
  options.observer = &injecting;
  FaultRun run;
  run.result = table.run(injecting, options);
  run.faults = injecting.faults();
  run.recovered = injecting.recovered_flags();
  return run;
}

class RecoversFrom : public ::testing::TestWithParam<FaultKind> {};

TEST_P(RecoversFrom, EveryFaultOverTenSeeds) {
  std::size_t faults = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const FaultRun run = run_with(GetParam(), 0.5, seed);
    EXPECT_TRUE(run.result.success)
        << to_string(GetParam()) << " seed " << seed << ": " << run.result.failure_text();
    for (std::size_t i = 0; i < run.faults.size(); ++i) {
      EXPECT_EQ(run.faults[i].kind, GetParam());
      EXPECT_FALSE(run.faults[i].description.empty());
      EXPECT_TRUE(run.recovered[i]) << "seed " << seed << ": " << run.faults[i].description;
    }
    faults += run.faults.size();
  }
  EXPECT_GE(faults, 3u) << "too few faults drawn to test recovery";
}

INSTANTIATE_TEST_SUITE_P(SymbolicWorld, RecoversFrom,
                         ::testing::Values(FaultKind::Slip, FaultKind::Knock, FaultKind::Block,
                                           FaultKind::Perturb),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(RecoversFromTip, AnEmptyContainerIsRightedAndASpillIsReported) {
  std::size_t righted = 0, spilled = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const FaultRun run = run_with(FaultKind::Tip, 0.5, seed);
    bool any_spill = false;
    for (const InjectedFault& f : run.faults) any_spill = any_spill || !f.recoverable;
    if (any_spill) {
      ++spilled;
      // A spill the recipe still needs: the run ends naming what is gone (a
      // precondition that no longer holds, or a goal atom no plan can reach
      // again), or it spilled what the recipe needed no more.
      if (!run.result.success) {
        const std::string& why = run.result.reason;
        EXPECT_TRUE(why.find("no longer holds") != std::string::npos ||
                    why.find("is not reachable") != std::string::npos)
            << why;
      }
    } else {
      EXPECT_TRUE(run.result.success) << "seed " << seed << ": " << run.result.failure_text();
      righted += run.faults.size();
    }
  }
  EXPECT_GE(righted, 1u);
  EXPECT_GE(spilled, 1u);
}

TEST(FaultInjection, TheSameSeedMakesTheSameFaults) {
  const FaultRun a = run_with(FaultKind::Knock, 0.5, 7);
  const FaultRun b = run_with(FaultKind::Knock, 0.5, 7);
  ASSERT_EQ(a.faults.size(), b.faults.size());
  for (std::size_t i = 0; i < a.faults.size(); ++i)
    EXPECT_EQ(a.faults[i].description, b.faults[i].description);
}

}  // namespace
}  // namespace foon
