#include "ethoarena/runtime/liveness.hpp"

#include <gtest/gtest.h>

namespace ethoarena::runtime {
namespace {
using namespace std::chrono_literals;

class LivenessTrackerTest : public ::testing::Test {
 protected:
  LivenessTracker tracker;
  LivenessTracker::Clock::time_point t0 = LivenessTracker::Clock::now();
};

TEST_F(LivenessTrackerTest, UnknownPeerIsDead) {
  EXPECT_EQ(tracker.liveness("x", t0), Liveness::kDead);
}

TEST_F(LivenessTrackerTest, AgeMovesAliveToStaleToDead) {
  tracker.on_sample("a", 11, 500ms, t0);
  EXPECT_EQ(tracker.liveness("a", t0 + 100ms), Liveness::kAlive);
  EXPECT_EQ(tracker.liveness("a", t0 + 1400ms), Liveness::kStale);  // > 2.5 periods
  EXPECT_EQ(tracker.liveness("a", t0 + 2600ms), Liveness::kDead);   // > 5 periods
  tracker.on_sample("a", 11, 500ms, t0 + 3s);
  EXPECT_EQ(tracker.liveness("a", t0 + 3100ms), Liveness::kAlive);
}

// Over DDS a paused process looks exactly like a killed one: a lost writer is stale, and dead only
// after five periods of silence like any other peer, so a short pause is survived.
TEST_F(LivenessTrackerTest, WriterLossIsStaleAndOnlyForThatWriterDeadAfterFivePeriods) {
  tracker.on_sample("a", 11, 500ms, t0);
  tracker.on_sample("b", 22, 500ms, t0);
  tracker.on_writer_not_alive(11);
  EXPECT_EQ(tracker.liveness("a", t0), Liveness::kStale);
  EXPECT_EQ(tracker.liveness("b", t0), Liveness::kAlive);
  EXPECT_EQ(tracker.liveness("a", t0 + 2400ms), Liveness::kStale);  // < 5 periods
  EXPECT_EQ(tracker.liveness("a", t0 + 2600ms), Liveness::kDead);   // > 5 periods
}

TEST_F(LivenessTrackerTest, PausedPeerIsAliveAgainWhenItsSamplesResume) {
  tracker.on_sample("a", 11, 1s, t0);
  tracker.on_writer_not_alive(11);  // liveliness lease expired during a 3 s SIGSTOP
  EXPECT_EQ(tracker.liveness("a", t0 + 3s), Liveness::kStale);
  tracker.on_sample("a", 11, 1s, t0 + 3s);  // SIGCONT: the same writer speaks again
  EXPECT_EQ(tracker.liveness("a", t0 + 3s), Liveness::kAlive);
}

TEST_F(LivenessTrackerTest, FinalSampleThenWriterGoneIsDeadAtOnce) {
  tracker.on_sample("a", 11, 1s, t0, /*last_word=*/true);
  EXPECT_EQ(tracker.liveness("a", t0), Liveness::kAlive);
  tracker.on_writer_not_alive(11);
  EXPECT_EQ(tracker.liveness("a", t0), Liveness::kDead);
}

TEST_F(LivenessTrackerTest, RestartedWriterIsAliveAgainAndOldWriterLossIgnored) {
  tracker.on_sample("a", 11, 500ms, t0);
  tracker.on_writer_not_alive(11);
  tracker.on_sample("a", 33, 500ms, t0 + 1s);  // new process, new writer
  EXPECT_EQ(tracker.liveness("a", t0 + 1s), Liveness::kAlive);
  tracker.on_writer_not_alive(11);  // a late report about the old writer
  EXPECT_EQ(tracker.liveness("a", t0 + 1s), Liveness::kAlive);
}

TEST_F(LivenessTrackerTest, DeadlineMissedIsStaleUntilNextSample) {
  // Cyclone 0.10.2: after a missed deadline the instance may never turn NOT_ALIVE; the age still
  // works.
  tracker.on_sample("a", 11, 500ms, t0);
  tracker.on_deadline_missed("a");
  EXPECT_EQ(tracker.liveness("a", t0 + 10ms), Liveness::kStale);
  EXPECT_EQ(tracker.liveness("a", t0 + 3s), Liveness::kDead);
  tracker.on_sample("a", 11, 500ms, t0 + 3s);
  EXPECT_EQ(tracker.liveness("a", t0 + 3s), Liveness::kAlive);
}

TEST_F(LivenessTrackerTest, InstanceNotAliveIsStaleUnlessThePeerSaidGoodbye) {
  tracker.on_sample("a", 11, 500ms, t0);
  tracker.on_instance_not_alive("a");  // e.g. DDS dropped a paused participant
  EXPECT_EQ(tracker.liveness("a", t0), Liveness::kStale);
  EXPECT_EQ(tracker.liveness("a", t0 + 2600ms), Liveness::kDead);
  tracker.on_sample("b", 22, 500ms, t0, /*last_word=*/true);
  tracker.on_instance_not_alive("b");  // finalized, then its writer was deleted
  EXPECT_EQ(tracker.liveness("b", t0), Liveness::kDead);
}

TEST_F(LivenessTrackerTest, ShortPeriodsUseMinimumStaleTime) {
  tracker.on_sample("fast", 1, 10ms, t0);
  EXPECT_EQ(tracker.liveness("fast", t0 + 100ms), Liveness::kAlive);
  EXPECT_EQ(tracker.liveness("fast", t0 + 600ms), Liveness::kDead);
}

}  // namespace
}  // namespace ethoarena::runtime
