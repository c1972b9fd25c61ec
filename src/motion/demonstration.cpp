// Gripper command names (foon/motion/demonstration.hpp).
#include "foon/motion/demonstration.hpp"

namespace foon {

const char* to_string(GripperCommand command) {
  switch (command) {
    case GripperCommand::None:
      return "none";
    case GripperCommand::Open:
      return "open";
    case GripperCommand::Close:
      return "close";
  }
  return "none";
}

std::optional<GripperCommand> gripper_command_from_string(const std::string& text) {
  if (text == "none") return GripperCommand::None;
  if (text == "open") return GripperCommand::Open;
  if (text == "close") return GripperCommand::Close;
  return std::nullopt;
}

}  // namespace foon
