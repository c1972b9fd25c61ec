// plan_skill() over the Bullet world queries keeps the rejected candidates
// when it finds no plan at all: the caller (the Bullet executor) reports
// NoCandidate with every candidate that was tried, under which strategy, and why.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "foon/scene/scene_loader.hpp"
#include "foon/sim/bullet_robot.hpp"
#include "foon/sim/bullet_trial.hpp"
#include "foon/sim/bullet_world.hpp"
#include "foon/sim/bullet_world_query.hpp"
#include "foon/skills/skill_plan.hpp"

namespace foon {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = FOON_SOURCE_DIR;

/// The Bullet robot with a gripper too narrow to close on anything.
class NarrowGripperQuery : public sim::BulletRobotQuery {
 public:
  explicit NarrowGripperQuery(const sim::BulletRobot& robot) : sim::BulletRobotQuery(robot) {
    description_ = robot.description();
    description_.gripper_graspable_width_m = 0.001;
  }
  const RobotDescription& description() const override { return description_; }

 private:
  RobotDescription description_;
};

TEST(BulletSkillPlan, AnObjectTooWideForEveryCandidateLeavesTheRejectedCandidatesToTheCaller) {
  // Greek salad: the pepper shaker lies on its side (the rotate skill rights it).
  const sim::Scene scene =
      sim::randomized(sim::load_scene_file((kRoot / "data/scenes/greek_salad.yaml").string()), 7);
  sim::BulletWorld world(scene);
  (void)world.settle(2.0);
  sim::BulletRobot robot(world, sim::resolve_data_path(scene, scene.robot.urdf),
                         sim::T_world_robot_base(scene.robot));
  robot.set_arm_positions(home_configuration(robot, scene));
  robot.open_gripper();
  world.step(300);

  const sim::BulletWorldQuery world_query(world);
  const NarrowGripperQuery robot_query(robot);
  std::string why;
  std::vector<RejectedCandidate> rejected;
  const std::optional<skills::SkillPlan> plan =
      skills::plan_skill(pddl::PlanStep{"rotate", {"shaker_black_pepper"}}, {}, world_query,
                         robot_query, robot.T_world_tcp(), why, {}, &rejected);
  ASSERT_FALSE(plan);
  EXPECT_NE(why.find("too wide"), std::string::npos) << why;
  ASSERT_FALSE(rejected.empty());
  for (const RejectedCandidate& r : rejected) {
    EXPECT_FALSE(r.strategy.empty());
    EXPECT_NE(r.reason.find("too wide"), std::string::npos) << r.reason;
  }
}

}  // namespace
}  // namespace foon
