// The arena's Intelligent Space mode as a real process on real DDS (domains 130-132): the test is
// the positioning system, publishing observed poses of the dog the way the vision adapter does, and
// watches what the arena makes of them on its authoritative pose topic and its tracking status.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <thread>

#include "ethoarena/ispace_dds/topics.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "ethoarena/testing/process.hpp"

namespace ethoarena::testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

class ArenaTracking : public ::testing::Test {
 protected:
  void SetUp() override {
    // One episode, nobody scripted at the start: the arena starts as soon as the dog is seen.
    std::ofstream(dir_.path() / "empty.scenario") << "duration 0:40\nepisode 1 0:00 dog alone\n"
                                                     "0:30 owner passive\n";
  }
  void TearDown() override {
    if (HasFailure() && arena_) std::cerr << "---- arena\n" << arena_->output() << "\n";
  }

  void use_domain(int domain) {
    domain_ = domain;
    participant_.emplace(runtime::DomainOptions{.domain_id = domain, .config = LoopbackUri()});
    observed_topic_.emplace(*participant_, ispace_dds::topics::kObservedPose, sst_dds::topics::pose.qos,
                            runtime::TopicType<sst_dds::DevicePose>::descriptor());
    observed_writer_.emplace(*observed_topic_);
    pose_topic_.emplace(*participant_, sst_dds::topics::pose);
    poses_.emplace(*pose_topic_);
    pose_v2_topic_.emplace(*participant_, sst_dds::topics::pose_v2);
    poses_v2_.emplace(*pose_v2_topic_);
    tracking_topic_.emplace(*participant_, ispace_dds::topics::tracking);
    tracking_.emplace(*tracking_topic_);
  }

  Process& start_arena(std::vector<std::string> params) {
    std::vector<std::string> args{Bin("ethoarena-arena"),
                                  "--domain",
                                  std::to_string(domain_),
                                  "--dds-config",
                                  LoopbackUri(),
                                  "--name",
                                  "arena"};
    std::map<std::string, std::string> values{
        {"sync", "realtime"},
        {"frame_rate", "0"},
        {"scenario", (dir_.path() / "empty.scenario").string()}};
    for (const auto& p : params)
      values[p.substr(0, p.find('='))] = p.substr(p.find('=') + 1);
    for (const auto& [k, v] : values)
      args.insert(args.end(), {"--param", k + "=" + v});
    arena_ =
        std::make_unique<Process>(args, std::map<std::string, std::string>{}, dir_.path(), "arena");
    return *arena_;
  }

  /// One observed pose of the dog, as the vision adapter publishes it (capture time in `time`).
  void observe(double x, double y, double heading) {
    last_observed_x_ = x;
    sst_dds::DevicePose p{};
    runtime::copy_bounded(p.id, "dog");
    p.x = x;
    p.y = y;
    p.heading = heading;
    p.in_room = true;
    p.time = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
    observed_writer_->write(p);
  }

  /// Publishes the dog at 20 Hz along `path(t)` (t in seconds since the call) until `until(arena
  /// dog pose)` holds or `timeout`; returns whether it held.
  bool drive(const std::function<std::pair<double, double>(double)>& path,
             const std::function<bool(const sst_dds::DevicePose&)>& until,
             std::chrono::seconds timeout) {
    const auto start = Clock::now();
    auto next = start;
    while (Clock::now() - start < timeout) {
      const double t = std::chrono::duration<double>(Clock::now() - start).count();
      const auto [x, y] = path(t);
      observe(x, y, 0.0);
      next += 50ms;  // the adapter's rate: the pace of a data source, not a synchronisation
      while (Clock::now() < next) {
        for (const auto& s : poses_->take()) {
          if (s.valid() && sst_dds::view(s->id) == "dog" && until(s.data())) return true;
        }
        (void)poses_->wait_for_data(next - Clock::now());
      }
    }
    return false;
  }

