#pragma once
/// @file
/// The environment interface, mirroring Gymnasium: `reset(seed) -> observation`,
/// `step(action) -> (observation, reward, terminated, truncated)`, and time limits as a wrapper.
/// Actions are indices into a finite list of action values (FRIQ's action antecedent values).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ethoarena::friq {

using Observation = std::vector<double>;

/// What `Environment::step` returns (Gymnasium's 5-tuple without the info dict).
struct StepResult {
  Observation observation;
  double reward = 0.0;
  bool terminated = false;  ///< a terminal state of the task (failure or goal)
  bool truncated = false;   ///< cut off from outside, e.g. by TimeLimit
};

class Environment {
 public:
  virtual ~Environment() = default;

  /// Registry name, e.g. "cartpole".
  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] virtual std::size_t observation_size() const = 0;
  /// The action values; `step(i)` applies `actions()[i]`.
  [[nodiscard]] virtual const std::vector<double>& actions() const = 0;
  /// Starts an episode. Deterministic environments ignore the seed; stochastic ones re-seed when
  /// one is given and continue their random stream otherwise (as Gymnasium does).
  virtual Observation reset(std::optional<std::uint64_t> seed = std::nullopt) = 0;
  /// Applies action index `action`; throws ethoarena::Error (kValidation) for a bad index.
  virtual StepResult step(std::size_t action) = 0;
};

/// Gymnasium's TimeLimit: `truncated` becomes true on the step that reaches `max_steps`
/// (unless that step is also terminal).
class TimeLimit final : public Environment {
 public:
  TimeLimit(std::unique_ptr<Environment> inner, std::size_t max_steps);

  [[nodiscard]] std::string name() const override { return inner_->name(); }
  [[nodiscard]] std::size_t observation_size() const override { return inner_->observation_size(); }
  [[nodiscard]] const std::vector<double>& actions() const override { return inner_->actions(); }
  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(std::size_t action) override;

  [[nodiscard]] std::size_t max_steps() const noexcept { return max_steps_; }
  [[nodiscard]] std::size_t elapsed_steps() const noexcept { return elapsed_; }
  [[nodiscard]] Environment& inner() noexcept { return *inner_; }

 private:
  std::unique_ptr<Environment> inner_;
  std::size_t max_steps_;
  std::size_t elapsed_ = 0;
};

}  // namespace ethoarena::friq
