// Faults in a running system (docs/safety.md, "Faults in a running system"), with real processes on
// loopback DDS (domains 160–163) supervised by the real launcher:
// - a component whose main thread blocks for six heartbeat periods keeps its heartbeat;
// - a paused component (SIGSTOP for three periods) is stale, not dead, and is not killed; one that
//   stays paused is killed as hung after five periods, not before;
// - the distributed SST survives 3 s pauses of the arena, the dog brain and the observer with the
//   in-process report, byte for byte;
// - a distributed SST that lost a component writes a degraded report and exits 1.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/launch/launcher.hpp"
#include "ethoarena/runtime/heartbeat.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/testing/process.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using runtime::Liveness;

// --- one supervised test component ----------------------------------------------------------

launch::LaunchSpec BlockerLaunch(int domain, double heartbeat_period_s, double block_s) {
  launch::LaunchSpec spec;
  spec.domain = domain;
  spec.dds_config = LoopbackUri();
  spec.startup_timeout_s = 30;
  launch::ComponentSpec c;
  c.name = "blocker";
  c.binary = ETHOARENA_TEST_BLOCKER;
  c.binary_path = ETHOARENA_TEST_BLOCKER;
  c.args = {"--heartbeat-period", std::to_string(heartbeat_period_s)};
  c.params = {{"block_s", std::to_string(block_s), {}}};
  c.wait = true;
  spec.components.push_back(c);
  return spec;
}

struct Supervised {
  Supervised(int domain, double period_s, double block_s, const fs::path& dir)
      : launcher(BlockerLaunch(domain, period_s, block_s),
                 {.log = [this](const std::string& line) { log += line + "\n"; }, .log_dir = dir}),
        participant(test_participant(domain)),
        monitor(participant) {}
  // Supervises (the launcher's heartbeat checks run only while it does) until `pred(peer)` holds.
  std::optional<runtime::PeerStatus> until(
      const std::function<bool(const runtime::PeerStatus&)>& pred, std::chrono::seconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline && !launcher.outcome()) {
      if (auto p = monitor.peer("blocker"); p && pred(*p)) return p;
      for (const auto& e : launcher.supervise(50ms))
        exits.push_back(e);
    }
    return std::nullopt;
  }
  // A heartbeat newer than `seq` arrived: the next one is a period away.
  std::optional<runtime::PeerStatus> fresh_heartbeat(std::uint64_t seq) {
    return until([&](const auto& p) { return p.seq > seq && p.liveness == Liveness::kAlive; }, 10s);
  }

  std::string log;
  launch::Launcher launcher;
  runtime::Participant participant;
  runtime::HeartbeatMonitor monitor;
  std::vector<launch::ComponentExit> exits;
};

// The arena waits inside long calls (start-up, a slow peer's ack): its heartbeat must not.
TEST(Faults, MainThreadBlockedForSixHeartbeatPeriodsKeepsItsHeartbeat) {
  const TempDir dir;
  Supervised s(160, 0.5, 3.0, dir.path());  // blocks 3 s = six periods of 0.5 s
  s.launcher.start();
  const auto active =
      s.until([](const auto& p) { return p.state == runtime::LifecycleState::kActive; }, 30s);
  ASSERT_TRUE(active) << s.log;
  const auto active_at = Clock::now();
  // Its first execution, 50 ms after activation, blocks the main thread until active_at + ~3 s.
  std::uint64_t heartbeats = 0;
  std::uint64_t seq = active->seq;
  bool ever_not_alive = false;
  while (Clock::now() < active_at + 2800ms) {
    const auto p = s.monitor.peer("blocker");
    ASSERT_TRUE(p);
    if (p->state == runtime::LifecycleState::kActive && p->liveness != Liveness::kAlive)
      ever_not_alive = true;
    if (p->seq > seq) heartbeats += p->seq - seq;
    seq = p->seq;
    for (const auto& e : s.launcher.supervise(50ms))
      s.exits.push_back(e);
  }
  EXPECT_FALSE(ever_not_alive);
  EXPECT_GE(heartbeats, 4U);  // one per 0.5 s while the main thread slept
  const auto result = s.launcher.run(30s);
  EXPECT_EQ(result.exit_code, 0) << s.log;
  EXPECT_TRUE(result.failures.empty()) << s.log;
  const std::string component_log = read_file(dir.path() / "blocker.log");
  EXPECT_NE(component_log.find("blocking the main thread"), std::string::npos) << component_log;
  EXPECT_NE(component_log.find("unblocked"), std::string::npos) << component_log;
  EXPECT_GE(Clock::now() - active_at, 2900ms);  // it really blocked that long
}

