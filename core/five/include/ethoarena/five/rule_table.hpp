#pragma once
/// @file
/// Numeric rule tables: one rule per line `a_1, ..., a_m, b` (comma or white-space separated),
/// `NaN` or an empty field = don't care, `#` comments, an optional header line of names. This is
/// also the format of the FRIQ reference rule bases (columns s1 s2 s3 s4 a q).
/// Parse errors throw ethoarena::Error (kParse) naming file, line and column.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/five/rule_base.hpp"

namespace ethoarena::five {

struct RuleTable {
  std::vector<std::string> names;  ///< column names (empty if the file had no header)
  std::size_t columns = 0;         ///< antecedents + 1
  std::vector<double> values;      ///< row-major, rows() * columns
  [[nodiscard]] std::size_t rows() const noexcept { return columns ? values.size() / columns : 0; }
  [[nodiscard]] double at(std::size_t row, std::size_t col) const {
    return values[row * columns + col];
  }
};

[[nodiscard]] RuleTable parse_rule_table(std::string_view text, std::string_view file = "<csv>");
[[nodiscard]] RuleTable load_rule_table(const std::filesystem::path& file);
/// CSV with a header line when names are present; values with 17 significant digits (round-trips).
[[nodiscard]] std::string to_csv(const RuleTable& table);
/// The rules of a rule base as a table.
[[nodiscard]] RuleTable to_rule_table(const RuleBase& rb, std::vector<std::string> names = {});
/// Adds every row of the table to rb (columns must be rb.dims() + 1).
void add_rules(RuleBase& rb, const RuleTable& table);

}  // namespace ethoarena::five
