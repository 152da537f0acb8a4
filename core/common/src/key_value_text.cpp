#include "ethoarena/common/key_value_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

#include "ethoarena/common/printable.hpp"
#include "ethoarena/common/text_lines.hpp"

namespace ethoarena {
namespace {

double to_number(std::string_view s, const KeyValueEntry& e, double lo, double hi) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) {
    throw Error(ErrorCategory::kParse, e.where,
                fmt::format("{} needs a number, got '{}'", e.key, printable(s)));
  }
  if (!(v >= lo && v <= hi)) {
    throw Error(ErrorCategory::kValidation, e.where,
                fmt::format("{} = {} is outside [{:g}, {:g}]", e.key, printable(s), lo, hi));
  }
  return v;
}

}  // namespace

const std::string& KeyValueEntry::text() const {
  if (printable(value, value.size()) != value) {
    throw Error(
        ErrorCategory::kParse, where,
        fmt::format("{} '{}' holds control characters or invalid UTF-8", key, printable(value)));
  }
  return value;
}

double KeyValueEntry::number(double lo, double hi) const {
  return to_number(value, *this, lo, hi);
}

std::pair<double, double> KeyValueEntry::point(double lo, double hi) const {
  std::string_view v = value;
  auto split = v.find(',');
  std::string_view x;
  std::string_view y;
  if (split != std::string_view::npos) {
    x = trim_blanks(v.substr(0, split));
    y = trim_blanks(v.substr(split + 1));
  } else if (split = v.find_first_of(" \t"); split != std::string_view::npos) {
    x = trim_blanks(v.substr(0, split));
    y = trim_blanks(v.substr(split + 1));
  } else {
    throw Error(ErrorCategory::kParse, where,
                fmt::format("{} needs a point 'x, y', got '{}'", key, printable(value)));
  }
  return {to_number(x, *this, lo, hi), to_number(y, *this, lo, hi)};
}

std::vector<KeyValueEntry> parse_key_values(std::string_view text, const std::string& file,
                                            std::span<const std::string_view> allowed,
                                            std::string_view what) {
  std::vector<KeyValueEntry> out;
  std::map<std::string, int, std::less<>> first_line;
  for (const TextLine& line : text_lines(text, file)) {
    const auto gap = line.text.find_first_of(" \t");
    const std::string_view key = line.text.substr(0, gap);
    const std::string_view rest =
        gap == std::string_view::npos ? "" : trim_blanks(line.text.substr(gap));
    const SourceLocation& where = line.where;
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string names;
      for (const std::string_view a : allowed)
        names += (names.empty() ? "" : ", ") + std::string(a);
      throw Error(
          ErrorCategory::kParse, where,
          fmt::format("unknown {} key '{}' (expected one of: {})", what, printable(key), names));
    }
    if (const auto [it, fresh] = first_line.emplace(std::string(key), where.line); !fresh) {
      throw Error(ErrorCategory::kParse, where,
                  fmt::format("duplicate key '{}' (first given on line {})", key, it->second));
    }
    out.push_back({std::string(key), std::string(rest), where});
  }
  return out;
}

}  // namespace ethoarena
