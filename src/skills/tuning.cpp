// The table of skill tuning parameters (foon/skills/tuning.hpp).
#include "foon/skills/tuning.hpp"

namespace foon::skills {

const std::vector<TuningParameter>& skill_tuning_parameters() {
  static const SkillTuning defaults;
  static const std::vector<TuningParameter> table = {
      {"transport_clearance_m", "m", defaults.transport_clearance_m, 0.0, 0.5,
       "transport height above what lies near the path", &SkillTuning::transport_clearance_m},
      {"upright_min_cos", "1", defaults.upright_min_cos, 0.0, 1.0,
       "an object whose z axis makes a cosine below this with world z is tipped", &SkillTuning::upright_min_cos},
  };
  return table;
}

}  // namespace foon::skills
