#include "ethoarena/homecare/ultrasonic.hpp"

#include <algorithm>
#include <cmath>

namespace ethoarena::homecare {
namespace {

Pose2 dock_of(const Apartment& apt) {
  const Place* p = apt.find_place(apt.dock_place);
  return p ? Pose2{p->at.x(), p->at.y(), 0} : Pose2{};
}

}  // namespace

UltrasonicSimulator::UltrasonicSimulator(const Apartment& apartment, UltrasonicSettings settings,
                                         std::uint64_t seed)
    : apt_(apartment),
      settings_(std::move(settings)),
      rng_(derive_seed(seed, 21)),
      world_(apartment, dock_of(apartment)),
      dock_(dock_of(apartment)) {
  for (const auto& b : apt_.beacons) {
    beacon_room_.push_back(apt_.room_at(b.at.head<2>()));
    failed_.push_back(std::find(settings_.failed.begin(), settings_.failed.end(), b.id) !=
                      settings_.failed.end());
  }
}

std::optional<double> UltrasonicSimulator::reflected_path(std::size_t beacon,
                                                          const Vec3& tag) const {
  const int room = beacon_room_[beacon];
  if (room < 0) return std::nullopt;
  const Vec3& b = apt_.beacons[beacon].at;
  const double half = world_.settings().wall_thickness / 2;
  std::optional<double> best;
  for (const Rect& part : apt_.rooms[static_cast<std::size_t>(room)].parts) {
    // The four inner wall faces: axis (0 = x, 1 = y), the face's coordinate, the side the wall is.
    const struct {
      int axis;
      double face;
      double into;
    } faces[4] = {{0, part.x0 + half, -1},
                  {0, part.x1 - half, +1},
                  {1, part.y0 + half, -1},
                  {1, part.y1 - half, +1}};
    for (const auto& f : faces) {
      Vec3 image = tag;
      image[f.axis] = 2 * f.face - tag[f.axis];
      const double db = b[f.axis] - f.face, di = image[f.axis] - f.face;
      if (db * di >= 0) continue;  // beacon and image on one side: no reflection
      const Vec3 hit = b + (image - b) * (db / (db - di));
      if (hit.z() <= 0 || hit.z() >= apt_.ceiling) continue;
      // It must be a wall there (not a doorway): just beyond the face is a wall box.
      Vec2 beyond = hit.head<2>();
      beyond[f.axis] += f.into * half;
      const bool on_wall = std::any_of(
          world_.statics().begin(), world_.statics().end(),
          [&](const HomeWorld::StaticBox& s) { return s.wall && s.footprint.contains(beyond); });
      if (!on_wall) continue;
      const double length = (image - b).norm();
      if (best && length >= *best) continue;
      if (world_.line_of_sight(b, hit) && world_.line_of_sight(tag, hit)) best = length;
    }
  }
  return best;
}

RangeFrame UltrasonicSimulator::measure(const Vec3& tag, double t,
                                        const std::optional<Pose2>& robot) {
  RangeFrame f;
  f.sequence = ++sequence_;
  f.time = t;
  world_.show_robot(robot.value_or(dock_));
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
    if (!world_.line_of_sight(apt_.beacons[i].at, tag)) {
      const std::optional<double> echo = reflected_path(i, tag);
      if (!echo) {
        ++shadowed_;
        continue;
      }
      ++reflected_;
      r = *echo;
    } else if (multi < settings_.outlier) {
      r += extra;
    }
    if (r > settings_.max_range_m) continue;
    r += noise;
    const double tof = std::max(0.0, r / kSpeedOfSound * 1e6);
    f.readings.push_back(
        {static_cast<std::uint16_t>(i), static_cast<std::uint32_t>(std::lround(tof))});
  }
  return f;
}

}  // namespace ethoarena::homecare
