// The apartment as a Bullet world (core/homecare home_world.hpp) and the ultrasound's line of
// sight through it. Golden values from the scene file's numbers, worked out by hand here: the
// kitchen table's face, the front wall, the Pioneer's bumper radius (0.26 m circumscribed − 4 cm
// = 0.22 m, pioneer.hpp), the distances from the bedroom's beacons to a tag by Pythagoras.
#include "ethoarena/homecare/home_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "ethoarena/homecare/ultrasonic.hpp"
#include "ethoarena/homecare/walls.hpp"
#include "homecare_test_support.hpp"

namespace ethoarena::homecare {
namespace {

using testing::scene;

constexpr double kBumper = 0.22;  // 0.26 − 0.04 [m]

TEST(Walls, FollowTheRoomsWithGapsAtDoorwaysAndTheFrontDoorShut) {
  // From the scene file by hand: the living room's top (y = 4.5, x 0–6.5) borders the bedroom
  // (x 0–4) and the bathroom (x 4–6.5) with the doorway x 2.6–3.6 in it, so two stretches: 0–2.6
  // and 3.6–6.5 (bedroom and bathroom parts run on as one wall); the hall's top (y = 8, x 6.5–10)
  // holds the front door (x 8.3–9.3) but is one unbroken wall. 10 cm thick, centred on the border.
  const std::vector<Rect> walls = wall_rects(scene().apartment);
  auto has = [&](Rect r) {
    return std::any_of(walls.begin(), walls.end(), [&](const Rect& w) {
      return std::abs(w.x0 - r.x0) < 1e-9 && std::abs(w.y0 - r.y0) < 1e-9 &&
             std::abs(w.x1 - r.x1) < 1e-9 && std::abs(w.y1 - r.y1) < 1e-9;
    });
  };
  EXPECT_TRUE(has({0, 4.45, 2.6, 4.55}));
  EXPECT_TRUE(has({3.6, 4.45, 6.5, 4.55}));
  EXPECT_TRUE(has({6.5, 7.95, 10, 8.05}));
  // Each shared border once: nothing at the doorway's middle, one wall at (5, 4.5).
  EXPECT_EQ(std::count_if(walls.begin(), walls.end(),
                          [](const Rect& w) {
                            return w.contains({3.1, 4.5});
                          }),
            0);
  EXPECT_EQ(std::count_if(walls.begin(), walls.end(),
                          [](const Rect& w) {
                            return w.contains({5.0, 4.5});
                          }),
            1);
}

TEST(HomeWorld, RobotDrivenIntoFurnitureStopsAtItsFaceAndCannotPass) {
  // The kitchen table spans y 1.0–1.8 under x 7.6–8.6; the robot comes from above, heading −y.
  HomeWorld world(scene().apartment, {8.1, 2.5, -std::numbers::pi / 2});
  for (int i = 0; i < 50; ++i)
    world.drive({0.5, 0}, 0.1);
  const double stop = 1.8 + kBumper;
  EXPECT_NEAR(world.base().pose().y, stop, 0.003);
  EXPECT_GE(world.base().pose().y, stop - 1e-4);  // never into the table
  EXPECT_NEAR(world.base().pose().x, 8.1, 1e-9);
  EXPECT_TRUE(world.base().bumped());
  EXPECT_EQ(world.base().velocity().v, 0.0);
  EXPECT_EQ(world.bumps(), 1u);
  // Pushing on for a minute does not get it through.
  for (int i = 0; i < 600; ++i) {
    world.drive({0.7, 0}, 0.1);
    ASSERT_GE(world.base().pose().y, stop - 1e-4) << "step " << i;
  }
  // Backing away is free again.
  for (int i = 0; i < 10; ++i)
    world.drive({-0.2, 0}, 0.1);
  EXPECT_FALSE(world.base().bumped());
  EXPECT_GT(world.base().pose().y, stop + 0.05);
}

TEST(Rect, MeetsASegmentThatCrossesOrEndsInItOnly) {
  const Rect wall{2.0, 0.0, 2.1, 3.0};                         // a vertical wall 10 cm thick
  EXPECT_TRUE(wall.meets_segment({1.0, 1.0}, {3.0, 2.0}));     // through it
  EXPECT_TRUE(wall.meets_segment({1.0, 1.0}, {2.05, 1.0}));    // ends inside it
  EXPECT_FALSE(wall.meets_segment({1.0, 1.0}, {1.95, 2.0}));   // ends short of it
  EXPECT_FALSE(wall.meets_segment({1.0, 3.5}, {3.0, 3.2}));    // passes beyond its end
  EXPECT_FALSE(wall.meets_segment({2.5, 0.5}, {2.5, 2.5}));    // parallel, beside it
  EXPECT_TRUE(wall.meets_segment({2.05, -1.0}, {2.05, 4.0}));  // along it
}

TEST(HomeWorld, FrontDoorIsAWallAndDoorwaysAreOpen) {
  // Heading +y from the hall towards the front door (x 8.3–9.3 in the wall at y = 8, 10 cm thick):
  // the base stops at 8 − 0.05 − 0.22.
  HomeWorld hall(scene().apartment, {8.8, 7.0, std::numbers::pi / 2});
  for (int i = 0; i < 40; ++i)
    hall.drive({0.5, 0}, 0.1);
  EXPECT_NEAR(hall.base().pose().y, 8.0 - 0.05 - kBumper, 0.003);
  EXPECT_TRUE(hall.base().bumped());
  // Through the living room – kitchen doorway (x = 6.5, y 1.0–2.0) at its middle, heading +x.
  HomeWorld living(scene().apartment, {5.8, 1.5, 0});
  for (int i = 0; i < 25; ++i)  // 1 m: 0.25 m accelerating to 0.5 m/s, then 1.5 s at it
    living.drive({0.5, 0}, 0.1);
  EXPECT_NEAR(living.base().pose().x, 6.8, 0.03);
  EXPECT_EQ(living.bumps(), 0u);
}

TEST(HomeWorld, NeverMovesSidewaysNorIntoWhatItHits) {
  // Random-looking commands in the kitchen for 2 minutes, bumps included: every step moves along
  // the chord of its arc (the heading halfway through the step), and the body never overlaps a
  // wall or a piece of furniture by more than the sweep's tolerance.
  HomeWorld world(scene().apartment, {8.0, 2.5, 0.3});
  for (int i = 1; i <= 1200; ++i) {
    const Pose2 before = world.base().pose();
    const double v = 0.6 * std::sin(0.037 * i) + 0.3;
    const double w = 1.6 * std::sin(0.011 * i);
    world.drive({v, w}, 0.1);
    const Pose2 after = world.base().pose();
    const Vec2 d = after.position() - before.position();
    const double mid = before.theta + DiffDrive::wrap(after.theta - before.theta) / 2;
    ASSERT_NEAR(d.x() * -std::sin(mid) + d.y() * std::cos(mid), 0.0, 1e-9) << "step " << i;
    for (const auto& box : world.statics())
      ASSERT_GE(box.footprint.distance(after.position()), kBumper - 0.003) << "step " << i;
  }
  EXPECT_GT(world.bumps(), 0u);  // it did run into things
}

TEST(HomeWorld, SameCommandsGiveBitIdenticalStates) {
  HomeWorld a(scene().apartment, {3.0, 2.8, 0});
  HomeWorld b(scene().apartment, {3.0, 2.8, 0});
  for (int i = 1; i <= 2000; ++i) {
    const DriveCommand c{0.7 * std::cos(0.013 * i), 1.7 * std::sin(0.029 * i)};
    a.drive(c, 0.1);
    b.drive(c, 0.1);
    ASSERT_EQ(a.base().pose().x, b.base().pose().x) << "step " << i;
    ASSERT_EQ(a.base().pose().y, b.base().pose().y) << "step " << i;
    ASSERT_EQ(a.base().pose().theta, b.base().pose().theta) << "step " << i;
    ASSERT_EQ(a.base().velocity().v, b.base().velocity().v) << "step " << i;
  }
  EXPECT_EQ(a.bumps(), b.bumps());
  EXPECT_GT(a.bumps(), 0u);
}

TEST(HomeWorld, ResidentsBodyFollowsTheTagsHeightAndStopsTheRobot) {
  HomeWorld world(scene().apartment, {3.0, 2.0, 0});
  world.place_resident({4.0, 2.0, 1.42});  // standing: the top 0.2 m above the neck
  EXPECT_NEAR(world.resident_top(), 1.62, 1e-9);
  for (int i = 0; i < 40; ++i)
    world.drive({0.5, 0}, 0.1);
  // Stops at the body: 4.0 − 0.2 (her radius) − 0.22.
  EXPECT_NEAR(world.base().pose().x, 4.0 - 0.2 - kBumper, 0.003);
  world.place_resident({4.0, 2.0, 0.12});  // lying on the floor
  EXPECT_NEAR(world.resident_top(), 0.32, 1e-9);
}

TEST(HomeWorld, WardrobeBlocksTheLineOfSightOfTheBeaconAboveIt) {
  // A tag on the floor (lying: 0.12 m) 25 cm in front of the wardrobe (x 2.8–3.9, y 7.3–7.9, 2 m
  // high). Beacon B4 (3.4, 7.4, 2.5) is above the wardrobe: its ray enters the wardrobe's top at
  // 0.5 / 2.38 of the way (y 7.326) and leaves its front (y = 7.3) at 0.1 / 0.35 of the way, at
  // z = 2.5 − 0.2857 · 2.38 = 1.82 < 2: blocked. Standing (1.42 m) it is at 2.19 there: clear.
  // Its wall reflections are blocked too (by the wardrobe, the bed) or fall into the doorway.
  const Apartment& apt = scene().apartment;
  const Vec3 lying{3.35, 7.05, 0.12};
  const HomeWorld world(apt, {5.9, 0.5, 0});  // the robot at its dock, far away
  const Vec3 b4{3.4, 7.4, 2.5};
  EXPECT_FALSE(world.line_of_sight(b4, lying));
  EXPECT_TRUE(world.line_of_sight(b4, {3.35, 7.05, 1.42}));

  UltrasonicSimulator sonar(apt, {.sigma_m = 0, .dropout = 0, .outlier = 0}, 1);
  const RangeFrame f = sonar.measure(lying, 0);
  auto beacon = [&](const char* id) {
    for (std::size_t i = 0; i < apt.beacons.size(); ++i)
      if (apt.beacons[i].id == id) return static_cast<std::uint16_t>(i);
    return std::uint16_t{0xFFFF};
  };
  auto range = [&](const char* id) -> double {
    for (const auto& r : f.readings)
      if (r.beacon == beacon(id)) return r.range();
    return -1;
  };
  EXPECT_EQ(range("B4"), -1) << "no direct range from B4";
  EXPECT_EQ(sonar.shadowed(), 1u);
  // The other three bedroom beacons see it directly (1 µs of ToF is 0.34 mm).
  EXPECT_NEAR(range("B1"), std::sqrt(2.75 * 2.75 + 1.95 * 1.95 + 2.38 * 2.38), 0.001);
  EXPECT_NEAR(range("B2"), std::sqrt(0.05 * 0.05 + 1.95 * 1.95 + 2.38 * 2.38), 0.001);
  EXPECT_NEAR(range("B3"), std::sqrt(2.75 * 2.75 + 0.35 * 0.35 + 2.38 * 2.38), 0.001);
}

TEST(UltrasonicSimulator, BlockedPathIsHeardAsItsWallReflection) {
  // Beacon K3 (7.1, 2.7, 2.5) is above the fridge (x 6.6–7.2, y 2.6–3.2, 1.8 m high); the ray to a
  // tag at (7.3, 2.9, 0.3) enters the fridge's top at 0.7 / 2.2 of the way (x 7.164, y 2.773):
  // blocked. The echo: mirrored in the kitchen's bottom wall face (y = 0.05) the tag is at
  // (7.3, −2.8, 0.3), and in its right wall face (x = 9.95) at (12.6, 2.9, 0.3) — both paths are
  // √(0.2² + 5.5² + 2.2²) = 5.927 m long, with both legs clear (over the counter, past the table).
  // The other faces: the left one's beacon leg runs through the fridge; the top one's point
  // (x 7.222) is in the kitchen – hall doorway (7.2–8.2). Direct it would be 2.218 m.
  const Apartment& apt = scene().apartment;
  UltrasonicSimulator sonar(apt, {.sigma_m = 0, .dropout = 0, .outlier = 0}, 1);
  const Vec3 tag{7.3, 2.9, 0.3};
  std::size_t k3 = apt.beacons.size();
  for (std::size_t i = 0; i < apt.beacons.size(); ++i)
    if (apt.beacons[i].id == "K3") k3 = i;
  ASSERT_LT(k3, apt.beacons.size());
  const double golden = std::sqrt(0.2 * 0.2 + 5.5 * 5.5 + 2.2 * 2.2);
  const auto echo = sonar.reflected_path(k3, tag);
  ASSERT_TRUE(echo.has_value());
  EXPECT_NEAR(*echo, golden, 1e-6);
  const RangeFrame f = sonar.measure(tag, 0);
  bool heard = false;
  for (const auto& r : f.readings) {
    if (r.beacon != k3) continue;
    heard = true;
    EXPECT_NEAR(r.range(), golden, 0.001);
  }
  EXPECT_TRUE(heard);
  EXPECT_EQ(sonar.reflected(), 1u);
}

}  // namespace
}  // namespace ethoarena::homecare
