// `ethoarena five eval` with several observations and CSV output, the warning about fuzzylite
// settings FIVE does not use, and the `ethoarena friq` hyperparameter and environment options, as a
// user runs them (real processes). Expected values come from the FIVE formula (two_rules.fll:
// y = x / 10) or from a separate single-observation run of the same binary.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "ethoarena/testing/cli_run.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;

using Result = CliResult;

class FiveFriqCli : public ::testing::Test {
 protected:
  Result Run(std::vector<std::string> args, const std::string& label = "cli") {
    return RunEthoarena(std::move(args), dir_.path(), label);
  }
  static std::string Data(const std::string& relative) { return TestData(relative); }
  static std::vector<std::string> Lines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) lines.push_back(line);
    return lines;
  }
  // CSV rows after the header as numbers ("nan" parses to NaN).
  static std::vector<std::vector<double>> Rows(const std::string& text) {
    std::vector<std::vector<double>> rows;
    const auto lines = Lines(text);
    for (std::size_t i = 1; i < lines.size(); ++i) {
      std::vector<double> row;
      std::istringstream in(lines[i]);
      for (std::string f; std::getline(in, f, ',');)
        row.push_back(std::stod(f));
      rows.push_back(row);
    }
    return rows;
  }
  fs::path Out(const std::string& name) const { return dir_.path() / name; }
  TempDir dir_;
};

