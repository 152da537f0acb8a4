#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ethoarena/common/error.hpp"
#include "ethoarena/friq/environments.hpp"
#include "ethoarena/friq/presets.hpp"
#include "ethoarena/friq/problem.hpp"

namespace ethoarena::friq {
namespace {

TEST(FriqCartPoleEnv, StartsOffCentreAndRewardsTheNextState) {
  CartPoleFriq env;
  const Observation s = env.reset().observation;
  EXPECT_EQ(s, (Observation{1.0, 0.0, 0.0, 0.0}));
  ASSERT_EQ(env.action_space().n, 21);
  const StepResult r = env.step(10);  // zero force
  // x moves by tau * x_dot = 0; reward 10 - 0 - 5 * |1| - 10 * 0 = 5.
  EXPECT_DOUBLE_EQ(r.observation[0], 1.0);
  EXPECT_DOUBLE_EQ(r.reward, 5.0);
  EXPECT_FALSE(r.terminated);
  EXPECT_THROW((void)env.step(21), Error);
}

TEST(FriqCartPoleEnv, FailsBeyondFortyFiveDegrees) {
  CartPoleFriq env({0.0, 0.0, 0.78, 2.0});
  (void)env.reset();
  const StepResult r = env.step(20);
  ASSERT_TRUE(r.terminated);
  EXPECT_NEAR(r.reward,
              -10000.0 - 50.0 * std::abs(r.observation[0]) - 100.0 * std::abs(r.observation[2]),
              1e-9);
}

TEST(FriqTimeLimit, TruncatesAtTheLimit) {
  TimeLimit env(std::make_unique<MountainCar>(), 3);
  (void)env.reset();
  EXPECT_FALSE(env.step(1).truncated);
  EXPECT_FALSE(env.step(1).truncated);
  const StepResult last = env.step(1);
  EXPECT_TRUE(last.truncated);
  EXPECT_FALSE(last.terminated);
  (void)env.reset();
  EXPECT_EQ(env.elapsed_steps(), 0U);
}

TEST(FriqCartPoleV1, GymnasiumTerminationAndReward) {
  CartPoleV1 env;
  const Observation a = env.reset(42).observation;
  const Observation b = env.reset(42).observation;
  EXPECT_EQ(a, b);
  for (const double v : a) {
    EXPECT_GE(v, -0.05);
    EXPECT_LT(v, 0.05);
  }
  std::size_t steps = 0;
  StepResult r;
  do {
    r = env.step(1);  // always push right: falls within a few dozen steps
    ++steps;
    EXPECT_EQ(r.reward, 1.0);
  } while (!r.terminated && steps < 500);
  EXPECT_TRUE(r.terminated);
  EXPECT_LT(steps, 100U);
  EXPECT_TRUE(std::abs(r.observation[2]) > 12 * 2 * std::numbers::pi / 360 - 1e-6 ||
              std::abs(r.observation[0]) > 2.4 - 1e-6);
  EXPECT_EQ(env.step(1).reward, 0.0);  // stepping past termination
}

TEST(FriqMountainCar, GoalGivesThousandAndTerminates) {
  MountainCar env;
  EXPECT_EQ(env.reset().observation, (Observation{-0.5, 0.0}));
  const StepResult r = env.step(2);
  EXPECT_EQ(r.reward, -10.0);
  EXPECT_FALSE(r.terminated);
  EXPECT_NEAR(r.observation[1], (0.001 - 0.0025 * std::cos(-1.5)) * 0.999, 1e-15);
}

TEST(FriqAcrobot, HangsStillWithoutTorque) {
  Acrobot env;
  (void)env.reset();
  const StepResult r = env.step(1);
  EXPECT_EQ(r.reward, -10.0);
  for (const double v : r.observation)
    EXPECT_NEAR(v, 0.0, 1e-12);
}

TEST(FriqProblems, UnknownEnvironmentNamesTheKnownOnes) {
  try {
    (void)make_problem("pendulum");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    EXPECT_NE(std::string(e.what()).find("cartpole"), std::string::npos);
  }
  for (const auto& name : problem_names())
    EXPECT_EQ(make_problem(name).name, name);
}

TEST(FriqProblems, CartPoleQuantiser) {
  const Observation q = presets::quantise_cartpole_friq({0.3, -1.7, 0.06, -0.2});
  EXPECT_EQ(q[0], 1.0);
  EXPECT_EQ(q[1], -1.0);
  EXPECT_DOUBLE_EQ(q[2], 3 * std::numbers::pi / 180);
  EXPECT_EQ(q[3], -1.0);
  EXPECT_DOUBLE_EQ(presets::quantise_cartpole_friq({0, 0, 0.5, 0})[2], 12 * std::numbers::pi / 180);
}

}  // namespace
}  // namespace ethoarena::friq
