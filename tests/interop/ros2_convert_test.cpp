// The bridge's value conversions to ROS 2 conventions (components/ros2_bridge/ros2_convert.hpp).
#include "ethoarena/ros2_bridge/ros2_convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ethoarena::ros2_bridge {
namespace {

TEST(Ros2Convert, TimeSplitsSecondsAndNanoseconds) {
  const auto t = to_ros_time(12.25);
  EXPECT_EQ(t.sec, 12);
  EXPECT_EQ(t.nanosec, 250'000'000u);
  EXPECT_EQ(to_ros_time(0.1).nanosec, 100'000'000u);
  EXPECT_EQ(to_ros_time(-3.0).sec, 0);           // before the start: 0
  const auto carry = to_ros_time(1.9999999999);  // rounds up into the next second
  EXPECT_EQ(carry.sec, 2);
  EXPECT_EQ(carry.nanosec, 0u);
}

TEST(Ros2Convert, HeadingIsARotationAboutZ) {
  const auto q = yaw_quaternion(std::numbers::pi / 2);  // facing +y
  EXPECT_DOUBLE_EQ(q.x, 0.0);
  EXPECT_DOUBLE_EQ(q.y, 0.0);
  EXPECT_NEAR(q.z, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.w, std::sqrt(0.5), 1e-15);
  // Rotating +x by q gives +y: x' = 1 - 2(y² + z²), y' = 2(xy + wz).
  EXPECT_NEAR(1 - 2 * (q.y * q.y + q.z * q.z), 0.0, 1e-15);
  EXPECT_NEAR(2 * (q.x * q.y + q.w * q.z), 1.0, 1e-15);
}

}  // namespace
}  // namespace ethoarena::ros2_bridge
