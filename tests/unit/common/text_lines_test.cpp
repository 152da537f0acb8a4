#include "ethoarena/common/text_lines.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ethoarena {
namespace {

TEST(TextLines, CommentsBlanksAndEmptyLinesGoAndEveryLineKeepsItsNumber) {
  const std::string text = "# heading\n\n  width 6.0   # inner size\r\n\t\n#only\nlast line";
  const auto lines = text_lines(text, "room.txt");
  ASSERT_EQ(lines.size(), 2U);
  EXPECT_EQ(lines[0].text, "width 6.0");
  EXPECT_EQ(lines[0].where.file, "room.txt");
  EXPECT_EQ(lines[0].where.line, 3);
  EXPECT_EQ(lines[1].text, "last line");
  EXPECT_EQ(lines[1].where.line, 6);
  EXPECT_TRUE(text_lines("", "x").empty());
  EXPECT_TRUE(text_lines("\n\n# c\n", "x").empty());
}

TEST(TextLines, WordsAreSeparatedByAnyRunOfBlanks) {
  EXPECT_EQ(split_words("  0:30 owner\t\tenter  door \r"),
            (std::vector<std::string_view>{"0:30", "owner", "enter", "door"}));
  EXPECT_TRUE(split_words(" \t ").empty());
  EXPECT_EQ(trim_blanks(" \t a b \r"), "a b");
}

TEST(TextLines, LineCountCountsALastLineWithoutNewline) {
  EXPECT_EQ(line_count(""), 0);
  EXPECT_EQ(line_count("a"), 1);
  EXPECT_EQ(line_count("a\n"), 1);
  EXPECT_EQ(line_count("a\n\n"), 2);
  EXPECT_EQ(line_count("a\nb"), 2);
}

}  // namespace
}  // namespace ethoarena