TEST(Faults, PausedComponentIsStaleNotDeadAndOneThatStaysPausedIsKilledAfterFivePeriods) {
  const TempDir dir;
  Supervised s(161, 1.0, 0.0, dir.path());
  s.launcher.start();
  auto hb = s.until([](const auto& p) { return p.state == runtime::LifecycleState::kActive; }, 30s);
  ASSERT_TRUE(hb) << s.log;
  hb = s.fresh_heartbeat(hb->seq);
  ASSERT_TRUE(hb) << s.log;

  // Three periods of SIGSTOP: stale (the heartbeat stops, DDS loses the writer's liveliness) but
  // not dead, and the launcher does not kill it.
  ASSERT_TRUE(s.launcher.kill("blocker", SIGSTOP));
  const auto stopped = Clock::now();
  bool stale = false;
  bool dead = false;
  while (Clock::now() < stopped + 3s) {
    const auto p = s.monitor.peer("blocker");
    stale = stale || (p && p->liveness == Liveness::kStale);
    dead = dead || (p && p->liveness == Liveness::kDead);
    for (const auto& e : s.launcher.supervise(50ms))
      s.exits.push_back(e);
  }
  ASSERT_TRUE(s.launcher.kill("blocker", SIGCONT));
  EXPECT_TRUE(stale);
  EXPECT_FALSE(dead);
  EXPECT_TRUE(s.exits.empty()) << s.log;
  hb = s.fresh_heartbeat(hb->seq);
  ASSERT_TRUE(hb) << "not heard again after SIGCONT\n" << s.log;
  EXPECT_TRUE(s.launcher.running("blocker"));
  EXPECT_TRUE(s.launcher.failures().empty()) << s.log;
  EXPECT_NE(s.log.find("launch: 'blocker' is silent"), std::string::npos) << s.log;
  // The launcher judges at its next supervision step.
  EXPECT_TRUE(s.until(
      [&](const auto&) {
        return s.log.find("launch: 'blocker' is heard again") != std::string::npos;
      },
      5s))
      << s.log;

  // Paused for good: hung, killed once five periods (5 s) passed without a heartbeat.
  hb = s.fresh_heartbeat(hb->seq);
  ASSERT_TRUE(hb) << s.log;
  ASSERT_TRUE(s.launcher.kill("blocker", SIGSTOP));
  const auto hung_from = Clock::now();
  while (s.exits.empty() && Clock::now() < hung_from + 20s) {
    for (const auto& e : s.launcher.supervise(100ms))
      s.exits.push_back(e);
  }
  const auto killed_after = Clock::now() - hung_from;
  ASSERT_EQ(s.exits.size(), 1U) << s.log;
  EXPECT_FALSE(s.exits[0].ok);
  EXPECT_NE(s.exits[0].reason.find("heartbeat lost"), std::string::npos) << s.exits[0].reason;
  EXPECT_NE(s.exits[0].reason.find("hung"), std::string::npos) << s.exits[0].reason;
  // The last heartbeat came just before the SIGSTOP: five periods of 1 s minus what polling and
  // delivery take, and the launcher looks every 100 ms.
  EXPECT_GE(killed_after, 4500ms);
  EXPECT_LT(killed_after, 8s);
  ASSERT_EQ(s.launcher.failures().size(), 1U);
  EXPECT_NE(s.launcher.failures()[0].find("component 'blocker' heartbeat lost"), std::string::npos)
      << s.launcher.failures()[0];
}

// --- the distributed SST --------------------------------------------------------------------

