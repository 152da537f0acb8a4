// The `ethoarena` verbs as a user runs them: exit codes, files written, and values that come from
// the references (the reference implementation's FRIQ trace in tests/data/friq, dissertation Tables 4-5) or from the FIVE formula.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "ethoarena/testing/cli_run.hpp"
#include "ethoarena/testing/process.hpp"
#include "ethoarena/testing/udp_port.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;

using Result = CliResult;

class CliTest : public ::testing::Test {
 protected:
  Result Run(std::vector<std::string> args, const std::string& label = "cli") {
    return RunEthoarena(std::move(args), dir_.path(), label, {{"ETHOARENA_DOMAIN", "190"}});
  }
  static std::string Data(const std::string& relative) { return TestData(relative); }
  static std::vector<std::string> Lines(const fs::path& file) {
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) lines.push_back(line);
    }
    return lines;
  }
  fs::path Out(const std::string& name) const { return dir_.path() / name; }
  TempDir dir_;
};

TEST_F(CliTest, HelpListsEveryVerb) {
  const Result r = Run({"--help"});
  EXPECT_EQ(r.code, 0);
  for (const char* verb : {"five", "friq", "sst", "topic", "component", "launch", "record", "replay"}) {
    EXPECT_NE(r.out.find(verb), std::string::npos) << verb;
  }
}

TEST_F(CliTest, UnknownVerbIsAUsageError) {
  const Result r = Run({"no-such-verb"});
  EXPECT_NE(r.code, 0);
  EXPECT_FALSE(r.err.empty());
}

// CLI11's own exit codes (105-114) never leak: every command-line mistake is exit 2 (README).
TEST_F(CliTest, EveryCommandLineMistakeExitsTwo) {
  const std::vector<std::vector<std::string>> mistakes = {
      {"sst", "run"},                                       // a required option missing (was 106)
      {"five", "eval", "--rulebase", Data("five/example.fll"), "--obs", "0.1", "--obs", "0.3"},
      {"five", "plot", "--bogus"},                          // an unknown option (was 109)
      {"no-such-verb"},
      {"securty", "--help"}};  // an unknown verb, help or not (was 0 for `security --help`, before
                                // that verb existed)
  for (const auto& args : mistakes) {
    const Result r = Run(args);
    EXPECT_EQ(r.code, 2) << args[0] << " " << (args.size() > 1 ? args[1] : "") << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
  }
}

TEST_F(CliTest, ComponentCommandLineMistakeExitsTwo) {
  Process p({Bin("ethoarena-arena"), "--bogus"}, {}, ".", "arena-bogus");
  const auto status = p.wait(std::chrono::seconds(30));
  ASSERT_TRUE(status.has_value());
  EXPECT_TRUE(status->exited);
  EXPECT_EQ(status->code, 2) << p.err();
}

