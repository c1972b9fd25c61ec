// foon::printable(): what it escapes (controls, broken UTF-8) and what it keeps.
#include "foon/printable.hpp"

#include <gtest/gtest.h>

#include <string>

namespace foon {
namespace {

TEST(Printable, KeepsPrintableAsciiAndValidUtf8) {
  EXPECT_EQ(printable(""), "");
  EXPECT_EQ(printable("cutting board [bowl] {salt,pepper} ~\\"),
            "cutting board [bowl] {salt,pepper} ~\\");
  const std::string french =
      "cr\xc3\xa8"
      "me br\xc3\xbb"
      "l\xc3\xa9"
      "e \xe2\x82\xac \xf0\x9f\x8d\x85";
  EXPECT_EQ(printable(french), french);
}

TEST(Printable, WritesOutControlCharacters) {
  EXPECT_EQ(printable("bot\rtle"), "bot\\rtle");
  EXPECT_EQ(printable("a\tb\nc"), "a\\tb\\nc");
  EXPECT_EQ(printable(std::string("nul\0end", 7)), "nul\\x00end");
  EXPECT_EQ(printable("\x1b[2J\x7f\x01\x1f"), "\\x1b[2J\\x7f\\x01\\x1f");
  // C1 controls (U+0080..U+009F): a terminal may act on them too.
  EXPECT_EQ(printable("a\xc2\x9b"
                      "2Jb\xc2\xa0"),
            "a\\xc2\\x9b2Jb\xc2\xa0");
}

TEST(Printable, WritesOutBytesThatAreNotUtf8) {
  EXPECT_EQ(printable("\x89PNG"), "\\x89PNG");
  EXPECT_EQ(printable("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(printable("\xc3"), "\\xc3");                             // cut sequence at the end
  EXPECT_EQ(printable("\xe2\x82x"), "\\xe2\\x82x");                  // cut sequence in the middle
  EXPECT_EQ(printable("\xc0\xaf"), "\\xc0\\xaf");                    // overlong '/'
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");           // a surrogate
  EXPECT_EQ(printable("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // beyond U+10FFFF
  // In text that is not UTF-8 a sequence that looks valid is no character.
  EXPECT_EQ(printable("\xff caf\xc3\xa9"), "\\xff caf\\xc3\\xa9");
}

TEST(Printable, ShortenedOnACharacterBoundary) {
  EXPECT_EQ(printable("abcdef", 6), "abcdef");
  EXPECT_EQ(printable("abcdefg", 6), "abcdef...");
  EXPECT_EQ(printable("abcde\xc3\xa9", 6), "abcde...");
  EXPECT_EQ(printable("a\rbcdefg", 3), "a\\rb...");
  EXPECT_EQ(printable("\xff\xc3\xa9"
                      "abc",
                      3),
            "\\xff\\xc3\\xa9...");
}

TEST(Printable, EscapingTwiceChangesNothing) {
  for (const std::string text : {"a\rb", "\x89\t\xc2\x85", "x\\ry", "plain"})
    EXPECT_EQ(printable(printable(text)), printable(text)) << text;
}

}  // namespace
}  // namespace foon
