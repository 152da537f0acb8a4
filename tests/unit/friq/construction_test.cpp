#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/friq/learner.hpp"
#include "ethoarena/friq/outputs.hpp"

namespace ethoarena::friq {
namespace {

TEST(FriqConstruction, InitialRuleBaseIsTheCornersInTable3Order) {
  const Problem problem = make_problem("cartpole");
  const RuleBase rules = initial_rule_base(problem);
  ASSERT_EQ(rules.size(), 32U);
  // Table 3 row 01: N N N12 N AN10; row 02: … AP10; row 17: P N N12 N AN10; row 32: all max.
  EXPECT_EQ(label_of(problem, 4, rules.antecedents(0)[4]), "AN10");
  EXPECT_EQ(label_of(problem, 4, rules.antecedents(1)[4]), "AP10");
  EXPECT_EQ(label_of(problem, 3, rules.antecedents(2)[3]), "P");
  EXPECT_EQ(label_of(problem, 2, rules.antecedents(4)[2]), "P12");
  EXPECT_EQ(label_of(problem, 1, rules.antecedents(8)[1]), "P");
  EXPECT_EQ(label_of(problem, 0, rules.antecedents(16)[0]), "P");
  for (std::size_t d = 0; d < 5; ++d) {
    EXPECT_EQ(rules.antecedents(31)[d], problem.dimension(d).values.back());
    EXPECT_EQ(rules.antecedents(0)[d], problem.dimension(d).values.front());
  }
  for (std::size_t k = 0; k < 32; ++k)
    EXPECT_EQ(rules.q(k), 0.0);
}

TEST(FriqConstruction, PossiblePositionsSnapInsertAndBreakTiesUpwards) {
  std::vector<double> positions{0.0, 1.0};
  // Coarse epsilon: no mid-point; nearer neighbour; an exact tie goes to the upper one.
  EXPECT_EQ(snap_to_possible_position(0.3, positions, 1.0), 0.0);
  EXPECT_EQ(snap_to_possible_position(0.5, positions, 1.0), 1.0);
  EXPECT_EQ(snap_to_possible_position(-3.0, positions, 1.0), 0.0);
  EXPECT_EQ(snap_to_possible_position(1.0, positions, 1.0), 1.0);
  EXPECT_EQ(snap_to_possible_position(7.0, positions, 1.0), 1.0);
  EXPECT_EQ(positions.size(), 2U);
  // Fine epsilon: an observation in the middle half of the gap inserts the mid-point.
  EXPECT_EQ(snap_to_possible_position(0.6, positions, 0.25), 0.5);
  EXPECT_EQ(positions, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(snap_to_possible_position(0.1, positions, 0.25), 0.0);  // outside the middle half
  EXPECT_EQ(snap_to_possible_position(0.26, positions, 0.25), 0.25);
  EXPECT_EQ(positions.size(), 4U);
}

TEST(FriqConstruction, GradientFormIsSelectable) {
  LearnerOptions options;
  options.update = UpdateForm::kGradient;
  options.max_episodes = 5;
  FriqLearner gradient(make_problem("cartpole"), options);
  const ConstructionResult g = gradient.construct();
  options.update = UpdateForm::kReference;
  FriqLearner reference(make_problem("cartpole"), options);
  const ConstructionResult r = reference.construct();
  ASSERT_EQ(g.episodes.size(), 5U);
  EXPECT_NE(g.rules, r.rules);
}

TEST(FriqConstruction, ExplorationIsSeededAndDecays) {
  LearnerOptions options;
  options.epsilon = 0.2;
  options.seed = 11;
  options.max_episodes = 6;
  auto run = [&] {
    FriqLearner learner(make_problem("cartpole"), options);
    return learner.construct();
  };
  const ConstructionResult a = run();
  const ConstructionResult b = run();
  EXPECT_EQ(a.rules, b.rules);
  EXPECT_DOUBLE_EQ(a.episodes[1].epsilon, 0.2 * 0.99);
  options.seed = 12;
  EXPECT_NE(run().rules, a.rules);
}

class FriqOtherTasks : public ::testing::TestWithParam<const char*> {};

TEST_P(FriqOtherTasks, ConstructsABaseThatSolvesTheTaskDeterministically) {
  const Problem problem = make_problem(GetParam());
  auto run = [&] {
    FriqLearner learner(problem, LearnerOptions{});
    return learner.construct();
  };
  const ConstructionResult first = run();
  EXPECT_TRUE(first.converged);
  EXPECT_GT(first.rules.size(), std::size_t{1} << problem.antecedent_count());
  const EvaluationResult eval = evaluate_greedy(problem, first.rules);
  EXPECT_TRUE(eval.terminated) << "greedy episode did not reach the goal";
  EXPECT_LT(eval.steps, problem.parameters.max_steps);
  EXPECT_GT(eval.reward, problem.parameters.reward_good_above);

  // Same seed, same bytes: the trace and the final base, and the written files.
  const ConstructionResult second = run();
  EXPECT_EQ(format_episodes_csv(first.episodes), format_episodes_csv(second.episodes));
  EXPECT_EQ(format_rule_base_csv(first.rules, problem),
            format_rule_base_csv(second.rules, problem));
  const auto tmp = std::filesystem::temp_directory_path() /
                   ("friq_det_" + std::string(GetParam()) + "_" + std::to_string(::getpid()));
  write_training_outputs(tmp / "a", problem, LearnerOptions{}, first, eval);
  write_training_outputs(tmp / "b", problem, LearnerOptions{}, second, eval);
  for (const char* file :
       {"episodes.csv", "rulebase.csv", "rulebase.txt", "summary.json", "learning.svg"}) {
    EXPECT_EQ(read_file(tmp / "a" / file), read_file(tmp / "b" / file)) << file;
  }
  std::filesystem::remove_all(tmp);
}

INSTANTIATE_TEST_SUITE_P(MountainCarAndAcrobot, FriqOtherTasks,
                         ::testing::Values("mountaincar", "acrobot"));

}  // namespace
}  // namespace ethoarena::friq
