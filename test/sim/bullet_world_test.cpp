// Tests of BulletWorld: time stepping, gravity, resting, containers that hold
// things inside, mass properties, lookups and the held object.
#include "foon/sim/bullet_world.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "foon/error.hpp"
#include "scene/sim_test_scenes.hpp"

namespace {

using namespace foon::sim;

const char* kCupAndBowl = R"(
  - {name: cup, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.15, container: {wall: 0.003, bottom: 0.005}, cell: cell_0_0}
  - {name: bowl, type: mixing bowl, category: wide, shape: cylinder, radius: 0.12, length: 0.10, mass: 0.5, container: {wall: 0.004, bottom: 0.006}, cell: cell_1_0}
  - {name: bottle, type: bottle, category: small, shape: cylinder, radius: 0.04, length: 0.28, mass: 1.2, container: {wall: 0.004, bottom: 0.008, opening: 0.03}, cell: cell_0_2}
  - {name: tomato, type: tomato, category: small, shape: cylinder, radius: 0.035, length: 0.06, mass: 0.12, cell: cell_0_1}
  - {name: cube, type: cube, category: small, shape: box, size: [0.012, 0.012, 0.012], mass: 0.01, cell: cell_0_3}
  - {name: knife, type: knife, category: long, shape: box, size: [0.23, 0.025, 0.015], mass: 0.08, cell: cell_1_1}
)";

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

TEST(BulletWorld, StepsOneMillisecondAtATime) {
  BulletWorld world(test_scene(kCupAndBowl));
  EXPECT_DOUBLE_EQ(world.time_s(), 0.0);
  world.step();
  world.step(9);
  EXPECT_EQ(world.step_count(), 10);
  EXPECT_NEAR(world.time_s(), 0.010, 1e-12);
  EXPECT_THROW(world.step(-1), std::invalid_argument);
  EXPECT_NEAR(world.dynamics().getGravity().z(), -9.81, 1e-12);
}

TEST(BulletWorld, AFreeObjectFallsWithGravity) {
  BulletWorld world(test_scene(kCupAndBowl));
  const Eigen::Isometry3d start = at(0.0, 0.0, 1.5);  // well above the table
  world.set_T_world_object("tomato", start);
  world.step(100);  // 0.1 s
  const double fallen_m =
      start.translation().z() - world.T_world_object("tomato").translation().z();
  EXPECT_NEAR(fallen_m, 0.5 * 9.81 * 0.1 * 0.1, 0.002);
}

TEST(BulletWorld, ObjectsRestWhereTheSceneSaysAndThenSleep) {
  const Scene scene = test_scene(kCupAndBowl);
  BulletWorld world(scene);
  const SettleResult r = world.settle(3.0);
  EXPECT_TRUE(r.at_rest);
  EXPECT_LT(r.simulated_s, 1.0);
  for (const WorldObject& o : world.objects()) {
    const Eigen::Isometry3d expected = initial_T_world_object(scene, o.spec.name, 0.0);
    const Eigen::Isometry3d actual = world.T_world_object(o.spec.name);
    EXPECT_LT((actual.translation() - expected.translation()).norm(), 0.002) << o.spec.name;
    EXPECT_GT(actual.linear().col(2).z(), std::cos(0.02)) << o.spec.name;
  }
  // Each object is an island of its own (the table is static): after Bullet's
  // 2 s deactivation time at rest every one sleeps, where it lay.
  world.step(2500);
  for (const WorldObject& o : world.objects()) {
    EXPECT_EQ(o.body->getActivationState(), ISLAND_SLEEPING) << o.spec.name;
    const Eigen::Isometry3d expected = initial_T_world_object(scene, o.spec.name, 0.0);
    EXPECT_LT((world.T_world_object(o.spec.name).translation() - expected.translation()).norm(),
              0.002)
        << o.spec.name;
  }
}

