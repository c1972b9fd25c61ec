// plan_skill() over the Bullet world queries: a transport that no straight
// tcp path clears, however high, is planned round in joint space (the
// "joint-space" strategy) instead of being played unchecked.
#include <gtest/gtest.h>

#include <filesystem>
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

TEST(JointSpaceTransport, AColumnNoTransportHeightClearsIsGoneRoundInJointSpace) {
  const sim::Scene scene = sim::load_scene_file((kRoot / "data/scenes/greek_salad.yaml").string());
  sim::BulletWorld world(scene);
  (void)world.settle(2.0);
  sim::BulletRobot robot(world, sim::resolve_data_path(scene, scene.robot.urdf),
                         sim::T_world_robot_base(scene.robot));
  robot.set_arm_positions(home_configuration(robot, scene));
  robot.open_gripper();
  world.step(300);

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

}  // namespace
}  // namespace foon
