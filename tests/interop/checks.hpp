#pragma once
/// @file
/// What the interop client asserts: named checks (each failure printed once with its count),
/// per-topic sample counts, and the room of core/sst (6 m × 5 m) restated independently.

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

namespace interop {

/// core/sst's Room as the docs describe it: inner size 6 m (x) × 5 m (y), origin at a corner.
struct Room {
  double width = 6.0;
  double depth = 5.0;
  [[nodiscard]] bool inside(double x, double y) const {
    return std::isfinite(x) && std::isfinite(y) && x > 0 && x < width && y > 0 && y < depth;
  }
};

[[nodiscard]] inline bool in01(double v) {
  return std::isfinite(v) && v >= 0.0 && v <= 1.0;
}

class Checks {
 public:
  void expect(bool ok, const std::string& what) {
    if (!ok) ++failed_[what];
  }
  void count(const std::string& topic) { ++received_[topic]; }
  void expect_received(const std::string& topic) {
    expect(received_[topic] > 0, "received " + topic);
  }
  /// Prints the counts and every failed check; 0 when none failed.
  int report() const {
    for (const auto& [topic, n] : received_)
      std::printf("interop: %-40s %6d samples\n", topic.c_str(), n);
    for (const auto& [what, n] : failed_)
      std::printf("interop: FAILED %s (%d times)\n", what.c_str(), n);
    std::printf("interop: %s\n", failed_.empty() ? "all checks passed" : "checks failed");
    return failed_.empty() ? 0 : 1;
  }

 private:
  std::map<std::string, int> received_;
  std::map<std::string, int> failed_;
};

}  // namespace interop
