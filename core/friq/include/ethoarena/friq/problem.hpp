#pragma once
/// @file
/// A FRIQ-learning problem: the environment factory plus everything FRIQ needs to model Q(s, a)
/// with FIVE (state grids, insertion epsilons, steepness, universes), the observation quantiser,
/// the learning parameters and the linguistic labels used to print rule bases. make_problem builds
/// one for each registered environment (registry.hpp) from its preset (presets.hpp): the FRIQ
/// reference (cart-pole, docs/friq.md) and the FRIQ framework's examples (mountain car, acrobot).
/// Learners use only the Environment API and these fields, never the name.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/friq/environment.hpp"

namespace ethoarena::friq {

/// One antecedent dimension (a state variable or the action).
struct Dimension {
  std::string name;                 ///< e.g. "s3" or "a"
  std::string description;          ///< e.g. "angular offset of the pole"
  std::vector<double> values;       ///< grid of possible rule positions ("possible states")
  double insertion_epsilon = 1.0;   ///< FRIQ's statediv: mid-points need epsilon <= gap / 2
  double steepness = 1.0;           ///< constant scaling of the vague environment
  std::vector<double> universe;     ///< discrete, uniformly spaced universe
  std::vector<std::string> labels;  ///< one linguistic label per grid value (may be empty)
};

/// Learning parameters (defaults: the cart-pole reference).
struct LearningParameters {
  double alpha = 0.3;
  double gamma = 1.0;
  double epsilon = 0.001;              ///< the preset's suggested exploration probability
                                       ///< (informative; LearnerOptions::epsilon is what runs)
  double epsilon_decay = 0.99;         ///< multiplied into epsilon after each construction episode
  double epsilon_min = 0.0;            ///< the decay stops at this exploration probability
  double qdiff_pos_boundary = 1.0;     ///< insert a rule when Qdiff > this …
  double qdiff_neg_boundary = -200.0;  ///< … or Qdiff < this
  double qdiff_final_tolerance = 250.0;  ///< stop needs max |q change| in an episode below this
  double reward_good_above = 0.0;        ///< stop / reduction need a total reward above this (the
                                         ///< registry's reward_threshold)
  std::size_t max_steps = 1000;          ///< the registry's max_episode_steps
  std::size_t max_episodes = 2000;
  /// On a terminating step (not a time-limit truncation) the reference still adds
  /// gamma * Q(s', a') of the failure state (true). false uses the Q-learning target r alone,
  /// which a +1-per-step reward such as Gymnasium's CartPole-v1 needs (docs/friq.md).
  bool bootstrap_terminal = true;
  /// q of the 2^(N+1) corner rules the construction starts from (the reference: 0). An
  /// optimistic value (e.g. the largest return, 1/(1 - gamma) for +1 per step) makes greedy
  /// action selection try every action (docs/friq.md, "CartPole-v1").
  double initial_q = 0.0;
  /// The learner settings the problem was tuned with (default_learner_options): the dissertation's
  /// gradient update (eq. 18) instead of the reference's overwrite, and whether the newest rule is
  /// left out of the update (the reference quirk). Command-line and problem-file values win.
  bool gradient_update = false;
  bool exclude_newest_rule = true;
};

/// A problem's own state table for the discrete SARSA baseline (sarsa.hpp), when it has one.
struct TableBaseline {
  std::vector<std::vector<double>> grids;  ///< per state dimension; states = their product
  std::vector<bool> use_sign;              ///< map the raw value to its sign first
  /// The environment (without time limit); `martin_start` picks Martin's start state.
  std::function<std::unique_ptr<Environment>(bool martin_start)> make_environment;
};

/// Maps a raw observation to the point the rule base sees.
using Quantiser = std::function<Observation(const Observation&)>;

/// What a successful episode is, for reports and the SARSA baseline's "first success".
enum class Success {
  kSurviveTimeLimit,  ///< balancing tasks: the episode lasts until the time limit (truncated)
  kReachGoal,         ///< goal tasks (mountain car, acrobot): the episode terminates at the goal;
                      ///< reaching the time limit is a time-out, a failure
};

struct Problem {
  std::string name;
  std::string title;
  std::function<std::unique_ptr<Environment>()> make_environment;  ///< without time limit
  std::vector<Dimension> states;
  Dimension action;  ///< values = the environment's action values
  Quantiser quantise;
  LearningParameters parameters;
  Success success = Success::kSurviveTimeLimit;
  /// Empty: the baseline uses the FRIQ grids and make_environment.
  std::optional<TableBaseline> table_baseline;

  [[nodiscard]] std::size_t state_count() const noexcept { return states.size(); }
  [[nodiscard]] std::size_t antecedent_count() const noexcept { return states.size() + 1; }
  /// Dimension i, counting the action as the last one.
  [[nodiscard]] const Dimension& dimension(std::size_t i) const {
    return i < states.size() ? states[i] : action;
  }
  /// A fresh environment wrapped in TimeLimit(parameters.max_steps).
  [[nodiscard]] std::unique_ptr<Environment> environment() const;
};

/// The ids of the registered environments (registry.hpp), in registration order.
[[nodiscard]] std::vector<std::string> problem_names();
/// The FRIQ problem of a registered environment: its preset (presets.hpp) with the registry's
/// name, title, environment, max_episode_steps (parameters.max_steps) and reward_threshold
/// (parameters.reward_good_above). Throws ethoarena::Error (kValidation) naming the known ids for
/// an unknown one.
[[nodiscard]] Problem make_problem(std::string_view name);

}  // namespace ethoarena::friq
