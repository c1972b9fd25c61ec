// plan_skill() over the Bullet world queries: a transport that no straight
// tcp path clears, however high, is planned round in joint space (the
// "joint-space" strategy) instead of being played unchecked; a straight run
// of free-space segments is played along its checked samples when asked.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "foon/motion/forward_kinematics.hpp"
#include "foon/motion/joint_space_planner.hpp"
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

/// The Bullet robot's queries with one more obstacle: a vertical column of
/// infinite height (radius `radius_m` about `centre_xy`) that the tcp may not enter.
class ColumnQuery : public sim::BulletRobotQuery {
 public:
  ColumnQuery(const sim::BulletRobot& robot, Eigen::Vector2d centre_xy, double radius_m)
      : sim::BulletRobotQuery(robot), centre_(centre_xy), radius_m_(radius_m) {}
  std::vector<std::string> collisions_at(const Eigen::VectorXd& q_arm,
                                         const skills::ArmCollisionQuery& query) const override {
    std::vector<std::string> out = sim::BulletRobotQuery::collisions_at(q_arm, query);
    if (in_column(q_arm)) out.push_back("link_7 touches 'column'");
    return out;
  }
  bool in_column(const Eigen::VectorXd& q_arm) const {
    const Eigen::Vector3d p = (T_world_base() * tip_pose(arm(), q_arm)).translation();
    return (p.head<2>() - centre_).norm() < radius_m_;
  }

 private:
  Eigen::Vector2d centre_;
  double radius_m_;
};

/// The Greek salad scene settled, the robot at home with the gripper open.
struct RobotAtHome {
  sim::Scene scene = sim::load_scene_file((kRoot / "data/scenes/greek_salad.yaml").string());
  sim::BulletWorld world{scene};
  std::optional<sim::BulletRobot> robot_storage;
  sim::BulletRobot& robot;
  RobotAtHome() : robot(make_robot()) {
    robot.set_arm_positions(home_configuration(robot, scene));
    robot.open_gripper();
    world.step(300);
  }

 private:
  sim::BulletRobot& make_robot() {
    (void)world.settle(2.0);
    return robot_storage.emplace(world, sim::resolve_data_path(scene, scene.robot.urdf),
                                 sim::T_world_robot_base(scene.robot));
  }
};

TEST(JointSpaceTransport, AColumnNoTransportHeightClearsIsGoneRoundInJointSpace) {
  RobotAtHome home;
  sim::BulletWorld& world = home.world;
  sim::BulletRobot& robot = home.robot;

  // The column stands half way between the tcp and the shaker.
  const Eigen::Vector3d from = robot.T_world_tcp().translation();
  const Eigen::Vector3d to = world.T_world_object("shaker_salt").translation();
  const Eigen::Vector2d centre = 0.5 * (from.head<2>() + to.head<2>());
  const sim::BulletWorldQuery world_query(world);
  const ColumnQuery robot_query(robot, centre, 0.06);
  std::string why;
  const std::optional<skills::SkillPlan> plan =
      skills::plan_skill(pddl::PlanStep{"pick-from-cell", {"shaker_salt", "cell_0_6"}}, {},
                         world_query, robot_query, robot.T_world_tcp(), why);
  ASSERT_TRUE(plan) << why;
  EXPECT_EQ(plan->strategy, "joint-space");
  EXPECT_FALSE(plan->unchecked);
  std::size_t planned = 0;
  for (const skills::SkillKeypoint& k : plan->keypoints) {
    if (k.joint_path_rad.empty()) continue;
    ++planned;
    EXPECT_TRUE(skills::is_free_space_segment(k.label)) << k.label;
    // Every motion of the path keeps the tcp out of the column ...
    const auto free = [&](const Eigen::VectorXd& q) { return !robot_query.in_column(q); };
    for (std::size_t i = 0; i + 1 < k.joint_path_rad.size(); ++i)
      EXPECT_TRUE(joint_motion_valid(k.joint_path_rad[i], k.joint_path_rad[i + 1], free, 0.01));
    // ... and ends at the keypoint's pose.
    const Eigen::Isometry3d T_end =
        robot.T_world_base() * tip_pose(robot.arm(), k.joint_path_rad.back());
    EXPECT_LT((T_end.translation() - k.T_world_tcp.translation()).norm(), 1e-3) << k.label;
  }
  EXPECT_EQ(planned, 1u);
}

// With straight_runs_in_joint_space, a pick whose path goes straight plays
// each run of free-space segments along the IK samples its check found free:
// the run's last keypoint carries them (nothing planned round), the poses
// before are passed by, and the arm rests only at the run's ends and sharp turns.
TEST(JointSpaceTransport, AStraightRunIsPlayedAlongItsCheckedSamplesInOneMotion) {
  RobotAtHome home;
  sim::BulletWorld& world = home.world;
  sim::BulletRobot& robot = home.robot;
  const sim::BulletWorldQuery world_query(world);
  const sim::BulletRobotQuery robot_query(robot);
  skills::SkillPlanOptions options;
  options.tuning.straight_runs_in_joint_space = 1.0;
  std::string why;
  const std::optional<skills::SkillPlan> plan =
      skills::plan_skill(pddl::PlanStep{"pick-from-cell", {"shaker_salt", "cell_0_6"}}, {},
                         world_query, robot_query, robot.T_world_tcp(), why, options);
  ASSERT_TRUE(plan) << why;
  EXPECT_FALSE(plan->unchecked);
  std::size_t runs = 0, long_runs = 0;
  for (std::size_t i = 0; i < plan->keypoints.size(); ++i) {
    const skills::SkillKeypoint& k = plan->keypoints[i];
    if (k.passed_by) {
      EXPECT_TRUE(skills::is_free_space_segment(k.label)) << k.label;
      ASSERT_LT(i + 1, plan->keypoints.size());
    }
    if (k.joint_path_rad.empty()) {
      EXPECT_FALSE(skills::is_free_space_segment(k.label) && !k.passed_by) << k.label;
      continue;
    }
    ++runs;
    EXPECT_FALSE(k.planned_round);
    ASSERT_EQ(k.joint_path_rest.size(), k.joint_path_rad.size());
    EXPECT_TRUE(k.joint_path_rest.front());
    EXPECT_TRUE(k.joint_path_rest.back());
    // Samples every centimetre or so; along a long run most are passed without a rest.
    const auto rests = std::count(k.joint_path_rest.begin(), k.joint_path_rest.end(), true);
    if (k.joint_path_rad.size() >= 10) {
      ++long_runs;
      EXPECT_LT(2 * rests, static_cast<long>(k.joint_path_rad.size())) << k.label;
    }
    const Eigen::Isometry3d T_end =
        robot.T_world_base() * tip_pose(robot.arm(), k.joint_path_rad.back());
    EXPECT_LT((T_end.translation() - k.T_world_tcp.translation()).norm(), 1e-3) << k.label;
  }
  EXPECT_GE(runs, 1u);
  EXPECT_GE(long_runs, 1u);
  // Without the option the same pick is played as DMPs, one per segment.
  const std::optional<skills::SkillPlan> dmps =
      skills::plan_skill(pddl::PlanStep{"pick-from-cell", {"shaker_salt", "cell_0_6"}}, {},
                         world_query, robot_query, robot.T_world_tcp(), why);
  ASSERT_TRUE(dmps) << why;
  for (const skills::SkillKeypoint& k : dmps->keypoints) {
    EXPECT_TRUE(k.joint_path_rad.empty()) << k.label;
    EXPECT_FALSE(k.passed_by) << k.label;
  }
}

}  // namespace
}  // namespace foon
