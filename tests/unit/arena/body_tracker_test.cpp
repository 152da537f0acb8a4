// BodyTracker: the smoothing of observed poses, the two clocks, staleness and bad samples.
#include "ethoarena/arena/body_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ethoarena::arena {
namespace {

using sst::Vec2;

TEST(BodyTracker, WaitsUntilTheFirstObservation) {
  BodyTracker t;
  EXPECT_FALSE(t.update(1.0).has_value());
  EXPECT_EQ(t.state(), TrackState::kWaiting);
  EXPECT_FALSE(t.estimate().has_value());
  EXPECT_FALSE(t.age(1.0).has_value());
  EXPECT_TRUE(t.observe(100.0, {1.0, 2.0}, 0.5, 1.0));
  EXPECT_EQ(t.update(1.01), TrackState::kFresh);
  ASSERT_TRUE(t.estimate().has_value());
  EXPECT_EQ(t.estimate()->position, Vec2(1.0, 2.0));
  EXPECT_EQ(t.estimate()->velocity, Vec2::Zero());  // one sample: no velocity yet
  EXPECT_NEAR(*t.age(1.25), 0.25, 1e-12);
}

TEST(BodyTracker, SteadyMotionIsFollowedWithoutLagAndItsVelocityIsTheSlope) {
  BodyTracker t;
  // 20 Hz, 0.8 m/s along x, 0.3 m/s along y, captured by a clock far from ours.
  for (int i = 0; i <= 20; ++i) {
    const double tc = 1.7e9 + 0.05 * i;
    ASSERT_TRUE(t.observe(tc, {1.0 + 0.04 * i, 2.0 + 0.015 * i}, 0.0, 0.05 * i));
  }
  const auto e = t.estimate();
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->position.x(), 1.8, 1e-6);
  EXPECT_NEAR(e->position.y(), 2.3, 1e-6);
  EXPECT_NEAR(e->velocity.x(), 0.8, 1e-6);
  EXPECT_NEAR(e->velocity.y(), 0.3, 1e-6);
}

TEST(BodyTracker, CameraNoiseDoesNotLookLikeMotion) {
  // A body standing still, seen at 20 Hz with 1 cm of noise: differentiated frame to frame that is
  // ~0.3 m/s, the observer's line between standing and moving; the fit stays far below it.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.01);
  BodyTracker t;
  double worst = 0;
  double worst_frame_to_frame = 0;
  Vec2 previous{2.0, 2.0};
  for (int i = 0; i < 400; ++i) {
    const Vec2 p{2.0 + noise(rng), 2.0 + noise(rng)};
    ASSERT_TRUE(t.observe(0.05 * i, p, 0.0, 0.05 * i));
    if (i > 10) {
      worst = std::max(worst, t.estimate()->velocity.norm());
      worst_frame_to_frame = std::max(worst_frame_to_frame, ((p - previous) / 0.05).norm());
    }
    previous = p;
  }
  EXPECT_GT(worst_frame_to_frame, 0.3);
  EXPECT_LT(worst, 0.2);
}

TEST(BodyTracker, GoesStaleOnOurClockHoldsStillAndRecovers) {
  BodyTracker t({.window_s = 0.3, .timeout_s = 0.5});
  for (int i = 0; i <= 10; ++i)
    t.observe(0.05 * i, {1.0 + 0.05 * i, 1.0}, 0.0, 0.05 * i);
  EXPECT_EQ(t.update(0.5), TrackState::kFresh);
  EXPECT_GT(t.estimate()->velocity.x(), 0.9);
  // The capture clock says nothing about staleness; arrival does.
  EXPECT_FALSE(t.update(0.99).has_value());
  EXPECT_EQ(t.update(1.01), TrackState::kStale);
  EXPECT_EQ(t.counters().stale_events, 1U);
  const auto held = t.estimate();
  ASSERT_TRUE(held.has_value());
  EXPECT_NEAR(held->position.x(), 1.5, 1e-9);
  EXPECT_EQ(held->velocity, Vec2::Zero());
  t.observe(3.0, {2.5, 1.0}, 0.0, 3.0);
  EXPECT_EQ(t.update(3.0), TrackState::kFresh);
  EXPECT_NEAR(t.estimate()->position.x(), 2.5, 1e-9);
  EXPECT_EQ(t.estimate()->velocity, Vec2::Zero());  // the old samples left the window
}

TEST(BodyTracker, BadAndOutOfOrderSamplesAreDroppedAndCounted) {
  BodyTracker t;
  EXPECT_TRUE(t.observe(10.0, {1.0, 1.0}, 0.0, 0.0));
  EXPECT_FALSE(t.observe(10.1, {std::nan(""), 1.0}, 0.0, 0.1));
  EXPECT_FALSE(t.observe(10.1, {1.0, 1.0}, INFINITY, 0.1));
  EXPECT_FALSE(t.observe(9.9, {5.0, 5.0}, 0.0, 0.1));   // older than the newest
  EXPECT_FALSE(t.observe(10.0, {5.0, 5.0}, 0.0, 0.1));  // not newer
  EXPECT_EQ(t.counters().rejected, 2U);
  EXPECT_EQ(t.counters().out_of_order, 2U);
  EXPECT_EQ(t.counters().received, 1U);
  EXPECT_EQ(t.estimate()->position, Vec2(1.0, 1.0));
  // A sender that restarted its clock is followed again, not ignored forever.
  EXPECT_TRUE(t.observe(0.5, {3.0, 3.0}, 0.0, 0.2));
  EXPECT_EQ(t.counters().restarts, 1U);
  EXPECT_EQ(t.estimate()->position, Vec2(3.0, 3.0));
}

TEST(BodyTracker, HeadingIsAveragedAcrossTheWrap) {
  BodyTracker t;
  t.observe(0.00, {1, 1}, 3.10, 0.00);
  t.observe(0.05, {1, 1}, -3.10, 0.05);
  t.observe(0.10, {1, 1}, 3.12, 0.10);
  EXPECT_GT(std::abs(t.estimate()->heading), 3.0);
}

}  // namespace
}  // namespace ethoarena::arena
