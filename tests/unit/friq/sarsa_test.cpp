// Acceptance: Martin's discrete SARSA (docs/friq.md).
#include "ethoarena/friq/sarsa.hpp"

#include <gtest/gtest.h>

namespace ethoarena::friq {
namespace {

TEST(FriqDiscreteSarsa, MartinSettingsFirstSucceedAtEpisode134) {
  const SarsaResult r = run_discrete_sarsa(make_problem("cartpole"));
  EXPECT_EQ(r.states, 108U);
  EXPECT_EQ(r.actions, 21U);
  ASSERT_TRUE(r.first_success.has_value());
  EXPECT_EQ(*r.first_success, 134U);
  EXPECT_EQ(r.episodes.size(), 134U);
  EXPECT_EQ(r.episodes.back().steps, 1000U);
  for (std::size_t i = 0; i + 1 < r.episodes.size(); ++i)
    EXPECT_LT(r.episodes[i].steps, 1000U);
}

TEST(FriqDiscreteSarsa, FriqStartStateFirstSucceedsAtEpisode36) {
  SarsaOptions options;
  options.martin_start = false;
  const SarsaResult r = run_discrete_sarsa(make_problem("cartpole"), options);
  ASSERT_TRUE(r.first_success.has_value());
  EXPECT_EQ(*r.first_success, 36U);
}

TEST(FriqDiscreteSarsa, ExplorationIsSeeded) {
  SarsaOptions options;
  options.epsilon = 0.05;
  options.max_episodes = 20;
  options.seed = 7;
  const SarsaResult a = run_discrete_sarsa(make_problem("cartpole"), options);
  const SarsaResult b = run_discrete_sarsa(make_problem("cartpole"), options);
  EXPECT_EQ(a.q, b.q);
  options.seed = 8;
  const SarsaResult c = run_discrete_sarsa(make_problem("cartpole"), options);
  EXPECT_NE(a.q, c.q);
}

}  // namespace
}  // namespace ethoarena::friq
