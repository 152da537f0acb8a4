// The `ethoarena` verbs as a user runs them: exit codes, files written, and values that come from
// the design references (friq.md golden trace, dissertation Tables 4-5) or from the FIVE formula.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "ethoarena/testing/process.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out;
  std::string err;
};

class CliTest : public ::testing::Test {
 protected:
  Result Run(std::vector<std::string> args, const std::string& label = "cli") {
    args.insert(args.begin(), Bin("ethoarena"));
    Process p(args, {{"ETHOARENA_DOMAIN", "190"}}, dir_.path(), label);
    const auto status = p.wait(std::chrono::seconds(240));
    EXPECT_TRUE(status.has_value()) << "ethoarena did not finish";
    Result r;
    if (status && status->exited) r.code = status->code;
    r.out = p.out();
    r.err = p.err();
    return r;
  }
  static std::string Data(const std::string& relative) {
    return std::string(ETHOARENA_TEST_DATA_DIR) + "/" + relative;
  }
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
  ASSERT_EQ(episodes.size(), 59u);  // header + 58 episodes (friq.md section 4)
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
  // friq.md section 5: strict min-|q| keeps 7 rules of the 58-episode base.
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
    for (const char* key : {"playing", "exploring", "door", "passive"}) {
      total += episode.at("seconds").at(key).get<double>();
    }
    EXPECT_TRUE(episode.at("contact_s").contains("owner"));
    EXPECT_TRUE(episode.at("near_s").contains("toy"));
  }
  // The classes are exclusive and cover the whole 14-minute test (sst.md: seven 2-minute episodes).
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

TEST_F(CliTest, SstRunRejectsAProfileOutsideTheUnitInterval) {
  const Result r = Run({"sst", "run", "--inprocess", "--profile", Data("sst/bad/out_of_range.profile"), "--out",
                        Out("bad").string()});
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("out_of_range.profile:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(Out("bad")));
}

}  // namespace
}  // namespace ethoarena::testing
