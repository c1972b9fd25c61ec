// The Bullet skill executor on the Bloody Mary scene (randomized with seed 1,
// as trial 1 of foon_exec): picking the vodka bottle and pouring it into the
// glass is demonstrated by the scripted teacher, learned as DMPs and played
// at 1 kHz through IK; the vodka moves (ledger) only because the bottle's
// opening was held tilted above the glass. A second robot with the learned
// library needs no demonstration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <filesystem>
#include <memory>
#include <string>

#include "foon/pddl/parser.hpp"
#include "foon/scene/scene_loader.hpp"
#include "foon/scene/symbolic_scene.hpp"
#include "foon/sim/bullet_skill_executor.hpp"
#include "foon/sim/bullet_trial.hpp"
#include "foon/sim/scripted_teacher.hpp"

namespace foon {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = FOON_SOURCE_DIR;

pddl::PlanStep step(std::string action, std::vector<std::string> args) {
  return {std::move(action), std::move(args)};
}

/// A settled world with the robot at home, and an executor over `library`.
struct Rig {
  sim::Scene scene;
  std::unique_ptr<sim::BulletWorld> world;
  std::unique_ptr<sim::BulletRobot> robot;
  std::unique_ptr<sim::ScriptedTeacher> teacher;
  std::unique_ptr<BulletSkillExecutor> executor;

