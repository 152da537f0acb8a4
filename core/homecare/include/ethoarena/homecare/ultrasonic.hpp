#pragma once
/// @file
/// The ultrasonic positioning system's measurements: each ceiling beacon hears the neck tag's
/// ultrasonic burst and reports the time of flight (ToF) in whole microseconds; range = ToF · c.
/// The simulator makes them as a real system does: Gaussian timing noise, dropouts (the burst not
/// heard), multipath outliers (an echo heard instead of the direct path: always *longer*), beacons
/// that only hear a tag in their own room (walls block ultrasound), and failed beacons (silent).
/// A RangeFrame is what one measurement cycle (one burst) yields; at 10 Hz, ten a second.

#include <cstdint>
#include <string>
#include <vector>

#include "ethoarena/common/random.hpp"
#include "ethoarena/homecare/apartment.hpp"

namespace ethoarena::homecare {

inline constexpr double kSpeedOfSound = 343.2;  ///< m/s in air at 20 °C

/// One beacon's reading in a cycle.
struct RangeReading {
  std::uint16_t beacon = 0;  ///< index into Apartment::beacons
  std::uint32_t tof_us = 0;  ///< time of flight [µs]
  [[nodiscard]] double range(double c = kSpeedOfSound) const { return tof_us * 1e-6 * c; }
};

struct RangeFrame {
  std::uint32_t sequence = 0;
  double time = 0;  ///< simulation time of the burst [s]
  std::uint32_t tag = 1;
  std::vector<RangeReading> readings;  ///< only beacons that heard something
};

struct UltrasonicSettings {
  double rate_hz = 10;
  double sigma_m = 0.01;  ///< range noise (1 σ) [m]
  double dropout = 0.05;  ///< probability that a beacon in range hears nothing
  double outlier = 0.05;  ///< probability that a reading is a multipath echo
  double outlier_min_m = 0.3;
  double outlier_max_m = 2.0;
  double max_range_m = 8.0;
  std::vector<std::string> failed;  ///< beacon ids that are silent (from `fail_from` on)
  double fail_from = 0;
};

class UltrasonicSimulator {
 public:
  UltrasonicSimulator(const Apartment& apartment, UltrasonicSettings settings, std::uint64_t seed);
  /// One cycle for a tag at `tag` (the true position) at time t.
  [[nodiscard]] RangeFrame measure(const Vec3& tag, double t);
  [[nodiscard]] const UltrasonicSettings& settings() const noexcept { return settings_; }

 private:
  const Apartment& apt_;
  UltrasonicSettings settings_;
  Random rng_;
  std::vector<int> beacon_room_;
  std::vector<bool> failed_;
  std::uint32_t sequence_ = 0;
};

}  // namespace ethoarena::homecare
