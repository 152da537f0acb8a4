#pragma once
/// @file
/// The small line format of the scene files that are a list of settings (a dog profile, a room):
/// one `key value` per line, `#` starts a comment, blank lines are skipped, a key may be given
/// once.
///
///     width   6.0          # inner size along x [m]
///     owner_chair 1.0, 0.9
///
/// The reader splits and checks the lines; the file's own parser gives the values their meaning
/// with the typed accessors below, which report file:line and what was expected (ethoarena::Error).

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ethoarena/common/error.hpp"

namespace ethoarena {

/// One `key value` line.
struct KeyValueEntry {
  std::string key;
  std::string value;  ///< the rest of the line, trimmed; may be empty
  SourceLocation where;

  /// `value` as text: refused (kParse) when it holds control characters or invalid UTF-8.
  [[nodiscard]] const std::string& text() const;
  /// `value` as a finite number in [lo, hi] (kParse when it is not a number, kValidation when
  /// it lies outside).
  [[nodiscard]] double number(double lo, double hi) const;
  /// `value` as `x, y` (or `x y`), each a finite number in [lo, hi].
  [[nodiscard]] std::pair<double, double> point(double lo, double hi) const;
};

/// Splits `text` (named `file` in messages) into entries, in file order. Every key must be one of
/// `allowed` (kParse naming them otherwise) and may appear once (kParse naming the first line).
[[nodiscard]] std::vector<KeyValueEntry> parse_key_values(std::string_view text,
                                                          const std::string& file,
                                                          std::span<const std::string_view> allowed,
                                                          std::string_view what);

}  // namespace ethoarena
