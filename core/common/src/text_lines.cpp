#include "ethoarena/common/text_lines.hpp"

#include <algorithm>

namespace ethoarena {
namespace {
constexpr std::string_view kBlanks = " \t\r";
}

std::string_view trim_blanks(std::string_view s) {
  const auto first = s.find_first_not_of(kBlanks);
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(kBlanks) - first + 1);
}

std::vector<TextLine> text_lines(std::string_view text, const std::string& file) {
  std::vector<TextLine> lines;
  int line_no = 0;
  while (!text.empty()) {
    ++line_no;
    const auto nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    line = trim_blanks(line);
    if (!line.empty()) lines.push_back({line, SourceLocation{file, line_no, 0}});
  }
  return lines;
}

int line_count(std::string_view text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n')) +
         (!text.empty() && text.back() != '\n' ? 1 : 0);
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (true) {
    i = line.find_first_not_of(kBlanks, i);
    if (i == std::string_view::npos) break;
    const auto end = line.find_first_of(kBlanks, i);
    words.push_back(
        line.substr(i, end == std::string_view::npos ? std::string_view::npos : end - i));
    if (end == std::string_view::npos) break;
    i = end;
  }
  return words;
}

}  // namespace ethoarena
