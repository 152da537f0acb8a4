#pragma once
/// @file
/// Which IPv4 senders a socket accepts: a list of `ADDR[/PREFIX]` ranges (CIDR). An empty list
/// allows every sender.

#include <cstdint>
#include <string>
#include <vector>

namespace ethoarena::ispace_io {

/// One CIDR range: the addresses whose first `prefix` bits equal `address`'s.
struct AddressRange {
  std::uint32_t address = 0;  ///< host byte order, host bits cleared
  int prefix = 32;            ///< 0..32

  /// Parses "a.b.c.d" (= /32) or "a.b.c.d/N". Host bits set below the prefix are an error (they
  /// usually mean a typo). Throws ethoarena::Error (usage) naming the text.
  [[nodiscard]] static AddressRange parse(const std::string& text);
  [[nodiscard]] bool contains(std::uint32_t candidate) const noexcept;
  [[nodiscard]] std::string str() const;
};

class AllowList {
 public:
  AllowList() = default;
  explicit AllowList(std::vector<AddressRange> ranges) : ranges_(std::move(ranges)) {}
  /// Comma-separated ranges ("127.0.0.1/32,10.0.0.0/8"); empty text = allow all.
  [[nodiscard]] static AllowList parse(const std::string& text);

  [[nodiscard]] bool allows(std::uint32_t address) const noexcept;
  [[nodiscard]] bool empty() const noexcept { return ranges_.empty(); }
  [[nodiscard]] const std::vector<AddressRange>& ranges() const noexcept { return ranges_; }
  /// "any" or the ranges, comma-separated.
  [[nodiscard]] std::string str() const;

 private:
  std::vector<AddressRange> ranges_;
};

}  // namespace ethoarena::ispace_io
