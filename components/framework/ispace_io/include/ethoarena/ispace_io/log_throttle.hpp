#pragma once
/// @file
/// Logging input that may arrive at any rate (bad commands, refused datagrams) without flooding
/// the log: the first event is logged at once, then at most one line per period, which says how
/// many events it held back since the line before.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace ethoarena::ispace_io {

class LogThrottle {
 public:
  using Clock = std::chrono::steady_clock;
  explicit LogThrottle(std::chrono::nanoseconds period = std::chrono::seconds(5))
      : period_(period) {}

  /// Call once per event with its description; returns the line to log now, or nothing.
  [[nodiscard]] std::optional<std::string> event(const std::string& what,
                                                 Clock::time_point now = Clock::now()) {
    if (last_ && now - *last_ < period_) {
      ++held_back_;
      return std::nullopt;
    }
    std::string line = what;
    if (held_back_ > 0) {
      line += " (and " + std::to_string(held_back_) + " more since the last report)";
    }
    held_back_ = 0;
    last_ = now;
    return line;
  }

 private:
  std::chrono::nanoseconds period_;
  std::optional<Clock::time_point> last_;
  std::uint64_t held_back_ = 0;
};

}  // namespace ethoarena::ispace_io
