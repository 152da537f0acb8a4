#pragma once
/// @file
/// The registry of environments, like gymnasium.register / gymnasium.make: an id names an entry
/// point (the environment factory) and its metadata (max_episode_steps for the TimeLimit wrapper,
/// reward_threshold: the total episode reward above which the task counts as solved), plus FRIQ's
/// preset for it (presets.hpp). make_problem (problem.hpp) and the CLI (`ethoarena friq envs`)
/// read this table; nothing else lists environments.

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "ethoarena/friq/environment.hpp"

namespace ethoarena::friq {

struct Problem;

/// One registered environment (gymnasium.envs.registration.EnvSpec).
struct EnvSpec {
  std::string_view id;                            ///< e.g. "cartpole-v1"
  std::string_view title;                         ///< one line for listings
  std::unique_ptr<Environment> (*entry_point)();  ///< the environment without time limit
  std::optional<std::size_t> max_episode_steps;   ///< TimeLimit of make_env
  std::optional<double> reward_threshold;         ///< solved above this total reward
  Problem (*preset)();                            ///< FRIQ's set-up (presets.hpp)
};

/// Every registered environment, in registration order.
[[nodiscard]] std::span<const EnvSpec> registered_envs() noexcept;
/// The spec of `id`; throws ethoarena::Error (kValidation) naming the known ids otherwise.
[[nodiscard]] const EnvSpec& env_spec(std::string_view id);
/// gymnasium.make: the environment of `id`, wrapped in TimeLimit(max_episode_steps) when it has
/// one.
[[nodiscard]] std::unique_ptr<Environment> make_env(std::string_view id);

}  // namespace ethoarena::friq
