// randomized() on the two bundled scenes, compared with layouts recorded in
// test/data/sim/randomized_layouts.txt: a change to the randomization that
// changes what an existing scene file draws for a seed (and with it every
// published trial of that seed) shows here. The file was written by the code
// before the layout variations existed; a scene without their keys must still
// draw the same. To record it anew after a deliberate change:
//   FOON_WRITE_GOLDEN=1 ./build/bin/foon_scene_tests --gtest_filter='RandomizationGolden.*'
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "foon/scene/scene.hpp"
#include "foon/scene/scene_loader.hpp"
#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;
using namespace foon::sim;

const fs::path kGolden = fs::path(FOON_TEST_DATA_DIR) / "sim" / "randomized_layouts.txt";
constexpr std::uint64_t kSeeds = 25;

/// A number with every bit of it (so that a last-digit change shows).
std::string exact(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

/// What the randomization may change, on one line: robot pose, grid rows,
/// every object's support, yaw and posture, the obstacles list.
std::string layout_line(const Scene& s) {
  std::ostringstream out;
  out << "base " << exact(s.robot.x_m) << " " << exact(s.robot.y_m) << " " << exact(s.robot.yaw_rad)
      << " | rows";
  for (const GridSpec::Row& row : s.table.grid.rows) {
    out << " ";
    for (SizeCategory c : row.cells) out << to_string(c)[0];
  }
  out << " |";
  for (const SceneObject& o : s.objects)
    out << " " << o.name << "@" << (o.cell.empty() ? "on:" + o.on_object : o.cell) << "/"
        << exact(o.yaw_rad) << (o.posture == Posture::Tipped ? "/tipped" : "");
  out << " | obstacles";
  for (const std::string& name : s.randomization.obstacles) out << " " << name;
  return out.str();
}

std::vector<std::string> current_lines() {
  std::vector<std::string> lines;
  for (const char* name : {"bloody_mary", "greek_salad"}) {
    const Scene base = load_scene_file(
        (fs::path(FOON_SOURCE_DIR) / "data" / "scenes" / (std::string(name) + ".yaml")).string());
    for (std::uint64_t seed = 0; seed < kSeeds; ++seed)
      lines.push_back(std::string(name) + " " + std::to_string(seed) + " " +
                      layout_line(randomized(base, seed)));
  }
  return lines;
}

TEST(RandomizationGolden, BundledScenesDrawWhatTheyDrewBefore) {
  const std::vector<std::string> now = current_lines();
  if (std::getenv("FOON_WRITE_GOLDEN") != nullptr) {
    std::ofstream out(kGolden);
    for (const std::string& line : now) out << line << "\n";
    ASSERT_TRUE(out.good()) << kGolden;
    return;
  }
  const std::vector<std::string> golden = foon::test::lines(foon::test::slurp(kGolden));
  ASSERT_EQ(golden.size(), now.size()) << kGolden;
  for (std::size_t i = 0; i < now.size(); ++i) EXPECT_EQ(now[i], golden[i]);
}

}  // namespace
