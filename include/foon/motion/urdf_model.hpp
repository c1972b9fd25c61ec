// Reading URDF robot descriptions with urdfdom, and converting urdfdom's
// poses and vectors to Eigen.
//
// Errors: a file that cannot be read throws foon::IoError; text that urdfdom
// rejects throws foon::ParseError whose what() starts with the file name and
// carries urdfdom's own explanation (line numbers are not known: 0).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <urdf_model/model.h>
#include <Eigen/Geometry>

namespace foon {

/// Parses the URDF file at `path`. Never returns null.
std::shared_ptr<urdf::ModelInterface> load_urdf_file(const std::filesystem::path& path);

/// Parses URDF text; `source_name` names it in errors (e.g. "<robot string>").
std::shared_ptr<urdf::ModelInterface> parse_urdf_string(const std::string& xml,
                                                        const std::string& source_name);

/// urdfdom pose (position in metres, unit quaternion) as an isometry.
Eigen::Isometry3d to_isometry(const urdf::Pose& pose);

inline Eigen::Vector3d to_vector(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

}  // namespace foon
