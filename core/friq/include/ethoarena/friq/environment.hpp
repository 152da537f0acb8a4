#pragma once
/// @file
/// The environment interface, following Gymnasium's `Env` (docs/friq.md, "Environments"):
/// `action_space()` (a Discrete) and `observation_space()` (a Box); `reset(seed)` returns
/// `{observation, info}`; `step(action)` returns `{observation, reward, terminated, truncated,
/// info}`; time limits are a wrapper (TimeLimit). Actions are elements of the action space; a
/// learner maps its i-th action value to `action_space().start + i`. Registered environments and
/// their metadata are in registry.hpp.

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/friq/spaces.hpp"

namespace ethoarena::friq {

using Observation = std::vector<double>;
/// Gymnasium's info dict, restricted to numbers (empty for the built-in environments).
using Info = std::map<std::string, double>;

/// What `Environment::reset` returns.
struct ResetResult {
  Observation observation;
  Info info;
};

/// What `Environment::step` returns (Gymnasium's 5-tuple).
struct StepResult {
  Observation observation;
  double reward = 0.0;
  bool terminated = false;  ///< a terminal state of the task (failure or goal)
  bool truncated = false;   ///< cut off from outside, e.g. by TimeLimit
  Info info;
};

class Environment {
 public:
  virtual ~Environment() = default;

  [[nodiscard]] virtual Discrete action_space() const = 0;
  [[nodiscard]] virtual Box observation_space() const = 0;
  /// Starts an episode. Deterministic environments ignore the seed; stochastic ones re-seed when
  /// one is given and continue their random stream otherwise (as Gymnasium does).
  virtual ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) = 0;
  /// Applies `action`; throws ethoarena::Error (kValidation) when it is not in action_space().
  virtual StepResult step(std::int64_t action) = 0;
};

/// Gymnasium's TimeLimit: `truncated` becomes true on the step that reaches `max_episode_steps`
/// (unless that step is also terminal).
class TimeLimit final : public Environment {
 public:
  TimeLimit(std::unique_ptr<Environment> inner, std::size_t max_episode_steps);

  [[nodiscard]] Discrete action_space() const override { return inner_->action_space(); }
  [[nodiscard]] Box observation_space() const override { return inner_->observation_space(); }
  ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(std::int64_t action) override;

  [[nodiscard]] std::size_t max_episode_steps() const noexcept { return max_steps_; }
  [[nodiscard]] std::size_t elapsed_steps() const noexcept { return elapsed_; }
  [[nodiscard]] Environment& inner() noexcept { return *inner_; }

 private:
  std::unique_ptr<Environment> inner_;
  std::size_t max_steps_;
  std::size_t elapsed_ = 0;
};

}  // namespace ethoarena::friq
