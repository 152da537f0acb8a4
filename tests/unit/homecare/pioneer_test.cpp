// The Pioneer3-DX base: differential-drive kinematics (references: circle geometry), no sideways
// motion, the limits, and a wall stops it.
#include "ethoarena/homecare/pioneer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ethoarena::homecare {
namespace {

TEST(Pioneer, ConstantSpeedAndTurnRateDrawACircleOfRadiusVOverOmega) {
  PioneerLimits lim;
  lim.max_accel = lim.max_turn_accel = 1e9;  // reach the command at once
  DiffDrive d({0, 0, 0}, lim);
  const double v = 0.4, w = 0.5;  // radius 0.8 m, centre (0, 0.8)
  const double period = 2 * std::numbers::pi / w;
  const int steps = 1000;
  double max_dev = 0;
  for (int i = 0; i < steps; ++i) {
    d.step({v, w}, period / steps);
    max_dev = std::max(max_dev, std::abs((d.pose().position() - Vec2(0, 0.8)).norm() - 0.8));
  }
  EXPECT_LT(max_dev, 1e-9);
  EXPECT_NEAR(d.pose().x, 0, 1e-9);
  EXPECT_NEAR(d.pose().y, 0, 1e-9);
  EXPECT_NEAR(std::abs(DiffDrive::wrap(d.pose().theta)), 0, 1e-9);
}

TEST(Pioneer, MovesOnlyAlongItsHeading) {
  DiffDrive d({1, 1, 0.7});
  for (int i = 0; i < 200; ++i) {
    const Pose2 before = d.pose();
    d.step({0.5, 0.0}, 0.05);
    const Vec2 step = d.pose().position() - before.position();
    const Vec2 side(-std::sin(before.theta), std::cos(before.theta));
    EXPECT_NEAR(step.dot(side), 0, 1e-12);
  }
  // A pure turn does not move the centre.
  const Vec2 at = d.pose().position();
  DiffDrive spin(d.pose());
  for (int i = 0; i < 100; ++i)
    spin.step({0, 1.0}, 0.05);
  EXPECT_LT((spin.pose().position() - at).norm(), 1e-12);
}

TEST(Pioneer, SpeedTurnAndWheelLimitsAndAcceleration) {
  const PioneerLimits lim;
  DiffDrive d({}, lim);
  const DriveCommand c = d.limit({5.0, 0.0});
  EXPECT_DOUBLE_EQ(c.v, lim.max_speed);
  EXPECT_DOUBLE_EQ(d.limit({-5, 0}).v, -lim.max_reverse);
  EXPECT_DOUBLE_EQ(d.limit({0, 50}).w, lim.max_turn);
  // Fast forward + fast turn: a wheel would exceed its limit, so both scale down together.
  const DriveCommand both = d.limit({0.7, 1.75});
  const double half = both.w * lim.track / 2;
  EXPECT_LE(std::max(std::abs(both.v - half), std::abs(both.v + half)), lim.max_wheel + 1e-12);
  EXPECT_NEAR(both.w / both.v, 1.75 / 0.7, 1e-12);  // same curvature
  // Acceleration: from rest, 0.1 s gives at most max_accel · 0.1.
  d.step({0.7, 0}, 0.1);
  EXPECT_NEAR(d.velocity().v, lim.max_accel * 0.1, 1e-12);
  // NaN commands stop rather than propagate.
  EXPECT_EQ(d.limit({NAN, NAN}).v, 0.0);
}

TEST(Pioneer, WheelSpeedsRoundTrip) {
  PioneerLimits lim;
  lim.max_accel = lim.max_turn_accel = 1e9;
  DiffDrive d({}, lim);
  d.step({0.3, 0.6}, 0.1);
  const WheelSpeeds w = d.wheels();
  EXPECT_NEAR(w.right - w.left, 0.6 * lim.track, 1e-12);
  const DriveCommand back = DiffDrive::from_wheels(w, lim.track);
  EXPECT_NEAR(back.v, 0.3, 1e-12);
  EXPECT_NEAR(back.w, 0.6, 1e-12);
}

TEST(Pioneer, AWallStopsItWhereItIs) {
  DiffDrive d({0, 0, 0});
  const auto wall = [](const Vec2& p) { return p.x() > 0.5; };
  int bumps = 0;
  for (int i = 0; i < 200; ++i) {
    d.step({0.5, 0}, 0.05, wall);
    if (d.bumped()) {
      ++bumps;
      EXPECT_DOUBLE_EQ(d.velocity().v, 0.0);
    }
    EXPECT_LE(d.pose().x, 0.5);
  }
  EXPECT_GT(d.pose().x, 0.45);
  EXPECT_GT(bumps, 0);
}

}  // namespace
}  // namespace ethoarena::homecare
