// Acceptance: decremental reduction (docs/friq.md, dissertation Tables 4 and 5).
#include "ethoarena/friq/reduction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "ethoarena/common/error.hpp"
#include "ethoarena/friq/learner.hpp"
#include "test_data.hpp"

namespace ethoarena::friq {
namespace {

constexpr double kLenient = std::numeric_limits<double>::infinity();

struct LabelledRule {
  std::vector<std::string> labels;
  double q;
};

std::vector<LabelledRule> table(const std::string& name) {
  std::ifstream in(testing::data_path(name));
  std::vector<LabelledRule> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    LabelledRule r;
    for (int d = 0; d < 5; ++d) {
      std::string l;
      fields >> l;
      r.labels.push_back(l);
    }
    fields >> r.q;
    rows.push_back(r);
  }
  return rows;
}

ReductionResult reduce(const RuleBase& rules, const std::string& strategy, double tolerance) {
  auto s = make_reduction_strategy(strategy);
  ReductionOptions options;
  options.tolerance = tolerance;
  return reduce_rule_base(make_problem("cartpole"), rules, *s, options);
}

const RuleBase& base58() {
  static const RuleBase rules = load_rule_base(testing::data_path("cartpole_58ep_rulebase.txt"), 5);
  return rules;
}

/// The base after exactly 61 construction episodes (past the stop, as the dissertation's tables).
const RuleBase& base61() {
  static const RuleBase rules = [] {
    LearnerOptions options;
    options.max_episodes = 61;
    options.stop_on_convergence = false;
    FriqLearner learner(make_problem("cartpole"), options);
    const ConstructionResult run = learner.construct();
    EXPECT_EQ(run.episodes.size(), 61U);
    return run.rules;
  }();
  return rules;
}

void expect_table(const ReductionResult& result, const std::string& table_name) {
  const Problem problem = make_problem("cartpole");
  const auto expected = table(table_name);
  ASSERT_EQ(result.rules.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    SCOPED_TRACE("rule " + std::to_string(k + 1));
    for (std::size_t d = 0; d < 5; ++d) {
      EXPECT_EQ(label_of(problem, d, result.rules.antecedents(k)[d]), expected[k].labels[d]);
    }
    EXPECT_NEAR(result.rules.q(k), expected[k].q, 0.005 + 1e-9);
  }
}

TEST(FriqReduction, StrictMinQFrom58EpisodesKeepsSeven) {
  const ReductionResult r = reduce(base58(), "min-q", 0.0);
  EXPECT_EQ(r.rules.size(), 7U);
  EXPECT_EQ(r.evaluations.size(), 183U);
  EXPECT_NEAR(r.reward, 5010.5752, 0.5e-4);
  EXPECT_EQ(r.steps, 1000U);
}

TEST(FriqReduction, LenientMinQFrom58EpisodesKeepsFive) {
  const ReductionResult r = reduce(base58(), "min-q", kLenient);
  EXPECT_EQ(r.rules.size(), 5U);
  EXPECT_EQ(r.evaluations.size(), 183U);
  EXPECT_NEAR(r.reward, 2654.5270, 0.5e-4);
}

TEST(FriqReduction, StrictMinQFrom61EpisodesIsDissertationTable4) {
  ASSERT_EQ(base61().size(), 182U);
  const ReductionResult r = reduce(base61(), "min-q", 0.0);
  EXPECT_EQ(r.evaluations.size(), 183U);
  EXPECT_NEAR(r.reward, 5010.5752, 0.5e-4);
  expect_table(r, "table4_strict.txt");
}

TEST(FriqReduction, LenientMinQFrom61EpisodesIsDissertationTable5) {
  const ReductionResult r = reduce(base61(), "min-q", kLenient);
  EXPECT_EQ(r.evaluations.size(), 183U);
  EXPECT_NEAR(r.reward, 2654.5270, 0.5e-4);
  expect_table(r, "table5_lenient.txt");
}

TEST(FriqReduction, EvaluationLogIsConsistent) {
  const ReductionResult r = reduce(base58(), "min-q", 0.0);
  ASSERT_FALSE(r.evaluations.empty());
  EXPECT_EQ(r.evaluations.front().rules, 182U);
  EXPECT_TRUE(r.evaluations.front().accepted);
  std::size_t current = 182;
  for (std::size_t i = 1; i < r.evaluations.size(); ++i) {
    const auto& e = r.evaluations[i];
    EXPECT_EQ(e.evaluation, i + 1);
    EXPECT_EQ(e.rules, current - 1);
    if (e.accepted) {
      current = e.rules;
      EXPECT_GT(e.reward, 0.0);
      EXPECT_NEAR(e.reward, 5010.5752, 0.5e-4);
    }
  }
  EXPECT_EQ(current, r.rules.size());
}

TEST(FriqReduction, GroupRemovalNeedsFewerEvaluations) {
  const ReductionResult strict = reduce(base61(), "group", 0.0);
  EXPECT_LT(strict.evaluations.size(), 183U);
  EXPECT_NEAR(strict.reward, 5010.5752, 0.5e-4);
  EXPECT_LE(strict.rules.size(), 10U);
  const EvaluationResult check = evaluate_greedy(make_problem("cartpole"), strict.rules);
  EXPECT_EQ(check.steps, 1000U);
  EXPECT_NEAR(check.reward, 5010.5752, 0.5e-4);
  const ReductionResult lenient = reduce(base61(), "group", kLenient);
  EXPECT_GT(lenient.reward, 0.0);
  EXPECT_LE(lenient.rules.size(), strict.rules.size());
}

TEST(FriqReduction, MaxQKeepsARewardMatchingBase) {
  const ReductionResult r = reduce(base58(), "max-q", 0.0);
  EXPECT_EQ(r.evaluations.size(), 183U);
  EXPECT_NEAR(r.reward, 5010.5752, 0.5e-4);
  EXPECT_LT(r.rules.size(), 182U);
}

TEST(FriqReduction, UnknownStrategyIsAClearError) {
  try {
    (void)make_reduction_strategy("k-means");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    EXPECT_NE(std::string(e.what()).find("min-q"), std::string::npos);
  }
  auto s = make_reduction_strategy("min-q");
  ReductionOptions bad;
  bad.tolerance = -1;
  EXPECT_THROW((void)reduce_rule_base(make_problem("cartpole"), base58(), *s, bad), Error);
}

// Cells (rules sharing their state antecedents) are proposed whole, the one whose actions' q
// differ least first; a cell that had to stay is not proposed again; then single rules by |q|.
TEST(FriqReduction, CellStrategyProposesWholeCellsLeastDiscriminatingFirst) {
  RuleBase rules(2);  // one state dimension, then the action
  const auto add = [&](double s, double a, double q) {
    const std::vector<double> row{s, a};
    rules.append(row, q);
  };
  add(0, -1, -5.0);  // cell s=0: spread 10
  add(0, 1, 5.0);
  add(1, -1, 2.0);  // cell s=1: spread 0.1
  add(1, 1, 2.1);
  add(2, -1, 0.5);  // cell s=2: one rule
  CellRemovalStrategy cell;
  EXPECT_EQ(cell.name(), "cell");
  std::vector<bool> tested(rules.size(), false);
  EXPECT_EQ(cell.propose(rules, tested), (std::vector<std::size_t>{4}));  // spread 0
  cell.feedback(false);
  EXPECT_EQ(cell.propose(rules, tested), (std::vector<std::size_t>{2, 3}));
  cell.feedback(false);
  EXPECT_EQ(cell.propose(rules, tested), (std::vector<std::size_t>{0, 1}));
  cell.feedback(false);
  // Every cell tried: single rules, smallest |q| first (as min-q).
  EXPECT_EQ(cell.propose(rules, tested), (std::vector<std::size_t>{4}));
  EXPECT_NE(make_reduction_strategy("cell"), nullptr);
}

// With episodes = 1 an evaluation is the reference's single greedy episode.
TEST(FriqReduction, OneEpisodePerEvaluationIsTheReference) {
  ReductionOptions one;
  one.episodes = 1;
  auto a = make_reduction_strategy("group");
  auto b = make_reduction_strategy("group");
  const ReductionResult x = reduce_rule_base(make_problem("cartpole"), base61(), *a);
  const ReductionResult y = reduce_rule_base(make_problem("cartpole"), base61(), *b, one);
  EXPECT_EQ(x.rules, y.rules);
  EXPECT_EQ(x.evaluations.size(), y.evaluations.size());
}

}  // namespace
}  // namespace ethoarena::friq
