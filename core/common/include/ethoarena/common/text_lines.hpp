#pragma once
/// @file
/// The lines of our line-based text formats (scenarios, scene files, key-value settings): `#`
/// starts a comment that runs to the end of the line, blanks around a line do not count, blank
/// lines are skipped, and every line keeps where it stands (file and 1-based line number) for the
/// format's own error messages.

#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/common/error.hpp"

namespace ethoarena {

/// One non-blank line: comment removed, trimmed of spaces, tabs and carriage returns.
struct TextLine {
  std::string_view text;  ///< a view into the text given to text_lines()
  SourceLocation where;   ///< file and line; column 0
};

/// The non-blank lines of `text` (named `file` in their locations), in order.
[[nodiscard]] std::vector<TextLine> text_lines(std::string_view text, const std::string& file);

/// The words of a line: runs of characters other than space, tab and carriage return.
[[nodiscard]] std::vector<std::string_view> split_words(std::string_view line);

/// How many lines `text` has (a last line without a newline counts; an empty text has none), for
/// messages about the end of a file.
[[nodiscard]] int line_count(std::string_view text);

/// `s` without the spaces, tabs and carriage returns around it.
[[nodiscard]] std::string_view trim_blanks(std::string_view s);

}  // namespace ethoarena