  /// Waits for a TrackedBody sample satisfying `pred`.
  std::optional<ispace_dds::TrackedBody> wait_tracking(
      const std::function<bool(const ispace_dds::TrackedBody&)>& pred,
      std::chrono::seconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      for (const auto& s : tracking_->take()) {
        if (s.valid() && pred(s.data())) return s.data();
      }
      (void)tracking_->wait_for_data(deadline - Clock::now());
    }
    return std::nullopt;
  }

  /// Waits until the arena's stderr contains `text`, while its tracking status keeps arriving.
  bool wait_log(const std::string& text, std::chrono::seconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      if (arena_->err().find(text) != std::string::npos) return true;
      (void)tracking_->take();
      (void)tracking_->wait_for_data(200ms);  // status every 0.5 s: a log line has a sample too
    }
    return arena_->err().find(text) != std::string::npos;
  }

  TempDir dir_;
  int domain_ = 130;
  double last_observed_x_ = 0.0;
  std::optional<runtime::Participant> participant_;
  std::optional<runtime::Topic<sst_dds::DevicePose>> observed_topic_;
  std::optional<runtime::Writer<sst_dds::DevicePose>> observed_writer_;
  std::optional<runtime::Topic<sst_dds::DevicePose>> pose_topic_;
  std::optional<runtime::Reader<sst_dds::DevicePose>> poses_;
  std::optional<runtime::Topic<sst_dds::DevicePoseV2>> pose_v2_topic_;
  std::optional<runtime::Reader<sst_dds::DevicePoseV2>> poses_v2_;
  std::optional<runtime::Topic<ispace_dds::TrackedBody>> tracking_topic_;
  std::optional<runtime::Reader<ispace_dds::TrackedBody>> tracking_;
  std::unique_ptr<Process> arena_;
};

TEST_F(ArenaTracking, TheDogFollowsItsObservedPosesIsHeldWhenTheyStopAndFollowsAgain) {
  use_domain(130);
  const auto wall_ns = [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
  };
  const std::int64_t started_ns = wall_ns();
  start_arena({"tracked=dog", "track_timeout_s=0.5"});
  // Walking along y = 2.5 at 0.5 m/s from x = 2: the arena's dog (which no dog brain commands, so a
  // simulated one would stand at its start, x ≈ 2.4) goes along, at the observed speed.
  const auto walk = [](double t) { return std::pair{2.0 + 0.5 * t, 2.5}; };
  sst_dds::DevicePose seen{};
  ASSERT_TRUE(drive(
      walk,
      [&](const sst_dds::DevicePose& p) {
        seen = p;
        return p.x > 3.2;
      },
      20s));
  EXPECT_NEAR(seen.y, 2.5, 0.01);
  EXPECT_NEAR(seen.vx, 0.5, 0.05);
  EXPECT_NEAR(seen.vy, 0.0, 0.05);
  // v2 of the arena's poses: World time (0.1 s per step) and the wall clock it was computed at.
  std::optional<sst_dds::DevicePoseV2> v2;
  for (const auto& s : poses_v2_->take()) {
    if (s.valid() && sst_dds::view(s->id) == "dog") v2 = s.data();
  }
  ASSERT_TRUE(v2.has_value());
  EXPECT_NEAR(v2->sim_time, 0.1 * static_cast<double>(v2->step), 1e-9);
  EXPECT_GE(v2->capture_time_ns, started_ns);
  EXPECT_LE(v2->capture_time_ns, wall_ns());
  const auto fresh = wait_tracking(
      [](const ispace_dds::TrackedBody& t) { return t.state == 1 && t.received > 10; }, 5s);
  ASSERT_TRUE(fresh.has_value());
  EXPECT_EQ(std::string(fresh->id), "dog");
  EXPECT_EQ(std::string(fresh->component), "arena");
  EXPECT_EQ(fresh->rejected, 0U);

  // The tag is lost: reported once, the body held where it was last seen, standing.
  const double last_x = last_observed_x_;
  const auto stale =
      wait_tracking([](const ispace_dds::TrackedBody& t) { return t.state == 2; }, 5s);
  ASSERT_TRUE(stale.has_value());
  EXPECT_EQ(stale->stale_events, 1U);
  EXPECT_GE(stale->age_s, 0.5);
  EXPECT_NEAR(stale->x, last_x, 0.03);
  EXPECT_DOUBLE_EQ(stale->vx, 0.0);
  EXPECT_NE(
      arena_->err().find("dog: no observed pose for 0.5 s: holding its body at its last pose"),
      std::string::npos)
      << arena_->err();
  (void)poses_->take();
  std::optional<sst_dds::DevicePose> first;
  int held = 0;
  const auto until = Clock::now() + 1s;
  while (Clock::now() < until && held < 5) {
    for (const auto& s : poses_->take()) {
      if (!s.valid() || sst_dds::view(s->id) != "dog") continue;
      if (!first) first = s.data();
      EXPECT_DOUBLE_EQ(s->x, first->x);
      EXPECT_DOUBLE_EQ(s->vx, 0.0);
      ++held;
    }
    (void)poses_->wait_for_data(until - Clock::now());
  }
  EXPECT_GE(held, 5);
  EXPECT_TRUE(arena_->running());

  // Seen again somewhere else: followed again.
  ASSERT_TRUE(drive(
      [](double) {
        return std::pair{4.0, 3.0};
      },
      [](const sst_dds::DevicePose& p) { return std::hypot(p.x - 4.0, p.y - 3.0) < 0.01; }, 10s));
  EXPECT_TRUE(wait_log("dog: observed again at (4.00, 3.00)", 5s)) << arena_->err();
  EXPECT_EQ(arena_->stop(), 0);
}