// The standard 14-minute test (8400 lock-step ticks, a few seconds): long enough that every
// process has discovered every other before the first fault.
cli::DistributedSstOptions StandardRun(int domain, const fs::path& out) {
  auto o = standard_options(domain, out);
  o.frames = false;
  o.frame_rate = 0;
  return o;
}

// The launcher logged every component alive: from then on it judges their heartbeats.
bool LauncherSeesAll(cli::SstLaunch& launch) {
  const std::string log = read_file(launch.log_dir() / "launch.log");
  return std::all_of(launch.launcher().spec().components.begin(),
                     launch.launcher().spec().components.end(), [&](const auto& c) {
                       return log.find("launch: '" + c.name + "' is alive") != std::string::npos;
                     });
}

// The arena's clock as the lock-step clients see it (a plain reader: not a lock-step participant).
class SimClock {
 public:
  explicit SimClock(const runtime::Participant& p)
      : topic_(p, runtime::topics::clock_tick),
        reader_(topic_) {}
  // Supervises the launch until a tick at or after `sim_s` was published (and `ready()` holds);
  // false if it ended first.
  bool supervise_until(
      launch::Launcher& launcher, double sim_s, std::chrono::seconds timeout,
      const std::function<bool()>& ready = [] { return true; }) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline && !launcher.outcome()) {
      for (const auto& s : reader_.take(16)) {
        if (s.valid()) seen_s_ = std::max(seen_s_, static_cast<double>(s->sim_time_ns) * 1e-9);
      }
      if (seen_s_ >= sim_s && ready()) return true;
      (void)reader_.wait_for_data(50ms);
      for (const auto& e : launcher.supervise(0ms))
        exits_.push_back(e);
    }
    return false;
  }
  [[nodiscard]] double seen_s() const { return seen_s_; }
  [[nodiscard]] const std::vector<launch::ComponentExit>& exits() const { return exits_; }

 private:
  runtime::Topic<runtime::ClockTick> topic_;
  runtime::Reader<runtime::ClockTick> reader_;
  double seen_s_ = 0;
  std::vector<launch::ComponentExit> exits_;
};

// SIGSTOP for `pause`, supervising all the while, then SIGCONT.
std::vector<launch::ComponentExit> Pause(launch::Launcher& launcher, const std::string& name,
                                         std::chrono::milliseconds pause) {
  std::vector<launch::ComponentExit> exits;
  if (!launcher.kill(name, SIGSTOP)) return {{name, false, "not running"}};
  const auto until = Clock::now() + pause;
  while (Clock::now() < until && !launcher.outcome()) {
    for (const auto& e : launcher.supervise(
             std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now())))
      exits.push_back(e);
  }
  (void)launcher.kill(name, SIGCONT);
  return exits;
}

TEST(FaultsSst, ThreeSecondPausesOfArenaDogBrainAndObserverGiveTheInProcessReport) {
  const fs::path dir = fresh_dir("faults_pauses");
  const auto options = StandardRun(162, dir / "distributed");
  const std::string expected = in_process_report(options, dir / "inprocess");
  const auto participant = test_participant(162);
  SimClock clock(participant);
  cli::SstLaunch launch(options);
  launch.start();
  launch::Launcher& launcher = launch.launcher();
  const std::vector<std::pair<std::string, double>> pauses = {
      {"arena", 150.0}, {"dog_brain", 400.0}, {"observer", 650.0}};
  for (const auto& [name, at_s] : pauses) {
    ASSERT_TRUE(clock.supervise_until(launcher, at_s, 60s, [&] { return LauncherSeesAll(launch); }))
        << "no tick at " << at_s << " s; logs in " << launch.log_dir();
    const auto exits = Pause(launcher, name, 3s);
    EXPECT_TRUE(exits.empty()) << name << ": " << (exits.empty() ? "" : exits[0].reason);
  }
  EXPECT_TRUE(clock.exits().empty());
  const auto result = launch.wait(120s);
  ASSERT_EQ(result.exit_code, 0) << (result.failures.empty() ? "" : result.failures.front())
                                 << "; logs in " << (dir / "distributed" / "logs");
  EXPECT_TRUE(result.failures.empty());
  EXPECT_TRUE(result.degraded.empty());
  EXPECT_EQ(read_file(dir / "distributed" / "report.json"), expected);
  for (const char* f : {"report.txt", "timeline.csv", "plan_view.svg", "states.svg"}) {
    EXPECT_EQ(read_file(dir / "distributed" / f), read_file(dir / "inprocess" / f)) << f;
  }
  // Each pause was long enough to be noticed, and was survived.
  const std::string log = read_file(dir / "distributed" / "logs" / "launch.log");
  for (const auto& [name, at_s] : pauses) {
    EXPECT_NE(log.find("launch: '" + name + "' is silent"), std::string::npos) << name << "\n"
                                                                               << log;
    EXPECT_NE(log.find("launch: '" + name + "' is heard again"), std::string::npos) << name;
  }
  EXPECT_EQ(log.find("heartbeat lost"), std::string::npos) << log;
  EXPECT_EQ(read_file(dir / "distributed" / "logs" / "arena.log").find("the dog is stopped"),
            std::string::npos);
}

