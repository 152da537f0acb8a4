// The SST learning environments: registered in the friq registry, seeded episodes reproduce bit for
// bit, the observation is the dog model's (distances measured on the world's own snapshot), bad
// actions are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "behaviours_test_support.hpp"
#include "ethoarena/behaviours/tasks.hpp"
#include "ethoarena/common/error.hpp"

namespace ethoarena::behaviours {
namespace {

const char* const kIds[] = {"sst-approach-owner", "sst-fetch-toy", "sst-wait-at-door"};

TEST(SstEnvironments, AreRegisteredBesideTheBuiltIns) {
  register_sst_environments();
  register_sst_environments();  // idempotent
  for (const char* id : kIds) {
    const friq::EnvSpec& spec = friq::env_spec(id);
    const auto env = spec.entry_point();
    const friq::Problem p = friq::make_problem(id);
    EXPECT_EQ(p.state_count(), env->observation_space().size()) << id;
    EXPECT_EQ(p.action.values.size(), static_cast<std::size_t>(env->action_space().n)) << id;
    EXPECT_TRUE(spec.max_episode_steps.has_value()) << id;
  }
  EXPECT_NO_THROW((void)friq::env_spec("cartpole"));
  // The same id with another entry point is refused.
  friq::EnvSpec clash = friq::env_spec("sst-fetch-toy");
  clash.entry_point = friq::env_spec("sst-wait-at-door").entry_point;
  EXPECT_THROW(friq::register_env(clash), Error);
}

// A fixed action pattern, so that two runs can be compared step by step.
std::vector<friq::StepResult> episode(friq::Environment& env, std::uint64_t seed,
                                      friq::Observation* first = nullptr) {
  const auto reset = env.reset(seed);
  if (first) *first = reset.observation;
  std::vector<friq::StepResult> steps;
  const std::int64_t n = env.action_space().n;
  for (std::int64_t k = 0; k < 120; ++k) {
    steps.push_back(env.step((k / 7) % n));
    if (steps.back().terminated) break;
  }
  return steps;
}

TEST(SstEnvironments, ASeedReproducesAnEpisodeBitForBit) {
  for (const char* id : kIds) {
    const auto a = testing::problem(id).make_environment();
    const auto b = testing::problem(id).make_environment();
    const auto x = episode(*a, 42);
    const auto y = episode(*b, 42);
    ASSERT_EQ(x.size(), y.size()) << id;
    for (std::size_t k = 0; k < x.size(); ++k) {
      EXPECT_EQ(x[k].observation, y[k].observation) << id << " step " << k;
      EXPECT_EQ(x[k].reward, y[k].reward) << id << " step " << k;
    }
    // Another seed is another episode (other start, other script).
    friq::Observation first42, first43;
    (void)episode(*a, 42, &first42);
    (void)episode(*a, 43, &first43);
    EXPECT_NE(first42, first43) << id;
  }
}

TEST(SstEnvironments, ObservesWhatTheDogModelObserves) {
  ApproachOwner env;
  const friq::Observation o = env.reset(7).observation;
  const sst::Snapshot view = env.world().snapshot();
  ASSERT_EQ(o.size(), 3u);
  const auto distance = [&](sst::Role r) {
    return (view.human(r).position - view.dog.position).norm();
  };
  ASSERT_TRUE(view.human(sst::Role::kOwner).in_room);
  EXPECT_DOUBLE_EQ(o[1], std::min(8.0, distance(sst::Role::kOwner)));
  EXPECT_DOUBLE_EQ(o[2], view.human(sst::Role::kStranger).in_room
                             ? std::min(8.0, distance(sst::Role::kStranger))
                             : 8.0);
  EXPECT_TRUE(o[0] == 0.0 || o[0] == 1.0);
  EXPECT_TRUE(env.observation_space().contains(o));
}

TEST(SstEnvironments, FullLevelTakesTheDogToTheOwnerZeroKeepsItStill) {
  // Episodes in which the dog is wanted from the start; Full closes the distance, Zero does not.
  ApproachOwner go, stay;
  for (std::uint64_t seed = 1; seed < 40; ++seed) {
    const friq::Observation o = go.reset(seed).observation;
    (void)stay.reset(seed);
    if (o[0] != 1.0 || o[1] < 2.5) continue;
    friq::StepResult a, b;
    for (int k = 0; k < 10; ++k) {
      a = go.step(2);
      b = stay.step(0);
    }
    EXPECT_LT(a.observation[1], o[1] - 1.0);
    EXPECT_NEAR(b.observation[1], o[1], 0.3);  // the owner may shift on their chair
    return;
  }
  FAIL() << "no wanted-from-the-start episode in the first seeds";
}

TEST(SstEnvironments, RefusesActionsOutsideTheSpaceAndStepsBeforeReset) {
  FetchToy env;
  EXPECT_THROW((void)env.step(0), Error);
  (void)env.reset(1);
  EXPECT_THROW((void)env.step(3), Error);
  EXPECT_THROW((void)env.step(-1), Error);
  WaitAtDoor door;
  EXPECT_EQ(door.action_space().n, 2);
}

}  // namespace
}  // namespace ethoarena::behaviours
