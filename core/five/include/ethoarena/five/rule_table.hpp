#pragma once
/// @file
/// The rule-table format, FIVE's one reader and writer of numeric rule bases (also the format of
/// the FRIQ reference rule bases and of `friq` rulebase.csv, columns s1 s2 s3 s4 a q). One rule
/// per line `a_1, ..., a_m, b`, comma-separated when the line has a comma, else separated by
/// spaces or tabs; `NaN` or an empty comma field = don't care; `#` starts a comment. The first
/// line is a header of column names when every field of it is a name (a letter or '_' first, not a
/// number such as `nan`); a line that does not parse is never taken for a header.
/// Errors throw ethoarena::Error naming file, line and column: kParse for text that is not a
/// number (including a line of names after the first), kNumeric for a number outside the range
/// of a double (`1e400`), an infinite value or a NaN consequent, kValidation for a column count
/// other than the one the caller expects.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/rule_base.hpp"

namespace ethoarena::five {

struct RuleTable {
  std::string file;                ///< where it was read (error messages)
  std::vector<std::string> names;  ///< column names (empty if the file had no header)
  std::size_t columns = 0;         ///< antecedents + 1
  std::vector<double> values;      ///< row-major, rows() * columns
  std::vector<int> lines;          ///< source line of every row (empty for built tables)
  [[nodiscard]] std::size_t rows() const noexcept { return columns ? values.size() / columns : 0; }
  [[nodiscard]] double at(std::size_t row, std::size_t col) const {
    return values[row * columns + col];
  }
  /// file:line of a row (line 0 when unknown).
  [[nodiscard]] SourceLocation where(std::size_t row) const;
};

/// `expected_columns` (0 = any, at least 2): the header and every row must have that many.
[[nodiscard]] RuleTable parse_rule_table(std::string_view text, std::string_view file = "<csv>",
                                         std::size_t expected_columns = 0);
/// Reads and parses a file (kIo if it cannot be read, e.g. a directory).
[[nodiscard]] RuleTable load_rule_table(const std::filesystem::path& file,
                                        std::size_t expected_columns = 0);
/// The same format for observations (`ethoarena five eval --obs-file`): every column is an input,
/// NaN or an empty field is a don't care in any column, one column is enough. The table's
/// `columns` is the number of inputs; errors as above.
[[nodiscard]] RuleTable parse_observation_table(std::string_view text,
                                                std::string_view file = "<csv>",
                                                std::size_t expected_columns = 0);
/// Reads and parses an observation file (kIo if it cannot be read, e.g. a directory).
[[nodiscard]] RuleTable load_observation_table(const std::filesystem::path& file,
                                               std::size_t expected_columns = 0);
/// CSV with a header line when names are present; values with 17 significant digits (round-trips).
[[nodiscard]] std::string to_csv(const RuleTable& table);
/// The rules of a rule base as a table.
[[nodiscard]] RuleTable to_rule_table(const RuleBase& rb, std::vector<std::string> names = {});
/// Adds every row of the table to rb (columns must be rb.dims() + 1); a rule rb refuses (e.g. an
/// antecedent outside its universe) is reported at the row's file:line.
void add_rules(RuleBase& rb, const RuleTable& table);

}  // namespace ethoarena::five
