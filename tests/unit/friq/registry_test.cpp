// The Gymnasium-style environment API: every registered environment's spaces have the documented
// bounds and shape (docs/friq.md, "Environments"; CartPole-v1's are Gymnasium's float32 values),
// observations stay inside the observation space, reset(seed) is deterministic, and CartPole-v1
// under its registered TimeLimit is truncated at 500 steps and terminated when the pole falls.
#include "ethoarena/friq/registry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/friq/problem.hpp"

namespace ethoarena::friq {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

struct ExpectedSpaces {
  std::string id;
  Discrete action;
  std::vector<double> low;
  std::vector<double> high;
};

std::vector<ExpectedSpaces> Expected() {
  // CartPole-v1: numpy's float32 of 4.8, of 24 degrees in radians and np.finfo(np.float32).max.
  const double f32_max = 3.4028234663852886e38;
  const double x32 = 4.800000190734863;
  const double theta32 = 0.41887903213500977;
  return {{"cartpole", {21, 0}, {-8.0, -kInf, -kPi / 2, -kInf}, {8.0, kInf, kPi / 2, kInf}},
          {"cartpole-v1",
           {2, 0},
           {-x32, -f32_max, -theta32, -f32_max},
           {x32, f32_max, theta32, f32_max}},
          {"mountaincar", {3, 0}, {-1.5, -0.07}, {0.6, 0.07}},
          {"acrobot", {3, 0}, {-kPi, -kPi, -4 * kPi, -9 * kPi}, {kPi, kPi, 4 * kPi, 9 * kPi}}};
}

TEST(FriqRegistry, ListsEveryEnvironmentOnce) {
  std::vector<std::string> ids;
  for (const auto& spec : registered_envs())
    ids.emplace_back(spec.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"cartpole", "cartpole-v1", "mountaincar", "acrobot"}));
  EXPECT_EQ(problem_names(), ids);
}

TEST(FriqRegistry, SpacesHaveTheDocumentedBoundsAndShape) {
  for (const auto& e : Expected()) {
    SCOPED_TRACE(e.id);
    const auto env = make_env(e.id);
    EXPECT_EQ(env->action_space(), e.action);
    const Box box = env->observation_space();
    EXPECT_EQ(box.shape, (std::vector<std::size_t>{e.high.size()}));
    EXPECT_EQ(box.low, e.low);
    EXPECT_EQ(box.high, e.high);
    // FRIQ's action values index the action space.
    EXPECT_EQ(static_cast<std::int64_t>(make_problem(e.id).action.values.size()), e.action.n);
  }
}

TEST(FriqRegistry, ObservationsStayInsideTheObservationSpace) {
  for (const auto& spec : registered_envs()) {
    SCOPED_TRACE(std::string(spec.id));
    const auto env = make_env(spec.id);
    const Box box = env->observation_space();
    const Discrete actions = env->action_space();
    std::mt19937_64 rng(5);
    for (int episode = 0; episode < 3; ++episode) {
      const ResetResult start = env->reset(episode);
      EXPECT_TRUE(box.contains(start.observation));
      for (;;) {
        const auto a = actions.start + static_cast<std::int64_t>(rng() % actions.n);
        const StepResult r = env->step(a);
        ASSERT_TRUE(box.contains(r.observation));
        if (r.terminated || r.truncated) break;
      }
    }
  }
}

TEST(FriqRegistry, ResetWithASeedIsDeterministic) {
  for (const auto& spec : registered_envs()) {
    SCOPED_TRACE(std::string(spec.id));
    auto run = [&](std::uint64_t seed) {
      const auto env = make_env(spec.id);
      std::vector<double> trace = env->reset(seed).observation;
      for (int t = 0; t < 30; ++t) {
        const StepResult r = env->step(env->action_space().start + t % env->action_space().n);
        trace.insert(trace.end(), r.observation.begin(), r.observation.end());
        trace.push_back(r.reward);
        if (r.terminated) break;
      }
      return trace;
    };
    EXPECT_EQ(run(11), run(11));
  }
  // CartPole-v1 draws its start state: another seed, another start; no seed continues the stream.
  const auto env = make_env("cartpole-v1");
  const Observation a = env->reset(11).observation;
  EXPECT_NE(env->reset(12).observation, a);
  EXPECT_EQ(env->reset(11).observation, a);
  EXPECT_NE(env->reset().observation, a);
}

TEST(FriqRegistry, ActionsOutsideTheSpaceAreValidationErrors) {
  const auto env = make_env("cartpole-v1");
  (void)env->reset(0);
  EXPECT_THROW((void)env->step(2), Error);
  EXPECT_THROW((void)env->step(-1), Error);
}

TEST(FriqRegistry, UnknownIdNamesTheKnownOnes) {
  try {
    (void)make_env("CartPole-v0");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    EXPECT_NE(std::string(e.what()).find("cartpole-v1"), std::string::npos);
  }
}

TEST(FriqRegistry, ProblemsTakeTheRegistryMetadata) {
  // Gymnasium registers CartPole-v1 with max_episode_steps=500 and reward_threshold=475.
  const EnvSpec& v1 = env_spec("cartpole-v1");
  EXPECT_EQ(v1.max_episode_steps, 500U);
  EXPECT_EQ(v1.reward_threshold, 475.0);
  for (const auto& spec : registered_envs()) {
    const Problem p = make_problem(spec.id);
    EXPECT_EQ(p.name, spec.id);
    EXPECT_EQ(p.parameters.max_steps, spec.max_episode_steps.value());
    EXPECT_EQ(p.parameters.reward_good_above, spec.reward_threshold.value());
  }
}

// CartPole-v1 as Gymnasium defines it: +1 per step, terminated when |x| > 2.4 or |theta| > 12
// degrees, truncated (not terminated) by the TimeLimit on step 500.
TEST(FriqCartPoleV1, TruncatedAtMaxEpisodeStepsWhenBalanced) {
  const auto env = make_env("cartpole-v1");
  Observation s = env->reset(3).observation;
  double total = 0;
  for (int step = 1; step <= 500; ++step) {
    // A linear state-feedback policy that keeps the pole up and the cart near the centre.
    const double u = s[0] * 1.0 + s[1] * 1.5 + s[2] * 18.0 + s[3] * 3.0;
    const StepResult r = env->step(u > 0 ? 1 : 0);
    total += r.reward;
    ASSERT_FALSE(r.terminated) << "fell at step " << step;
    ASSERT_EQ(r.truncated, step == 500) << "step " << step;
    s = r.observation;
  }
  EXPECT_EQ(total, 500.0);
  EXPECT_GT(total, env_spec("cartpole-v1").reward_threshold.value());
}

TEST(FriqCartPoleV1, TerminatedWhenThePoleFalls) {
  const auto env = make_env("cartpole-v1");
  (void)env->reset(3);
  StepResult r;
  int steps = 0;
  do {
    r = env->step(1);  // always push right
    ++steps;
  } while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_LT(steps, 100);
  EXPECT_EQ(r.reward, 1.0);  // the step that terminates still pays +1
  EXPECT_TRUE(std::abs(r.observation[2]) > 12 * 2 * kPi / 360 || std::abs(r.observation[0]) > 2.4);
}

}  // namespace
}  // namespace ethoarena::friq