TEST(FaultsSst, KilledOwnerDeviceGivesADegradedReportAndExitOne) {
  const fs::path dir = fresh_dir("faults_degraded");
  const auto options = StandardRun(163, dir / "out");
  const auto participant = test_participant(163);
  SimClock clock(participant);
  cli::SstLaunch launch(options);
  launch.start();
  ASSERT_TRUE(clock.supervise_until(launch.launcher(), 200.0, 60s, [&] {
    return LauncherSeesAll(launch);
  })) << launch.log_dir();
  const double killed_at_s = clock.seen_s();
  ASSERT_TRUE(launch.launcher().kill("owner", SIGKILL));
  const auto result = launch.wait(120s);
  EXPECT_EQ(result.exit_code, exit_code::kFailure);
  ASSERT_TRUE(result.report) << (result.failures.empty() ? "" : result.failures.back());
  ASSERT_EQ(result.failures.size(), 1U);
  EXPECT_NE(result.failures[0].find("component 'owner' killed by signal 9"), std::string::npos)
      << result.failures[0];
  ASSERT_EQ(result.degraded.size(), 1U);
  EXPECT_NE(result.degraded[0].find("component 'owner' lost from"), std::string::npos)
      << result.degraded[0];

  const auto report = nlohmann::json::parse(read_file(dir / "out" / "report.json"));
  ASSERT_TRUE(report.contains("degraded")) << report.dump(2);
  const auto& lost = report["degraded"]["components"];
  ASSERT_EQ(lost.size(), 1U) << report["degraded"].dump(2);
  EXPECT_EQ(lost[0]["component"], "owner");
  EXPECT_EQ(lost[0]["until"], "end of run");
  // From its last heartbeat (at most a period before the kill) to the end of the 840 s scenario.
  const double from_s = lost[0]["from"]["sim_s"];
  const double to_s = lost[0]["to"]["sim_s"];
  EXPECT_GE(from_s, 0.0);
  EXPECT_LE(from_s, killed_at_s + 1.0);
  EXPECT_NEAR(to_s, 840.0, 0.15);
  const std::string from_wall = lost[0]["from"]["wall_utc"];
  const std::string to_wall = lost[0]["to"]["wall_utc"];
  EXPECT_EQ(from_wall.size(), std::string("2025-01-01T00:00:00.000Z").size()) << from_wall;
  EXPECT_LT(from_wall, to_wall);  // ISO 8601 UTC: text order is time order
  EXPECT_NE(lost[0]["reason"].get<std::string>().find("no heartbeat"), std::string::npos);

  const std::string text = read_file(dir / "out" / "report.txt");
  EXPECT_NE(text.find("DEGRADED RUN"), std::string::npos) << text;
  EXPECT_NE(text.find("owner      lost from"), std::string::npos) << text;
  EXPECT_NE(text.find(from_wall), std::string::npos) << text;
}

}  // namespace
}  // namespace ethoarena::testing
