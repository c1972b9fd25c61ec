// foon::sim::BulletWorldQuery and BulletRobotQuery: the skills' world and
// robot queries (foon/skills/world_query.hpp) answered by a BulletWorld and
// a BulletRobot. Shapes' extents come from the collision shapes (margin
// included); the path-validity check is BulletRobot::collisions_at, which
// leaves the simulation exactly as it was.
//
// Both keep references: the world and the robot must outlive them. The
// object list is read once, at construction (the planner does not add or
// remove objects). Frames: the Bullet world's. Units: metres, radians.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "foon/sim/bullet_robot.hpp"
#include "foon/sim/bullet_world.hpp"
#include "foon/skills/world_query.hpp"

namespace foon::sim {

class BulletWorldQuery : public skills::WorldQuery {
 public:
  explicit BulletWorldQuery(const BulletWorld& world);
  const Scene& scene() const override;
  const std::vector<skills::ObjectView>& objects() const override { return objects_; }
  const skills::ObjectView* object(const std::string& name) const override;
  Eigen::Isometry3d T_world_object(const std::string& name) const override;
  const std::optional<std::string>& held_object() const override;
  double top_z(const std::string& name) const override;
  double bottom_z(const std::string& name) const override;
  Eigen::AlignedBox3d world_aabb(const std::string& name) const override;

 private:
  const BulletWorld& world_;
  std::vector<skills::ObjectView> objects_;
  std::map<std::string, std::size_t> index_;
};

class BulletRobotQuery : public skills::RobotQuery {
 public:
  explicit BulletRobotQuery(const BulletRobot& robot) : robot_(robot) {}
  const KinematicModel& arm() const override { return robot_.arm(); }
  const RobotDescription& description() const override { return robot_.description(); }
  Eigen::VectorXd arm_positions() const override { return robot_.arm_positions(); }
  Eigen::Isometry3d T_world_base() const override { return robot_.T_world_base(); }
  Eigen::Isometry3d T_world_tcp() const override { return robot_.T_world_tcp(); }
  double gripper_opening_m() const override { return robot_.gripper_opening_m(); }
  double max_gripper_opening_m() const override { return robot_.max_gripper_opening_m(); }
  std::vector<std::string> collisions_at(const Eigen::VectorXd& q_arm,
                                         const skills::ArmCollisionQuery& query) const override {
    return robot_.collisions_at(q_arm, query);
  }

 private:
  const BulletRobot& robot_;
};

}  // namespace foon::sim
