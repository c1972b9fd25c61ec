// Tests of BulletPerceiver on small scenes built for each predicate: stacks,
// tipped objects, objects between cells, objects in containers, the hand, the
// floor, support without contact, and hysteresis.
#include "foon/sim/bullet_perceiver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "foon/perceiver.hpp"
#include "scene/sim_test_scenes.hpp"

namespace {

using namespace foon::sim;
using foon::PredicateSet;
using foon::pddl::Atom;

Atom A(const std::string& p, const std::string& a) { return {p, {a}}; }
Atom A(const std::string& p, const std::string& a, const std::string& b) { return {p, {a, b}}; }

std::string dump(const PredicateSet& atoms) {
  std::string out;
  for (const auto& a : atoms) out += foon::to_string(a) + "\n";
  return out;
}

#define EXPECT_HAS(atoms, atom) \
  EXPECT_EQ((atoms).count(atom), 1u) << foon::to_string(atom) << " missing from\n" << dump(atoms)
#define EXPECT_LACKS(atoms, atom) \
  EXPECT_EQ((atoms).count(atom), 0u) << foon::to_string(atom) << " wrongly in\n" << dump(atoms)

/// The supports (cell, object, container, floor, hand) the atoms give `name`.
int support_count(const PredicateSet& atoms, const std::string& name) {
  int n = 0;
  for (const auto& a : atoms)
    if (a.predicate == "under" && a.args[0] == name) ++n;
  return n;
}

Eigen::Isometry3d pose(double x, double y, double z, double yaw = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

TEST(BulletPerceiver, AStackOfThree) {
  BulletWorld world(test_scene(R"(
  - {name: board, type: cutting board, category: wide, shape: box, size: [0.25, 0.18, 0.02], mass: 0.6, cell: cell_1_0}
  - {name: box_a, type: box, category: small, shape: box, size: [0.08, 0.08, 0.05], mass: 0.15, on: board}
  - {name: box_b, type: box, category: small, shape: box, size: [0.06, 0.06, 0.04], mass: 0.1, on: box_a, yaw: 0.4}
)"));
  ASSERT_TRUE(world.settle(3.0).at_rest);
  BulletPerceiver perceiver(world);
  const PredicateSet atoms = perceiver.perceive();
  EXPECT_HAS(atoms, A("on", "cell_1_0", "board"));
  EXPECT_HAS(atoms, A("under", "board", "cell_1_0"));
  EXPECT_HAS(atoms, A("on", "board", "box_a"));
  EXPECT_HAS(atoms, A("under", "box_a", "board"));
  EXPECT_HAS(atoms, A("on", "box_a", "box_b"));
  EXPECT_HAS(atoms, A("under", "box_b", "box_a"));
  EXPECT_HAS(atoms, A("on", "box_b", "air"));
  EXPECT_LACKS(atoms, A("on", "board", "air"));
  EXPECT_LACKS(atoms, A("on", "box_a", "air"));
  EXPECT_LACKS(atoms, A("on", "cell_1_0", "air"));
  EXPECT_LACKS(atoms, A("on", "cell_1_0", "box_a"));  // the table is not a second support
  EXPECT_HAS(atoms, A("on", "cell_0_0", "air"));
  EXPECT_HAS(atoms, A("in", "hand", "air"));
  for (const char* name : {"board", "box_a", "box_b"}) {
    EXPECT_EQ(support_count(atoms, name), 1) << name;
    EXPECT_HAS(atoms, A("is-upright", name));
  }
}

TEST(BulletPerceiver, SupportsWithoutContactBeforeTheFirstStep) {
  // Objects start 0.5 mm above their supports: no contact yet, the gaps decide.
  BulletWorld world(test_scene(R"(
  - {name: board, type: cutting board, category: wide, shape: box, size: [0.25, 0.18, 0.02], mass: 0.6, cell: cell_1_2}
  - {name: box_a, type: box, category: small, shape: box, size: [0.08, 0.08, 0.05], mass: 0.15, on: board}
  - {name: box_b, type: box, category: small, shape: box, size: [0.06, 0.06, 0.04], mass: 0.1, on: box_a}
  - {name: cup, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.15, container: {wall: 0.003, bottom: 0.005}, cell: cell_0_4}
)"));
  BulletPerceiver perceiver(world);
  const PredicateSet atoms = perceiver.perceive();
  EXPECT_HAS(atoms, A("on", "cell_1_2", "board"));
  EXPECT_HAS(atoms, A("on", "board", "box_a"));
  EXPECT_HAS(atoms, A("on", "box_a", "box_b"));
  EXPECT_HAS(atoms, A("on", "cell_0_4", "cup"));
  EXPECT_HAS(atoms, A("in", "cup", "air"));
}

TEST(BulletPerceiver, ATippedGlassIsNotUpright) {
  BulletWorld world(test_scene(R"(
  - {name: glass, type: drinking glass, category: small, shape: cylinder, radius: 0.037, length: 0.14, mass: 0.3, container: {wall: 0.003, bottom: 0.012}, cell: cell_0_1, posture: tipped}
  - {name: glass_2, type: drinking glass, category: small, shape: cylinder, radius: 0.037, length: 0.14, mass: 0.3, container: {wall: 0.003, bottom: 0.012}, cell: cell_0_3}
  - {name: cucumber, type: cucumber, category: long, shape: cylinder, axis: x, radius: 0.022, length: 0.20, mass: 0.3, cell: cell_1_1}
  - {name: box, type: box, category: small, shape: box, size: [0.1, 0.06, 0.04], mass: 0.1, cell: cell_0_4, posture: tipped}
)"));
  ASSERT_TRUE(world.settle(3.0).at_rest);
  BulletPerceiver perceiver(world);
  const PredicateSet atoms = perceiver.perceive();
  EXPECT_LACKS(atoms, A("is-upright", "glass"));
  EXPECT_HAS(atoms, A("on", "cell_0_1", "glass"));
  EXPECT_HAS(atoms, A("in", "glass", "air"));
  EXPECT_HAS(atoms, A("is-upright", "glass_2"));
  EXPECT_HAS(atoms, A("is-upright", "cucumber"));  // lying along x is how a cucumber stands
  EXPECT_HAS(atoms, A("on", "cell_1_1", "cucumber"));
  EXPECT_LACKS(atoms, A("is-upright", "box"));
  // Stand the cucumber on its end: no longer upright.
  Eigen::Isometry3d T = world.T_world_object("cucumber");
  T.linear() = Eigen::AngleAxisd(1.5707963267948966, Eigen::Vector3d::UnitY()).toRotationMatrix();
  T.translation().z() = 0.75 + 0.1005;
  world.set_T_world_object("cucumber", T);
  EXPECT_LACKS(perceiver.perceive(), A("is-upright", "cucumber"));
}

TEST(BulletPerceiver, AnObjectBetweenCellsGoesToTheCellOfItsCentre) {
  const Scene scene = test_scene(R"(
  - {name: cup, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.15, container: {wall: 0.003, bottom: 0.005}, cell: cell_0_1}
)");
  BulletWorld world(scene);
  const Cell& c1 = *scene.find_cell("cell_0_1");
  const Cell& c2 = *scene.find_cell("cell_0_2");
  auto place = [&](double y_table, int steps) {
    // The table frame is the world frame moved up to the top.
    world.set_T_world_object("cup", pose(c1.centre_table_m.x(), y_table, 0.75 + 0.0405));
    world.step(steps);
  };
  // Centre in cell_0_1, the cup overlapping cell_0_2.
  const double edge = c1.centre_table_m.y() + c1.size_m.y() / 2;
  place(edge - 0.01, 100);
  BulletPerceiver perceiver(world);
  PredicateSet atoms = perceiver.perceive();
  EXPECT_HAS(atoms, A("on", "cell_0_1", "cup"));
  EXPECT_HAS(atoms, A("on", "cell_0_2", "air"));
  EXPECT_EQ(support_count(atoms, "cup"), 1);
  // Centre in the gap between the cells, nearer cell_0_2: kept in cell_0_1
  // (within the hysteresis band) ...
  place(edge + 0.008, 100);
  atoms = perceiver.perceive();
  EXPECT_HAS(atoms, A("on", "cell_0_1", "cup"));
  // ... while a fresh perceiver (no history) takes the nearest cell, cell_0_2.
  perceiver.reset();
  atoms = perceiver.perceive();
  EXPECT_HAS(atoms, A("on", "cell_0_2", "cup"));
  // Centre in the gap nearer cell_0_1: the nearest cell.
  perceiver.reset();
  place(edge + 0.004, 100);
  EXPECT_HAS(perceiver.perceive(), A("on", "cell_0_1", "cup"));
  // Well inside cell_0_2: cell_0_2, whatever the history.
  place(c2.centre_table_m.y(), 100);
  atoms = perceiver.perceive();
  EXPECT_HAS(atoms, A("on", "cell_0_2", "cup"));
  EXPECT_HAS(atoms, A("on", "cell_0_1", "air"));
}

TEST(BulletPerceiver, AnObjectInABowl) {
  BulletWorld world(test_scene(R"(
  - {name: bowl, type: mixing bowl, category: wide, shape: cylinder, radius: 0.12, length: 0.10, mass: 0.5, container: {wall: 0.004, bottom: 0.006}, cell: cell_1_0}
  - {name: tomato, type: tomato, category: small, shape: cylinder, radius: 0.035, length: 0.06, mass: 0.12, cell: cell_0_0}
  - {name: lid, type: board, category: wide, shape: box, size: [0.27, 0.27, 0.01], mass: 0.2, cell: cell_1_2}
)"));
  ASSERT_TRUE(world.settle(2.0).at_rest);
  BulletPerceiver perceiver(world);
  PredicateSet atoms = perceiver.perceive();
  EXPECT_HAS(atoms, A("in", "bowl", "air"));
  EXPECT_HAS(atoms, A("on", "cell_0_0", "tomato"));

  Eigen::Isometry3d T = world.T_world_object("bowl");
  T.translation() += Eigen::Vector3d(0.02, 0.03, 0.1);
  world.set_T_world_object("tomato", T);
  ASSERT_TRUE(world.settle(3.0).at_rest);
  atoms = perceiver.perceive();
  EXPECT_HAS(atoms, A("in", "bowl", "tomato"));
  EXPECT_HAS(atoms, A("under", "tomato", "bowl"));
  EXPECT_LACKS(atoms, A("in", "bowl", "air"));
  EXPECT_LACKS(atoms, A("on", "bowl", "tomato"));
  EXPECT_HAS(atoms, A("on", "bowl", "air"));  // nothing on top of the bowl
  EXPECT_HAS(atoms, A("on", "cell_0_0", "air"));
  EXPECT_EQ(support_count(atoms, "tomato"), 1);

  // A board laid over the bowl is on the bowl, not in it.
  Eigen::Isometry3d over = world.T_world_object("bowl");
  over.translation().z() += 0.05 + 0.0055;
  world.set_T_world_object("lid", over);
  ASSERT_TRUE(world.settle(3.0).at_rest);
  atoms = perceiver.perceive();
  EXPECT_HAS(atoms, A("on", "bowl", "lid"));
  EXPECT_LACKS(atoms, A("in", "bowl", "lid"));
  EXPECT_LACKS(atoms, A("on", "bowl", "air"));
  EXPECT_HAS(atoms, A("in", "bowl", "tomato"));
}

TEST(BulletPerceiver, AHeldObject) {
  BulletWorld world(test_scene(R"(
  - {name: cup, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.15, container: {wall: 0.003, bottom: 0.005}, cell: cell_0_2}
  - {name: cube, type: cube, category: small, shape: box, size: [0.02, 0.02, 0.02], mass: 0.01, cell: cell_0_3}
)"));
  ASSERT_TRUE(world.settle(2.0).at_rest);
  BulletPerceiver perceiver(world);
  EXPECT_HAS(perceiver.perceive(), A("in", "hand", "air"));
  // Grasped and lifted (the grasp code holds it still in the air).
  Eigen::Isometry3d up = world.T_world_object("cup");
  up.translation().z() += 0.2;
  world.set_T_world_object("cup", up);
  world.set_held_object("cup");
  const PredicateSet atoms = perceiver.perceive();
  EXPECT_HAS(atoms, A("in", "hand", "cup"));
  EXPECT_HAS(atoms, A("under", "cup", "hand"));
  EXPECT_LACKS(atoms, A("in", "hand", "air"));
  EXPECT_HAS(atoms, A("on", "cell_0_2", "air"));
  EXPECT_EQ(support_count(atoms, "cup"), 1);
  EXPECT_HAS(atoms, A("is-upright", "cup"));
  EXPECT_HAS(atoms, A("on", "cup", "air"));
  // Released in the air: falling, supported by nothing until it lands.
  world.set_held_object(std::nullopt);
  world.step(50);
  EXPECT_EQ(support_count(perceiver.perceive(), "cup"), 0);
  ASSERT_TRUE(world.settle(3.0).at_rest);
  EXPECT_HAS(perceiver.perceive(), A("on", "cell_0_2", "cup"));
}

TEST(BulletPerceiver, AnObjectOnTheFloor) {
  BulletWorld world(test_scene(R"(
  - {name: cube, type: cube, category: small, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, cell: cell_0_3}
)"));
  world.set_T_world_object("cube", pose(0.0, 1.0, 0.2));  // beside the table
  ASSERT_TRUE(world.settle(3.0).at_rest);
  const PredicateSet atoms = BulletPerceiver(world).perceive();
  EXPECT_HAS(atoms, A("on", "floor", "cube"));
  EXPECT_HAS(atoms, A("under", "cube", "floor"));
  EXPECT_HAS(atoms, A("on", "cell_0_3", "air"));
}

TEST(BulletPerceiver, UprightHysteresis) {
  BulletWorld world(test_scene(R"(
  - {name: cube, type: cube, category: small, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, cell: cell_0_3}
)"));
  BulletPerceiver perceiver(world);
  const Eigen::Isometry3d T0 = world.T_world_object("cube");
  auto tilt = [&](double angle_rad) {
    Eigen::Isometry3d T = T0;
    T.linear() = Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
    T.translation().z() += 0.05;  // in the air: only the orientation matters here
    world.set_T_world_object("cube", T);
  };
  tilt(0.0);
  EXPECT_HAS(perceiver.perceive(), A("is-upright", "cube"));
  tilt(0.45);  // between the bands: stays upright
  EXPECT_HAS(perceiver.perceive(), A("is-upright", "cube"));
  tilt(0.6);
  EXPECT_LACKS(perceiver.perceive(), A("is-upright", "cube"));
  tilt(0.45);  // between the bands: stays tipped
  EXPECT_LACKS(perceiver.perceive(), A("is-upright", "cube"));
  tilt(0.2);
  EXPECT_HAS(perceiver.perceive(), A("is-upright", "cube"));
}

TEST(BulletPerceiver, AnObjectLeaningOnTwoThingsHasOneSupport) {
  const Scene scene = test_scene(R"(
  - {name: board, type: cutting board, category: wide, shape: box, size: [0.25, 0.18, 0.02], mass: 0.6, cell: cell_1_0}
  - {name: knife, type: knife, category: long, shape: box, size: [0.23, 0.025, 0.015], mass: 0.08, cell: cell_1_1}
)");
  BulletWorld world(scene);
  ASSERT_TRUE(world.settle(2.0).at_rest);
  // The knife from the board's +y edge down to the table, across the gap to cell_1_1.
  const Eigen::Isometry3d board = world.T_world_object("board");
  const double edge_y = board.translation().y() + 0.09;
  const double tilt = std::asin(0.02 / 0.2);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(1.5707963267948966, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(board.translation().x(), edge_y + 0.08, 0.75 + 0.015);
  world.set_T_world_object("knife", T);
  ASSERT_TRUE(world.settle(3.0).at_rest);
  BulletPerceiver perceiver(world);
  const PredicateSet atoms = perceiver.perceive();
  EXPECT_EQ(support_count(atoms, "knife"), 1) << dump(atoms);
  const bool on_board = atoms.count(A("on", "board", "knife")) == 1;
  const bool on_cell =
      atoms.count(A("under", "knife", "cell_1_0")) + atoms.count(A("under", "knife", "cell_1_1")) ==
      1;
  EXPECT_NE(on_board, on_cell) << dump(atoms);
  // The knife really does lean: one end up on the board, the other down on the table.
  const Eigen::Isometry3d knife = world.T_world_object("knife");
  EXPECT_GT(std::abs(knife.linear().col(0).z()),
            0.08);  // tilt ~0.1 (asin(0.02 / 0.2)), less the contact sinking
  EXPECT_LT(std::abs(knife.translation().y() - edge_y), 0.1);
  // Stable over time.
  for (int i = 0; i < 5; ++i) {
    world.step(100);
    EXPECT_EQ(perceiver.perceive(), atoms);
  }
}

TEST(BulletPerceiver, PerceptsNameEachObjectsSupport) {
  BulletWorld world(test_scene(R"(
  - {name: board, type: cutting board, category: wide, shape: box, size: [0.25, 0.18, 0.02], mass: 0.6, cell: cell_1_0}
  - {name: box_a, type: box, category: small, shape: box, size: [0.08, 0.08, 0.05], mass: 0.15, on: board}
)"));
  ASSERT_TRUE(world.settle(2.0).at_rest);
  BulletPerceiver perceiver(world);
  perceiver.perceive();
  ASSERT_EQ(perceiver.last_percepts().size(), 2u);
  EXPECT_EQ(perceiver.last_percepts()[0].support, ObjectPercept::Support::Cell);
  EXPECT_EQ(perceiver.last_percepts()[0].support_name, "cell_1_0");
  EXPECT_EQ(perceiver.last_percepts()[1].support, ObjectPercept::Support::Object);
  EXPECT_EQ(perceiver.last_percepts()[1].support_name, "board");
}

TEST(Perceiver, AtomsAsText) {
  EXPECT_EQ(foon::to_string(A("on", "cell_2_3", "tomato")), "(on cell_2_3 tomato)");
  EXPECT_EQ(foon::to_string(A("is-upright", "cup")), "(is-upright cup)");
  EXPECT_EQ(foon::to_string(Atom{"handempty", {}}), "(handempty)");
}

}  // namespace
