// Acceptance: the FRIQ cart-pole construction on QModel reproduces the reference exactly
// (tests/data/friq: the reference trace, cartpole_58ep_rulebase.txt, greedy evaluation 1000 /
// 5010.5752).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "ethoarena/friq/learner.hpp"
#include "test_data.hpp"

namespace ethoarena::friq {
namespace {

struct TraceRow {
  std::size_t episode, steps;
  double reward;
  std::size_t rules;
};

std::vector<TraceRow> golden_trace() {
  std::ifstream in(testing::data_path("cartpole_golden_trace.txt"));
  std::vector<TraceRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    TraceRow r{};
    fields >> r.episode >> r.steps >> r.reward >> r.rules;
    rows.push_back(r);
  }
  return rows;
}

/// The 58-episode reference run, computed once for all tests of this file.
const ConstructionResult& reference_run() {
  static const ConstructionResult result = [] {
    FriqLearner learner(make_problem("cartpole"));
    return learner.construct();
  }();
  return result;
}

TEST(FriqCartPoleGolden, TraceOfAll58EpisodesMatches) {
  const auto golden = golden_trace();
  ASSERT_EQ(golden.size(), 58U);
  const auto& run = reference_run();
  EXPECT_TRUE(run.converged);
  EXPECT_EQ(run.converged_episode, 58U);
  ASSERT_EQ(run.episodes.size(), golden.size());
  for (std::size_t i = 0; i < golden.size(); ++i) {
    SCOPED_TRACE("episode " + std::to_string(golden[i].episode));
    EXPECT_EQ(run.episodes[i].episode, golden[i].episode);
    EXPECT_EQ(run.episodes[i].steps, golden[i].steps);
    EXPECT_NEAR(run.episodes[i].reward, golden[i].reward, 0.5e-4);
    EXPECT_EQ(run.episodes[i].rules, golden[i].rules);
  }
  EXPECT_EQ(run.total_steps, 33002U);
}

TEST(FriqCartPoleGolden, FinalRuleBaseMatchesInOrder) {
  const RuleBase golden = load_rule_base(testing::data_path("cartpole_58ep_rulebase.txt"), 5);
  const RuleBase& rules = reference_run().rules;
  ASSERT_EQ(golden.size(), 182U);
  ASSERT_EQ(rules.size(), golden.size());
  for (std::size_t k = 0; k < golden.size(); ++k) {
    SCOPED_TRACE("rule " + std::to_string(k + 1));
    for (std::size_t d = 0; d < 5; ++d)
      EXPECT_EQ(rules.antecedents(k)[d], golden.antecedents(k)[d]);
    EXPECT_NEAR(rules.q(k), golden.q(k), 1e-9 * std::max(1.0, std::abs(golden.q(k))));
  }
}

TEST(FriqCartPoleGolden, GreedyEvaluationOfTheFinalBase) {
  const Problem problem = make_problem("cartpole");
  const EvaluationResult eval = evaluate_greedy(problem, reference_run().rules);
  EXPECT_EQ(eval.steps, 1000U);
  EXPECT_NEAR(eval.reward, 5010.5752, 0.5e-4);
  EXPECT_TRUE(eval.truncated);
  const EvaluationResult golden_eval =
      evaluate_greedy(problem, load_rule_base(testing::data_path("cartpole_58ep_rulebase.txt"), 5));
  EXPECT_EQ(golden_eval.steps, 1000U);
  EXPECT_NEAR(golden_eval.reward, 5010.5752, 0.5e-4);
}

TEST(FriqCartPoleGolden, CacheDoesNotChangeABit) {
  // QModel's per-state weight cache must give bit-identical results (first 12 episodes:
  // 75 rules).
  auto run = [](bool cache) {
    LearnerOptions options;
    options.q.cache = cache;
    options.max_episodes = 12;
    FriqLearner learner(make_problem("cartpole"), options);
    return learner.construct();
  };
  const ConstructionResult cached = run(true);
  const ConstructionResult uncached = run(false);
  EXPECT_EQ(cached.rules, uncached.rules);
  ASSERT_EQ(cached.episodes.size(), uncached.episodes.size());
  for (std::size_t i = 0; i < cached.episodes.size(); ++i) {
    EXPECT_EQ(cached.episodes[i].reward, uncached.episodes[i].reward);
  }
}

TEST(FriqCartPoleGolden, RemovingTheNewestRuleQuirkDiverges) {
  // docs/friq.md: without the numofrules quirk the run does not reproduce the trace.
  LearnerOptions options;
  options.exclude_newest_rule = false;
  options.max_episodes = 30;
  FriqLearner learner(make_problem("cartpole"), options);
  const ConstructionResult run = learner.construct();
  const auto golden = golden_trace();
  bool differs = false;
  for (std::size_t i = 0; i < run.episodes.size(); ++i) {
    differs = differs || run.episodes[i].steps != golden[i].steps ||
              run.episodes[i].rules != golden[i].rules;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace ethoarena::friq
