#include "ethoarena/sst/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ethoarena::sst {
namespace {

TEST(World, DogMovesWithCommandAndTurnsItsBody) {
  World w;
  const Vec2 start = w.snapshot().dog.position;
  DogCommand c;
  c.velocity = {1.0, 0.0};
  c.gaze = 0.0;
  for (int i = 0; i < 20; ++i) {
    w.apply_dog(c);
    w.step(0.1);
  }
  const Snapshot s = w.snapshot();
  EXPECT_GT(s.dog.position.x() - start.x(), 1.2);
  EXPECT_NEAR(s.dog.position.y(), start.y(), 0.05);
  EXPECT_NEAR(s.dog.heading, 0.0, 0.05);
  EXPECT_NEAR(s.dog.gaze, 0.0, 0.05);
  EXPECT_NEAR(s.time, 2.0, 1e-9);
}

TEST(World, WallsAndDoorBarrierKeepTheDogInside) {
  World w;
  const Room& r = w.settings().room;
  // Run straight at the door for a long time: the dog must stay in the room.
  for (int i = 0; i < 200; ++i) {
    DogCommand c;
    const Vec2 to = r.door_outside() + Vec2(0, 2) - w.snapshot().dog.position;
    c.velocity = 1.8 * to.normalized();
    w.apply_dog(c);
    w.step(0.1);
  }
  const Vec2 p = w.snapshot().dog.position;
  EXPECT_TRUE(r.inside(p)) << p.transpose();
  EXPECT_LT(p.y(), r.depth);
  EXPECT_GT(p.y(), r.depth - 0.6);  // it got to the door
}

TEST(World, HumansPassTheDoorAndAreSeenInOrOut) {
  World w;
  const Room& r = w.settings().room;
  EXPECT_FALSE(w.snapshot().human(Role::kOwner).in_room);
  for (int i = 0; i < 100; ++i) {
    const Vec2 p = w.snapshot().human(Role::kOwner).position;
    const Vec2 goal = p.y() > r.depth - 0.2 && std::abs(p.x() - r.door_x) > 0.2
                          ? Vec2(r.door_x, p.y())
                          : Vec2(r.door_x, 2.0);
    HumanCommand c;
    c.velocity = (goal - p).normalized();
    w.apply_human(Role::kOwner, c);
    w.step(0.1);
  }
  EXPECT_TRUE(w.snapshot().human(Role::kOwner).in_room);
}

TEST(World, ToyCanBePickedCarriedDroppedAndThrown) {
  World w;
  const Room& r = w.settings().room;
  // Put the owner next to the toy, pick it up, throw it.
  w.place_human(Role::kOwner, r.toy_start + Vec2(0.5, 0), 3.14159);
  ASSERT_TRUE(w.human_pick_toy(Role::kOwner));
  EXPECT_EQ(w.snapshot().toy.holder, ToyHolder::kOwner);
  ASSERT_TRUE(w.human_throw_toy(Role::kOwner, 0.0, 2.0));
  w.step(0.1);
  Snapshot s = w.snapshot();
  EXPECT_EQ(s.toy.holder, ToyHolder::kNone);
  EXPECT_EQ(s.toy.last_thrower, ToyHolder::kOwner);
  EXPECT_GT(s.toy.velocity.x(), 1.0);
  for (int i = 0; i < 60; ++i)
    w.step(0.1);
  s = w.snapshot();
  EXPECT_LT(s.toy.velocity.norm(), 0.2);  // it rolled out
  EXPECT_TRUE(r.inside(s.toy.position));
  // The dog walks to it, picks it up, carries it and drops it.
  for (int i = 0; i < 100 && w.snapshot().toy.holder != ToyHolder::kDog; ++i) {
    const Snapshot v = w.snapshot();
    DogCommand c;
    const Vec2 d = v.toy.position - v.dog.position;
    c.velocity = d.norm() > 0.3 ? Vec2(d.normalized()) : Vec2::Zero();
    c.gaze = std::atan2(d.y(), d.x());
    c.toy = ToyAction::kPick;
    w.apply_dog(c);
    w.step(0.1);
  }
  ASSERT_EQ(w.snapshot().toy.holder, ToyHolder::kDog);
  DogCommand carry;
  carry.velocity = {0, -0.8};
  for (int i = 0; i < 10; ++i) {
    w.apply_dog(carry);
    w.step(0.1);
  }
  s = w.snapshot();
  EXPECT_LT((s.toy.position - s.dog.position).norm(), 0.5);
  DogCommand drop;
  drop.toy = ToyAction::kDrop;
  w.apply_dog(drop);
  EXPECT_EQ(w.snapshot().toy.holder, ToyHolder::kNone);
}

TEST(World, SameCommandsGiveBitIdenticalStates) {
  auto run = [](std::uint64_t seed) {
    World w(WorldSettings{}, seed);
    for (int i = 0; i < 50; ++i) {
      DogCommand c;
      c.velocity = {std::cos(i * 0.3), std::sin(i * 0.2)};
      w.apply_dog(c);
      w.step(0.1);
    }
    return w.snapshot().dog.position;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));  // the seed jitters the start
}

}  // namespace
}  // namespace ethoarena::sst
