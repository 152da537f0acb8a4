#include "ethoarena/friq/registry.hpp"

#include <array>
#include <mutex>
#include <string>
#include <vector>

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

// The table gymnasium.register writes to: the built-ins, then what register_env added. It is the
// process's one environment table (as Gymnasium's registry is); it only ever grows.
std::vector<EnvSpec>& table() {
  static std::vector<EnvSpec> specs(kRegistry.begin(), kRegistry.end());
  return specs;
}

}  // namespace

std::span<const EnvSpec> registered_envs() noexcept {
  return table();
}

void register_env(const EnvSpec& spec) {
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  if (spec.id.empty() || spec.entry_point == nullptr || spec.preset == nullptr) {
    throw Error(ErrorCategory::kValidation,
                "register_env needs an id, an entry point and a preset");
  }
  for (const auto& known : table()) {
    if (known.id != spec.id) continue;
    if (known.entry_point == spec.entry_point && known.preset == spec.preset) return;
    throw Error(ErrorCategory::kValidation,
                "environment '" + std::string(spec.id) + "' is already registered differently");
  }
  table().push_back(spec);
}

const EnvSpec& env_spec(std::string_view id) {
  for (const auto& spec : table()) {
    if (spec.id == id) return spec;
  }
  std::string known;
  for (const auto& spec : table())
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
  for (const auto& spec : table())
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
