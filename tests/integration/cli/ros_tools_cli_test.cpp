// The ROS 2-like tools as a user runs them, against real components on real DDS (loopback config,
// domain 232; one test holds every check that needs components, so nothing else shares the domain):
// `topic info` (type, writers and readers with their QoS), `topic hz` (with the standard deviation
// of the gaps), `record --all` (every recordable topic seen, the Intelligent Space's among them),
// `bag info` (duration, topics, types, counts), a recording path that cannot be written failing at
// once, `replay --topics` and its progress on a terminal (a pty); `topic pub` (domain 160) received
// by `topic echo` processes.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "ethoarena/recording/format.hpp"
#include "ethoarena/testing/process.hpp"
#include "ethoarena/testing/pty.hpp"
#include "ethoarena/testing/udp_port.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

struct Result {
  int code = -1;
  std::string out;
  std::string err;
};

class RosTools : public ::testing::Test {
 protected:
  std::unique_ptr<Process> Component(const std::string& binary, std::vector<std::string> args) {
    args.insert(args.begin(), Bin(binary));
    args.insert(args.end(), {"--domain", domain_, "--dds-config", LoopbackUri()});
    return std::make_unique<Process>(args, std::map<std::string, std::string>{}, dir_.path(),
                                     binary);
  }
  Result Cli(std::vector<std::string> args, const std::string& label,
             std::chrono::seconds timeout = 60s) {
    args.insert(args.begin(), Bin("ethoarena"));
    Process p(args, {{"ETHOARENA_DOMAIN", domain_}, {"CYCLONEDDS_URI", LoopbackUri()}}, dir_.path(),
              label);
    Result r;
    if (const auto st = p.wait(timeout); st && st->exited) r.code = st->code;
    r.out = p.out();
    r.err = p.err();
    return r;
  }
  // `component list --wait-for NAME`: returns once the component's heartbeat is alive.
  void WaitAlive(const std::string& name) {
    const Result r = Cli({"component", "list", "--wait-for", name, "--timeout", "30"}, "wait");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  fs::path Path(const std::string& name) const { return dir_.path() / name; }
  TempDir dir_;
  std::string domain_;
};

TEST_F(RosTools, InfoHzRecordAllBagInfoAndReplayTopicsOnRealComponents) {
  domain_ = "232";
  // pong heartbeats at 20 Hz and reads the ping topic; robot-sim publishes an Intelligent Space
  // topic (its state, 100 Hz).
  const auto pong = Component("ethoarena-pong", {"--heartbeat-period", "0.05"});
  const auto sim =
      Component("ethoarena-robot-sim", {"--udp", "127.0.0.1:" + std::to_string(FreeUdpPort())});
  WaitAlive("pong");
  WaitAlive("robot_sim");
  {
    // pong writes its heartbeat (transient-local) and reads the ping topic.
    const Result hb = Cli({"topic", "info", "ethoarena/heartbeat", "--json"}, "info");
    ASSERT_EQ(hb.code, 0) << hb.err;
    const auto j = nlohmann::json::parse(hb.out);
    EXPECT_EQ(j.at("types"), nlohmann::json::array({"ethoarena::runtime::Heartbeat"}));
    ASSERT_GE(j.at("writers").size(), 1U);
    EXPECT_NE(j["writers"][0].at("qos").get<std::string>().find("transient"), std::string::npos)
        << j.dump();
    const Result ping = Cli({"topic", "info", "ethoarena/demo/ping"}, "info_ping");
    ASSERT_EQ(ping.code, 0) << ping.err;
    EXPECT_NE(ping.out.find("Writer count: 0\nReader count: 1\n"), std::string::npos) << ping.out;
    EXPECT_NE(ping.out.find("\nReader\n  participant "), std::string::npos) << ping.out;
    const Result none = Cli({"topic", "info", "no/such/topic", "--timeout", "0.5"}, "info_none");
    EXPECT_EQ(none.code, 1);
    EXPECT_NE(none.err.find("no writer or reader of 'no/such/topic'"), std::string::npos);
  }
  {
    const Result r =
        Cli({"topic", "hz", "ethoarena/heartbeat", "--window", "1", "--duration", "1.2", "--json"},
            "hz");
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream in(r.out);
    std::string line;
    ASSERT_TRUE(std::getline(in, line)) << r.out;
    const auto j = nlohmann::json::parse(line);
    // 20 Hz (pong) + 1 Hz (robot-sim) announced; one window's measured rate is near that.
    EXPECT_GT(j.at("rate_hz").get<double>(), 10.0);
    EXPECT_LT(j.at("rate_hz").get<double>(), 30.0);
    ASSERT_TRUE(j.contains("std_dev_gap_s")) << line;
    EXPECT_GE(j["std_dev_gap_s"].get<double>(), 0.0);
    EXPECT_LT(j["std_dev_gap_s"].get<double>(), j.at("max_gap_s").get<double>());
    const Result text = Cli(
        {"topic", "hz", "ethoarena/heartbeat", "--window", "0.5", "--duration", "0.6"}, "hz_text");
    EXPECT_NE(text.out.find("std dev"), std::string::npos) << text.out;
  }
  // `record --all` picks up every recordable topic with a writer — the heartbeat, and the
  // Intelligent Space's robot-simulator state (refused before) — and `bag info` tells what the
  // file holds: its counts agree with the file read independently.
  const Result rec = Cli({"record", "--all", "--discovery", "2", "--duration", "1.5", "--out",
                          Path("all.rec").string()},
                         "record");
  ASSERT_EQ(rec.code, 0) << rec.err;
  const Result info = Cli({"bag", "info", Path("all.rec").string(), "--json"}, "bag");
  ASSERT_EQ(info.code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  const recording::Recording file = recording::read_recording_file(Path("all.rec"));
  std::map<std::string, std::uint64_t> counted;
  for (const auto& s : file.samples)
    ++counted[file.topics.at(s.topic).name];
  std::map<std::string, std::string> types;
  for (const auto& t : j.at("topics")) {
    types[t.at("topic")] = t.at("type");
    EXPECT_EQ(t.at("count").get<std::uint64_t>(), counted[t.at("topic")]) << t.dump();
  }
  EXPECT_EQ(types["ethoarena/heartbeat"], "ethoarena::runtime::Heartbeat");
  EXPECT_EQ(types["ethoarena/ispace/sim/robot"], "ethoarena::ispace::RobotState") << info.out;
  EXPECT_GT(counted["ethoarena/ispace/sim/robot"], 0U);
  EXPECT_EQ(j.at("samples").get<std::size_t>(), file.samples.size());
  EXPECT_GE(j.at("duration_s").get<double>(), 0.0);
  EXPECT_LE(j.at("duration_s").get<double>(), 5.0);
  // replay --topics: only the named topic is sent (and an unknown one is refused by name).
  const Result one = Cli(
      {"replay", Path("all.rec").string(), "--rate", "0", "--topics", "ethoarena/ispace/sim/robot"},
      "replay");
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_NE(one.out.find("replayed " + std::to_string(counted["ethoarena/ispace/sim/robot"]) +
                         " samples"),
            std::string::npos)
      << one.out;
  {
    // On a terminal `replay --loop --topics` shows where it is within each pass (not only a line
    // per pass); Ctrl-C ends it. The recording lasts about 1.5 s, replayed 4 times as fast.
    Pty pty;
    Process loop({Bin("ethoarena"), "replay", Path("all.rec").string(), "--loop", "--rate", "4",
                  "--topics", "ethoarena/ispace/sim/robot"},
                 {{"ETHOARENA_DOMAIN", domain_}, {"CYCLONEDDS_URI", LoopbackUri()}}, dir_.path(),
                 "replay_loop", pty.slave_path());
    const std::regex within_second_pass(
        R"(replay: pass 2: [0-9.]+ s of [0-9.]+ s recorded, [0-9]+ of [0-9]+ samples)");
    EXPECT_TRUE(pty.read_until(
        [&](const std::string& t) { return std::regex_search(t, within_second_pass); }, 30s))
        << pty.text();
    EXPECT_NE(pty.text().find("replay: pass 1 done ("), std::string::npos) << pty.text();
    loop.signal(SIGINT);
    EXPECT_TRUE(loop.wait(10s).has_value());
    // -q: nothing on the terminal, not even the summary.
    Pty quiet_pty;
    Process quiet({Bin("ethoarena"), "-q", "replay", Path("all.rec").string(), "--rate", "0",
                   "--topics", "ethoarena/ispace/sim/robot"},
                  {{"ETHOARENA_DOMAIN", domain_}, {"CYCLONEDDS_URI", LoopbackUri()}}, dir_.path(),
                  "replay_quiet", quiet_pty.slave_path());
    const auto st = quiet.wait(30s);
    ASSERT_TRUE(st && st->exited);
    EXPECT_EQ(st->code, 0);
    (void)quiet_pty.read_until([](const std::string&) { return false; }, 1s);
    EXPECT_EQ(quiet_pty.text(), "");
  }
  const Result unknown = Cli({"replay", Path("all.rec").string(), "--topics", "no/such"}, "bad");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("'no/such' is not in the recording"), std::string::npos)
      << unknown.err;
}

// `topic pub` in one process, `topic echo` in others: each echo receives exactly the values given
// — a keyed state (a pose), an operator command (sent three times at a rate), a live profile
// change and an enum field —, and the writer has the topic's QoS (echo's reader copies the
// writer's and prints it). Bad samples are refused before anything joins DDS.
TEST_F(RosTools, PubSendsExactlyTheGivenValuesToEchoProcesses) {
  domain_ = "160";
  struct Case {
    std::string topic;
    std::string json;
    // The writer's reliability, durability, liveliness and lifespan as echo prints them (its own
    // depth is 64): the topic's preset.
    std::string qos;
    int times = 1;
  };
  const std::vector<Case> cases{
      {"ethoarena/sst/pose",
       R"({"id":"stranger","kind":1,"x":1.25,"y":-0.5,"heading":3.0,"vx":0.125,"vy":0,"in_room":true,"step":42,"time":4.2})",
       "reliable keep-last 64 transient-local liveliness 2000ms\n"},
      {"ethoarena/sst/device/operator", R"({"id":"owner","seq":9,"command":"walk_to 3.0,2.5"})",
       "reliable keep-last 64 volatile lifespan 300ms\n", 3},
      {"ethoarena/sst/dog/profile",
       R"({"id":"dog","anxiety":0.75,"acceptance":0.25,"attachment":0.5})",
       "reliable keep-last 64 transient-local\n"},
      {"ethoarena/sst/world", R"({"tick":7,"phase":"PHASE_FINAL","episode":3})",
       "reliable keep-last 64 transient-local liveliness 2000ms\n"},
  };
  std::vector<std::unique_ptr<Process>> echoes;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    echoes.push_back(std::make_unique<Process>(
        std::vector<std::string>{Bin("ethoarena"), "topic", "echo", cases[i].topic, "-n",
                                 std::to_string(cases[i].times), "--timeout", "30"},
        std::map<std::string, std::string>{{"ETHOARENA_DOMAIN", domain_},
                                           {"CYCLONEDDS_URI", LoopbackUri()}},
        dir_.path(), "echo" + std::to_string(i)));
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Result r = Cli({"topic", "pub", cases[i].topic, cases[i].json, "--times",
                          std::to_string(cases[i].times), "--rate", "20", "--wait-matched", "20"},
                         "pub" + std::to_string(i));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("publishing #" + std::to_string(cases[i].times) + ": "), std::string::npos)
        << r.out;
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto st = echoes[i]->wait(30s);
    ASSERT_TRUE(st && st->exited) << cases[i].topic;
    EXPECT_EQ(st->code, 0) << echoes[i]->err();
    std::istringstream out(echoes[i]->out());
    std::string line;
    int lines = 0;
    while (std::getline(out, line)) {
      ++lines;
      EXPECT_EQ(nlohmann::json::parse(line), nlohmann::json::parse(cases[i].json)) << line;
    }
    EXPECT_EQ(lines, cases[i].times) << echoes[i]->out();
    EXPECT_NE(echoes[i]->err().find(cases[i].qos), std::string::npos) << echoes[i]->err();
  }
  // Refused before DDS: exit 65 naming the field, 2 for an unknown topic or a bad option.
  const Result missing =
      Cli({"topic", "pub", "ethoarena/sst/device/operator", R"({"id":"owner","seq":1})"}, "bad1");
  EXPECT_EQ(missing.code, 65);
  EXPECT_NE(missing.err.find("ethoarena::sst::OperatorCommand sample: field 'command': missing"),
            std::string::npos)
      << missing.err;
  const Result wrong =
      Cli({"topic", "pub", "ethoarena/sst/world", R"({"tick":1,"phase":"PHASE_LATE","episode":1})"},
          "bad2");
  EXPECT_EQ(wrong.code, 65);
  EXPECT_NE(wrong.err.find("field 'phase': expected one of PHASE_INITIAL"), std::string::npos)
      << wrong.err;
  const Result syntax = Cli({"topic", "pub", "ethoarena/sst/world", "{\"tick\":"}, "bad3");
  EXPECT_EQ(syntax.code, 65);
  EXPECT_NE(syntax.err.find("parse error at line 1"), std::string::npos) << syntax.err;
  const Result unknown = Cli({"topic", "pub", "no/such/topic", "{}"}, "bad4");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("name its type with --type"), std::string::npos) << unknown.err;
  const Result rate =
      Cli({"topic", "pub", "ethoarena/sst/world", cases[3].json, "--rate", "0"}, "bad5");
  EXPECT_EQ(rate.code, 2) << rate.err;
}

// A path that cannot be written fails before the recording starts (not after --duration).
TEST_F(RosTools, UnwritableRecordingPathFailsAtOnce) {
  domain_ = "232";  // never joined: the path is checked first
  const auto started = std::chrono::steady_clock::now();
  const Result r = Cli({"record", "-t", "ethoarena/heartbeat", "--duration", "120", "--out",
                        Path("missing/dir/x.rec").string()},
                       "record", 20s);
  EXPECT_EQ(r.code, 74) << r.err;
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_LT(std::chrono::steady_clock::now() - started, 20s);
  const Result all = Cli({"record", "--all", "--out", Path("missing/x.rec").string()}, "all", 20s);
  EXPECT_EQ(all.code, 74) << all.err;
}

}  // namespace
}  // namespace ethoarena::testing
