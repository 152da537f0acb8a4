// World::set_tracked / move_tracked (the arena's Intelligent Space mode): a tracked body goes where
// it is told, whatever its commands and the walls say; it pushes the simulated dog, and simulated
// people pass through it. (That
// a World tracking nothing is unchanged is what the byte-for-byte comparisons of the in-process and
// distributed reports check.)
#include <gtest/gtest.h>

#include <cmath>

#include "ethoarena/sst/world.hpp"

namespace ethoarena::sst {
namespace {

TEST(WorldTracking, TrackedDogFollowsItsPosesNotItsCommands) {
  World w;
  w.set_tracked(Body::kDog, true);
  EXPECT_TRUE(w.tracked(Body::kDog));
  EXPECT_FALSE(w.tracked(Body::kOwner));
  DogCommand c;
  c.velocity = {-1.8, 0.0};  // commands say left, observations say right
  c.gaze = 0.0;
  c.tail_rate = 2.0;
  for (int i = 1; i <= 10; ++i) {
    w.apply_dog(c);
    w.move_tracked(Body::kDog, {2.0 + 0.1 * i, 2.5}, 0.3, {1.0, 0.0});
    w.step(0.1);
    const Snapshot s = w.snapshot();
    EXPECT_NEAR(s.dog.position.x(), 2.0 + 0.1 * i, 1e-6);
    EXPECT_NEAR(s.dog.position.y(), 2.5, 1e-6);
  }
  const Snapshot s = w.snapshot();
  EXPECT_NEAR(s.dog.heading, 0.3, 1e-9);
  EXPECT_NEAR(s.dog.velocity.x(), 1.0, 1e-6);  // the velocity given, not Bullet's estimate
  EXPECT_NEAR(s.dog.gaze, 0.0, 0.05);          // the head still follows the brain's gaze
  EXPECT_DOUBLE_EQ(s.dog.tail_rate, 2.0);
}

TEST(WorldTracking, WallsDoNotStopATrackedBody) {
  World w;
  const Room& r = w.settings().room;
  w.set_tracked(Body::kDog, true);
  const Vec2 outside{r.door_x + 1.5, r.depth + 0.8};  // beyond the wall, not through the door
  w.move_tracked(Body::kDog, outside, 0.0, Vec2::Zero());
  w.step(0.1);
  EXPECT_LT((w.snapshot().dog.position - outside).norm(), 1e-6);
}

TEST(WorldTracking, ATrackedPersonPushesTheSimulatedDog) {
  World w;
  w.set_tracked(Body::kOwner, true);
  const Vec2 dog = w.snapshot().dog.position;
  // The owner walks through where the (simulated, standing) dog is.
  for (int i = 0; i <= 20; ++i) {
    w.move_tracked(Body::kOwner, {dog.x() - 1.5 + 0.15 * i, dog.y()}, 0.0, {1.5, 0.0});
    w.apply_dog(DogCommand{});
    w.step(0.1);
  }
  const Snapshot s = w.snapshot();
  EXPECT_NEAR(s.human(Role::kOwner).position.x(), dog.x() + 1.5, 1e-6);
  EXPECT_TRUE(s.human(Role::kOwner).in_room);
  EXPECT_GT((s.dog.position - dog).norm(), 0.2);
}

TEST(WorldTracking, SimulatedPeoplePassThroughATrackedBody) {
  // A scripted person cannot walk around a robot it cannot push; it must not get stuck on it.
  World w;
  w.set_tracked(Body::kDog, true);
  w.move_tracked(Body::kDog, {3.0, 2.0}, 0.0, Vec2::Zero());
  w.step(0.1);
  w.place_human(Role::kOwner, {1.5, 2.0}, 0.0);
  HumanCommand walk;
  walk.velocity = {1.0, 0.0};
  for (int i = 0; i < 30; ++i) {
    w.apply_human(Role::kOwner, walk);
    w.step(0.1);
  }
  const Snapshot s = w.snapshot();
  EXPECT_GT(s.human(Role::kOwner).position.x(), 4.0);
  EXPECT_NEAR(s.human(Role::kOwner).position.y(), 2.0, 0.01);
  EXPECT_LT((s.dog.position - Vec2(3.0, 2.0)).norm(), 1e-6);
}

TEST(WorldTracking, TeleportsLeaveATrackedPersonWhereObserved) {
  World w;
  w.set_tracked(Body::kOwner, true);
  w.move_tracked(Body::kOwner, {2.0, 2.0}, 0.0, Vec2::Zero());
  w.step(0.1);
  w.place_human(Role::kOwner, w.settings().room.owner_chair, 0.0);  // a scenario's `appear`
  HumanCommand sit;
  sit.sit = true;  // within 0.8 m of no chair: nothing; then near the chair: sits without snapping
  w.apply_human(Role::kOwner, sit);
  w.step(0.1);
  EXPECT_LT((w.snapshot().human(Role::kOwner).position - Vec2(2.0, 2.0)).norm(), 1e-6);
  const Vec2 near_chair = w.settings().room.owner_chair + Vec2(0.3, 0.3);
  w.move_tracked(Body::kOwner, near_chair, 0.0, Vec2::Zero());
  w.step(0.1);
  w.apply_human(Role::kOwner, sit);
  w.step(0.1);
  const Snapshot s = w.snapshot();
  EXPECT_TRUE(s.human(Role::kOwner).sitting);
  EXPECT_LT((s.human(Role::kOwner).position - near_chair).norm(), 1e-6);
}

TEST(WorldTracking, AFreeTrackedToyFollowsAndAHeldOneStaysInTheMouth) {
  World w;
  w.set_tracked(Body::kToy, true);
  w.set_tracked(Body::kDog, true);
  const Vec2 dog{3.0, 2.5};
  w.move_tracked(Body::kDog, dog, -1.5708, Vec2::Zero());
  w.move_tracked(Body::kToy, {3.0, 2.2}, 0.0, Vec2::Zero());
  w.step(0.1);
  EXPECT_LT((w.snapshot().toy.position - Vec2(3.0, 2.2)).norm(), 1e-6);
  DogCommand pick;
  pick.gaze = -1.5708;
  pick.toy = ToyAction::kPick;
  w.apply_dog(pick);
  EXPECT_EQ(w.snapshot().toy.holder, ToyHolder::kDog);
  w.move_tracked(Body::kToy, {5.0, 4.0}, 0.0, Vec2::Zero());  // ignored while held
  w.step(0.1);
  const Snapshot s = w.snapshot();
  EXPECT_LT((s.toy.position - dog).norm(), 0.5);
}

TEST(WorldTracking, UntrackingGivesTheBodyBackToItsCommands) {
  World w;
  w.set_tracked(Body::kDog, true);
  w.move_tracked(Body::kDog, {2.0, 2.0}, 0.0, Vec2::Zero());
  w.step(0.1);
  w.set_tracked(Body::kDog, false);
  DogCommand c;
  c.velocity = {1.0, 0.0};
  for (int i = 0; i < 10; ++i) {
    w.apply_dog(c);
    w.step(0.1);
  }
  EXPECT_GT(w.snapshot().dog.position.x(), 2.5);
}

}  // namespace
}  // namespace ethoarena::sst
