// Ultrasonic positioning: trilateration reproduces a known point from exact ranges (geometry is the
// reference), keeps the target accuracy at 10 Hz with one beacon of four failed and 5 % multipath
// outliers, and makes the tag's height observable.
#include <gtest/gtest.h>

#include <cmath>

#include "ethoarena/homecare/trilateration.hpp"
#include "ethoarena/homecare/ultrasonic.hpp"
#include "homecare_test_support.hpp"

namespace ethoarena::homecare {
namespace {

std::vector<Vec3> beacons(const Apartment& a) {
  std::vector<Vec3> out;
  for (const auto& b : a.beacons)
    out.push_back(b.at);
  return out;
}

/// A frame with the exact time of flight from each listed beacon to `tag`.
RangeFrame exact(const Apartment& a, const Vec3& tag, std::vector<std::uint16_t> ids, double t) {
  RangeFrame f;
  f.time = t;
  for (const auto id : ids) {
    const double r = (a.beacons[id].at - tag).norm();
    f.readings.push_back({id, static_cast<std::uint32_t>(std::lround(r / kSpeedOfSound * 1e6))});
  }
  return f;
}

TEST(Positioning, ExactRangesGiveThePointIncludingItsHeight) {
  const Apartment& a = testing::scene().apartment;
  // Living-room beacons are 0..3; points standing, sitting and lying on the floor.
  for (const Vec3& p : {Vec3(3.0, 2.0, 1.42), Vec3(1.2, 3.1, 1.0), Vec3(4.5, 1.0, 0.12)}) {
    Trilaterator tri(beacons(a));
    std::optional<Fix> fix;
    for (int k = 0; k < 3 && !fix; ++k)
      fix = tri.update(exact(a, p, {0, 1, 2, 3}, 0.1 * k));
    ASSERT_TRUE(fix.has_value());
    // 1 µs of time of flight is 0.34 mm of range: millimetres at most.
    EXPECT_LT((fix->position - p).norm(), 0.003) << p.transpose();
    // Three beacons are enough once tracking (two agreeing fixes start the track).
    Trilaterator three(beacons(a));
    std::optional<Fix> f3;
    for (int k = 0; k < 3 && !f3; ++k)
      f3 = three.update(exact(a, p, {0, 1, 3}, 0.1 * k));
    ASSERT_TRUE(f3.has_value());
    EXPECT_LT((f3->position - p).norm(), 0.005) << p.transpose();
  }
}

TEST(Positioning, RmsWithinFiveCentimetresAtTenHertzWithThreeOfFourBeaconsAndOutliers) {
  const Apartment& a = testing::scene().apartment;
  UltrasonicSettings us;  // 1 cm noise, 5 % dropouts, 5 % multipath outliers
  ASSERT_DOUBLE_EQ(us.outlier, 0.05);
  ASSERT_DOUBLE_EQ(us.rate_hz, 10);
  us.failed = {"L4"};  // one of the living room's four beacons is dead
  UltrasonicSimulator sim(a, us, 42);
  Trilaterator tri(beacons(a));
  // The resident walks loops through the living room at 0.6 m/s (standing tag height), sits, and
  // lies on the floor for a while: ten minutes at 10 Hz. (Sitting and lying in the open, clear of
  // the coffee table: lying half under it, its top shadows the beacons, which
  // HomeWorld.WardrobeBlocksTheLineOfSightOfTheBeaconAboveIt and the run tests cover.)
  double sq = 0;
  int fixes = 0, frames = 0;
  const Vec2 c{3.2, 2.4};
  for (int k = 0; k < 6000; ++k) {
    const double t = k * 0.1;
    const double ang = 0.6 * t / 1.4;
    Vec3 tag(c.x() + 1.4 * std::cos(ang), c.y() + 1.4 * std::sin(ang), 1.42);
    if (k >= 4000) tag = {3.0, 2.0, k < 5000 ? 1.0 : 0.12};
    const auto fix = tri.update(sim.measure(tag, t));
    ++frames;
    if (!fix) continue;
    ++fixes;
    sq += (fix->position - tag).squaredNorm();
  }
  const double rms = std::sqrt(sq / fixes);
  EXPECT_LE(rms, 0.05);
  RecordProperty("rms_cm", std::to_string(rms * 100));
  // Most cycles give a fix: with three beacons left, a cycle needs all three heard (95 % each) and
  // none an echo (95 % each): 0.95^6 = 73.5 %.
  EXPECT_GT(static_cast<double>(fixes) / frames, 0.65);
  // And outliers were indeed present and rejected.
  EXPECT_GT(tri.counters().rejected, 100u);
}

TEST(Positioning, OutlierFreeNoiseOnlyGivesCentimetreAccuracy) {
  const Apartment& a = testing::scene().apartment;
  UltrasonicSettings us;
  us.outlier = 0;
  us.dropout = 0;
  UltrasonicSimulator sim(a, us, 3);
  Trilaterator tri(beacons(a));
  double sq = 0;
  int n = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 tag(3.0, 2.0, 1.42);
    if (const auto fix = tri.update(sim.measure(tag, 0.1 * k))) {
      sq += (fix->position - tag).squaredNorm();
      ++n;
    }
  }
  EXPECT_EQ(n, 2000);
  EXPECT_LT(std::sqrt(sq / n), 0.03);
  EXPECT_EQ(tri.counters().rejected, 0u);
}

TEST(Positioning, StandingSittingAndLyingAreSeparatedByHeight) {
  const Apartment& a = testing::scene().apartment;
  UltrasonicSimulator sim(a, {}, 9);
  for (const double z : {1.42, 1.03, 0.12}) {
    Trilaterator tri(beacons(a));
    int low = 0, n = 0;
    for (int k = 0; k < 600; ++k) {
      // In the kitchen, 0.6 m clear of the table's edge (at 0.4 m a tag on the floor is below
      // the table's top on the line to K1 and K2: shadowed).
      if (const auto fix = tri.update(sim.measure({8.0, 2.4, z}, 0.1 * k))) {
        ++n;
        if (fix->position.z() < 0.45) ++low;
        EXPECT_NEAR(fix->position.z(), z, 0.25);
      }
    }
    ASSERT_GT(n, 500);
    if (z < 0.45)
      EXPECT_EQ(low, n);
    else
      EXPECT_EQ(low, 0);
  }
}

TEST(Positioning, ReadingsOfUnknownBeaconsOrImpossibleRangesAreDroppedAndCounted) {
  const Apartment& a = testing::scene().apartment;
  Trilaterator tri(beacons(a));
  RangeFrame f = exact(a, {3, 2, 1.4}, {0, 1, 2, 3}, 0);
  f.readings.push_back({999, 5000});          // no such beacon
  f.readings.push_back({1, 0});               // zero time of flight
  f.readings.push_back({2, 4'000'000'000u});  // a kilometre away
  const auto fix = tri.update(f);
  ASSERT_TRUE(fix.has_value());
  EXPECT_LT((fix->position - Vec3(3, 2, 1.4)).norm(), 0.01);
  EXPECT_GE(tri.counters().rejected, 3u);
  // Fewer than three readings: no fix, nothing invented.
  Trilaterator fresh(beacons(a));
  EXPECT_FALSE(fresh.update(exact(a, {3, 2, 1.4}, {0, 1}, 0)).has_value());
}

TEST(Positioning, BeaconsHearOnlyTheirOwnRoomAndFailedBeaconsAreSilent) {
  const Apartment& a = testing::scene().apartment;
  UltrasonicSettings us;
  us.dropout = 0;
  us.failed = {"K2"};
  UltrasonicSimulator sim(a, us, 1);
  const RangeFrame f = sim.measure({8.0, 2.0, 1.4}, 0);  // in the kitchen
  ASSERT_EQ(f.readings.size(), 3u);
  for (const auto& r : f.readings) {
    EXPECT_EQ(a.beacons[r.beacon].id[0], 'K');
    EXPECT_NE(a.beacons[r.beacon].id, "K2");
  }
}

/// A frame of exact direct ranges from `direct` and the given echo ranges (longer than direct).
RangeFrame with_echoes(const Apartment& a, const Vec3& tag, std::vector<std::uint16_t> direct,
                       const std::vector<std::pair<std::uint16_t, double>>& echoes, double t) {
  RangeFrame f = exact(a, tag, std::move(direct), t);
  for (const auto& [id, range] : echoes)
    f.readings.push_back(
        {id, static_cast<std::uint32_t>(std::lround(range / kSpeedOfSound * 1e6))});
  return f;
}

// The case of seed 7's day 16 (docs/homecare.md, Evaluation): the resident falls in the kitchen
// at (7.978, 2.025) and lies with her tag 0.12 m above the floor where the table shadows K1 (no
// reading) and K2 (only its wall reflection, 4.76 m against a direct 3.12 m). Only K3 and K4
// (indices 6, 7) reach the tag directly. Before, the gate lost the tag in the fall (its ranges
// grow ≈ 0.19 m per cycle), and the three readings K2-echo, K3, K4 gave a ghost at y ≈ 5.1 in the
// hall, 2 m up, which the track then followed: the fall was not seen. Now the gate follows the
// fall, a wall between the kitchen's K2 and the hall refuses the ghost, and the two direct ranges
// carry the track at the point of their circle nearest to it: on the floor, where she is.
TEST(Positioning, FallWhereOnlyTwoBeaconsReachTheTagIsTrackedToTheFloorNotToAGhost) {
  const Apartment& a = testing::scene().apartment;
  ASSERT_EQ(a.beacons[4].id, "K1");
  ASSERT_EQ(a.beacons[7].id, "K4");
  Trilaterator tri = Trilaterator::for_apartment(a);
  const Vec2 at{7.978, 2.025};
  double t = 0;
  for (int k = 0; k < 10; ++k, t += 0.1)
    (void)tri.update(exact(a, {at.x(), at.y(), 1.42}, {4, 5, 6, 7}, t));
  ASSERT_TRUE(tri.last().has_value());
  // The fall: 0.25 m down per 0.1 s cycle; from 0.42 m the table shadows K1 and K2.
  for (const double z : {1.17, 0.92, 0.67}) {
    (void)tri.update(exact(a, {at.x(), at.y(), z}, {4, 5, 6, 7}, t));
    t += 0.1;
  }
  int fixes = 0;
  double worst = 0;
  for (int k = 0; k < 600; ++k, t += 0.1) {
    const double z = k == 0 ? 0.42 : k == 1 ? 0.17 : 0.12;
    const Vec3 tag{at.x(), at.y(), z};
    const auto fix = tri.update(with_echoes(a, tag, {6, 7}, {{5, 4.76}}, t));
    if (!fix) continue;
    ++fixes;
    EXPECT_LT(fix->position.y(), 3.0) << "a fix outside the kitchen at t " << t;
    if (k >= 10) worst = std::max(worst, (fix->position - tag).norm());
  }
  EXPECT_GE(fixes, 590);   // a minute of the resident lying there: tracked all along
  EXPECT_GE(tri.counters().two_range, 590U);  // by the two ranges and the track
  EXPECT_LT(worst, 0.25);  // on the floor where she lies (the prior picks the circle's point)
  EXPECT_LT(tri.last()->position.z(), 0.35);
}

// With no track, the same three readings give no fix: their only solution is seen through a wall.
TEST(Positioning, SolutionBehindAWallFromTheBeaconsUsedIsNoFix) {
  const Apartment& a = testing::scene().apartment;
  Trilaterator tri = Trilaterator::for_apartment(a);
  const Vec3 tag{7.978, 2.025, 0.12};
  for (int k = 0; k < 30; ++k)
    EXPECT_FALSE(tri.update(with_echoes(a, tag, {6, 7}, {{5, 4.76}}, 0.1 * k)).has_value());
  // Without the walls (the plain constructor) the ghost is taken: the test's reason to exist.
  Trilaterator blind(beacons(a));
  std::optional<Fix> ghost;
  for (int k = 0; k < 30 && !ghost; ++k)
    ghost = blind.update(with_echoes(a, tag, {6, 7}, {{5, 4.76}}, 0.1 * k));
  ASSERT_TRUE(ghost.has_value());
  EXPECT_GT(ghost->position.y(), 3.0);
}

}  // namespace
}  // namespace ethoarena::homecare
