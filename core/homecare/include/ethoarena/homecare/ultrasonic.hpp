#pragma once
/// @file
/// The ultrasonic positioning system's measurements: each ceiling beacon hears the neck tag's
/// ultrasonic burst and reports the time of flight (ToF) in whole microseconds; range = ToF · c.
/// The simulator makes them as a real system does: Gaussian timing noise, dropouts (the burst not
/// heard), multipath outliers (an echo heard instead of the direct path: always *longer*), beacons
/// that only hear a tag in their own room, and failed beacons (silent).
///
/// Line of sight (home_world.hpp): a Bullet ray from each beacon to the tag against the walls, the
/// furniture and the robot's body. A blocked direct path gives no direct echo; the beacon hears
/// instead the shortest first-order reflection off one of the room's walls whose two legs are clear
/// (image-source method: the tag mirrored in the wall's face; the path is as long as the straight
/// line to the image) — a multipath outlier, always longer — or nothing (a dropout) when there is
/// none. The random dropouts and outliers above come on top (other causes: noise, bodies, angles).
/// A RangeFrame is what one measurement cycle (one burst) yields; at 10 Hz, ten a second.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/common/random.hpp"
#include "ethoarena/homecare/apartment.hpp"
#include "ethoarena/homecare/home_world.hpp"
#include "ethoarena/homecare/pioneer.hpp"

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
  /// One cycle for a tag at `tag` (the true position) at time t, with the robot's body at `robot`
  /// (where it was last; its dock when not given).
  [[nodiscard]] RangeFrame measure(const Vec3& tag, double t,
                                   const std::optional<Pose2>& robot = std::nullopt);
  /// The shortest first-order wall reflection from beacon `beacon` to `tag` with both legs clear
  /// [m]; nothing when there is none.
  [[nodiscard]] std::optional<double> reflected_path(std::size_t beacon, const Vec3& tag) const;
  /// Readings replaced by a reflection (line of sight blocked) and lost to a blocked path so far.
  [[nodiscard]] std::uint64_t reflected() const noexcept { return reflected_; }
  [[nodiscard]] std::uint64_t shadowed() const noexcept { return shadowed_; }
  [[nodiscard]] const UltrasonicSettings& settings() const noexcept { return settings_; }

 private:
  const Apartment& apt_;
  UltrasonicSettings settings_;
  Random rng_;
  HomeWorld world_;  ///< answers the rays (only its static boxes and the robot's body)
  Pose2 dock_;
  std::vector<int> beacon_room_;
  std::vector<bool> failed_;
  std::uint64_t reflected_ = 0;
  std::uint64_t shadowed_ = 0;
  std::uint32_t sequence_ = 0;
};

}  // namespace ethoarena::homecare
