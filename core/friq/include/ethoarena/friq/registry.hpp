#pragma once
/// @file
/// The registry of environments, like gymnasium.register / gymnasium.make: an id names an entry
/// point (the environment factory) and its metadata (max_episode_steps for the TimeLimit wrapper,
/// reward_threshold: the total episode reward above which the task counts as solved), plus FRIQ's
/// preset for it (presets.hpp). make_problem (problem.hpp) and the CLI (`ethoarena friq envs`)
/// read this table; nothing else lists environments. The built-in environments are always there;
/// a library above core/friq adds its own with register_env (gymnasium.register), e.g. the SST
/// behaviour environments of core/behaviours.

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

/// Every registered environment, in registration order (the built-ins first). The span is valid
/// until the next register_env.
[[nodiscard]] std::span<const EnvSpec> registered_envs() noexcept;
/// gymnasium.register: adds `spec` (its id and title must outlive the process, e.g. literals).
/// Registering an id again with the same entry point and preset is a no-op; with different ones it
/// throws ethoarena::Error (kValidation). Thread-safe against other register_env calls; call it
/// before any thread reads the registry (at start-up).
void register_env(const EnvSpec& spec);
/// The spec of `id`; throws ethoarena::Error (kValidation) naming the known ids otherwise.
[[nodiscard]] const EnvSpec& env_spec(std::string_view id);
/// gymnasium.make: the environment of `id`, wrapped in TimeLimit(max_episode_steps) when it has
/// one.
[[nodiscard]] std::unique_ptr<Environment> make_env(std::string_view id);

}  // namespace ethoarena::friq
