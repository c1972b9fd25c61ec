// SizeClass names.
#include "foon/planning/size_class.hpp"

namespace foon {

const char* to_string(SizeClass size) {
  switch (size) {
    case SizeClass::Small:
      return "small";
    case SizeClass::Long:
      return "long";
    case SizeClass::Wide:
      return "wide";
  }
  return "small";
}

std::optional<SizeClass> size_class_from_string(const std::string& text) {
  if (text == "small") return SizeClass::Small;
  if (text == "long") return SizeClass::Long;
  if (text == "wide") return SizeClass::Wide;
  return std::nullopt;
}

}  // namespace foon
