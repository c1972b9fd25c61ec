#include "foon/motion/urdf_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <mutex>
#include <sstream>
#include <system_error>

#include "foon/error.hpp"

namespace foon {

namespace {

// urdfdom reports why it rejects a document through console_bridge; collect
// those messages while parsing so that the exception can carry them.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    if (!messages.empty()) messages += "; ";
    messages += text;
  }
  std::string messages;
};

std::mutex& parse_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

std::shared_ptr<urdf::ModelInterface> parse_urdf_string(const std::string& xml,
                                                        const std::string& source_name) {
  CollectingHandler handler;
  urdf::ModelInterfaceSharedPtr model;
  {
    std::lock_guard<std::mutex> lock(parse_mutex());
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (...) {
      console_bridge::restorePreviousOutputHandler();
      throw;
    }
    console_bridge::restorePreviousOutputHandler();
  }
  if (!model) {
    throw ParseError(source_name, 0, 0,
                     "not a valid URDF robot description" +
                         (handler.messages.empty() ? std::string() : ": " + handler.messages));
  }
  return model;
}

std::shared_ptr<urdf::ModelInterface> load_urdf_file(const std::filesystem::path& path) {
  // A directory opens as a stream but reads as nothing: say so instead of "empty document".
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError(path.string() + ": cannot read URDF file: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string() + ": cannot open URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError(path.string() + ": cannot read URDF file");
  return parse_urdf_string(text.str(), path.string());
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Quaterniond rotation(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotation.normalized().toRotationMatrix();
  T.translation() = to_vector(pose.position);
  return T;
}

}  // namespace foon
