#include "ethoarena/sst/observer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ethoarena::sst {
namespace {

// Hand-made outside views: the observer must code them without any model state.
Snapshot base_view(double t) {
  Snapshot s;
  s.time = t;
  s.dog.position = {3.0, 2.5};
  s.toy.position = {5.0, 4.0};
  s.humans[0].role = Role::kOwner;
  s.humans[0].position = {1.0, 1.0};
  s.humans[0].in_room = true;
  s.humans[1].role = Role::kStranger;
  s.humans[1].position = {3.0, 7.0};
  return s;
}

Observer make() {
  return Observer(Room{}, {{1, 0.0, "one", {}}, {2, 10.0, "two", {}}}, 20.0);
}

TEST(Observer, ClassifiesByPriority) {
  Observer o = make();
  Snapshot s = base_view(0.1);
  s.dog.velocity = {1.0, 0.0};
  EXPECT_EQ(o.observe(s, 0.1).activity, Activity::kExploring);
  s.time = 0.2;
  s.toy.holder = ToyHolder::kDog;
  EXPECT_EQ(o.observe(s, 0.1).activity, Activity::kPlaying);
  s.time = 0.3;
  s.toy.holder = ToyHolder::kNone;
  s.dog.velocity = Vec2::Zero();
  s.dog.position = Room{}.door_inside();
  s.dog.gaze = std::numbers::pi / 2;  // facing the door (up)
  EXPECT_EQ(o.observe(s, 0.1).activity, Activity::kDoor);
  s.time = 0.4;
  s.dog.gaze = -std::numbers::pi / 2;  // back to the door
  EXPECT_EQ(o.observe(s, 0.1).activity, Activity::kPassive);
}

TEST(Observer, ContactNeedsProximityGazeAndOneSecond) {
  Observer o = make();
  Snapshot s = base_view(0);
  s.dog.position = s.humans[0].position + Vec2(0.7, 0);
  s.dog.gaze = std::numbers::pi;  // looking at the owner
  for (int i = 1; i <= 5; ++i) {
    s.time = 0.1 * i;
    EXPECT_FALSE(o.observe(s, 0.1).contact_owner);  // not yet a second
  }
  for (int i = 6; i <= 20; ++i) {
    s.time = 0.1 * i;
    o.observe(s, 0.1);
  }
  EXPECT_TRUE(o.frames().back().contact_owner);
  EXPECT_NEAR(o.summary()[0].contact_owner_s, 2.0, 1e-9);  // the whole bout counts
  s.dog.gaze = 0;                                          // looks away: no contact
  s.time = 2.1;
  EXPECT_FALSE(o.observe(s, 0.1).contact_owner);
}

TEST(Observer, ScoresAGreetingAfterAnEntryAndASeparationAfterAnExit) {
  Observer o = make();
  Snapshot s = base_view(0.1);
  s.humans[0].in_room = false;
  s.humans[0].position = Room{}.door_outside();
  o.observe(s, 0.1);
  // The owner enters at t = 1 and the dog is at the owner within 2 s, wagging.
  for (int i = 2; i <= 60; ++i) {
    s.time = 0.1 * i + 0.9;
    s.humans[0].in_room = true;
    s.humans[0].position = {3.0, 3.0};
    s.dog.position = i < 20 ? Vec2(3.0, 0.8) : Vec2(3.0, 2.3);
    s.dog.gaze = std::numbers::pi / 2;
    s.dog.tail_rate = 3.0;
    o.observe(s, 0.1);
  }
  // The owner leaves at 7 s; the dog stays near the door.
  for (int i = 1; i <= 80; ++i) {
    s.time = 6.9 + 0.1 * i;
    s.humans[0].in_room = false;
    s.humans[0].position = Room{}.door_outside();
    s.dog.position = Room{}.door_inside();
    s.dog.tail_rate = 0;
    o.observe(s, 0.1);
  }
  const auto sum = o.summary();
  ASSERT_EQ(sum[0].greetings.size(), 1u);
  const GreetingScore& g = sum[0].greetings[0];
  EXPECT_EQ(g.who, Role::kOwner);
  EXPECT_EQ(g.approach, 3);
  EXPECT_TRUE(g.contact_reached);
  EXPECT_DOUBLE_EQ(g.tail, 3.0);
  ASSERT_EQ(sum[0].separations.size(), 1u);
  EXPECT_EQ(sum[0].separations[0].follows, 1);
  EXPECT_GT(sum[1].door_s, 4.5);  // episode 2 starts at 10 s
}

TEST(Observer, CodesApproachesTailPositionAndWagging) {
  // Approaches count coming within 1 m after more than 1.5 m away (staying close, or backing off
  // to 1.2 m, is still the same approach); the tail position is the mean 1–5 score.
  Observer o = make();
  Snapshot s = base_view(0);
  const Vec2 owner = s.humans[0].position;
  const double away[] = {3.0, 0.8, 0.7, 1.2, 0.8, 2.0, 0.9, 3.0, 0.5};  // approaches: 3
  int step = 0;
  for (const double d : away) {
    for (int i = 0; i < 10; ++i) {
      s.time = 0.1 * ++step;
      s.dog.position = owner + Vec2(d, 0.3);
      s.dog.tail_length = step <= 45 ? 0.2 : 0.9;  // tucked (1), then erect (5)
      s.dog.tail_rate = step <= 30 ? 2.0 : 0.0;
      o.observe(s, 0.1);
    }
  }
  const EpisodeSummary e = o.summary()[0];
  EXPECT_EQ(e.approaches_owner, 3);
  EXPECT_EQ(e.approaches_stranger, 0);
  EXPECT_NEAR(e.tail_position_s, 4.5 * 1 + 4.5 * 5, 1e-9);
  EXPECT_NEAR(e.tail_low_s, 4.5, 1e-9);
  EXPECT_NEAR(e.tail_high_s, 4.5, 1e-9);
  EXPECT_NEAR(e.wagging_s, 3.0, 1e-9);
}

TEST(Observer, DetectsRunningInCircles) {
  Observer o = make();
  Snapshot s = base_view(0);
  for (int i = 1; i <= 80; ++i) {
    const double a = 0.25 * i;
    s.time = 0.1 * i;
    s.dog.position = Vec2(3, 2.5) + 0.6 * Vec2(std::cos(a), std::sin(a));
    s.dog.velocity = 1.5 * Vec2(-std::sin(a), std::cos(a));
    o.observe(s, 0.1);
  }
  EXPECT_GT(o.summary()[0].circling_s, 1.0);
}

TEST(Observer, ClassesAreExclusiveCirclingIsNotAlsoExploring) {
  // A dog running in circles away from everyone moves fast enough to be "exploring"; the classes
  // are exclusive, so once the circling is seen its steps are coded circling and nothing else, and
  // the five classes add up to the time observed.
  Observer o = make();
  Snapshot s = base_view(0);
  int circling_frames = 0;
  for (int i = 1; i <= 80; ++i) {
    const double a = 0.25 * i;
    s.time = 0.1 * i;
    s.dog.position = Vec2(3, 2.5) + 0.6 * Vec2(std::cos(a), std::sin(a));
    s.dog.velocity = 1.5 * Vec2(-std::sin(a), std::cos(a));
    const Frame& f = o.observe(s, 0.1);
    EXPECT_EQ(f.circling, f.activity == Activity::kCircling);
    circling_frames += f.activity == Activity::kCircling;
  }
  EXPECT_GT(circling_frames, 10);
  const EpisodeSummary e = o.summary()[0];
  EXPECT_NEAR(e.circling_s, 0.1 * circling_frames, 1e-9);
  EXPECT_NEAR(e.exploring_s, 0.1 * (80 - circling_frames), 1e-9);  // before it was seen
  EXPECT_NEAR(e.playing_s + e.door_s + e.exploring_s + e.passive_s + e.circling_s, 8.0, 1e-9);
}

TEST(Observer, RunningAfterTheToyInAGameIsPlay) {
  Observer o = make();
  Snapshot s = base_view(0.1);
  s.humans[0].activity = HumanActivity::kInvitePlay;
  s.dog.velocity = {1.0, 0.75};  // towards the toy at (5, 4)
  s.dog.gaze = std::atan2(0.75, 1.0);
  EXPECT_EQ(o.observe(s, 0.1).activity, Activity::kPlaying);
  s.time = 0.2;
  s.dog.gaze = std::atan2(0.75, 1.0) + std::numbers::pi / 2;  // not looking at it
  EXPECT_EQ(o.observe(s, 0.1).activity, Activity::kExploring);
  s.time = 0.3;
  s.humans[0].activity = HumanActivity::kPassive;  // no game: running towards it is exploring
  s.dog.gaze = std::atan2(0.75, 1.0);
  EXPECT_EQ(o.observe(s, 0.1).activity, Activity::kExploring);
}

}  // namespace
}  // namespace ethoarena::sst