  explicit Rig(ActionContextLibrary& library, BulletSkillExecutorOptions options = {},
               std::uint64_t seed = 1, const std::string& scene_name = "bloody_mary") {
    scene = sim::randomized(
        sim::load_scene_file((kRoot / "data/scenes" / (scene_name + ".yaml")).string()), seed);
    world = std::make_unique<sim::BulletWorld>(scene);
    (void)world->settle(2.0);
    robot =
        std::make_unique<sim::BulletRobot>(*world, sim::resolve_data_path(scene, scene.robot.urdf),
                                           sim::T_world_robot_base(scene.robot));
    robot->set_arm_positions(home_configuration(*robot, scene));
    robot->open_gripper();
    world->step(300);
    teacher = std::make_unique<sim::ScriptedTeacher>(
        *world, *robot, [this] { return executor->T_world_command(); });
    const sim::SymbolicScene symbolic = sim::symbolic_scene(scene);
    executor = std::make_unique<BulletSkillExecutor>(
        *world, *robot, pddl::parse_domain_file(kRoot / "pddl/micro_domain.pddl"), symbolic.world,
        symbolic.initial_state, library, *teacher, std::move(options));
  }
  std::string cell_of(const std::string& object) {
    for (const pddl::Atom& atom : executor->perceive())
      if (atom.predicate == "on" && atom.args.size() == 2 && atom.args[1] == object &&
          atom.args[0].rfind("cell_", 0) == 0)
        return atom.args[0];
    return "";
  }
};

TEST(BulletSkillExecutor, PicksAndPoursTheVodkaByDemonstrationThenFromTheLearnedContexts) {
  ActionContextLibrary library;
  const pddl::Atom vodka_in_glass{"in", {"drinking_glass", "vodka"}};
  {
    Rig rig(library);
    const double t0_s = rig.world->time_s();
    const std::string cell = rig.cell_of("bottle_vodka");
    ASSERT_FALSE(cell.empty());
    const pddl::PlanStep pick = step("pick-from-cell", {"bottle_vodka", cell});
    const pddl::PlanStep pour = step("pour", {"bottle_vodka", "drinking_glass", "vodka"});
    EXPECT_FALSE(rig.executor->perceive().count(vodka_in_glass));
    const SkillResult picked = rig.executor->execute_in_context(pick, {std::nullopt, pour});
    ASSERT_TRUE(picked) << picked.reason;
    EXPECT_TRUE(rig.executor->perceive().count(pddl::Atom{"in", {"hand", "bottle_vodka"}}));
    const SkillResult poured = rig.executor->execute_in_context(pour, {pick, std::nullopt});
    ASSERT_TRUE(poured) << poured.reason;
    const PredicateSet after = rig.executor->perceive();
    EXPECT_TRUE(after.count(vodka_in_glass));
    EXPECT_FALSE(after.count(pddl::Atom{"in", {"bottle_vodka", "vodka"}}));
    EXPECT_EQ(rig.executor->counts().demonstrations, 2u);
    EXPECT_EQ(library.size(), 2u);
    // 1 kHz: the simulated time is the number of world steps taken, each 1 ms.
    EXPECT_NEAR(rig.executor->simulated_s(), rig.world->time_s() - t0_s, 1e-6);
    EXPECT_GT(rig.executor->simulated_s(), 5.0);
  }
  {
    Rig rig(library);  // the same scene, a fresh world: the contexts match exactly
    const std::string cell = rig.cell_of("bottle_vodka");
    const pddl::PlanStep pick = step("pick-from-cell", {"bottle_vodka", cell});
    const pddl::PlanStep pour = step("pour", {"bottle_vodka", "drinking_glass", "vodka"});
    ASSERT_TRUE(rig.executor->execute_in_context(pick, {std::nullopt, pour}));
    ASSERT_TRUE(rig.executor->execute_in_context(pour, {pick, std::nullopt}));
    EXPECT_EQ(rig.executor->counts().demonstrations, 0u);
    EXPECT_EQ(rig.executor->counts().exact_matches, 2u);
    EXPECT_TRUE(rig.executor->perceive().count(vodka_in_glass));
  }
}

TEST(BulletSkillExecutor, RefusesAnActionWhosePreconditionIsNotPerceived) {
  ActionContextLibrary library;
  Rig rig(library);
  // The hand is empty: pouring from the bottle is refused before anything moves.
  const SkillResult r =
      rig.executor->execute(step("pour", {"bottle_vodka", "drinking_glass", "vodka"}));
  EXPECT_FALSE(r);
  EXPECT_NE(r.reason.find("(in hand bottle_vodka)"), std::string::npos) << r.reason;
  EXPECT_EQ(r.failure, SkillFailure::PreconditionFalse);
  EXPECT_EQ(r.missing_atom, "(in hand bottle_vodka)");
  EXPECT_EQ(r.strategy, "");  // nothing was planned
  EXPECT_EQ(rig.executor->counts().demonstrations, 0u);
  EXPECT_EQ(rig.executor->simulated_s(), 0.0);
}

// Greek salad seed 5 stopped with "IkSolver::solve: seed outside the joint
// limits": the simulated A6 stood a hair past its limit when a skill was planned.
TEST(BulletSkillExecutor, PlansFromJointsAHairPastTheirLimits) {
  ActionContextLibrary library;
  Rig rig(library);
  sim::UrdfMultiBody& body = rig.robot->multibody();
  const std::size_t a6 = body.joint_index("joint_a6");
  body.set_joint_position(a6, body.joints()[a6].limits.position_max + 1e-6);
  body.update_link_transforms();
  const std::string cell = rig.cell_of("bottle_vodka");
  ASSERT_FALSE(cell.empty());
  SkillResult r;
  EXPECT_NO_THROW(r = rig.executor->execute(step("pick-from-cell", {"bottle_vodka", cell})));
  EXPECT_TRUE(r) << r.reason;
}

// Bloody Mary seeds 9, 12, 20: a motion faster than the joints can follow left
// the arm behind its trajectory until the IK jumped configurations. The DMP's
// phase now slows while the command lags (phase stopping), so a pick planned
// five times too fast still follows its path, and takes longer than planned.
TEST(BulletSkillExecutor, AMotionFasterThanTheJointsIsSlowedToTheirSpeed) {
  ActionContextLibrary library;
  BulletSkillExecutorOptions fast;
  fast.skills.tuning.segment_speed_m_s = 1.5;
  fast.skills.tuning.segment_turn_speed_rad_s = 6.0;
  fast.skills.tuning.segment_min_duration_s = 0.1;
  Rig rig(library, fast);
  const std::string cell = rig.cell_of("bottle_vodka");
  ASSERT_FALSE(cell.empty());
  const pddl::PlanStep pick = step("pick-from-cell", {"bottle_vodka", cell});
  std::string why;
  const std::optional<sim::SkillPlan> plan = sim::plan_skill(
      pick, {}, *rig.world, *rig.robot, rig.executor->T_world_command(), why, fast.skills);
  ASSERT_TRUE(plan) << why;
  double planned_s = 0.0;
  for (const sim::SkillKeypoint& k : plan->keypoints)
    planned_s += k.duration_s + k.hold_s + fast.settle_s;
  const SkillResult r = rig.executor->execute(pick);
  ASSERT_TRUE(r) << r.reason;
  // The result names the strategy the played motion was planned under.
  EXPECT_EQ(r.strategy, plan->strategy);
  EXPECT_FALSE(r.strategy.empty());
  EXPECT_TRUE(rig.executor->perceive().count(pddl::Atom{"in", {"hand", "bottle_vodka"}}));
  EXPECT_GT(rig.executor->simulated_s(), planned_s + 0.2);
}

// Bloody Mary seed 9: righting the tipped glass from home turned the hand by
// 180 deg in one segment, which has no defined direction: the path check went
// one way round, the DMP the other, into A7's limit. Such turns are now split.
TEST(BulletSkillExecutor, NoSegmentTurnsTheHandByHalfATurn) {
  ActionContextLibrary library;
  Rig rig(library, {}, 9);
  ASSERT_FALSE(
      rig.executor->perceive().count(pddl::Atom{"is-upright", {"drinking_glass"}}));  // tipped
  std::string why;
  const std::optional<sim::SkillPlan> plan =
      sim::plan_skill(step("rotate", {"drinking_glass"}), {}, *rig.world, *rig.robot,
                      rig.executor->T_world_command(), why);
  ASSERT_TRUE(plan) << why;
  Eigen::Isometry3d from = rig.executor->T_world_command();
  for (const sim::SkillKeypoint& k : plan->keypoints) {
    const double turn =
        Eigen::AngleAxisd(from.linear().transpose() * k.T_world_tcp.linear()).angle();
    EXPECT_LT(turn, 2.5) << k.label;
    from = k.T_world_tcp;
  }
}

// Greek salad seed 4: the obstacle lying on the tomato at one end of the table
// was to go to cell_0_8 at the other end; the straight transport passed 0.36 m
// from the base axis, nearer than the wrist can come, and the arm stopped
// there. A transport now goes round the base, the hand turning with the arm.
// The box lies on the round tomato and creeps off it by 2.4 cm while the arm
// reaches for it: the pick follows it (its frame moves with the box's
// perceived position at each segment until the fingers close), else the
// fingers come down on its edge and push it off.
TEST(BulletSkillExecutor, ATransportAcrossTheTableGoesRoundTheBase) {
  ActionContextLibrary library;
  Rig rig(library, {}, 4, "greek_salad");
  ASSERT_TRUE(rig.executor->perceive().count(pddl::Atom{"on", {"tomato", "obstacle_box_1"}}));
  ASSERT_EQ(rig.cell_of("obstacle_box_1"), "");
  const SkillResult picked =
      rig.executor->execute(step("pick-from-object", {"obstacle_box_1", "tomato"}));
  ASSERT_TRUE(picked) << picked.reason;
  const pddl::PlanStep place = step("place-small", {"obstacle_box_1", "cell_0_8"});
  std::string why;
  const std::optional<sim::SkillPlan> plan =
      sim::plan_skill(place, {}, *rig.world, *rig.robot, rig.executor->T_world_command(), why);
  ASSERT_TRUE(plan) << why;
  const Eigen::Vector2d base = rig.robot->T_world_base().translation().head<2>();
  const Eigen::Vector2d from = rig.executor->T_world_command().translation().head<2>() - base;
  const Eigen::Vector2d to = plan->keypoints.back().T_world_tcp.translation().head<2>() - base;
  ASSERT_LT(from.normalized().dot(to.normalized()), 0.0)
      << "the two ends are more than 90 deg apart about the base";
  // Every segment keeps the tcp at least 0.48 m from the base axis.
  Eigen::Vector2d a = from;
  for (const sim::SkillKeypoint& k : plan->keypoints) {
    const Eigen::Vector2d b = k.T_world_tcp.translation().head<2>() - base;
    const double s = (b - a).squaredNorm() > 1e-12
                         ? std::clamp(-a.dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0)
                         : 0.0;
    EXPECT_GT((a + s * (b - a)).norm(), 0.48) << k.label;
    a = b;
  }
  const SkillResult placed = rig.executor->execute(place);
  ASSERT_TRUE(placed) << placed.reason;
  EXPECT_EQ(rig.cell_of("obstacle_box_1"), "cell_0_8");
}

// Greek salad seeds 2, 6, 16, 19: the fingers opened as wide as they go
// (8.5 cm) round a knife or a spoon 2.5-3.5 cm wide beside the mixing bowl and
// pushed the bowl over. The hand now opens 3 cm wider than the object.
TEST(BulletSkillExecutor, APickOpensTheFingersOnlyAsWideAsTheObjectNeeds) {
  ActionContextLibrary library;
  BulletSkillExecutorOptions options;
  // The gap between the pads when the descending tcp first comes within 1 cm
  // of the grasp pose (the fingers close only once it is there).
  double grasp_z_m = -1.0, opening_on_arrival_m = -1.0;
  options.on_sample = [&](double, const Eigen::Isometry3d& T_world_tcp, const Eigen::VectorXd&,
                          double opening_m) {
    if (opening_on_arrival_m < 0 && grasp_z_m > 0 &&
        T_world_tcp.translation().z() < grasp_z_m + 0.01)
      opening_on_arrival_m = opening_m;
  };
  Rig rig(library, options);
  const std::string cell = rig.cell_of("spoon");
  ASSERT_FALSE(cell.empty());
  const pddl::PlanStep pick = step("pick-from-cell", {"spoon", cell});
  std::string why;
  const std::optional<sim::SkillPlan> plan =
      sim::plan_skill(pick, {}, *rig.world, *rig.robot, rig.executor->T_world_command(), why);
  ASSERT_TRUE(plan) << why;
  const double spoon_width_m = rig.world->object("spoon")->spec.shape.box_size_m.y();
  double opening_m = 0.0;
  for (const sim::SkillKeypoint& k : plan->keypoints) {
    if (k.gripper_after == GripperCommand::Open) opening_m = k.opening_m;
    if (k.label == "grasp") grasp_z_m = k.T_world_tcp.translation().z();
  }
  EXPECT_NEAR(opening_m, spoon_width_m + 0.03, 0.005);
  EXPECT_LT(opening_m, rig.robot->max_gripper_opening_m() - 0.01);
  // Executed: the fingers arrive at that aperture, close from it and hold the spoon.
  const SkillResult r = rig.executor->execute(pick);
  ASSERT_TRUE(r) << r.reason;
  // The result names the strategy the played motion was planned under.
  EXPECT_EQ(r.strategy, plan->strategy);
  EXPECT_FALSE(r.strategy.empty());
  EXPECT_TRUE(rig.executor->perceive().count(pddl::Atom{"in", {"hand", "spoon"}}));
  EXPECT_NEAR(opening_on_arrival_m, opening_m, 0.003);
}

// counts().knocked: an object an action is not about that moves more than
// 2 cm while it runs (here the spoon, moved 5 cm by hand mid-action) is
// counted; the target the action moves is not.
TEST(BulletSkillExecutor, CountsTheObjectsAnActionKnocksButNotItsTarget) {
  ActionContextLibrary library;
  BulletSkillExecutorOptions options;
  Rig* rig_ptr = nullptr;
  bool push_spoon = false;
  options.on_sample = [&](double, const Eigen::Isometry3d&, const Eigen::VectorXd&, double) {
    if (!push_spoon) return;
    push_spoon = false;
    Eigen::Isometry3d T = rig_ptr->world->T_world_object("spoon");
    T.translation().y() += 0.05;
    rig_ptr->world->set_T_world_object("spoon", T);
  };
  Rig rig(library, options);
  rig_ptr = &rig;
  const std::string cell = rig.cell_of("bottle_vodka");
  ASSERT_FALSE(cell.empty());
  const SkillResult picked = rig.executor->execute(step("pick-from-cell", {"bottle_vodka", cell}));
  ASSERT_TRUE(picked) << picked.reason;
  EXPECT_EQ(rig.executor->counts().knocked, 0u);  // the bottle moved, but it was the target
  push_spoon = true;
  const SkillResult placed = rig.executor->execute(step("place-small", {"bottle_vodka", cell}));
  ASSERT_TRUE(placed) << placed.reason;
  EXPECT_EQ(rig.executor->counts().knocked, 1u);
}

// Greek salad seeds 7, 24, 29 and 30: the pepper shaker, tipped over by the
// scene's randomization, lay at the right end of the table, 0.73 m from the
// base axis. Every grasp pitched
// 40-60 deg below horizontal towards its bottom end put the wrist beyond the
// arm's reach; a steeper one (70-80 deg below horizontal) keeps the wrist over it.
TEST(BulletSkillExecutor, RightsAShakerLyingAtTheEdgeOfTheReach) {
  ActionContextLibrary library;
  Rig rig(library, {}, 7, "greek_salad");
  const Eigen::Vector3d p = rig.world->T_world_object("shaker_black_pepper").translation();
  const Eigen::Vector2d from_base = p.head<2>() - rig.robot->T_world_base().translation().head<2>();
  EXPECT_GT(from_base.norm(), 0.72);
  ASSERT_FALSE(rig.executor->perceive().count(pddl::Atom{"is-upright", {"shaker_black_pepper"}}));
  const SkillResult righted = rig.executor->execute(step("rotate", {"shaker_black_pepper"}));
  ASSERT_TRUE(righted) << righted.reason;
  EXPECT_TRUE(rig.executor->perceive().count(pddl::Atom{"is-upright", {"shaker_black_pepper"}}));
}

// Greek salad seed 9: the knife, held with its blade pointing away from the
// robot, cut with the hand over the row in front of the board and swept the
// olive oil bottle standing there off the table. A cut may now be made with
// the knife turned about the food, the hand on another side.
TEST(BulletSkillExecutor, ACutKeepsTheKnifeOffATallBottleInFrontOfTheBoard) {
  ActionContextLibrary library;
  Rig rig(library, {}, 9, "greek_salad");
  const std::string knife_cell = rig.cell_of("knife");
  ASSERT_FALSE(knife_cell.empty());
  // In this scene the obstacle box lies on the board: it goes to the tomato's
  // cell, the tomato onto the board.
  ASSERT_TRUE(
      rig.executor->perceive().count(pddl::Atom{"on", {"cutting_board", "obstacle_box_1"}}));
  Eigen::Isometry3d T_box = rig.world->T_world_object("tomato");
  T_box.translation().z() = rig.scene.table.height_m + 0.025 + 0.0005;
  rig.world->set_T_world_object("obstacle_box_1", T_box);
  // The tomato on the middle of the board; the oil bottle stands where this
  // scene has it, in the row-0 cell in front of the board.
  const Eigen::Isometry3d T_board = rig.world->T_world_object("cutting_board");
  const sim::WorldObject& board = *rig.world->object("cutting_board");
  Eigen::Isometry3d T_tomato = Eigen::Isometry3d::Identity();
  T_tomato.translation() =
      T_board.translation() + Eigen::Vector3d(0, 0, 0.5 * board.spec.shape.box_size_m.z() + 0.031);
  rig.world->set_T_world_object("tomato", T_tomato);
  const Eigen::Vector3d to_bottle =
      rig.world->T_world_object("bottle_olive_oil").translation() - T_board.translation();
  ASSERT_LT(to_bottle.head<2>().norm(), 0.25);
  ASSERT_GT((rig.robot->T_world_base().translation() - T_board.translation())
                .head<2>()
                .normalized()
                .dot(to_bottle.head<2>().normalized()),
            0.7);  // between the board and the robot
  (void)rig.world->settle(1.0);
  const Eigen::Vector3d bottle_before = rig.world->T_world_object("bottle_olive_oil").translation();

  const SkillResult picked = rig.executor->execute(step("pick-from-cell", {"knife", knife_cell}));
  ASSERT_TRUE(picked) << picked.reason;
  const SkillResult cut = rig.executor->execute(step("dice", {"knife", "tomato", "cutting_board"}));
  ASSERT_TRUE(cut) << cut.reason;
  EXPECT_TRUE(rig.executor->perceive().count(pddl::Atom{"is-diced", {"tomato"}}));
  EXPECT_LT((rig.world->T_world_object("bottle_olive_oil").translation() - bottle_before).norm(),
            0.01);
}

/// Picks the spoon from where the scene puts it and stirs the drinking glass.
SkillResult pick_spoon_and_stir_the_glass(Rig& rig) {
  const std::string spoon_cell = rig.cell_of("spoon");
  EXPECT_FALSE(spoon_cell.empty());
  const SkillResult picked = rig.executor->execute(step("pick-from-cell", {"spoon", spoon_cell}));
  if (!picked) return picked;
  return rig.executor->execute(step("stir", {"spoon", "drinking_glass"}));
}

// Bloody Mary seeds 8 and 15: the glass stood 0.73 m from the base axis. To
// point the spoon another way the stir turned the hand by the shortest
// rotation from how it held the spoon, which rolled the tool sideways and
// inwards: no heading or tilt left a pose the arm could reach. The hand now
// turns about the vertical first, then pitches the spoon down, the tool in the
// spoon's vertical plane pointing away from the tip.
TEST(BulletSkillExecutor, StirsANarrowGlassAtTheEdgeOfTheReach) {
  ActionContextLibrary library;
  Rig rig(library, {}, 8);
  const Eigen::Vector3d p = rig.world->T_world_object("drinking_glass").translation();
  EXPECT_GT((p.head<2>() - rig.robot->T_world_base().translation().head<2>()).norm(), 0.72);
  const SkillResult stirred = pick_spoon_and_stir_the_glass(rig);
  ASSERT_TRUE(stirred) << stirred.reason;
  EXPECT_TRUE(rig.executor->perceive().count(pddl::Atom{"is-mixed", {"drinking_glass"}}));
}

// Bloody Mary seed 28: the glass 0.57 m from the base axis, the vodka bottle
// beside it. With the tool pointing straight out the elbow would have to bend
// past its limit, pointing sideways the arm meets the bottle: the spoon is
// also tried pointing diagonally.
TEST(BulletSkillExecutor, StirsANarrowGlassNearTheBaseWithTheSpoonDiagonal) {
  ActionContextLibrary library;
  Rig rig(library, {}, 28);
  const SkillResult stirred = pick_spoon_and_stir_the_glass(rig);
  ASSERT_TRUE(stirred) << stirred.reason;
  EXPECT_TRUE(rig.executor->perceive().count(pddl::Atom{"is-mixed", {"drinking_glass"}}));
}

// A stir with the long spoon high above a tall bottle, into a glass near the
// far end of the table, has no path within the arm's reach, even ignoring
// collisions: it is not played (the arm stopping short of a pose would leave
// the spoon in the air where nothing else reaches) but fails as out of reach,
// naming a free cell where the glass is within the stir's reach.
TEST(BulletSkillExecutor, AStirOutOfReachAsksToMoveTheGlassInsteadOfPlaying) {
  ActionContextLibrary library;
  Rig rig(library, {}, 7014);
  const std::string spoon_cell = rig.cell_of("spoon");
  ASSERT_FALSE(spoon_cell.empty());
  ASSERT_TRUE(rig.executor->execute(step("pick-from-cell", {"spoon", spoon_cell})));
  const Eigen::Vector3d tcp_before = rig.robot->T_world_tcp().translation();
  const SkillResult stirred = rig.executor->execute(step("stir", {"spoon", "drinking_glass"}));
  ASSERT_FALSE(stirred);
  EXPECT_EQ(stirred.failure, SkillFailure::IkUnreachable) << stirred.reason;
  EXPECT_EQ(stirred.blocked_by, "drinking_glass");
  EXPECT_EQ(rig.scene.find_cell(stirred.clear_to) != nullptr, true) << stirred.clear_to;
  EXPECT_LT((rig.robot->T_world_tcp().translation() - tcp_before).norm(), 0.01);
}

// Greek salad seed 22: the olive oil bottle, knocked against an obstacle box,
// leant 10 deg on it. The top grasp centred the pads on the vertical through
// the bottle's centre, 1.8 cm beside its body at the grasp height, and a pad
// landed on the bottle three times. The pads now close about the body's axis.
// Here the bottle stands in the row-0 cell in front of the mixing bowl and
// leans 18 deg on its rim (less would not stay leaning).
TEST(BulletSkillExecutor, PicksABottleLeaningOnTheMixingBowl) {
  ActionContextLibrary library;
  Rig rig(library, {}, 1, "greek_salad");
  const double kPi = 3.14159265358979;
  const double table_z = rig.scene.table.height_m;
  const Eigen::Vector3d bowl = rig.world->T_world_object("mixing_bowl").translation();
  const double bowl_radius_m = rig.world->object("mixing_bowl")->spec.shape.radius_m;
  const double bowl_height_m = rig.world->object("mixing_bowl")->spec.shape.length_m;
  // The row-0 cell nearest the bowl; what stands there goes to the free cell_0_7.
  std::string front;
  double nearest = 1e9;
  for (const sim::Cell& cell : rig.scene.cells) {
    const double d =
        (sim::T_world_cell(rig.scene, cell.name).translation() - bowl).head<2>().norm();
    if (cell.row == 0 && d < nearest) nearest = d, front = cell.name;
  }
  ASSERT_NE(front, "cell_0_7");
  ASSERT_EQ(rig.cell_of("bottle_olive_oil"), "cell_0_0");
  ASSERT_TRUE(rig.executor->perceive().count(pddl::Atom{"on", {"cell_0_7", "air"}}));
  for (const pddl::Atom& atom : rig.executor->perceive())
    if (atom.predicate == "on" && atom.args[0] == front && atom.args[1] != "air") {
      Eigen::Isometry3d T = rig.world->T_world_object(atom.args[1]);
      T.translation().head<2>() = sim::T_world_cell(rig.scene, "cell_0_7").translation().head<2>();
      rig.world->set_T_world_object(atom.args[1], T);
    }
  // Tipped towards the bowl about its rim's lowest point, onto the bowl's rim.
  const sim::WorldObject& bottle = *rig.world->object("bottle_olive_oil");
  const double radius_m = bottle.spec.shape.radius_m,
               half_length_m = 0.5 * bottle.spec.shape.length_m;
  const double lean_rad = 18.0 * kPi / 180.0;
  const Eigen::Vector3d to_bowl =
      Eigen::Vector3d(bowl.x(), bowl.y(), 0) -
      Eigen::Vector3d(sim::T_world_cell(rig.scene, front).translation().x(),
                      sim::T_world_cell(rig.scene, front).translation().y(), 0);
  const Eigen::Vector3d d = to_bowl.normalized();
  Eigen::Vector3d pivot = Eigen::Vector3d(bowl.x(), bowl.y(), table_z) -
                          (bowl_radius_m + bowl_height_m * std::tan(lean_rad) + 0.001) * d;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(lean_rad, Eigen::Vector3d::UnitZ().cross(d)).toRotationMatrix();
  Eigen::Isometry3d T_bottle = Eigen::Isometry3d::Identity();
  T_bottle.linear() = R;
  T_bottle.translation() = pivot + R * (-radius_m * d + Eigen::Vector3d(0, 0, half_length_m));
  rig.world->set_T_world_object("bottle_olive_oil", T_bottle);
  (void)rig.world->settle(1.0);
  const double tilt_deg =
      std::acos(rig.world->T_world_object("bottle_olive_oil").linear()(2, 2)) * 180.0 / kPi;
  ASSERT_GT(tilt_deg, 12.0);  // still leaning on the bowl
  ASSERT_EQ(rig.cell_of("bottle_olive_oil"), front);
  const Eigen::Vector3d bowl_before = rig.world->T_world_object("mixing_bowl").translation();
  const SkillResult picked =
      rig.executor->execute(step("pick-from-cell", {"bottle_olive_oil", front}));
  ASSERT_TRUE(picked) << picked.reason;
  EXPECT_TRUE(rig.executor->perceive().count(pddl::Atom{"in", {"hand", "bottle_olive_oil"}}));
  EXPECT_LT((rig.world->T_world_object("mixing_bowl").translation() - bowl_before).norm(), 0.02);
}

// Bloody Mary seeds 15 and 27: the celery, dropped by a failed insert, stood
// on an end leaning on the glass. The pick took it for lying (its thin axis
// horizontal) and closed 7.5 cm beside it, near "one end" along that axis. A
// long item standing on an end is now grasped at its top like a bottle, and
// an insert lowers it into the glass hanging from the hand. Here it leans
// 30 deg on the glass's rim from the next cell.
TEST(BulletSkillExecutor, PicksACeleryStandingOnAnEndAndInsertsItHanging) {
  ActionContextLibrary library;
  Rig rig(library);
  const double kPi = 3.14159265358979;
  ASSERT_EQ(rig.cell_of("drinking_glass"), "cell_1_4");
  ASSERT_TRUE(rig.executor->perceive().count(pddl::Atom{"on", {"cell_1_5", "air"}}));
  const Eigen::Vector3d to_cell = sim::T_world_cell(rig.scene, "cell_1_5").translation();
  Eigen::Vector3d d = sim::T_world_cell(rig.scene, "cell_1_4").translation() - to_cell;
  d.z() = 0;
  d.normalize();  // from the celery's cell towards the glass's
  // The glass 4.5 cm from its cell's centre towards cell_1_5.
  Eigen::Isometry3d T_glass = rig.world->T_world_object("drinking_glass");
  T_glass.translation().head<2>() =
      (sim::T_world_cell(rig.scene, "cell_1_4").translation() - 0.045 * d).head<2>();
  rig.world->set_T_world_object("drinking_glass", T_glass);
  const sim::WorldObject& glass = *rig.world->object("drinking_glass");
  const Eigen::Vector3d rim = T_glass.translation() - glass.spec.shape.radius_m * d +
                              Eigen::Vector3d(0, 0, 0.5 * glass.spec.shape.length_m);
  // Long axis 30 deg from the vertical towards the glass, the thin axis
  // facing it, its face 1 mm above the rim; the bottom edge 1 mm above the table.
  const Eigen::Vector3d size = rig.world->object("celery")->spec.shape.box_size_m;
  const double half_x = 0.5 * size.x(), half_z = 0.5 * size.z();
  const double lean_rad = 30.0 * kPi / 180.0, c = std::cos(lean_rad), s = std::sin(lean_rad);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d x = c * up + s * d, z = -s * up + c * d;
  Eigen::Vector3d bottom_end = rim - rim.dot(d) * d;  // the bottom face's centre, built up below
  bottom_end.z() = rig.scene.table.height_m + 0.001 + half_z * s;
  const double along =
      (rim.z() - bottom_end.z() + half_z * s) / c;  // where the face meets the rim's height
  bottom_end += (rim.dot(d) - 0.001 - half_z * c - along * s) * d;
  Eigen::Isometry3d T_celery = Eigen::Isometry3d::Identity();
  T_celery.linear() << x, z.cross(x), z;
  T_celery.translation() = bottom_end + half_x * x;
  rig.world->set_T_world_object("celery", T_celery);
  (void)rig.world->settle(1.0);
  ASSERT_GT(rig.world->T_world_object("celery").linear().col(0).z(),
            std::cos(kPi / 4));  // still standing
  ASSERT_EQ(rig.cell_of("drinking_glass"), "cell_1_4");
  const std::string cell = rig.cell_of("celery");
  ASSERT_EQ(cell, "cell_1_5");
  const SkillResult picked = rig.executor->execute(step("pick-from-cell", {"celery", cell}));
  ASSERT_TRUE(picked) << picked.reason;
  const SkillResult inserted = rig.executor->execute(step("insert", {"celery", "drinking_glass"}));
  ASSERT_TRUE(inserted) << inserted.reason;
  EXPECT_TRUE(rig.executor->perceive().count(pddl::Atom{"in", {"drinking_glass", "celery"}}));
}

// A long item lying on a side (its thin z axis horizontal) is taken for
// tipped, and the target frame's x is that z axis: the grasp near "one end"
// went 7.5 cm along it, beside the celery. It goes along the long axis.
TEST(BulletSkillExecutor, PicksACeleryLyingOnItsNarrowSide) {
  ActionContextLibrary library;
  Rig rig(library);
  const std::string cell = rig.cell_of("celery");
  ASSERT_FALSE(cell.empty());
  Eigen::Isometry3d T = rig.world->T_world_object("celery");
  T.linear() =
      T.linear() *
      Eigen::AngleAxisd(0.5 * 3.14159265358979, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d size = rig.world->object("celery")->spec.shape.box_size_m;
  T.translation().z() = rig.scene.table.height_m + 0.5 * size.y() + 0.001;
  rig.world->set_T_world_object("celery", T);
  (void)rig.world->settle(1.0);
  ASSERT_LT(std::abs(rig.world->T_world_object("celery").linear().col(2).z()), 0.2);  // on its side
  ASSERT_EQ(rig.cell_of("celery"), cell);
  const SkillResult picked = rig.executor->execute(step("pick-from-cell", {"celery", cell}));
  ASSERT_TRUE(picked) << picked.reason;
  EXPECT_TRUE(rig.executor->perceive().count(pddl::Atom{"in", {"hand", "celery"}}));
}

// Greek salad seed 19, step 2: after the tomato is placed on the board, the
// hand is above the board with A7 0.2 rad from its upper limit, and the
// cucumber lies beside the mixing bowl.
// Both grasps the fingers allow turned A7 into its limit on the straight
// transport (A1 turns 0.4 rad on the way), every other candidate touched the
// bowl, and the unchecked fallback pushed the bowl 8 cm. Turning the hand with
// the arm about the base, A7 unwinds the other way round and the bowl stays.
TEST(BulletSkillExecutor, PicksWithTheWristTurningTheOtherWayRoundFromNearItsLimit) {
  ActionContextLibrary library;
  Rig rig(library, {}, 19, "greek_salad");
  ASSERT_EQ(rig.cell_of("cucumber"), "cell_1_3");
  ASSERT_EQ(rig.cell_of("tomato"), "cell_0_6");
  const pddl::PlanStep pick_tomato = step("pick-from-cell", {"tomato", "cell_0_6"});
  const pddl::PlanStep place_tomato = step("place-on-board", {"tomato", "cutting_board"});
  ASSERT_TRUE(rig.executor->execute_in_context(pick_tomato, {std::nullopt, place_tomato}));
  ASSERT_TRUE(rig.executor->execute_in_context(place_tomato, {pick_tomato, std::nullopt}));
  const double a7_margin_rad = rig.robot->arm().position_max()[6] - rig.robot->arm_positions()[6];
  ASSERT_GT(a7_margin_rad, 0.1);
  ASSERT_LT(a7_margin_rad, 0.3);
  const Eigen::Vector3d bowl_before = rig.world->T_world_object("mixing_bowl").translation();
  const SkillResult picked =
      rig.executor->execute(step("pick-from-cell", {"cucumber", "cell_1_3"}));
  ASSERT_TRUE(picked) << picked.reason;
  EXPECT_TRUE(rig.executor->perceive().count(pddl::Atom{"in", {"hand", "cucumber"}}));
  EXPECT_LT((rig.world->T_world_object("mixing_bowl").translation() - bowl_before).norm(), 0.02);
}

// Greek salad seed 29, steps 1-4: the hand comes to the knife with A7 near
// its limit. Picked with the grasp nearer the hand's orientation, the knife
// left A7 0.02 rad from its limit: setting it down after the slice was
// blocked, and the dice fell back to an unchecked path that knocked the
// mixing bowl over. A knife about to cut is grasped the other way when the
// nearer grasp leaves A7 that close to a limit.
TEST(BulletSkillExecutor, PicksTheKnifeForACutWithTheWristFreeToTurn) {
  ActionContextLibrary library;
  Rig rig(library, {}, 29, "greek_salad");
  const std::vector<pddl::PlanStep> steps = {
      step("pick-from-object", {"obstacle_box_1", "cutting_board"}),
      step("place-small", {"obstacle_box_1", "cell_0_2"}),
      step("pick-from-cell", {"tomato", "cell_0_3"}),
      step("place-on-board", {"tomato", "cutting_board"}),
      step("pick-from-cell", {"cucumber", "cell_1_0"}),
      step("place-on-board", {"cucumber", "cutting_board"}),
      step("pick-from-cell", {"knife", "cell_1_3"}),
      step("slice", {"knife", "cucumber", "cutting_board"}),
      step("place-long", {"knife", "cell_1_3"}),
      step("pick-from-cell", {"knife", "cell_1_3"}),
      step("dice", {"knife", "tomato", "cutting_board"}),
      step("place-long", {"knife", "cell_1_3"}),
  };
  const Eigen::Isometry3d T_bowl_before = rig.world->T_world_object("mixing_bowl");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    SkillContext context;
    if (i > 0) context.previous = steps[i - 1];
    if (i + 1 < steps.size()) context.next = steps[i + 1];
    const SkillResult r = rig.executor->execute_in_context(steps[i], context);
    ASSERT_TRUE(r) << steps[i].text() << ": " << r.reason;
  }
  const Eigen::Isometry3d T_bowl = rig.world->T_world_object("mixing_bowl");
  EXPECT_LT((T_bowl.translation() - T_bowl_before.translation()).norm(), 0.02);
  EXPECT_GT(T_bowl.linear()(2, 2), 0.98);  // upright
}

TEST(BulletSkillExecutor, AnUnreachableMotionFailsWithTheReason) {
  ActionContextLibrary library;
  Rig rig(library);
  // The vodka bottle moved to the floor far out of reach: the pick cannot get there.
  rig.world->set_T_world_object("bottle_vodka",
                                Eigen::Isometry3d(Eigen::Translation3d(3.0, 0.0, 0.14)));
  rig.world->step(50);
  const SkillResult r =
      rig.executor->execute(step("pick-from-object", {"bottle_vodka", "bottle_vodka"}));
  EXPECT_FALSE(r);
  EXPECT_FALSE(r.reason.empty());
}

}  // namespace
}  // namespace foon