// A sleeping object is woken by what comes to touch it: a tomato dropped into
// the sleeping bowl wakes it (and moving the tomato by hand wakes the tomato),
// and both come to rest with the tomato inside, as when nothing sleeps.
TEST(BulletWorld, ASleepingObjectWakesWhenSomethingComesToTouchIt) {
  BulletWorld world(test_scene(kCupAndBowl));
  world.step(3500);
  const WorldObject* bowl = world.object("bowl");
  const WorldObject* cup = world.object("cup");
  ASSERT_EQ(bowl->body->getActivationState(), ISLAND_SLEEPING);
  Eigen::Isometry3d T = world.T_world_object("bowl");
  T.translation() += Eigen::Vector3d(0.03, -0.02, 0.12);
  world.set_T_world_object("tomato", T);
  EXPECT_TRUE(world.object("tomato")->body->isActive());
  bool bowl_woke = false;
  for (int i = 0; i < 300; ++i) {
    world.step();
    bowl_woke = bowl_woke || bowl->body->isActive();
  }
  EXPECT_TRUE(bowl_woke);
  EXPECT_EQ(cup->body->getActivationState(), ISLAND_SLEEPING) << "nothing touched the cup";
  ASSERT_TRUE(world.settle(3.0).at_rest);
  const Eigen::Vector3d in_bowl =
      world.T_world_object("bowl").inverse() * world.T_world_object("tomato").translation();
  EXPECT_NEAR(in_bowl.z(), -0.05 + 0.006 + 0.03, 0.003) << "resting on the bowl's inner bottom";
  // At rest together they sleep again (neither keeps the other awake).
  world.step(2500);
  EXPECT_EQ(bowl->body->getActivationState(), ISLAND_SLEEPING);
  EXPECT_EQ(world.object("tomato")->body->getActivationState(), ISLAND_SLEEPING);
}

// Bloody Mary seed 15: the glass, pushed over 22 deg by the shaker sprinkling
// into it and held there while the hand stood still, was frozen leaning on
// nothing when the shaker left. An object at rest in an island that is kept
// awake (the robot's, which never sleeps) had its rest time run up all the
// same, and slept the very step it was left alone. Here the bottle stands for
// the robot: an awake body with the tomato resting on it for 3 s. When the
// bottle is taken away the tomato must fall, not hang in the air.
TEST(BulletWorld, AnObjectRestingOnAnAwakeBodyFallsWhenThatBodyGoes) {
  BulletWorld world(test_scene(kCupAndBowl));
  btRigidBody* bottle = world.object("bottle")->body;
  bottle->forceActivationState(DISABLE_DEACTIVATION);
  const Eigen::Isometry3d T_bottle = world.T_world_object("bottle");
  Eigen::Isometry3d T_on_bottle = T_bottle;
  T_on_bottle.translation().z() += 0.14 + 0.03 + 0.002;  // on the bottle's top
  world.set_T_world_object("tomato", T_on_bottle);
  world.step(3000);
  ASSERT_NEAR(world.T_world_object("tomato").translation().z(), T_on_bottle.translation().z(), 0.01)
      << "the tomato rests on the bottle";
  world.set_T_world_object("bottle", at(1.5, 1.5, 0.2));  // taken away, onto the floor
  world.step(500);
  EXPECT_LT(world.T_world_object("tomato").translation().z(), world.scene().table.height_m + 0.04)
      << "the tomato fell onto the table";
}

TEST(BulletWorld, SettleReportsAWorldThatDoesNotComeToRest) {
  BulletWorld world(test_scene(kCupAndBowl));
  world.set_T_world_object("tomato", at(0.0, 0.0, 3.0));  // falls for ~0.6 s
  const SettleResult r = world.settle(0.3);
  EXPECT_FALSE(r.at_rest);
  EXPECT_NEAR(r.simulated_s, 0.3, 1e-9);
}

