#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "ethoarena/common/build_info.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/friq/environments.hpp"
#include "ethoarena/friq/learner.hpp"
#include "ethoarena/friq/outputs.hpp"
#include "test_data.hpp"

namespace ethoarena::friq {
namespace {

Error parse_error(std::string_view text, std::size_t antecedents) {
  try {
    (void)parse_rule_base(text, antecedents, "bad.csv");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return Error(ErrorCategory::kRuntime, "none");
}

TEST(FriqRuleBaseIo, CsvRoundTripsExactly) {
  const Problem problem = make_problem("cartpole");
  const RuleBase golden = load_rule_base(testing::data_path("cartpole_58ep_rulebase.txt"), 5);
  const std::string csv = format_rule_base_csv(golden, problem);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "# environment: cartpole");
  const std::string second = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(second.substr(0, second.find('\n')), "s1,s2,s3,s4,a,q");
  EXPECT_EQ(parse_rule_base(csv, 5), golden);
  EXPECT_EQ(rule_base_environment(csv), "cartpole");
  // The reference's text files record no environment.
  EXPECT_EQ(rule_base_environment(format_rule_base_text(golden)), std::nullopt);
  EXPECT_EQ(rule_base_environment("s1,q\n# environment: acrobot\n1,2\n"), std::nullopt);
  EXPECT_EQ(parse_rule_base(format_rule_base_text(golden), 5), golden);
}

TEST(FriqRuleBaseIo, HumanReadableUsesLinguisticLabels) {
  const Problem problem = make_problem("cartpole");
  RuleBase rules(5);
  const std::vector<double> r{1.0, 0.0, 0.0, 1.0, 1.0};
  rules.append(r, 1907.3312);
  const std::string text = format_rule_base_human(rules, problem);
  EXPECT_NE(text.find("P      Z      Z      P   AP10      1907.33"), std::string::npos) << text;
}

TEST(FriqRuleBaseIo, MalformedLinesAreReportedWithTheirLine) {
  const Error e = parse_error("1 2 3 4 5 6\n1 2 x 4 5 6\n", 5);
  EXPECT_EQ(e.category(), ErrorCategory::kParse);
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->line, 2);
  EXPECT_NE(std::string(e.what()).find("bad.csv:2"), std::string::npos);
}

TEST(FriqRuleBaseIo, DimensionMismatchIsReportedWithItsLine) {
  const Error e = parse_error("# comment\n1 2 3 4 5 6\n\n1 2 3 4 5\n", 5);
  EXPECT_EQ(e.category(), ErrorCategory::kValidation);
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->line, 4);
  const Error header = parse_error("x,y,q\n", 5);
  EXPECT_EQ(header.where()->line, 1);
  const Error nan_q = parse_error("1 2 3 4 5 nan\n", 5);
  EXPECT_EQ(nan_q.category(), ErrorCategory::kNumeric);
}

TEST(FriqRuleBaseIo, RuleBaseOfTheWrongProblemIsRejected) {
  const RuleBase three = parse_rule_base("-1 -1 -1 0\n1 1 1 0\n", 3);
  EXPECT_THROW((void)make_q_model(make_problem("cartpole"), three), Error);
  // Antecedents outside the universe are numeric errors.
  const RuleBase outside = parse_rule_base("99 0 0 0 0 0\n", 5);
  EXPECT_THROW((void)make_q_model(make_problem("cartpole"), outside), Error);
  EXPECT_THROW((void)load_rule_base("/nonexistent/rules.csv", 5), Error);
}

TEST(FriqRuleBaseIo, OverflowInTheFirstRowIsAnErrorNotAHeader) {
  const Error e = parse_error("1e400 0 0 0 0 0\n1 0 0 0 0 0\n", 5);
  EXPECT_EQ(e.category(), ErrorCategory::kNumeric);
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->line, 1);
  EXPECT_NE(std::string(e.what()).find("bad.csv:1"), std::string::npos) << e.what();
}

TEST(FriqRuleBaseIo, RuleOutsideTheUniverseNamesFileAndLine) {
  const Problem problem = make_problem("cartpole");
  try {
    (void)parse_rule_base("s1,s2,s3,s4,a,q\n1 0 0 1 0 5\n1 0 0 1 9 5\n", problem, "r.csv");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kNumeric);
    ASSERT_TRUE(e.where().has_value());
    EXPECT_EQ(e.where()->line, 3);
    EXPECT_NE(std::string(e.what()).find("r.csv:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a = 9"), std::string::npos) << e.what();
  }
  try {
    (void)load_rule_base(testing::data_path(""), problem);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kIo);
  }
}

/// An environment that goes wrong after a few steps.
class NanRewardEnvironment final : public Environment {
 public:
  Discrete action_space() const override { return {3, 0}; }
  Box observation_space() const override { return Box::of({-1.5, -0.07}, {0.6, 0.07}); }
  ResetResult reset(std::optional<std::uint64_t>) override {
    steps_ = 0;
    return {{-0.5, 0.0}, {}};
  }
  StepResult step(std::int64_t) override {
    ++steps_;
    return {{-0.5, 0.0}, steps_ < 3 ? -1.0 : std::nan(""), false, false, {}};
  }

