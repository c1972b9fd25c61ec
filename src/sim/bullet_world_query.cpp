// The skills' world queries answered by Bullet (foon/sim/bullet_world_query.hpp).
#include "foon/sim/bullet_world_query.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "sim/shape_extent.hpp"

namespace foon::sim {

BulletWorldQuery::BulletWorldQuery(const BulletWorld& world) : world_(world) {
  for (const WorldObject& o : world.objects()) {
    index_.emplace(o.spec.name, objects_.size());
    objects_.push_back(skills::ObjectView{o.spec});
  }
}

const Scene& BulletWorldQuery::scene() const { return world_.scene(); }

const skills::ObjectView* BulletWorldQuery::object(const std::string& name) const {
  const auto it = index_.find(name);
  return it == index_.end() ? nullptr : &objects_[it->second];
}

Eigen::Isometry3d BulletWorldQuery::T_world_object(const std::string& name) const {
  return world_.T_world_object(name);
}

const std::optional<std::string>& BulletWorldQuery::held_object() const {
  return world_.held_object();
}

double BulletWorldQuery::top_z(const std::string& name) const {
  return support_point_world(*world_.object(name)->body, Eigen::Vector3d::UnitZ()).z();
}

double BulletWorldQuery::bottom_z(const std::string& name) const {
  return support_point_world(*world_.object(name)->body, -Eigen::Vector3d::UnitZ()).z();
}

Eigen::AlignedBox3d BulletWorldQuery::world_aabb(const std::string& name) const {
  return sim::world_aabb(*world_.object(name)->body);
}

}  // namespace foon::sim