TEST(BulletWorld, AContainerHoldsThingsInside) {
  BulletWorld world(test_scene(kCupAndBowl));
  ASSERT_TRUE(world.settle(2.0).at_rest);
  const Eigen::Isometry3d bowl = world.T_world_object("bowl");
  // Drop the tomato into the bowl, off its centre.
  Eigen::Isometry3d T = bowl;
  T.translation() += Eigen::Vector3d(0.03, -0.02, 0.12);
  world.set_T_world_object("tomato", T);
  ASSERT_TRUE(world.settle(3.0).at_rest);
  const Eigen::Vector3d in_bowl = bowl.inverse() * world.T_world_object("tomato").translation();
  const double inner_bottom_z = -0.05 + 0.006;
  EXPECT_NEAR(in_bowl.z(), inner_bottom_z + 0.03, 0.003) << "resting on the bowl's inner bottom";
  EXPECT_LT(std::hypot(in_bowl.x(), in_bowl.y()), 0.12 - 0.004 - 0.035 + 1e-3);
  // A small cube goes through the bottle's neck and rests on its inner bottom.
  Eigen::Isometry3d over_bottle = world.T_world_object("bottle");
  over_bottle.translation().z() += 0.16;
  world.set_T_world_object("cube", over_bottle);
  ASSERT_TRUE(world.settle(3.0).at_rest);
  const Eigen::Vector3d in_bottle =
      world.T_world_object("bottle").inverse() * world.T_world_object("cube").translation();
  EXPECT_NEAR(in_bottle.z(), -0.14 + 0.008 + 0.006, 0.003);
  // The knife laid over the neck rests on the bottle's top plate.
  Eigen::Isometry3d over = world.T_world_object("bottle");
  over.translation().z() += 0.14 + 0.02;
  world.set_T_world_object("knife", over);
  world.step(300);
  const Eigen::Vector3d knife_in_bottle =
      world.T_world_object("bottle").inverse() * world.T_world_object("knife").translation();
  EXPECT_NEAR(knife_in_bottle.z(), 0.14 + 0.0075, 0.003);
}

TEST(BulletWorld, MassPropertiesFollowTheShapes) {
  BulletWorld world(test_scene(kCupAndBowl));
  for (const WorldObject& o : world.objects())
    EXPECT_NEAR(1.0 / o.body->getInvMass(), o.spec.mass_kg, 1e-9) << o.spec.name;
  // A solid object's body frame is its object frame; a cup's centre of mass
  // lies below its middle (the bottom plate).
  EXPECT_TRUE(world.object("tomato")->T_body_object.isApprox(Eigen::Isometry3d::Identity()));
  const Eigen::Vector3d com_in_object = world.object("cup")->T_body_object.inverse().translation();
  EXPECT_NEAR(com_in_object.x(), 0.0, 1e-12);
  EXPECT_LT(com_in_object.z(), -0.005);
  // Solid cylinder inertia: m r^2 / 2 about its axis.
  const btVector3 inv = world.body("tomato")->getInvInertiaDiagLocal();
  EXPECT_NEAR(1.0 / inv.z(), 0.12 * 0.035 * 0.035 / 2, 1e-9);
  // A hollow cup has more inertia about its axis than a solid one of the same mass.
  const btVector3 cup_inv = world.body("cup")->getInvInertiaDiagLocal();
  EXPECT_GT(1.0 / cup_inv.z(), 0.15 * 0.035 * 0.035 / 2);
}

TEST(BulletWorld, LookupsAndTheHeldObject) {
  BulletWorld world(test_scene(kCupAndBowl));
  EXPECT_EQ(world.body("nothing"), nullptr);
  EXPECT_NE(world.body("cup"), nullptr);
  EXPECT_EQ(world.object_of(world.body("cup"))->spec.name, "cup");
  EXPECT_EQ(world.object_of(&world.table_body()), nullptr);
  EXPECT_THROW(world.T_world_object("nothing"), foon::InputError);
  EXPECT_TRUE(world.table_body().isStaticObject());
  EXPECT_NEAR(world.T_world_table().translation().z(), 0.75, 1e-12);
  EXPECT_EQ(world.scene().objects.size(), 6u);
  EXPECT_FALSE(world.held_object().has_value());
  world.set_held_object("cup");
  EXPECT_EQ(world.held_object(), std::optional<std::string>("cup"));
  world.set_held_object(std::nullopt);
  EXPECT_FALSE(world.held_object().has_value());
  EXPECT_THROW(world.set_held_object("ghost"), foon::InputError);
}

TEST(BulletWorld, RejectsAnInvalidScene) {
  Scene s = test_scene(kCupAndBowl);
  s.objects[0].mass_kg = -1.0;
  EXPECT_THROW(BulletWorld world(s), SceneError);
}

}  // namespace
