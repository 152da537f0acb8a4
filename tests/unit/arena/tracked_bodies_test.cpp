// TrackedBodies: the `tracked` parameter, the World following the observations, held bodies and the
// log lines that report them.
#include "ethoarena/arena/tracked_bodies.hpp"

#include <gtest/gtest.h>

#include "ethoarena/arena/arena_sim.hpp"
#include "ethoarena/common/error.hpp"

namespace ethoarena::arena {
namespace {

using sst::Vec2;

const std::array<std::string, 4> kIds{"dog", "owner", "stranger", "toy"};

TEST(TrackedBodies, ParsesTheTrackedListAgainstTheArenasIds) {
  const auto d = parse_tracked(" dog , stranger", kIds);
  ASSERT_EQ(d.size(), 2U);
  EXPECT_EQ(d[0].id, "dog");
  EXPECT_EQ(d[0].body, sst::Body::kDog);
  EXPECT_EQ(d[1].body, sst::Body::kStranger);
  EXPECT_TRUE(parse_tracked("", kIds).empty());
  try {
    (void)parse_tracked("dog,robot", kIds);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    EXPECT_NE(std::string(e.what()).find("'robot'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("known: dog, owner, stranger, toy"), std::string::npos);
  }
  EXPECT_THROW((void)parse_tracked("dog,dog", kIds), Error);
}

// The arena's step with a tracked dog, as ArenaComponent::realtime_step does it.
sst::Snapshot step(ArenaSim& sim, TrackedBodies& tracking, const sst::DogCommand& command) {
  (void)sim.begin_step();
  tracking.apply(sim.world());
  return sim.end_step(command);
}

TEST(TrackedBodies, TheDogFollowsTheRobotAndTheHumansKeepTheirScript) {
  ArenaSim sim(1, 0.1, 60.0);
  TrackedBodies tracking(parse_tracked("dog", kIds), {});
  tracking.attach(sim.world());
  sst::Action appear;
  appear.who = sst::Role::kOwner;
  appear.kind = sst::ActionKind::kAppear;
  appear.target = sst::Target{.kind = sst::Target::Kind::kPlace, .place = {1.0, 0.9}};
  sim.announce(appear, 0);
  sst::DogCommand run_away;
  run_away.velocity = {0.0, -1.8};  // the brain's command does not move a tracked body
  double t = 0;
  sst::Snapshot after;
  for (int i = 0; i < 20; ++i, t += 0.1) {
    for (int k = 0; k < 2; ++k)  // the adapter's 20 Hz
      tracking.observe("dog", t + 0.05 * k, {2.0 + 0.5 * (t + 0.05 * k), 3.0}, 0.0, t + 0.05 * k);
    (void)tracking.update(t + 0.05);
    after = step(sim, tracking, run_away);
  }
  EXPECT_NEAR(after.dog.position.x(), 2.0 + 0.5 * 1.95, 1e-6);
  EXPECT_NEAR(after.dog.position.y(), 3.0, 1e-6);
  EXPECT_NEAR(after.dog.velocity.x(), 0.5, 1e-3);
  // The owner's scripted `appear` still happened: she is simulated.
  EXPECT_LT((after.human(sst::Role::kOwner).position - Vec2(1.0, 0.9)).norm(), 0.05);
}

TEST(TrackedBodies, ALostBodyIsHeldReportedAndPickedUpAgain) {
  ArenaSim sim(1, 0.1, 60.0);
  TrackedBodies tracking(parse_tracked("dog", kIds), {.window_s = 0.3, .timeout_s = 0.5});
  tracking.attach(sim.world());
  EXPECT_FALSE(tracking.all_observed());
  EXPECT_EQ(tracking.unobserved(), std::vector<std::string>{"dog"});
  const Vec2 start = sim.world().snapshot().dog.position;
  (void)step(sim, tracking, {});
  EXPECT_LT((sim.world().snapshot().dog.position - start).norm(), 1e-9);  // never seen: held

  std::vector<std::string> log;
  auto note = [&](double now) {
    for (auto& line : tracking.update(now))
      log.push_back(line);
  };
  for (int i = 0; i < 10; ++i) {
    tracking.observe("dog", 0.05 * i, {2.0 + 0.05 * i, 2.0}, 0.0, 0.05 * i);
    tracking.observe("owner", 0.05 * i, {5.0, 5.0}, 0.0, 0.05 * i);  // not tracked: ignored
    note(0.05 * i);
    if (i % 2 == 1) (void)step(sim, tracking, {});
  }
  EXPECT_TRUE(tracking.all_observed());
  ASSERT_EQ(log.size(), 1U);
  EXPECT_NE(log[0].find("dog: first observed pose at (2.00, 2.00)"), std::string::npos) << log[0];
  // The tag is lost: after the timeout the dog is held where it was last seen, standing.
  for (double now = 0.5; now < 1.5; now += 0.1) {
    note(now);
    (void)step(sim, tracking, {});
  }
  ASSERT_EQ(log.size(), 2U);
  EXPECT_NE(log[1].find("dog: no observed pose for 0.5 s: holding its body at its last pose (2.45, "
                        "2.00)"),
            std::string::npos)
      << log[1];
  const sst::Snapshot held = sim.world().snapshot();
  EXPECT_NEAR(held.dog.position.x(), 2.45, 1e-6);
  EXPECT_EQ(held.dog.velocity, Vec2::Zero());
  const auto st = tracking.status(1.5);
  ASSERT_EQ(st.size(), 1U);
  EXPECT_EQ(st[0].state, TrackState::kStale);
  EXPECT_NEAR(*st[0].age_s, 1.05, 1e-9);
  EXPECT_EQ(st[0].counters.stale_events, 1U);
  // Seen again.
  tracking.observe("dog", 2.0, {3.0, 2.5}, 0.0, 2.0);
  note(2.0);
  (void)step(sim, tracking, {});
  ASSERT_EQ(log.size(), 3U);
  EXPECT_NE(log[2].find("dog: observed again at (3.00, 2.50)"), std::string::npos) << log[2];
  EXPECT_LT((sim.world().snapshot().dog.position - Vec2(3.0, 2.5)).norm(), 1e-6);
}

}  // namespace
}  // namespace ethoarena::arena
