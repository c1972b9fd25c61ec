// A small drinks table for the HierarchicalPlanner's tests: a glass, a jug
// of water and a cup of syrup on three small cells, and the two recipes of
// test/data/planning/universal/ (water into the glass, syrup into it).
#pragma once

#include <string>
#include <utility>

#include "foon/exec/symbolic_world.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/perceiver.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "foon/planning/hierarchical_planner.hpp"
#include "foon/planning/micro_world.hpp"
#include "micro_test_support.hpp"

namespace foon::test {

inline const std::string kData = std::string(FOON_TEST_DATA_DIR) + "/planning/universal/";

struct Drinks {
  MicroWorld world;
  PredicateSet state;
};

inline Drinks drinks() {
  Drinks d;
  d.world.cells = {{"cell_0_0", SizeClass::Small},
                   {"cell_0_1", SizeClass::Small},
                   {"cell_0_2", SizeClass::Small}};
  d.world.items = {test::item("glass", "glass", SizeClass::Small, {}, true),
                   test::item("jug_water", "jug", SizeClass::Small, {"water"}),
                   test::item("cup_syrup", "cup", SizeClass::Small, {"syrup"})};
  d.state = {{"in", {"hand", "air"}},        {"is-upright", {"glass"}},
             {"is-upright", {"jug_water"}},  {"is-upright", {"cup_syrup"}},
             {"in", {"glass", "air"}},       {"in", {"jug_water", "water"}},
             {"in", {"cup_syrup", "syrup"}}, {"on", {"glass", "air"}},
             {"on", {"jug_water", "air"}},   {"on", {"cup_syrup", "air"}}};
  test::rest(d.state, "cell_0_0", "glass");
  test::rest(d.state, "cell_0_1", "jug_water");
  test::rest(d.state, "cell_0_2", "cup_syrup");
  return d;
}

/// drinks() with a fourth, free small cell.
inline Drinks drinks_with_a_free_cell() {
  Drinks d = drinks();
  d.world.cells.push_back({"cell_0_3", SizeClass::Small});
  d.state.insert({"on", {"cell_0_3", "air"}});
  return d;
}

/// drinks_with_a_free_cell() with an obstacle (a small box, not a container)
/// on a fifth cell.
inline Drinks drinks_with_an_obstacle() {
  Drinks d = drinks_with_a_free_cell();
  d.world.cells.push_back({"cell_0_4", SizeClass::Small});
  d.world.items.push_back(item("box", "box", SizeClass::Small));
  d.state.insert({"on", {"box", "air"}});
  d.state.insert({"is-upright", {"box"}});
  rest(d.state, "cell_0_4", "box");
  return d;
}

/// The syrup recipe (water, then syrup into the glass) on
/// drinks_with_a_free_cell(), in a SymbolicWorld, ready to run.
struct DrinksTable {
  explicit DrinksTable(Drinks drinks = drinks_with_a_free_cell()) : d(std::move(drinks)) {}
  Drinks d;
  InstanceMap map{d.world};
  MacroTranslation macro = scene_macro_problem(
      {read_foon_file(kData + "water_glass.txt"), read_foon_file(kData + "syrup_glass.txt")},
      read_foon_file(kData + "syrup_glass.txt"), map);
  FastDownwardPlanner planner{validating_options()};
  SymbolicWorld world{micro_domain(), d.world, d.state};

  HierarchicalResult run(SkillExecutor& executor, HierarchicalPlannerOptions options = {}) {
    const HierarchicalPlanner hierarchical(
        planner, planner, MicroProblemBuilder(micro_domain(), map), std::move(options));
    return hierarchical.run(macro, world, executor);
  }
};

}  // namespace foon::test
