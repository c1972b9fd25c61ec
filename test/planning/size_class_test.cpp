// SizeClass: its names read back; scenes use the same type.
#include "foon/planning/size_class.hpp"

#include <gtest/gtest.h>

namespace foon {
namespace {

TEST(SizeClass, NamesReadBack) {
  for (SizeClass size : {SizeClass::Small, SizeClass::Long, SizeClass::Wide})
    EXPECT_EQ(size_class_from_string(to_string(size)), size) << to_string(size);
  EXPECT_STREQ(to_string(SizeClass::Long), "long");
  EXPECT_FALSE(size_class_from_string("Small").has_value());
  EXPECT_FALSE(size_class_from_string("").has_value());
}

}  // namespace
}  // namespace foon