 private:
  int steps_ = 0;
};

TEST(FriqLearner, NanRewardIsAClearNumericError) {
  Problem problem = make_problem("mountaincar");
  problem.make_environment = [] { return std::make_unique<NanRewardEnvironment>(); };
  FriqLearner learner(problem);
  try {
    (void)learner.run_episode();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kNumeric);
    EXPECT_NE(std::string(e.what()).find("NaN reward"), std::string::npos);
  }
  // A failed run leaves no output directory behind.
  const auto dir =
      std::filesystem::temp_directory_path() / ("friq_nan_" + std::to_string(::getpid()));
  try {
    StagedOutputDir out(dir);
    (void)learner.construct();
    out.commit();
  } catch (const Error&) {
  }
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(FriqOutputs, TrainingDirectoryHasEveryFile) {
  const Problem problem = make_problem("cartpole");
  LearnerOptions options;
  options.max_episodes = 3;
  FriqLearner learner(problem, options);
  const ConstructionResult run = learner.construct();
  const auto dir =
      std::filesystem::temp_directory_path() / ("friq_out_" + std::to_string(::getpid()));
  write_training_outputs(dir, problem, options, run, evaluate_greedy(problem, run.rules));
  const std::string episodes = read_file(dir / "episodes.csv");
  EXPECT_EQ(episodes.substr(0, episodes.find('\n')), "episode,steps,reward,rules");
  EXPECT_NE(episodes.find("\n1,32,-14310.82378"), std::string::npos) << episodes;
  EXPECT_EQ(parse_rule_base(read_file(dir / "rulebase.csv"), 5), run.rules);
  EXPECT_NE(read_file(dir / "summary.json").find("\"episodes\": 3"), std::string::npos);
  // Provenance: the program and the commit it was built from.
  EXPECT_NE(read_file(dir / "summary.json").find("\"commit\": \"" + std::string(program_commit())),
            std::string::npos);
  EXPECT_NE(read_file(dir / "learning.svg").find("<svg"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ethoarena::friq

namespace ethoarena::friq {
namespace {

TEST(FriqQModel, BadArgumentsAreValidationErrors) {
  const Problem problem = make_problem("cartpole");
  const auto model = make_q_model(problem, initial_rule_base(problem));
  const std::vector<double> state{1.0, 0.0, 0.0, 1.0};
  // Actions are values now (QModel): 21 lies outside the action universe [-4, 4].
  EXPECT_THROW((void)model.evaluate(state, 21), Error);
  EXPECT_THROW((void)model.evaluate(std::vector<double>{1.0, 0.0}, 0), Error);
  std::vector<double> w;
  EXPECT_THROW(model.weights(state, 99, w), Error);
  EXPECT_THROW((void)model.evaluate(std::vector<double>{50.0, 0.0, 0.0, 1.0}, 0), Error);
  EXPECT_EQ(model.evaluate(state, problem.action.values[0]), 0.0);
}

}  // namespace

// learning.svg: the axes say what the steps are (a time-out on goal tasks, not "survived"), and no
// legend label is longer than the legend margin holds (about 20 characters at 11 px).
TEST(FriqOutputs, LearningChartLabelsFitAndNameTheTask) {
  for (const char* id : {"cartpole", "mountaincar"}) {
    const Problem problem = make_problem(id);
    LearnerOptions options;
    options.max_episodes = 2;
    options.stop_on_convergence = false;
    FriqLearner learner(problem, options);
    const ConstructionResult run = learner.construct();
    const auto dir = std::filesystem::temp_directory_path() /
                     (std::string("friq_svg_") + id + std::to_string(::getpid()));
    write_training_outputs(dir, problem, options, run, evaluate_greedy(problem, run.rules));
    const std::string svg = read_file(dir / "learning.svg");
    const bool goal = std::string(id) == "mountaincar";
    EXPECT_EQ(svg.find("steps survived") != std::string::npos, !goal) << id;
    EXPECT_EQ(svg.find("steps to the goal") != std::string::npos, goal) << id;
    if (goal) EXPECT_NE(svg.find("1000 = time-out"), std::string::npos);
    // Legends and axis labels are the texts drawn at font-size 11; each must fit the margin.
    std::size_t pos = 0;
    int legends = 0;
    while ((pos = svg.find("font-size=\"11\"", pos)) != std::string::npos) {
      const auto open = svg.find('>', pos);
      const auto close = svg.find("</text>", open);
      const std::string text = svg.substr(open + 1, close - open - 1);
      pos = close;
      EXPECT_LE(text.size(), 20U) << id << ": '" << text << "'";
      ++legends;
    }
    EXPECT_GE(legends, 4) << svg.substr(0, 400);
    const std::string summary = read_file(dir / "summary.json");
    EXPECT_NE(summary.find("\"bootstrap_terminal\": true"), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"epsilon_decay\""), std::string::npos) << summary;
    std::filesystem::remove_all(dir);
  }
}

}  // namespace ethoarena::friq
