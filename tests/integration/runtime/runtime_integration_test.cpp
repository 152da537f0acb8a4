// Real processes (ethoarena-ping, ethoarena-pong, the ethoarena CLI) on the loopback config; every
// test has its own domain id (runtime range 20–39). Waits are on events with deadlines.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>

#include "ethoarena/demo_dds/topics.hpp"
#include "ethoarena/runtime/clock.hpp"
#include "ethoarena/runtime/heartbeat.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/testing/process.hpp"

namespace ethoarena::runtime {
namespace {
using demo_dds::DemoState;
using namespace std::chrono_literals;
using testing::Bin;
using testing::Process;
using testing::TempDir;

class RuntimeIntegration : public ::testing::Test {
 protected:
  std::map<std::string, std::string> Env(int domain) const {
    return {{"CYCLONEDDS_URI", testing::LoopbackUri()},
            {"ETHOARENA_DOMAIN", std::to_string(domain)}};
  }
  std::unique_ptr<Process> Start(int domain, std::vector<std::string> argv,
                                 const std::string& label) {
    return std::make_unique<Process>(std::move(argv), Env(domain), dir_.path(), label);
  }
  static Participant Observer(int domain) {
    return Participant(DomainOptions{.domain_id = domain, .config = testing::LoopbackUri()});
  }
  static bool HasPeer(const std::vector<PeerStatus>& peers, const std::string& name, Liveness l,
                      std::optional<LifecycleState> state = std::nullopt) {
    return std::any_of(peers.begin(), peers.end(), [&](const PeerStatus& p) {
      return p.name == name && p.liveness == l && (!state || p.state == *state);
    });
  }
  TempDir dir_;
};

TEST_F(RuntimeIntegration, PingAndPongDiscoverEachOtherAndExchangeData) {
  constexpr int kDomain = 20;
  auto pong = Start(kDomain, {Bin("ethoarena-pong")}, "pong");
  auto ping = Start(
      kDomain, {Bin("ethoarena-ping"), "--rate", "100", "--param", "count=30", "--run-for", "30"},
      "ping");
  const auto st = ping->wait(40s);
  ASSERT_TRUE(st) << "ping did not finish";
  EXPECT_TRUE(st->exited);
  EXPECT_EQ(st->code, 0) << ping->err();
  EXPECT_NE(ping->out().find("ping: 30 samples"), std::string::npos) << ping->out();
}

TEST_F(RuntimeIntegration, LateJoinerGetsLatestStateOfEveryKey) {
  constexpr int kDomain = 21;
  auto ping = Start(kDomain,
                    {Bin("ethoarena-ping"), "--param", "count=0", "--param", "state_keys=3",
                     "--param", "state_updates=5"},
                    "ping");
  const Participant p = Observer(kDomain);
  HeartbeatMonitor monitor(p);
  // The ping is active (it wrote its state in on_activate) before the reader exists.
  ASSERT_TRUE(monitor.wait_until(
      [](const auto& peers) {
        return HasPeer(peers, "ping", Liveness::kAlive, LifecycleState::kActive);
      },
      15s));
  const Topic<DemoState> topic(p, demo_dds::topics::state);
  const Reader<DemoState> late(topic);
  std::map<std::string, std::uint64_t> latest;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (latest.size() < 3 && std::chrono::steady_clock::now() < deadline) {
    for (const auto& s : late.take()) {
      if (s.valid()) latest[s->id] = s->value;
    }
    if (latest.size() < 3) (void)late.wait_for_data(200ms);
  }
  EXPECT_EQ(latest, (std::map<std::string, std::uint64_t>{{"key0", 5}, {"key1", 5}, {"key2", 5}}));
}

// Dead after five heartbeat periods of silence (the default period is 1 s), never from a DDS lease
// alone: a killed process and a paused one look the same until then.
TEST_F(RuntimeIntegration, KilledWriterIsReportedDeadAfterFivePeriodsAndRestartIsPickedUp) {
  constexpr int kDomain = 22;
  const Participant p = Observer(kDomain);
  HeartbeatMonitor monitor(p);
  auto pong = Start(kDomain, {Bin("ethoarena-pong")}, "pong");
  ASSERT_TRUE(monitor.wait_until(
      [](const auto& peers) { return HasPeer(peers, "pong", Liveness::kAlive); }, 15s));
  const auto killed_at = std::chrono::steady_clock::now();
  pong->signal(SIGKILL);
  ASSERT_TRUE(pong->wait(5s));
  ASSERT_TRUE(monitor.wait_until(
      [](const auto& peers) { return HasPeer(peers, "pong", Liveness::kDead); }, 10s));
  const auto detected = std::chrono::steady_clock::now() - killed_at;
  EXPECT_LT(detected, 6s) << "took " << std::chrono::duration<double>(detected).count() << " s";
  // Its last state is still known: it never said goodbye.
  EXPECT_EQ(monitor.peer("pong")->state, LifecycleState::kActive);

  auto restarted = Start(kDomain, {Bin("ethoarena-pong")}, "pong2");
  ASSERT_TRUE(monitor.wait_until(
      [](const auto& peers) { return HasPeer(peers, "pong", Liveness::kAlive); }, 15s));
  EXPECT_EQ(monitor.peer("pong")->pid, static_cast<std::uint32_t>(restarted->pid()));
}

TEST_F(RuntimeIntegration, SigtermShutsDownCleanlyAndHeartbeatShowsFinalState) {
  constexpr int kDomain = 23;
  const Participant p = Observer(kDomain);
  HeartbeatMonitor monitor(p);
  auto pong = Start(kDomain, {Bin("ethoarena-pong")}, "pong");
  ASSERT_TRUE(monitor.wait_until(
      [](const auto& peers) {
        return HasPeer(peers, "pong", Liveness::kAlive, LifecycleState::kActive);
      },
      15s));
  pong->signal(SIGTERM);
  const auto st = pong->wait(10s);
  ASSERT_TRUE(st);
  EXPECT_TRUE(st->exited);
  EXPECT_EQ(st->code, 0) << pong->err();
  ASSERT_TRUE(monitor.wait_until(
      [](const auto& peers) {
        return std::any_of(peers.begin(), peers.end(), [](const PeerStatus& s) {
          return s.name == "pong" && s.state == LifecycleState::kFinalized;
        });
      },
      5s));
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

TEST_F(RuntimeIntegration, LockstepClockCompletesTicksDeterministically) {
  constexpr int kDomain = 24;
  constexpr int kTicks = 40;
  const auto ping_log = dir_.path() / "ping.ticks";
  const auto pong_log = dir_.path() / "pong.ticks";
  const Participant p = Observer(kDomain);
  LockstepMaster master(p, 25ms, 1s);
  auto pong = Start(
      kDomain,
      {Bin("ethoarena-pong"), "--clock", "lockstep", "--param", "tick_log=" + pong_log.string()},
      "pong");
  auto ping = Start(kDomain,
                    {Bin("ethoarena-ping"), "--clock", "lockstep", "--param", "count=0", "--param",
                     "tick_log=" + ping_log.string()},
                    "ping");
  master.wait_for_participants({"ping", "pong"}, 15s);
  for (int i = 0; i < kTicks; ++i)
    (void)master.step(10s, i == kTicks - 1);
  // The last tick stops both components.
  for (auto* proc : {ping.get(), pong.get()}) {
    const auto st = proc->wait(10s);
    ASSERT_TRUE(st);
    EXPECT_EQ(st->code, 0) << proc->err();
  }
  std::vector<std::string> expected;
  for (int i = 0; i < kTicks; ++i)
    expected.push_back(fmt::format("{} {}", i + 1, 1'000'000'000LL + i * 25'000'000LL));
  EXPECT_EQ(Lines(testing::ReadFile(ping_log)), expected);
  EXPECT_EQ(Lines(testing::ReadFile(pong_log)), expected);
}

TEST_F(RuntimeIntegration, UnknownParameterIsOneClearMessageAndNonZeroExit) {
  auto ping = Start(25, {Bin("ethoarena-ping"), "--param", "speed=3"}, "ping");
  const auto st = ping->wait(10s);
  ASSERT_TRUE(st);
  EXPECT_TRUE(st->exited);
  EXPECT_EQ(st->code, 65);
  const auto err = ping->err();
  EXPECT_NE(err.find("unknown parameter 'speed'"), std::string::npos) << err;
  EXPECT_EQ(Lines(err).size(), 1u) << err;
}

TEST_F(RuntimeIntegration, MalformedYamlNamesFileAndLine) {
  const auto yaml = dir_.path() / "bad.yaml";
  std::ofstream(yaml) << "count: 3\nwarmup: [1,\n";
  auto ping = Start(26, {Bin("ethoarena-ping"), "--params", yaml.string()}, "ping");
  const auto st = ping->wait(10s);
  ASSERT_TRUE(st);
  EXPECT_TRUE(st->exited);
  EXPECT_EQ(st->code, 65);
  const auto err = ping->err();
  EXPECT_NE(err.find(yaml.string() + ":"), std::string::npos) << err;
  EXPECT_NE(err.find("parse error"), std::string::npos) << err;
  EXPECT_EQ(Lines(err).size(), 1u) << err;
}

TEST_F(RuntimeIntegration, UnreadableDdsConfigIsAClearMiddlewareError) {
  auto env = Env(27);
  env["CYCLONEDDS_URI"] = "file://" + (dir_.path() / "missing.xml").string();
  Process ping({Bin("ethoarena-ping")}, env, dir_.path(), "ping");
  const auto st = ping.wait(10s);
  ASSERT_TRUE(st);
  EXPECT_TRUE(st->exited) << "killed by signal " << st->code;
  EXPECT_EQ(st->code, 70);
  const auto err = ping.err();
  EXPECT_NE(err.find("ping: middleware error: dds_create_participant"), std::string::npos) << err;
  EXPECT_NE(err.find("CYCLONEDDS_URI"), std::string::npos) << err;
}

class CliIntegration : public RuntimeIntegration {
 protected:
  // ctest runs each test in its own process, possibly in parallel: one domain per test.
  static int DomainFor(const std::string& test) {
    static const std::map<std::string, int> kDomains = {
        {"TopicListShowsDemoTopicsWithTypes", 28},
        {"TopicEchoPrintsSamplesAsJson", 29},
        {"TopicEchoRawShowsCdrForTypesResolvedFromDiscovery", 30},
        {"TopicHzMeasuresRate", 31},
        {"ComponentListShowsLiveComponentsAndStates", 32},
        {"EchoOfMissingTopicFailsClearly", 33}};
    return kDomains.at(test);
  }
  void SetUp() override {
    kDomain = DomainFor(::testing::UnitTest::GetInstance()->current_test_info()->name());
    pong_ = Start(kDomain, {Bin("ethoarena-pong")}, "pong");
    ping_ = Start(kDomain, {Bin("ethoarena-ping"), "--param", "count=0", "--param", "state_keys=2"},
                  "ping");
    const Participant p = Observer(kDomain);
    HeartbeatMonitor monitor(p);
    ASSERT_TRUE(monitor.wait_until(
        [](const auto& peers) {
          return HasPeer(peers, "ping", Liveness::kAlive, LifecycleState::kActive) &&
                 HasPeer(peers, "pong", Liveness::kAlive, LifecycleState::kActive);
        },
        15s));
  }
  std::pair<int, std::string> Cli(std::vector<std::string> args, const std::string& label) {
    args.insert(args.begin(), Bin("ethoarena"));
    Process cli(std::move(args), Env(kDomain), dir_.path(), label);
    const auto st = cli.wait(20s);
    EXPECT_TRUE(st) << label << " did not finish";
    return {st ? st->code : -1, cli.out() + cli.err()};
  }
  int kDomain = 0;
  std::unique_ptr<Process> pong_;
  std::unique_ptr<Process> ping_;
};

TEST_F(CliIntegration, TopicListShowsDemoTopicsWithTypes) {
  const auto [code, out] = Cli({"topic", "list", "--timeout", "2"}, "list");
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("ethoarena/demo/ping   ethoarena::demo::Ping"), std::string::npos) << out;
  EXPECT_NE(out.find("ethoarena/demo/state  ethoarena::demo::DemoState"), std::string::npos)
      << out;
  EXPECT_NE(out.find("ethoarena/heartbeat   ethoarena::runtime::Heartbeat"), std::string::npos)
      << out;
}

TEST_F(CliIntegration, TopicEchoPrintsSamplesAsJson) {
  const auto [code, out] = Cli({"topic", "echo", "ethoarena/demo/state", "-n", "2"}, "echo");
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find(R"({"id":"key0","source":"ping","value":1})"), std::string::npos) << out;
  EXPECT_NE(out.find(R"({"id":"key1","source":"ping","value":1})"), std::string::npos) << out;
}

TEST_F(CliIntegration, TopicEchoRawShowsCdrForTypesResolvedFromDiscovery) {
  const auto [code, out] =
      Cli({"topic", "echo", "--raw", "ethoarena/demo/ping", "-n", "1"}, "echo-raw");
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("[24 bytes] 00010000"), std::string::npos) << out;
}

TEST_F(CliIntegration, TopicHzMeasuresRate) {
  const auto [code, out] =
      Cli({"topic", "hz", "ethoarena/demo/ping", "--duration", "2.5", "--json"}, "hz");
  EXPECT_EQ(code, 0) << out;
  const auto pos = out.rfind("\"rate_hz\":");
  ASSERT_NE(pos, std::string::npos) << out;
  const double rate = std::stod(out.substr(pos + 10));
  EXPECT_NEAR(rate, 20.0, 3.0) << out;
}

TEST_F(CliIntegration, ComponentListShowsLiveComponentsAndStates) {
  const auto [code, out] =
      Cli({"component", "list", "--wait-for", "ping", "--wait-for", "pong"}, "components");
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("ping  active        alive"), std::string::npos) << out;
  EXPECT_NE(out.find("pong  active        alive"), std::string::npos) << out;
}

TEST_F(CliIntegration, EchoOfMissingTopicFailsClearly) {
  const auto [code, out] = Cli({"topic", "echo", "no/such/topic", "--timeout", "0.5"}, "missing");
  EXPECT_EQ(code, 70) << out;
  EXPECT_NE(out.find("no writer of topic 'no/such/topic'"), std::string::npos) << out;
}

}  // namespace
}  // namespace ethoarena::runtime
