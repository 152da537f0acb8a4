#include "ethoarena/homecare/ultrasonic.hpp"

#include <algorithm>
#include <cmath>

namespace ethoarena::homecare {

UltrasonicSimulator::UltrasonicSimulator(const Apartment& apartment, UltrasonicSettings settings,
                                         std::uint64_t seed)
    : apt_(apartment), settings_(std::move(settings)), rng_(derive_seed(seed, 21)) {
  for (const auto& b : apt_.beacons) {
    beacon_room_.push_back(apt_.room_at(b.at.head<2>()));
    failed_.push_back(std::find(settings_.failed.begin(), settings_.failed.end(), b.id) !=
                      settings_.failed.end());
  }
}

RangeFrame UltrasonicSimulator::measure(const Vec3& tag, double t) {
  RangeFrame f;
  f.sequence = ++sequence_;
  f.time = t;
  const int room = apt_.room_at(tag.head<2>());
  for (std::size_t i = 0; i < apt_.beacons.size(); ++i) {
    if (beacon_room_[i] != room || room < 0) continue;
    // Draw the same number of random numbers for every beacon in range, so that a failed beacon
    // does not shift the noise of the others (runs with and without it stay comparable).
    const double drop = rng_.uniform();
    const double multi = rng_.uniform();
    const double extra = rng_.uniform(settings_.outlier_min_m, settings_.outlier_max_m);
    const double noise = rng_.normal(0, settings_.sigma_m);
    if (failed_[i] && t >= settings_.fail_from) continue;
    if (drop < settings_.dropout) continue;
    double r = (apt_.beacons[i].at - tag).norm();
    if (r > settings_.max_range_m) continue;
    r += noise;
    if (multi < settings_.outlier) r += extra;
    const double tof = std::max(0.0, r / kSpeedOfSound * 1e6);
    f.readings.push_back(
        {static_cast<std::uint16_t>(i), static_cast<std::uint32_t>(std::lround(tof))});
  }
  return f;
}

}  // namespace ethoarena::homecare
