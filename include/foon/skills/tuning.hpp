// foon::skills::SkillTuning: every number that tunes how the skills move
// (clearances, back-offs, heights, tilt angles, speeds, thresholds such as
// "upright" and "knocked"), declared once. Each field has one entry in
// skill_tuning_parameters(): its name (the key of a --tuning YAML file), unit,
// default, bounds and one line of help. One field per concept: code that needs
// "upright" reads upright_min_cos, never a literal.
//
// Robot-specific numbers (the gripper's opening and finger geometry, which
// joint is the elbow) are not tuning: they come from the robot description
// (foon/motion/robot_description.hpp).
//
// Units: metres, radians, seconds, as the field names say (_m, _rad, _s);
// dimensionless ratios and cosines have unit "1".
#pragma once

#include <string>
#include <vector>

namespace foon::skills {

struct SkillTuning {
  // Each field: a default here and one row in src/skills/tuning.cpp.
  double transport_clearance_m = 0.05;  ///< transport height above what lies near the path
  double upright_min_cos = 0.7;         ///< an object whose z axis makes a cosine below this with world z is tipped
};

/// One tunable number: a field of SkillTuning with its description.
struct TuningParameter {
  std::string name;  ///< snake_case, the field's name and the YAML key
  std::string unit;  ///< "m", "rad", "s", "m/s", "rad/s", "1", "count"
  double default_value = 0.0;
  double min = 0.0;  ///< inclusive bounds
  double max = 0.0;
  std::string help;  ///< one line
  double SkillTuning::*field = nullptr;
};

/// Every parameter, in a stable order (the order --print-tuning prints).
const std::vector<TuningParameter>& skill_tuning_parameters();

}  // namespace foon::skills
