#include "ethoarena/common/printable.hpp"

#include <gtest/gtest.h>

#include <string>

namespace ethoarena {
namespace {

using namespace std::string_literals;

TEST(Printable, KeepsPrintableAsciiAndUtf8) {
  EXPECT_EQ(printable("anxiety 0.3"), "anxiety 0.3");
  EXPECT_EQ(printable("Top\xc3\xa1l"), "Top\xc3\xa1l");          // á
  EXPECT_EQ(printable("\xe2\x82\xac 5"), "\xe2\x82\xac 5");      // €
  EXPECT_EQ(printable("\xf0\x9f\x90\x95"), "\xf0\x9f\x90\x95");  // dog
}

TEST(Printable, EscapesControlBytesAndInvalidUtf8) {
  EXPECT_EQ(printable("a\x1b[2Jb"), "a\\x1b[2Jb");  // terminal escape sequence
  EXPECT_EQ(printable("\0\x01\x7f"s), "\\x00\\x01\\x7f");
  EXPECT_EQ(printable("\r\n\t"), "\\x0d\\x0a\\x09");
  EXPECT_EQ(printable("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(printable("\xc3"), "\\xc3");                    // truncated sequence
  EXPECT_EQ(printable("\xc0\xaf"), "\\xc0\\xaf");           // overlong '/'
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // surrogate
  EXPECT_EQ(printable("\xc2\x9b"), "\\xc2\\x9b");           // C1 control (CSI)
}

TEST(Printable, CutsLongTextAndSaysHowLongItWas) {
  const std::string long_text(1000, 'x');
  EXPECT_EQ(printable(long_text, 10), "xxxxxxxxxx... (1000 bytes)");
  EXPECT_EQ(printable(long_text).size(), kMaxQuotedChars + std::string("... (1000 bytes)").size());
  EXPECT_EQ(printable(std::string(10, 'x'), 10), std::string(10, 'x'));
  // An escaped byte counts as one character.
  EXPECT_EQ(printable("\x01\x01\x01", 2), "\\x01\\x01... (3 bytes)");
}

}  // namespace
}  // namespace ethoarena
