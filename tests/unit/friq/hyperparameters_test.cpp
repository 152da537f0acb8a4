// Hyperparameters by name (ethoarena friq train --alpha …, --problem FILE): every key reaches its
// field, bad values and unknown keys are named, problem-file errors carry file:line:col.
#include "ethoarena/friq/hyperparameters.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <optional>

#include "ethoarena/common/error.hpp"
#include "ethoarena/friq/environment.hpp"
#include "ethoarena/friq/learner.hpp"
#include "ethoarena/friq/registry.hpp"

namespace ethoarena::friq {
namespace {

TEST(FriqHyperparameters, EveryKeyReachesItsField) {
  LearningParameters p;
  LearnerOptions o;
  parse_hyperparameters(
      "# CartPole-v1\n"
      "alpha 0.25\n"
      "gamma = 0.95\n"
      "epsilon 0.1   # start\n"
      "epsilon_decay 0.9\n"
      "epsilon_min 0.01\n"
      "pos_boundary 0.4\n"
      "neg_boundary -0.6\n"
      "final_tolerance 7\n"
      "reward_threshold 475\n"
      "max_steps 500\n"
      "max_episodes 1500\n"
      "bootstrap_terminal false\n"
      "seed 42\n"
      "weight_threshold 0.02\n"
      "update gradient\n"
      "initial_q 100\n",
      "p.txt", p, o);
  EXPECT_EQ(p.alpha, 0.25);
  EXPECT_EQ(p.gamma, 0.95);
  EXPECT_EQ(o.epsilon, 0.1);
  EXPECT_EQ(p.epsilon_decay, 0.9);
  EXPECT_EQ(p.epsilon_min, 0.01);
  EXPECT_EQ(p.qdiff_pos_boundary, 0.4);
  EXPECT_EQ(p.qdiff_neg_boundary, -0.6);
  EXPECT_EQ(p.qdiff_final_tolerance, 7.0);
  EXPECT_EQ(p.reward_good_above, 475.0);
  EXPECT_EQ(p.max_steps, 500U);
  EXPECT_EQ(p.max_episodes, 1500U);
  EXPECT_FALSE(p.bootstrap_terminal);
  EXPECT_EQ(o.seed, 42U);
  EXPECT_EQ(o.weight_threshold, 0.02);
  EXPECT_EQ(o.update, UpdateForm::kGradient);
  EXPECT_EQ(p.initial_q, 100.0);
  EXPECT_EQ(hyperparameter_names().size(), 16U);
}

TEST(FriqHyperparameters, BadValuesAndUnknownKeysAreNamed) {
  LearningParameters p;
  LearnerOptions o;
  auto message = [&](const char* key, const char* value) {
    try {
      set_hyperparameter(p, o, key, value);
    } catch (const Error& e) {
      EXPECT_EQ(e.category(), ErrorCategory::kValidation);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("alpha", "1.5").find("alpha: '1.5' is not a number in [0, 1]"),
            std::string::npos);
  EXPECT_NE(message("gamma", "abc").find("gamma"), std::string::npos);
  EXPECT_NE(message("max_steps", "0").find("whole number"), std::string::npos);
  EXPECT_NE(message("pos_boundary", "-1").find("pos_boundary"), std::string::npos);
  EXPECT_NE(message("bootstrap_terminal", "maybe").find("true or false"), std::string::npos);
  EXPECT_NE(message("alpah", "0.1").find("unknown hyperparameter 'alpah' (known: alpha,"),
            std::string::npos);
  EXPECT_EQ(p.alpha, LearningParameters{}.alpha);  // nothing changed
}

TEST(FriqHyperparameters, ProblemFileErrorsNameFileLineAndColumn) {
  LearningParameters p;
  LearnerOptions o;
  try {
    parse_hyperparameters("alpha 0.2\n\n   gamma two\n", "cp.txt", p, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    ASSERT_TRUE(e.where().has_value());
    EXPECT_EQ(e.where()->str(), "cp.txt:3:4");
    EXPECT_NE(e.detail().find("gamma"), std::string::npos);
  }
  EXPECT_THROW(parse_hyperparameters("alpha\n", "cp.txt", p, o), Error);
  EXPECT_THROW(load_hyperparameters("/nonexistent/problem.txt", p, o), Error);
}

// A mountain-car-shaped environment whose episodes end after two steps (terminated), with a
// terminal observation chosen by the test.
class TwoSteps final : public Environment {
 public:
  explicit TwoSteps(double terminal_position) : terminal_(terminal_position) {}
  [[nodiscard]] Discrete action_space() const override { return {3, 0}; }
  [[nodiscard]] Box observation_space() const override {
    return Box::of({-1.5, -0.07}, {0.6, 0.07});
  }
  ResetResult reset(std::optional<std::uint64_t>) override {
    steps_ = 0;
    return {{-0.5, 0.0}, {}};
  }
  StepResult step(std::int64_t) override {
    ++steps_;
    if (steps_ == 1) return {{-0.3, 0.01}, 2.0, false, false, {}};
    return {{terminal_, 0.0}, 1.0, true, false, {}};
  }

 private:
  double terminal_;
  int steps_ = 0;
};

RuleBase learn(bool bootstrap, double terminal_position) {
  Problem p = make_problem("mountaincar");
  p.parameters.bootstrap_terminal = bootstrap;
  p.make_environment = [terminal_position] {
    return std::make_unique<TwoSteps>(terminal_position);
  };
  LearnerOptions o;
  o.max_episodes = 5;
  o.stop_on_convergence = false;
  FriqLearner learner(p, o);
  return learner.construct().rules;
}

// bootstrap_terminal = false: the target of a terminating step is r alone, so where the episode
// ends cannot matter; with the reference's bootstrap it does.
TEST(FriqHyperparameters, WithoutBootstrapTheTerminalStateIsNotUsed) {
  EXPECT_EQ(learn(false, 0.5), learn(false, -1.4));
  EXPECT_NE(learn(true, 0.5), learn(true, -1.4));
  EXPECT_FALSE(make_problem("cartpole-v1").parameters.bootstrap_terminal);  // docs/friq.md
  EXPECT_TRUE(make_problem("cartpole").parameters.bootstrap_terminal);      // the reference
}

}  // namespace
}  // namespace ethoarena::friq
