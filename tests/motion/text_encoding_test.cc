#include "motion/text_encoding.h"

#include <gtest/gtest.h>

namespace odori {
namespace {

TEST(TextEncodingTest, AcceptsUtf8AndRejectsWhatBreaksIt) {
  EXPECT_TRUE(IsValidUtf8(""));
  EXPECT_TRUE(IsValidUtf8("plain ASCII"));
  EXPECT_TRUE(IsValidUtf8("踊り caf\xc3\xa9 \xf0\x9f\x92\x83"));  // CJK, é, U+1F483
  EXPECT_FALSE(IsValidUtf8("caf\xe9"));                        // Latin-1 é
  EXPECT_FALSE(IsValidUtf8("\xc0\xaf"));                       // overlong '/'
  EXPECT_FALSE(IsValidUtf8("\xe0\x80\xaf"));                   // overlong, 3 bytes
  EXPECT_FALSE(IsValidUtf8("\xed\xa0\x80"));                   // a UTF-16 surrogate
  EXPECT_FALSE(IsValidUtf8("\xf4\x90\x80\x80"));               // above U+10FFFF
  EXPECT_FALSE(IsValidUtf8("\xe8\xb8"));                       // truncated
  EXPECT_EQ(FirstInvalidUtf8("ab\xff" "cd"), 2u);
  EXPECT_EQ(FirstInvalidUtf8("abc"), std::string_view::npos);
}

TEST(TextEncodingTest, EscapesControlsAndBrokenBytesOnly) {
  EXPECT_EQ(EscapeForTerminal("line\n\ttab"), "line\n\ttab");
  EXPECT_EQ(EscapeForTerminal("\x1b[31mred"), "\\x1B[31mred");
  EXPECT_EQ(EscapeForTerminal("bell\x07 del\x7f"), "bell\\x07 del\\x7F");
  EXPECT_EQ(EscapeForTerminal("caf\xe9!"), "caf\\xE9!");
  EXPECT_EQ(EscapeForTerminal("\xc2\x9b" "2J"), "\\xC2\\x9B2J");  // C1 CSI
  EXPECT_EQ(EscapeForTerminal("踊り"), "踊り");
  EXPECT_EQ(EscapeForTerminal(std::string_view("a\0b", 3)), "a\\x00b");
}

}  // namespace
}  // namespace odori
