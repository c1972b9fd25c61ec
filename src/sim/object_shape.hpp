// The collision shape and mass properties of a scene object (private to
// foon::bullet; used by BulletWorld).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "foon/scene/scene.hpp"

class btCollisionShape;

namespace foon::sim {

struct ObjectShape {
  /// Every shape made (children first); `root` is the one to give the body.
  std::vector<std::unique_ptr<btCollisionShape>> owned;
  btCollisionShape* root = nullptr;
  /// Principal moments about the centre of mass along the body axes, kg m^2.
  Eigen::Vector3d inertia_kg_m2 = Eigen::Vector3d::Zero();
  /// From the body frame (centre of mass, axes of the object frame) to the
  /// object frame.
  Eigen::Isometry3d T_body_object = Eigen::Isometry3d::Identity();
};

/// Collision margin of every object part: 1 mm, less for parts thinner than 4 mm.
double collision_margin_m(double smallest_half_extent_m);

/// Solid boxes and cylinders as they are; containers as a compound of a bottom
/// plate, walls and (narrow opening) a top plate, with the total mass spread
/// over the parts by volume.
ObjectShape build_object_shape(const SceneObject& object);

}  // namespace foon::sim
