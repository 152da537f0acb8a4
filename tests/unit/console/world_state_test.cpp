// The console's state from the samples it receives: positions from the authoritative poses, the
// observer's running seconds per class within an episode, and the events of the log.
#include "ethoarena/console/world_state.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace ethoarena::console {
namespace {

sst_dds::WorldUpdate update(std::uint64_t step, bool owner_in) {
  sst_dds::WorldUpdate u{};
  u.phase = ethoarena_sst_PHASE_DECISION;
  u.has_decision = true;
  u.decision.step = step;
  u.decision.time = 0.1 * static_cast<double>(step);
  u.decision.dog.body.x = 1.0;
  u.decision.dog.body.y = 2.0;
  u.decision.owner.in_room = owner_in;
  return u;
}

sst_dds::ObserverEvent observed(double time, int episode, const char* behaviour) {
  sst_dds::ObserverEvent e{};
  e.time = time;
  e.episode = episode;
  std::strncpy(e.behaviour, behaviour, sizeof e.behaviour - 1);
  return e;
}

TEST(ConsoleWorldState, PosesOverrideTheViewAndEntriesAndExitsAreEvents) {
  WorldState w;
  EXPECT_EQ(w.on_world(update(10, true), 5).size(), 1u);  // "the test runs"
  sst_dds::DevicePose dog{};
  std::strncpy(dog.id, "dog", sizeof dog.id - 1);
  dog.x = 3.5;
  dog.y = 4.25;
  dog.step = 11;
  dog.time = 1.1;
  w.on_pose(dog, 7);
  auto j = w.state();
  EXPECT_DOUBLE_EQ(j["dog"]["x"].get<double>(), 3.5);
  EXPECT_DOUBLE_EQ(j["dog"]["y"].get<double>(), 4.25);
  EXPECT_EQ(j["step"].get<std::uint64_t>(), 11u);
  EXPECT_EQ(j["source_ns"].get<std::int64_t>(), 7);
  const auto events = w.on_world(update(11, false), 9);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, "exit");
  EXPECT_EQ(events[0].text, "owner leaves the room");
  EXPECT_EQ(w.events().size(), 2u);
}

TEST(ConsoleWorldState, ObserverSecondsAccumulatePerEpisodeAndRestart) {
  WorldState w;
  // Steps of 0.1 s: the first event of an episode only starts the clock.
  (void)w.on_observer_event(observed(0.0, 1, "exploring"));
  (void)w.on_observer_event(observed(0.1, 1, "exploring"));
  (void)w.on_observer_event(observed(0.2, 1, "exploring"));
  (void)w.on_observer_event(observed(0.3, 1, "passive"));
  auto j = w.state()["observer"];
  EXPECT_EQ(j["class"], "passive");
  EXPECT_NEAR(j["seconds"]["exploring"].get<double>(), 0.2, 1e-9);
  EXPECT_NEAR(j["seconds"]["passive"].get<double>(), 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(j["seconds"]["door"].get<double>(), 0.0);
  const auto events = w.on_observer_event(observed(60.0, 2, "door"));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].text, "episode 2 begins");
  j = w.state();
  EXPECT_EQ(j["episode"], 2);
  EXPECT_DOUBLE_EQ(j["observer"]["seconds"]["exploring"].get<double>(), 0.0);
}

TEST(ConsoleWorldState, TheEventLogIsBounded) {
  WorldState w;
  for (std::size_t i = 0; i < WorldState::kEventLog + 50; ++i)
    (void)w.add_event("command", "x" + std::to_string(i));
  EXPECT_EQ(w.events().size(), WorldState::kEventLog);
  EXPECT_EQ(w.events().front().text, "x50");
}

}  // namespace
}  // namespace ethoarena::console
