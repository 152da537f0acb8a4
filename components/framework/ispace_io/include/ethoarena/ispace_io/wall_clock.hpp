#pragma once
/// @file
/// The Intelligent Space's time base: microseconds since the Unix epoch (system clock), the unit of
/// the device packets' time stamps and of the adapters' staleness checks (docs/ispace.md).

#include <chrono>
#include <cstdint>

namespace ethoarena::ispace_io {

[[nodiscard]] inline std::uint64_t wall_us() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace ethoarena::ispace_io
