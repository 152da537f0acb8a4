#include "ethoarena/friq/registry.hpp"

#include <array>
#include <string>

#include "ethoarena/common/error.hpp"
#include "ethoarena/friq/environments.hpp"
#include "ethoarena/friq/presets.hpp"
#include "ethoarena/friq/problem.hpp"

namespace ethoarena::friq {

namespace {

template <class Env>
std::unique_ptr<Environment> make() {
  return std::make_unique<Env>();
}

// max_episode_steps and reward_threshold: the FRIQ reference's episode length and "good episode"
// reward for the FRIQ tasks, Gymnasium's registration for CartPole-v1 (500 steps, 475).
const std::array<EnvSpec, 4> kRegistry{{
    {"cartpole", "FRIQ cart-pole (Barto-Sutton-Anderson, 21 graded forces, start [1, 0, 0, 0])",
     make<CartPoleFriq>, 1000, 0.0, presets::cartpole},
    {"cartpole-v1", "Gymnasium CartPole-v1 (+-10 N, 2.4 m / 12 deg, +1 per step, 500 steps)",
     make<CartPoleV1>, 500, 475.0, presets::cartpole_v1},
    {"mountaincar", "FRIQ mountain car (-10 per step, +1000 at position 0.45)", make<MountainCar>,
     1000, -5000.0, presets::mountaincar},
    {"acrobot", "FRIQ acrobot (-10 per step, +1000 when the tip reaches height +1)", make<Acrobot>,
     1000, 0.0, presets::acrobot},
}};

}  // namespace

std::span<const EnvSpec> registered_envs() noexcept {
  return kRegistry;
}

const EnvSpec& env_spec(std::string_view id) {
  for (const auto& spec : kRegistry) {
    if (spec.id == id) return spec;
  }
  std::string known;
  for (const auto& spec : kRegistry)
    known += (known.empty() ? "" : ", ") + std::string(spec.id);
  throw Error(ErrorCategory::kValidation,
              "unknown environment '" + std::string(id) + "' (known: " + known + ")");
}

std::unique_ptr<Environment> make_env(std::string_view id) {
  const EnvSpec& spec = env_spec(id);
  auto env = spec.entry_point();
  if (spec.max_episode_steps)
    return std::make_unique<TimeLimit>(std::move(env), *spec.max_episode_steps);
  return env;
}

std::vector<std::string> problem_names() {
  std::vector<std::string> names;
  for (const auto& spec : kRegistry)
    names.emplace_back(spec.id);
  return names;
}

Problem make_problem(std::string_view name) {
  const EnvSpec& spec = env_spec(name);
  Problem p = spec.preset();
  p.name = spec.id;
  p.title = spec.title;
  p.make_environment = spec.entry_point;
  if (spec.max_episode_steps) p.parameters.max_steps = *spec.max_episode_steps;
  if (spec.reward_threshold) p.parameters.reward_good_above = *spec.reward_threshold;
  return p;
}

}  // namespace ethoarena::friq
