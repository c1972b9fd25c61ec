// The table of skill tuning parameters (foon/skills/tuning.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "foon/skills/tuning.hpp"

namespace foon::skills {
namespace {

TEST(SkillTuning, EveryFieldHasOneRowWhoseDefaultIsTheFieldsAndLiesInItsBounds) {
  const SkillTuning defaults;
  std::set<std::string> names;
  std::vector<double SkillTuning::*> fields;
  for (const TuningParameter& p : skill_tuning_parameters()) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_EQ(std::count(fields.begin(), fields.end(), p.field), 0)
        << p.name;  // member pointers have no order
    fields.push_back(p.field);
    EXPECT_EQ(p.default_value, defaults.*(p.field)) << p.name;
    EXPECT_LE(p.min, p.default_value) << p.name;
    EXPECT_GE(p.max, p.default_value) << p.name;
    EXPECT_FALSE(p.unit.empty()) << p.name;
    EXPECT_FALSE(p.help.empty()) << p.name;
  }
  // One row per double field of the struct.
  EXPECT_EQ(fields.size(), sizeof(SkillTuning) / sizeof(double));
}

}  // namespace
}  // namespace foon::skills