TEST_F(CliTest, FiveEvalGivesTheShepardConclusion) {
  // lambda 1, two rules at 0 and 10, constant scaling: y = x / 10 exactly on grid points.
  const Result r = Run({"five", "eval", "--rulebase", Data("cli/two_rules.fll"), "--obs", "2.5", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  const std::string dump = json.dump();
  ASSERT_TRUE(json.contains("conclusion") || json.contains("outputs")) << dump;
  double y = 0;
  if (json.contains("conclusion") && json["conclusion"].is_number()) {
    y = json["conclusion"].get<double>();
  } else if (json.contains("outputs")) {
    const auto& outs = json["outputs"];
    y = outs.is_array() ? outs.at(0).at("value").get<double>() : outs.at("y").get<double>();
  } else {
    y = json["conclusion"].at("y").get<double>();
  }
  EXPECT_NEAR(y, 0.25, 1e-12) << dump;
}

TEST_F(CliTest, FiveEvalNamesFileAndLineOfAParseError) {
  const Result r = Run({"five", "eval", "--rulebase", Data("cli/broken.fll"), "--obs", "1"});
  EXPECT_EQ(r.code, 65) << r.err;
  EXPECT_NE(r.err.find("broken.fll:7"), std::string::npos) << r.err;
}

TEST_F(CliTest, FiveEvalRejectsAMalformedObservation) {
  const Result r = Run({"five", "eval", "--rulebase", Data("cli/two_rules.fll"), "--obs", "abc"});
  EXPECT_NE(r.code, 0);
  EXPECT_FALSE(r.err.empty());
}

TEST_F(CliTest, FivePlotWritesOneSvgPerVariable) {
  const Result r = Run({"five", "plot", "--rulebase", Data("cli/two_rules.fll"), "--out", Out("plots").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(Out("plots") / "x.svg"));
}

TEST_F(CliTest, FriqTrainReproducesTheGoldenRunAndReduceKeepsSevenRules) {
  const Result train = Run({"-q", "friq", "train", "cartpole", "--out", Out("cp").string()}, "train");
  ASSERT_EQ(train.code, 0) << train.err;
  const auto episodes = Lines(Out("cp") / "episodes.csv");
  ASSERT_EQ(episodes.size(), 59u);  // header + 58 episodes (the reference construction, docs/friq.md)
  EXPECT_EQ(episodes.front(), "episode,steps,reward,rules");
  std::istringstream last(episodes.back());
  std::string field;
  std::vector<std::string> fields;
  while (std::getline(last, field, ',')) fields.push_back(field);
  ASSERT_EQ(fields.size(), 4u);
  EXPECT_EQ(fields[0], "58");
  EXPECT_EQ(fields[1], "1000");
  EXPECT_NEAR(std::stod(fields[2]), 5010.5752, 5e-5);
  EXPECT_EQ(fields[3], "182");
  EXPECT_TRUE(fs::exists(Out("cp") / "summary.json"));
  EXPECT_TRUE(fs::exists(Out("cp") / "learning.svg"));

  const Result reduce = Run({"-q", "friq", "reduce", "--rulebase", (Out("cp") / "rulebase.csv").string(), "--env",
                             "cartpole", "--strategy", "min-q", "--tolerance", "0", "--out", Out("strict").string()},
                            "reduce");
  ASSERT_EQ(reduce.code, 0) << reduce.err;
  // The reference reduction (docs/friq.md): strict min-|q| keeps 7 rules of the 58-episode base.
  std::size_t rules = 0;
  for (const auto& line : Lines(Out("strict") / "rulebase.csv")) {
    if (line.find_first_of("0123456789") == 0 || line[0] == '-') ++rules;
  }
  EXPECT_EQ(rules, 7u);
}

TEST_F(CliTest, FriqTrainWithUnknownEnvironmentFailsAndWritesNothing) {
  const Result r = Run({"friq", "train", "no-such-env", "--out", Out("none").string()});
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("no-such-env"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(Out("none")));
}

TEST_F(CliTest, SstRunInProcessWritesTheDocumentedReport) {
  const Result r = Run({"-q", "sst", "run", "--inprocess", "--seed", "3", "--out", Out("sst").string()}, "sst");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* file : {"report.json", "report.txt", "timeline.csv"}) {
    EXPECT_TRUE(fs::exists(Out("sst") / file)) << file;
  }
  const auto report = nlohmann::json::parse(ReadFile(Out("sst") / "report.json"));
  ASSERT_EQ(report.at("episodes").size(), 7u);
  EXPECT_EQ(report.at("seed").get<int>(), 3);
  double total = 0;
  for (const auto& episode : report.at("episodes")) {
    for (const char* key : {"playing", "exploring", "door", "passive", "circling"}) {
      total += episode.at("seconds").at(key).get<double>();
    }
    EXPECT_TRUE(episode.at("contact_s").contains("owner"));
    EXPECT_TRUE(episode.at("near_s").contains("toy"));
  }
  // The classes are exclusive and cover the whole 14-minute test (docs/sst.md: seven 2-minute episodes).
  EXPECT_NEAR(total, 7 * 120.0, 1.0);
}

TEST_F(CliTest, QuietSstSweepPrintsOnlyTheCsvTable) {
  const Result r = Run({"-q", "sst", "sweep", "--param", "attachment=0:1:0.5", "--jobs", "2"}, "sweep");
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(r.out);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u) << r.out;  // header + attachment 0, 0.5, 1
  EXPECT_EQ(lines[0].rfind("anxiety,acceptance,attachment,", 0), 0u) << lines[0];
  EXPECT_NE(lines[3].find(",1.000,"), std::string::npos) << lines[3];
}

// --seeds 1:3: every figure as mean and sample standard deviation over the seeds, equal to what
// the three single-seed sweeps give; the table's headers are printed whole.
TEST_F(CliTest, SstSweepOverSeedsReportsMeanAndStandardDeviation) {
  const auto csv_row = [](const std::string& out) {
    std::istringstream in(out);
    std::string header, row;
    std::getline(in, header);
    std::getline(in, row);
    std::map<std::string, double> values;
    std::istringstream h(header), v(row);
    for (std::string name, cell; std::getline(h, name, ',') && std::getline(v, cell, ',');) {
      if (name != "seeds") values[name] = std::stod(cell);
    }
    return values;
  };
  std::vector<std::map<std::string, double>> single;
  for (const char* seed : {"1", "2", "3"}) {
    const Result r = Run({"-q", "sst", "sweep", "--param", "attachment=0.5", "--seed", seed,
                          "--jobs", "1"},
                         std::string("seed") + seed);
    ASSERT_EQ(r.code, 0) << r.err;
    single.push_back(csv_row(r.out));
  }
  const Result r = Run({"-q", "sst", "sweep", "--param", "attachment=0.5", "--seeds", "1:3",
                        "--jobs", "2"},
                       "seeds");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find(",seeds,"), std::string::npos) << r.out;
  const auto stats = csv_row(r.out);
  for (const char* figure : {"exploring_s", "contact_owner_s", "passive_s"}) {
    double mean = 0;
    for (const auto& s : single) mean += s.at(figure) / 3;
    double sq = 0;
    for (const auto& s : single) sq += (s.at(figure) - mean) * (s.at(figure) - mean);
    // The single-seed table rounds to 0.1 s.
    EXPECT_NEAR(stats.at(std::string(figure) + "_mean"), mean, 0.06) << figure;
    EXPECT_NEAR(stats.at(std::string(figure) + "_sd"), std::sqrt(sq / 2), 0.1) << figure;
  }
  const Result table = Run({"sst", "sweep", "--param", "attachment=0.5", "--seeds", "1:2"}, "table");
  ASSERT_EQ(table.code, 0) << table.err;
  for (const char* header : {"door_separation_s", "play_with_stranger_s", "contact_stranger_s"})
    EXPECT_NE(table.out.find(header), std::string::npos) << header << " cut in\n" << table.out;
  EXPECT_NE(table.out.find(" ± "), std::string::npos) << table.out;
  for (const char* bad : {"3:1", "x", "1:100000"}) {
    EXPECT_EQ(Run({"sst", "sweep", "--param", "attachment=0.5", "--seeds", bad}, "bad").code, 2)
        << bad;
  }
}

