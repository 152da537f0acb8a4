#pragma once
// Internal to core/sst: the cells of the observed-figures CSVs (one dog: fit.cpp, many dogs:
// population_fit.cpp) — rows, cells, and a cell of seconds that may be missing.
#include <fmt/format.h>

#include <charconv>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/printable.hpp"

namespace ethoarena::sst::detail {

inline std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t\r") + 1);
  return s;
}

/// The comma-separated cells of a line, trimmed (a trailing comma is one more empty cell).
inline std::vector<std::string> split_cells(const std::string& raw) {
  std::vector<std::string> cells;
  std::istringstream ls(raw);
  for (std::string c; std::getline(ls, c, ',');)
    cells.push_back(trim(c));
  if (!raw.empty() && raw.back() == ',') cells.emplace_back();
  return cells;
}

/// Calls f(line_number, cells) for every line of `text` that is not blank once a `#` comment is
/// cut off; returns the number of lines read (for errors about the end of the file).
template <class F>
int for_each_row(std::string_view text, F&& f) {
  std::istringstream in{std::string(text)};
  int line_no = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++line_no;
    if (const auto h = raw.find('#'); h != std::string::npos) raw.resize(h);
    if (trim(raw).empty()) continue;
    f(line_no, split_cells(raw));
  }
  return line_no;
}

/// Seconds in a cell: nullopt for an empty cell or NA; an error naming file:line:column for
/// anything but a number in [0, 1e5].
inline std::optional<double> seconds_cell(const std::string& cell, const std::string& file,
                                          int line, int column) {
  if (cell.empty() || cell == "NA") return std::nullopt;
  double v = 0;
  const auto [q, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (ec != std::errc() || q != cell.data() + cell.size() || !(v >= 0 && v <= 1e5)) {
    throw Error(
        ErrorCategory::kParse, SourceLocation{file, line, column},
        fmt::format("expected seconds (a number ≥ 0), empty or NA, got '{}'", printable(cell)));
  }
  return v;
}

}  // namespace ethoarena::sst::detail
