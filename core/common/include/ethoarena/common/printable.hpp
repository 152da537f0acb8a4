#pragma once
/// @file
/// Untrusted text made safe to print in a message (docs/safety.md, "Input limits"): a word from a
/// bad input file may hold control characters or binary junk, which must never reach a terminal
/// raw.

#include <cstddef>
#include <string>
#include <string_view>

namespace ethoarena {

/// Longest excerpt of an input that a message quotes, in characters.
inline constexpr std::size_t kMaxQuotedChars = 80;

/// `text` with every control character (bytes 0x00-0x1f, 0x7f, U+0080-U+009F) and every byte that
/// is not part of valid UTF-8 written as `\xNN`; printable ASCII and valid UTF-8 are kept. More
/// than `max_chars` characters are cut to `max_chars`, followed by `... (N bytes)` giving the
/// original length.
[[nodiscard]] std::string printable(std::string_view text, std::size_t max_chars = kMaxQuotedChars);

}  // namespace ethoarena
