#pragma once
/// @file
/// Value conversions from the arena's plan coordinates to ROS 2 conventions (REP 103: metres,
/// right-handed, z up; REP 105-style frames): the room frame has its origin at the room's corner
/// (core/sst's Room), x along the 6 m wall, y along the 5 m wall, z up; a heading (radians,
/// counter-clockwise from +x) is a rotation about z.

#include <cmath>
#include <cstdint>

#include "ethoarena/ros2_dds/topics.hpp"

namespace ethoarena::ros2_bridge {

/// builtin_interfaces/Time of a time in seconds (simulated time of the World); negative times clamp
/// to 0.
[[nodiscard]] inline ros2_dds::Time to_ros_time(double seconds) noexcept {
  if (!(seconds > 0.0)) return {0, 0};
  const double whole = std::floor(seconds);
  auto nanosec = static_cast<std::uint32_t>(std::llround((seconds - whole) * 1e9));
  auto sec = static_cast<std::int32_t>(whole);
  if (nanosec >= 1'000'000'000u) {
    nanosec -= 1'000'000'000u;
    ++sec;
  }
  return {sec, nanosec};
}

/// The unit quaternion (x, y, z, w) of a rotation by `heading` about +z.
struct Quaternion {
  double x, y, z, w;
};
[[nodiscard]] inline Quaternion yaw_quaternion(double heading) noexcept {
  return {0.0, 0.0, std::sin(heading / 2.0), std::cos(heading / 2.0)};
}

}  // namespace ethoarena::ros2_bridge
