#pragma once
/// @file
/// The one way text files of every area read a number: the whole word, locale-independent
/// (std::from_chars), finite.

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <system_error>

namespace ethoarena {

/// The number `text` spells exactly, or nullopt (junk, trailing characters, NaN, infinity,
/// overflow).
[[nodiscard]] inline std::optional<double> parse_finite(std::string_view text) {
  double v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace ethoarena
