// The two recipe scenes, as written and randomized with 25 seeds each, load,
// come to rest in Bullet and are perceived consistently: every object is
// supported by exactly one thing (a cell, an object or a container), nothing
// interpenetrates (contact distances above -2 mm), the hand is empty, and the
// perceived layout is the scene's.
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "foon/perceiver.hpp"
#include "foon/scene/scene_loader.hpp"
#include "foon/sim/bullet_perceiver.hpp"
#include "foon/sim/bullet_world.hpp"

namespace {

namespace fs = std::filesystem;
using namespace foon::sim;
using foon::pddl::Atom;

struct Case {
  std::string scene;
  std::uint64_t seed;  ///< 0: as written
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.scene << " seed " << c.seed; }

class RecipeScene : public ::testing::TestWithParam<Case> {};

double min_contact_distance_m(BulletWorld& world) {
  double d = 1.0;
  btDispatcher* dispatcher = world.dynamics().getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    for (int k = 0; k < manifold->getNumContacts(); ++k)
      d = std::min(d, static_cast<double>(manifold->getContactPoint(k).getDistance()));
  }
  return d;
}

TEST_P(RecipeScene, SettlesAndIsPerceivedConsistently) {
  const Case c = GetParam();
  const Scene base =
      load_scene_file((fs::path(FOON_SOURCE_DIR) / "data/scenes" / (c.scene + ".yaml")).string());
  const Scene scene = c.seed == 0 ? base : randomized(base, c.seed);
  BulletWorld world(scene);
  const SettleResult settled = world.settle(5.0);
  ASSERT_TRUE(settled.at_rest) << "after " << settled.simulated_s << " s";
  BulletPerceiver perceiver(world);
  const foon::PredicateSet atoms = perceiver.perceive();
  std::string text;
  for (const auto& a : atoms) text += foon::to_string(a) + "\n";

  EXPECT_GT(min_contact_distance_m(world), -0.002) << text;
  EXPECT_EQ(atoms.count(Atom{"in", {"hand", "air"}}), 1u) << text;

  std::map<std::string, int> supports;
  for (const auto& a : atoms)
    if (a.predicate == "under") ++supports[a.args[0]];
  for (const SceneObject& o : scene.objects) {
    EXPECT_EQ(supports[o.name], 1) << o.name << "\n" << text;
    // What the scene says is what is perceived.
    if (!o.cell.empty()) {
      EXPECT_EQ(atoms.count(Atom{"on", {o.cell, o.name}}), 1u) << o.name << "\n" << text;
    } else {
      EXPECT_EQ(atoms.count(Atom{"on", {o.on_object, o.name}}), 1u) << o.name << "\n" << text;
    }
    EXPECT_EQ(atoms.count(Atom{"is-upright", {o.name}}), o.posture == Posture::Upright ? 1u : 0u)
        << o.name << "\n"
        << text;
    if (o.container) {
      EXPECT_EQ(atoms.count(Atom{"in", {o.name, "air"}}), 1u) << o.name << "\n" << text;
    }
    const bool carries = std::any_of(scene.objects.begin(), scene.objects.end(),
                                     [&](const SceneObject& x) { return x.on_object == o.name; });
    EXPECT_EQ(atoms.count(Atom{"on", {o.name, "air"}}), carries ? 0u : 1u) << o.name << "\n"
                                                                           << text;
  }
  for (const Cell& cell : scene.cells) {
    const bool taken = std::any_of(scene.objects.begin(), scene.objects.end(),
                                   [&](const SceneObject& x) { return x.cell == cell.name; });
    EXPECT_EQ(atoms.count(Atom{"on", {cell.name, "air"}}), taken ? 0u : 1u) << cell.name << "\n"
                                                                            << text;
  }
  // Stable: a second look a moment later sees the same.
  world.step(200);
  EXPECT_EQ(perceiver.perceive(), atoms);
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* scene : {"bloody_mary", "greek_salad"}) {
    out.push_back({scene, 0});
    for (std::uint64_t seed = 1; seed <= 25; ++seed) out.push_back({scene, seed});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Seeds, RecipeScene, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.scene + "_seed_" + std::to_string(info.param.seed);
                         });

}  // namespace
