// Bad robot descriptions given to UrdfMultiBody: each throws the error its
// header documents with a message that starts with the file, and leaves
// nothing in the Bullet world. Part of the bad-input catalogue
// (test/apps/bad_input_catalogue_test.cpp); meshes, massless joints and a
// missing file are in urdf_multibody_test.cpp.
#include "foon/sim/urdf_multibody.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "foon/error.hpp"
#include "sim/robot_test_world.hpp"
#include "support/scratch_directory_test.hpp"

namespace foon::sim {
namespace {

namespace fs = std::filesystem;

class UrdfMultiBodyBadInputTest : public test::ScratchDirectoryTest {
 protected:
  UrdfMultiBodyBadInputTest() : ScratchDirectoryTest("foon_multibody_bad_input") {}

  /// The world holds nothing after a failed construction.
  void expect_world_empty(const std::string& what) {
    EXPECT_EQ(world_.dynamics().getNumMultibodies(), 0) << what;
    EXPECT_EQ(world_.dynamics().getNumCollisionObjects(), 0) << what;
    EXPECT_EQ(world_.dynamics().getNumMultiBodyConstraints(), 0) << what;
  }

  test::RobotTestWorld world_;
};

TEST_F(UrdfMultiBodyBadInputTest, TextUrdfdomRejectsIsAParseErrorNamingTheFileAndTheReason) {
  const fs::path data = fs::path(FOON_TEST_DATA_DIR) / "motion";
  const struct {
    fs::path path;
    std::string reason;  ///< part of urdfdom's explanation
  } cases[] = {
      {data / "malformed.urdf", "missing_link"},  // a joint names a link that does not exist
      {data / "not_xml.urdf", ""},                // truncated XML
      {write("empty.urdf", ""), ""},
      {write("page.urdf", "<html><body/></html>\n"), "robot"},
  };
  for (const auto& c : cases) {
    try {
      UrdfMultiBody robot(c.path, world_.dynamics(), Eigen::Isometry3d::Identity());
      ADD_FAILURE() << c.path << " loaded";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), c.path.string());
      EXPECT_EQ(
          std::string(e.what()).rfind(c.path.string() + ": not a valid URDF robot description", 0),
          0u)
          << e.what();
      EXPECT_NE(e.message().find(c.reason), std::string::npos) << e.what();
    }
    expect_world_empty(c.path.string());
  }
}

TEST_F(UrdfMultiBodyBadInputTest, UnreadableFileIsAnIoErrorNamingTheFile) {
  // Tests run as root, so permissions do not stop reading: a directory is the
  // file that cannot be read.
  const fs::path folder = dir_ / "robot.urdf";
  fs::create_directories(folder);
  try {
    UrdfMultiBody robot(folder, world_.dynamics(), Eigen::Isometry3d::Identity());
    FAIL() << "a directory loaded";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(folder.string() + ": ", 0), 0u) << e.what();
  }
  expect_world_empty("directory");
}

TEST_F(UrdfMultiBodyBadInputTest, RobotWithoutLinksIsAnError) {
  const fs::path path = write("no_links.urdf", "<robot name=\"nothing\"/>\n");
  try {
    UrdfMultiBody robot(path, world_.dynamics(), Eigen::Isometry3d::Identity());
    FAIL() << "a robot without links loaded";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": ", 0), 0u) << e.what();
  }
  expect_world_empty("no links");
}

}  // namespace
}  // namespace foon::sim
