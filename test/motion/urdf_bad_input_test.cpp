// Bad robot descriptions given to load_urdf_file and KinematicModel::from_file:
// each throws the documented error (IoError for a file that cannot be read,
// ParseError for text urdfdom rejects), whose message starts with the file and
// says why. Part of the bad-input catalogue (test/apps/bad_input_catalogue_test.cpp);
// a missing file, malformed.urdf and not_xml.urdf are in kinematic_model_test.cpp.
#include "foon/motion/urdf_model.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "foon/error.hpp"
#include "foon/motion/kinematic_model.hpp"
#include "support/scratch_directory_test.hpp"

namespace foon {
namespace {

namespace fs = std::filesystem;

class UrdfBadInputTest : public test::ScratchDirectoryTest {
 protected:
  UrdfBadInputTest() : ScratchDirectoryTest("foon_urdf_bad_input") {}

  /// The ParseError of loading `path`, or a test failure when it loads or throws something else.
  static ParseError parse_error_of(const fs::path& path) {
    try {
      load_urdf_file(path);
    } catch (const ParseError& e) {
      return e;
    } catch (const std::exception& e) {
      ADD_FAILURE() << path << ": expected a ParseError, got: " << e.what();
      return ParseError("", 0, 0, "");
    }
    ADD_FAILURE() << path << " loaded";
    return ParseError("", 0, 0, "");
  }
};

TEST_F(UrdfBadInputTest, EmptyFileIsAParseErrorNamingTheFile) {
  const fs::path path = write("empty.urdf", "");
  const ParseError e = parse_error_of(path);
  EXPECT_EQ(e.file(), path.string());
  EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": not a valid URDF robot description", 0),
            0u)
      << e.what();
}

TEST_F(UrdfBadInputTest, BinaryGarbageIsAParseErrorNamingTheFile) {
  std::string bytes = "\x89PNG\r\n\x1a\n";
  for (int i = 0; i < 256; ++i) bytes.push_back(static_cast<char>((i * 37 + 11) & 0xff));
  const fs::path path = write("garbage.urdf", bytes);
  const ParseError e = parse_error_of(path);
  EXPECT_EQ(e.file(), path.string());
  EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": not a valid URDF robot description", 0),
            0u)
      << e.what();
}

TEST_F(UrdfBadInputTest, XmlWithoutARobotSaysSo) {
  const fs::path path = write("page.urdf", "<?xml version=\"1.0\"?>\n<html><body/></html>\n");
  const ParseError e = parse_error_of(path);
  EXPECT_EQ(e.file(), path.string());
  // urdfdom's reason is carried along.
  EXPECT_NE(e.message().find("robot"), std::string::npos) << e.what();
}

TEST_F(UrdfBadInputTest, UnknownJointTypeCarriesUrdfdomsReason) {
  const fs::path path = write("hinge.urdf",
                              "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n"
                              "  <joint name=\"a_b\" type=\"hinge\">\n    <parent link=\"a\"/>\n"
                              "    <child link=\"b\"/>\n  </joint>\n</robot>\n");
  const ParseError e = parse_error_of(path);
  EXPECT_EQ(e.file(), path.string());
  EXPECT_NE(e.message().find("hinge"), std::string::npos) << e.what();
}

TEST_F(UrdfBadInputTest, DirectoryIsAnIoErrorNotAnEmptyDescription) {
  // A directory opens as a stream on Linux but cannot be read: that is an I/O
  // problem, not an invalid robot description.
  const fs::path folder = dir_ / "robot.urdf";
  fs::create_directories(folder);
  try {
    load_urdf_file(folder);
    FAIL() << "a directory loaded";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(folder.string() + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
}

TEST_F(UrdfBadInputTest, KinematicModelFromAnEmptyFileNamesTheFile) {
  const fs::path path = write("empty.urdf", "");
  try {
    KinematicModel::from_file(path);
    FAIL() << "an empty file loaded";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace foon