TEST_F(ArenaTracking, TheTestWaitsForTheFirstObservedPoseThenStartsWithTheBodyHeld) {
  use_domain(131);
  start_arena({"tracked=dog", "track_start_timeout_s=1"});
  const auto waiting =
      wait_tracking([](const ispace_dds::TrackedBody& t) { return t.state == 0; }, 10s);
  ASSERT_TRUE(waiting.has_value());
  EXPECT_DOUBLE_EQ(waiting->age_s, -1.0);
  EXPECT_TRUE(wait_log("no observed pose of dog yet: the test starts with them held", 10s));
  EXPECT_NE(arena_->err().find("waiting up to 1 s for the first observed pose of dog"),
            std::string::npos);
  // The World runs: poses come with a growing time, the dog standing where it started.
  std::optional<sst_dds::DevicePose> first;
  std::optional<sst_dds::DevicePose> later;
  const auto deadline = Clock::now() + 10s;
  while (Clock::now() < deadline && !later) {
    for (const auto& s : poses_->take()) {
      if (!s.valid() || sst_dds::view(s->id) != "dog") continue;
      if (!first)
        first = s.data();
      else if (s->time > first->time + 0.5)
        later = s.data();
    }
    (void)poses_->wait_for_data(deadline - Clock::now());
  }
  ASSERT_TRUE(later.has_value());
  EXPECT_DOUBLE_EQ(later->x, first->x);
  EXPECT_DOUBLE_EQ(later->y, first->y);
  EXPECT_EQ(arena_->stop(), 0);
}

TEST_F(ArenaTracking, BadTrackingParametersAreClearErrors) {
  use_domain(132);
  struct Case {
    std::vector<std::string> params;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"tracked=dog,robot"},
       "tracked: 'robot' is not a body of the arena (known: dog, owner, "
       "stranger, toy)"},
      {{"tracked=dog", "sync=lockstep"}, "tracked bodies need sync realtime"},
      {{"tracked=dog", "observed_pose_topic=ethoarena/sst/pose"},
       "observed_pose_topic ethoarena/sst/pose is the arena's own pose topic"},
  };
  for (const auto& c : cases) {
    Process& arena = start_arena(c.params);
    const auto status = arena.wait(20s);
    ASSERT_TRUE(status.has_value());
    EXPECT_TRUE(status->exited);
    EXPECT_NE(status->code, 0);
    EXPECT_NE(arena.err().find(c.message), std::string::npos) << arena.err();
  }
}

}  // namespace
}  // namespace ethoarena::testing