// In process there are no frames: --frame-rate is refused there instead of being ignored.
TEST_F(CliTest, SstRunInProcessRefusesFrameRate) {
  const Result r = Run({"sst", "run", "--inprocess", "--frame-rate", "2", "--out", Out("f").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--frame-rate needs the distributed run"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(Out("f")));
}

TEST_F(CliTest, SstRunRejectsAProfileOutsideTheUnitInterval) {
  const Result r = Run({"sst", "run", "--inprocess", "--profile", Data("sst/bad/out_of_range.profile"), "--out",
                        Out("bad").string()});
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("out_of_range.profile:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(Out("bad")));
}

std::vector<nlohmann::json> JsonLines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  }
  return out;
}

// `topic echo` knows the Intelligent Space's types: the observed poses of the vision adapter, its
// counters, and the robot bridge's status, printed as JSON fields (not CDR hex). The devices are the
// simulators: robot-sim's truth is filmed by vision-sim and sent over UDP to the adapter (domain 134).
TEST_F(CliTest, TopicEchoPrintsTheIntelligentSpaceTopics) {
  const std::string domain = "134";
  const std::string robot = "127.0.0.1:" + std::to_string(FreeUdpPort());
  const std::string vision = "127.0.0.1:" + std::to_string(FreeUdpPort());
  const std::string map = "{tags: {10: dog}}";
  const std::string observed = "ethoarena/ispace/observed_pose";
  const auto component = [&](const std::string& binary, std::vector<std::string> args) {
    args.insert(args.begin(), Bin(binary));
    args.insert(args.end(), {"--domain", domain, "--dds-config", LoopbackUri()});
    return std::make_unique<Process>(args, std::map<std::string, std::string>{}, dir_.path(),
                                     binary);
  };
  const auto sim = component("ethoarena-robot-sim",
                             {"--udp", robot, "--param", "start_x=1.5", "--param", "start_y=2.0"});
  const auto camera = component("ethoarena-vision-sim",
                                {"--send-to", vision, "--map", map, "--param", "noise_m=0"});
  const auto adapter = component("ethoarena-vision-adapter", {"--listen", vision, "--map", map,
                                                              "--param", "pose_topic=" + observed});
  const auto bridge =
      component("ethoarena-robot-bridge", {"--udp", robot, "--param", "pose_topic=" + observed});
  // The CLI on the components' loopback configuration (CYCLONEDDS_URI, as a user would set it).
  const auto cli = [&](std::vector<std::string> args, const std::string& label) {
    args.insert(args.begin(), Bin("ethoarena"));
    Process p(args, {{"ETHOARENA_DOMAIN", domain}, {"CYCLONEDDS_URI", LoopbackUri()}}, dir_.path(),
              label);
    Result r;
    if (const auto st = p.wait(std::chrono::seconds(60)); st && st->exited) r.code = st->code;
    r.out = p.out();
    r.err = p.err();
    return r;
  };
  const auto echo = [&](const std::string& topic, const std::string& count) {
    return cli({"topic", "echo", topic, "--json", "-n", count, "--duration", "30", "--timeout",
                "20"},
               "echo");
  };

  const Result pose = echo(observed, "1");
  ASSERT_EQ(pose.code, 0) << pose.err << adapter->output();
  const auto poses = JsonLines(pose.out);
  ASSERT_EQ(poses.size(), 1u) << pose.out;
  EXPECT_EQ(poses[0].at("id"), "dog");
  EXPECT_NEAR(poses[0].at("x").get<double>(), 1.5, 1e-6);
  EXPECT_NEAR(poses[0].at("y").get<double>(), 2.0, 1e-6);

  const Result stats = echo("ethoarena/ispace/vision/stats", "1");
  ASSERT_EQ(stats.code, 0) << stats.err;
  const auto counters = JsonLines(stats.out);
  ASSERT_EQ(counters.size(), 1u) << stats.out;
  EXPECT_EQ(counters[0].at("component"), "vision_adapter");
  EXPECT_GT(counters[0].at("received").get<std::uint64_t>(), 0u);
  EXPECT_EQ(counters[0].at("malformed").get<std::uint64_t>(), 0u);

  // The bridge publishes every cycle; within a few it has the robot on its link and the vision pose.
  const Result status = echo("ethoarena/ispace/robot/status", "40");
  ASSERT_EQ(status.code, 0) << status.err << bridge->output();
  const auto states = JsonLines(status.out);
  ASSERT_EQ(states.size(), 40u);
  EXPECT_EQ(states.back().at("id"), "dog");
  EXPECT_TRUE(std::any_of(states.begin(), states.end(), [](const nlohmann::json& s) {
    return s.at("link_up").get<bool>() && s.at("pose_source") == 1 &&
           std::abs(s.at("x").get<double>() - 1.5) < 1e-6;
  })) << status.out;
  // Without --json the header names the type and no sample is shown as CDR.
  const Result plain = cli({"topic", "echo", "ethoarena/ispace/robot/status", "-n", "1",
                            "--duration", "30", "--timeout", "20"},
                           "echo_plain");
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_NE(plain.err.find("ethoarena::ispace::RobotState"), std::string::npos) << plain.err;
  EXPECT_EQ(plain.err.find("type not known here"), std::string::npos) << plain.err;
  EXPECT_NE(plain.out.find("\"pose_source\""), std::string::npos) << plain.out;
}

}  // namespace
}  // namespace ethoarena::testing
