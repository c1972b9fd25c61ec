// FOONs of a size the input alone sets, from the text to the SAS task (the
// path of `foon plan` and `foon ground` before the search): an object with
// 50,000 states, a chain of thousands of units. Each FOON is generated here.
// Checked: the result, and that it fits a generous address-space budget (a
// quadratic grounder does not); never a duration.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "foon/graph/foon_reader.hpp"
#include "foon/pddl/grounder.hpp"
#include "foon/pddl/sas_writer.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "foon/planning/macro_translator.hpp"
#include "pddl/limited_child.hpp"

namespace {

/// One unit: object `thing` with `states` states state-0 ... in, `done` out.
std::string object_with_many_states(std::size_t states) {
  std::string out = "O1\tthing\t1\n";
  for (std::size_t k = 0; k < states; ++k)
    out += "S" + std::to_string(k) + "\tstate-" + std::to_string(k) + "\n";
  out += "M1\tstir\tAssumed\tAssumed\nO1\tthing\t1\nS0\tdone\n//\n";
  return out;
}

/// Unit i turns item-i (state-i) into item-<i+1> (state-<i+1>): a new object
/// and a new state predicate per unit.
std::string chain_of_units(std::size_t units) {
  std::string out;
  for (std::size_t i = 0; i < units; ++i) {
    const std::string in = std::to_string(i);
    const std::string next = std::to_string(i + 1);
    out += "O" + in + "\titem-" + in + "\t1\nS1\tstate-" + in + "\nM1\tstir\tAssumed\tAssumed\n";
    out += "O" + next + "\titem-" + next + "\t1\nS1\tstate-" + next + "\n//\n";
  }
  return out;
}

foon::pddl::GroundTask ground_foon(const std::string& text) {
  const foon::MacroTranslation t =
      foon::MacroTranslator().translate(foon::read_foon_string(text, "generated"));
  return foon::pddl::ground(t.domain, t.problem);
}

// 30,000 precondition literals overflowed the grounder's stack (a recursion
// one level per literal): `foon plan` and `foon ground` died of SIGSEGV.
TEST(FoonScale, ObjectWithFiftyThousandStates) {
  const foon::pddl::GroundTask g = ground_foon(object_with_many_states(50'000));
  ASSERT_EQ(g.actions.size(), 1u);
  EXPECT_GE(g.actions[0].pre.size(), 50'000u);
  EXPECT_TRUE(g.solvable);
  EXPECT_FALSE(foon::pddl::write_sas(g).empty());
}

// The same FOON planned end to end: Fast Downward's search builds its
// successor generator with one level of recursion per precondition, and died
// on the default 8 MiB stack (`foon plan` exit 3: the planner crashed); it now
// runs with FastDownwardOptions::stack_bytes.
TEST(FoonScale, ObjectWithFiftyThousandStatesIsPlanned) {
  const foon::MacroTranslation t = foon::MacroTranslator().translate(
      foon::read_foon_string(object_with_many_states(50'000), "generated"));
  foon::FastDownwardOptions options;
  options.timeout_s = 120;
  foon::FastDownwardPlanner planner(options);
  std::error_code ec;
  ASSERT_TRUE(std::filesystem::is_regular_file(planner.resolved_search_binary(), ec))
      << "Fast Downward's search binary is needed (run scripts/setup.sh): "
      << planner.resolved_search_binary();
  const foon::PlanResult r = planner.solve(t.domain, t.problem);
  ASSERT_EQ(r.status, foon::PlanStatus::Solved) << r.message << "\n" << r.log.substr(0, 2000);
  EXPECT_EQ(r.steps.size(), 1u);
}

// The grounder's fact index was quadratic in a chain (a list per predicate,
// argument position and object): 230 MB for 3,000 units, 2.4 GB for 10,000,
// about 600 MB for the index alone with 5,000. The budget leaves room for
// sanitizer builds (redzones, quarantine of freed memory).
TEST(FoonScale, ChainOfUnitsFitsAGenerousMemoryBudget) {
  constexpr std::size_t kUnits = 5'000;
  constexpr rlim_t kMemoryBudget = rlim_t{256} << 20;
  const std::string text = chain_of_units(kUnits);
  foon::test::ChildLimits limits;
  limits.memory_budget_bytes = kMemoryBudget;
  const int code = foon::test::exit_code_in_limited_child(limits, [&] {
    const foon::pddl::GroundTask g = ground_foon(text);
    return g.actions.size() == kUnits && g.solvable && !foon::pddl::write_sas(g).empty();
  });
  EXPECT_EQ(code, 0)
      << "1: wrong task, 2: out of memory (or another exception), 3: setrlimit failed";
}

}  // namespace