TEST_F(FiveFriqCli, RepeatedObsGivesOneCsvRowEach) {
  const Result r = Run({"five", "eval", "--rulebase", Data("cli/two_rules.fll"), "--obs", "2.5",
                        "--obs", "5", "--obs", "7.5"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(Lines(r.out).at(0), "x,y");
  const auto rows = Rows(r.out);
  ASSERT_EQ(rows.size(), 3U);
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(rows[i].size(), 2U);
    EXPECT_EQ(rows[i][0], 2.5 * double(i + 1));
    EXPECT_NEAR(rows[i][1], rows[i][0] / 10, 1e-12);
  }
}

TEST_F(FiveFriqCli, ObsFileGivesCsvAndDontCares) {
  const Result r = Run({"-q", "five", "eval", "--rulebase", Data("cli/two_rules.fll"), "--obs-file",
                        Data("five/eval/two_rules_obs.csv")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(Lines(r.out).at(0), "x,y");
  const auto rows = Rows(r.out);
  ASSERT_EQ(rows.size(), 3U);
  EXPECT_NEAR(rows[0][1], 0.25, 1e-12);
  EXPECT_NEAR(rows[1][1], 0.5, 1e-12);
  // nan: no antecedent known, both rules hit exactly, the mean of 0 and 1.
  EXPECT_TRUE(std::isnan(rows[2][0]));
  EXPECT_EQ(rows[2][1], 0.5);
  EXPECT_TRUE(r.err.empty()) << r.err;  // -q silences the settings warning
}

TEST_F(FiveFriqCli, ObsFileHeaderMayReorderTheInputs) {
  const Result file = Run({"-q", "five", "eval", "--rulebase", Data("five/example.fll"),
                           "--obs-file", Data("five/eval/example_obs_reordered.txt")});
  ASSERT_EQ(file.code, 0) << file.err;
  const Result obs = Run({"-q", "five", "eval", "--rulebase", Data("five/example.fll"), "--csv",
                          "--obs", "3.3,0.25,1.2", "--obs", "0,0,nan"});
  ASSERT_EQ(obs.code, 0) << obs.err;
  ASSERT_EQ(Lines(obs.out).size(), 3U);
  EXPECT_EQ(Lines(obs.out)[0], "distance,angle,speed,turn,throttle");
  EXPECT_EQ(file.out, obs.out);
}

TEST_F(FiveFriqCli, BadObsFileNamesFileAndLine) {
  const Result r = Run({"five", "eval", "--rulebase", Data("cli/two_rules.fll"), "--obs-file",
                        Data("five/eval/bad_obs.csv")});
  EXPECT_EQ(r.code, 65) << r.err;
  EXPECT_NE(r.err.find("bad_obs.csv:3:1"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(FiveFriqCli, WrongObservationLengthIsAUsageError) {
  const Result r =
      Run({"five", "eval", "--rulebase", Data("five/example.fll"), "--obs", "0.1", "--obs", "0.3"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("3 inputs"), std::string::npos) << r.err;
}

TEST_F(FiveFriqCli, WarnsAboutFuzzyliteSettingsFiveDoesNotUse) {
  const Result r =
      Run({"five", "eval", "--rulebase", Data("five/example.fll"), "--obs", "3.3,0.25,nan"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* key :
       {"implication AlgebraicProduct", "activation General", "aggregation Maximum",
        "defuzzifier Centroid 200", "conjunction AlgebraicProduct"}) {
    EXPECT_NE(r.err.find(key), std::string::npos) << key << " in " << r.err;
  }
  EXPECT_EQ(r.err.find("disjunction"), std::string::npos) << "'disjunction: none' is neutral";
  EXPECT_NE(r.out.find("turn = "), std::string::npos) << r.out;
}

TEST_F(FiveFriqCli, FriqTrainRecordsEveryHyperparameter) {
  // The command line wins over the problem file (alpha), the file sets what the line does not.
  const Result r = Run({"-q",
                        "friq",
                        "train",
                        "cartpole",
                        "--out",
                        Out("cp").string(),
                        "--episodes",
                        "2",
                        "--no-stop",
                        "--problem",
                        Data("friq/problem_example.txt"),
                        "--alpha",
                        "0.2",
                        "--gamma",
                        "0.9",
                        "--epsilon",
                        "0.1",
                        "--epsilon-decay",
                        "0.5",
                        "--bootstrap-terminal",
                        "false",
                        "--max-steps",
                        "300",
                        "--eval-episodes",
                        "3"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(Out("cp") / "summary.json");
  const auto j = nlohmann::json::parse(in);
  const auto& p = j.at("parameters");
  EXPECT_EQ(p.at("alpha"), 0.2);
  EXPECT_EQ(p.at("gamma"), 0.9);
  EXPECT_EQ(p.at("qdiff_pos_boundary"), 2.0);
  EXPECT_EQ(p.at("epsilon_decay"), 0.5);
  EXPECT_EQ(p.at("bootstrap_terminal"), false);
  EXPECT_EQ(p.at("max_steps"), 300);
  EXPECT_EQ(j.at("epsilon"), 0.1);
  EXPECT_EQ(j.at("problem_file"), Data("friq/problem_example.txt"));
  EXPECT_EQ(j.at("evaluation").at("episodes"), 3);
}

TEST_F(FiveFriqCli, FriqProblemFileErrorNamesFileAndLine) {
  const Result r = Run({"friq", "train", "cartpole", "--out", Out("bad").string(), "--problem",
                        Data("friq/problem_bad.txt")});
  EXPECT_EQ(r.code, 65) << r.err;
  EXPECT_NE(r.err.find("problem_bad.txt:2:1"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(Out("bad")));
}

TEST_F(FiveFriqCli, FriqReduceNeedsTheEnvironment) {
  // The reference's text file records no environment: reduce must not guess cart-pole.
  const Result r = Run({"friq", "reduce", "--rulebase", Data("friq/cartpole_58ep_rulebase.txt"),
                        "--out", Out("red").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--env"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(Out("red")));
  // A base that records another environment than --env is bad input.
  const Result other =
      Run({"friq", "reduce", "--rulebase", Data("friq/cartpole_v1_311ep_rulebase.csv"), "--env",
           "cartpole", "--out", Out("red").string()});
  EXPECT_EQ(other.code, 65) << other.err;
  EXPECT_NE(other.err.find("records environment 'cartpole-v1'"), std::string::npos) << other.err;
}

TEST_F(FiveFriqCli, FriqTakesTheEnvironmentFromTheRuleBase) {
  // rulebase.csv of `friq train` starts with '# environment: ID'; eval and reduce read it.
  const Result train = Run({"-q", "friq", "train", "cartpole", "--out", Out("cp").string()});
  ASSERT_EQ(train.code, 0) << train.err;
  const Result reduce =
      Run({"-q", "friq", "reduce", "--rulebase", (Out("cp") / "rulebase.csv").string(), "--out",
           Out("strict").string()});
  ASSERT_EQ(reduce.code, 0) << reduce.err;
  std::ifstream in(Out("strict") / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("environment"), "cartpole");
  EXPECT_EQ(j.at("rules"), 7);  // the reference reduction of the 58-episode base (docs/friq.md)
  const Result eval = Run({"friq", "eval", "--rulebase",
                           Data("friq/cartpole_v1_311ep_rulebase.csv"), "--episodes", "100"});
  ASSERT_EQ(eval.code, 0) << eval.err;
  EXPECT_NE(eval.out.find("cartpole-v1: 298 rules, 100 episodes"), std::string::npos) << eval.out;
  EXPECT_NE(eval.out.find("mean return 500.00"), std::string::npos) << eval.out;
}

TEST_F(FiveFriqCli, SarsaBaselineOnAGoalTaskSpeaksOfTheGoal) {
  const Result timeout = Run({"friq", "baseline", "sarsa", "mountaincar", "--episodes", "2"});
  EXPECT_EQ(timeout.code, 1) << timeout.err;
  EXPECT_NE(timeout.out.find("never reached the goal in 2 episodes"), std::string::npos)
      << timeout.out;
  EXPECT_NE(timeout.out.find("time out at 1000 steps"), std::string::npos) << timeout.out;
  const Result goal =
      Run({"friq", "baseline", "sarsa", "mountaincar", "--out", Out("sarsa").string()});
  ASSERT_EQ(goal.code, 0) << goal.err;
  EXPECT_NE(goal.out.find("first reached the goal at episode"), std::string::npos) << goal.out;
  EXPECT_EQ(goal.out.find("1000 steps"), std::string::npos) << goal.out;
  std::ifstream svg(Out("sarsa") / "learning.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("steps to the goal"), std::string::npos);
  EXPECT_EQ(text.find("steps survived"), std::string::npos);
}

}  // namespace
}  // namespace ethoarena::testing
