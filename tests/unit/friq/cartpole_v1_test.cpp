// FRIQ solves Gymnasium's CartPole-v1 (docs/friq.md, "CartPole-v1"): Gymnasium's criterion is a
// mean return of at least the registered reward threshold, 475, over 100 episodes. Training takes
// well under a second, so the test trains the documented run and also checks the committed base.
#include <gtest/gtest.h>

#include "ethoarena/friq/learner.hpp"
#include "ethoarena/friq/registry.hpp"
#include "ethoarena/friq/rule_base.hpp"
#include "test_data.hpp"

namespace ethoarena::friq {
namespace {

constexpr std::uint64_t kTestSeeds = 1'000'000;        // the CLI's evaluation seeds
constexpr std::uint64_t kValidationSeeds = 2'000'000;  // seeds the run was chosen on

const ConstructionResult& documented_run() {
  static const ConstructionResult run = [] {
    LearnerOptions options;
    options.max_episodes = 311;
    options.stop_on_convergence = false;
    FriqLearner learner(make_problem("cartpole-v1"), options);
    return learner.construct();
  }();
  return run;
}

TEST(FriqCartPoleV1, DocumentedRunReachesTheRewardThreshold) {
  const Problem problem = make_problem("cartpole-v1");
  ASSERT_EQ(problem.parameters.reward_good_above, 475.0);  // Gymnasium's reward_threshold
  const ConstructionResult& run = documented_run();
  ASSERT_EQ(run.episodes.size(), 311U);
  EXPECT_GT(run.rules.size(), 32U);  // rules were inserted (the 32 corners alone fail)
  for (const std::uint64_t seeds : {kTestSeeds, kValidationSeeds}) {
    const EvaluationSummary e = evaluate_episodes(problem, run.rules, 100, seeds);
    EXPECT_GE(e.mean_return, 475.0) << "seeds " << seeds;
    EXPECT_EQ(e.episodes.size(), 100U);
  }
}

TEST(FriqCartPoleV1, CommittedBaseIsTheDocumentedRunAndSolvesIt) {
  const Problem problem = make_problem("cartpole-v1");
  const RuleBase committed =
      load_rule_base(testing::data_path("cartpole_v1_311ep_rulebase.csv"), problem);
  EXPECT_EQ(committed, documented_run().rules);
  const EvaluationSummary e = evaluate_episodes(problem, committed, 100, kTestSeeds);
  EXPECT_GE(e.mean_return, 475.0);
  EXPECT_EQ(e.min_return, 500.0);  // every episode lasts the full 500 steps
}

// Why the reference set-up does not learn CartPole-v1 (docs/friq.md): with the reference's
// bootstrap on the failing step and q = 0 corners, no rule is ever inserted.
TEST(FriqCartPoleV1, ReferenceSettingsNeverInsertARule) {
  Problem problem = make_problem("cartpole-v1");
  problem.parameters.bootstrap_terminal = true;
  problem.parameters.initial_q = 0.0;
  LearnerOptions options;
  options.max_episodes = 200;
  options.stop_on_convergence = false;
  FriqLearner learner(problem, options);
  const ConstructionResult run = learner.construct();
  EXPECT_EQ(run.rules.size(), 32U);  // the 2^5 corners
  EXPECT_LT(evaluate_episodes(problem, run.rules, 10, kTestSeeds).mean_return, 100.0);
}

}  // namespace
}  // namespace ethoarena::friq
