#pragma once
/// @file
/// A token bucket: how many messages a client may send (a burst, then a steady rate). Messages
/// beyond it are dropped and counted, so one flooding browser cannot take the console from others.

#include <algorithm>
#include <chrono>

namespace ethoarena::console {

class FloodLimit {
 public:
  using Clock = std::chrono::steady_clock;
  /// `rate` messages per second on average, at most `burst` at once.
  FloodLimit(double rate, double burst) : rate_(rate), burst_(burst), tokens_(burst) {}
  /// True when a message arriving at `now` may be handled (and takes its token).
  bool allow(Clock::time_point now) {
    if (last_ != Clock::time_point{}) {
      tokens_ =
          std::min(burst_, tokens_ + rate_ * std::chrono::duration<double>(now - last_).count());
    }
    last_ = now;
    if (tokens_ < 1.0) return false;
    tokens_ -= 1.0;
    return true;
  }

 private:
  double rate_;
  double burst_;
  double tokens_;
  Clock::time_point last_{};
};

}  // namespace ethoarena::console
