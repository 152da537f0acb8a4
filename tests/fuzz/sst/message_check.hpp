#pragma once
// Shared by the SST reader fuzz targets: an error message never carries a raw control byte
// (docs/safety.md, "Input limits": junk is quoted escaped).
#include <string_view>

namespace ethoarena::fuzz {

inline void check_message(std::string_view what) {
  for (const char c : what) {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x20 || b == 0x7f) __builtin_trap();
  }
  if (what.size() > 2000) __builtin_trap();  // quotes are cut
}

}  // namespace ethoarena::fuzz
