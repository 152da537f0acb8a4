#pragma once
/// @file
/// FRIQ-learning (dissertation chapter III; reference behaviour in docs/friq.md): SARSA-order
/// updates of a FIVE-modelled Q, incremental rule-base construction from the 2^(N+1) corners with
/// per-dimension possible-position vectors, and the stop criterion. The defaults reproduce the
/// reference exactly (overwrite update, 0.05 weight threshold, newest-rule exclusion, greedy action
/// selection); each quirk can be switched off.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "ethoarena/friq/problem.hpp"
#include "ethoarena/friq/q_function.hpp"
#include "ethoarena/friq/rule_base.hpp"

namespace ethoarena::friq {

enum class UpdateForm {
  kReference,  ///< q_k <- Q(s,a) + Qdiff * w_k (the MATLAB/C framework; default)
  kGradient,   ///< q_k <- q_k + Qdiff * w_k (dissertation eq. 18)
};

struct LearnerOptions {
  UpdateForm update = UpdateForm::kReference;
  double weight_threshold = 0.05;   ///< rules with w_k above this are updated
  bool exclude_newest_rule = true;  ///< the reference "numofrules" quirk
  /// Exploration probability; 0 = always greedy (the reference runs). Decays by the problem's
  /// epsilon_decay after each construction episode.
  double epsilon = 0.0;
  std::uint64_t seed = 0;  ///< seeds the exploration RNG and the environment resets
  std::optional<std::size_t> max_episodes;  ///< default: the problem's cap
  bool stop_on_convergence = true;          ///< false: run exactly max_episodes episodes
  QOptions q;
};

/// LearnerOptions{} with the update form and newest-rule rule the problem suggests
/// (LearningParameters::gradient_update, exclude_newest_rule): what `friq train ENV` runs.
[[nodiscard]] inline LearnerOptions default_learner_options(const Problem& problem) {
  LearnerOptions o;
  o.update = problem.parameters.gradient_update ? UpdateForm::kGradient : UpdateForm::kReference;
  o.exclude_newest_rule = problem.parameters.exclude_newest_rule;
  return o;
}

struct EpisodeRecord {
  std::size_t episode = 0;  ///< 1-based
  std::size_t steps = 0;
  double reward = 0.0;
  std::size_t rules = 0;      ///< rule count after the episode
  double max_q_change = 0.0;  ///< max |q_k(end) - q_k(start)| (NaN when rules were added)
  double epsilon = 0.0;       ///< exploration probability used
};

struct ConstructionResult {
  std::vector<EpisodeRecord> episodes;
  RuleBase rules;
  bool converged = false;             ///< the stop criterion was met
  std::size_t converged_episode = 0;  ///< first episode that met it (0 = never)
  std::size_t total_steps = 0;
  double seconds = 0.0;
};

struct EvaluationResult {
  std::size_t steps = 0;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  Info info;  ///< the last step's info (the environment's verdict, where it gives one)
};

/// The 2^(N+1) corner rules, q = parameters.initial_q (0 in the reference), first antecedent the
/// most significant bit (bit 0 = the min of that dimension's grid, bit 1 = the max), as
/// dissertation Table 3.
[[nodiscard]] RuleBase initial_rule_base(const Problem& problem);

/// FRIQ_check_possible_states: the position a new rule takes in one dimension for observation
/// `obs`, inserting a mid-point into `positions` when epsilon <= gap/2 and obs lies in the middle
/// half of the gap; otherwise the nearer neighbour, an exact tie going to the upper one; outside
/// the range the end point.
[[nodiscard]] double snap_to_possible_position(double obs, std::vector<double>& positions,
                                               double epsilon);

class FriqLearner {
 public:
  explicit FriqLearner(Problem problem, LearnerOptions options = {});
  FriqLearner(Problem problem, LearnerOptions options, const RuleBase& initial);

  /// One episode; with `learn` the rule base is updated and grown. Throws ethoarena::Error
  /// (kNumeric) when the environment returns a NaN reward.
  EpisodeRecord run_episode(bool learn = true);
  /// Episodes until the stop criterion (or the cap); `progress` is called after each.
  ConstructionResult construct(const std::function<void(const EpisodeRecord&)>& progress = {});

  [[nodiscard]] RuleBase rules() const { return rules_of(model_); }
  [[nodiscard]] const Problem& problem() const noexcept { return problem_; }
  [[nodiscard]] std::size_t total_steps() const noexcept { return total_steps_; }

 private:
  std::size_t select_action(std::span<const double> state);
  void update(std::span<const double> s, std::size_t a, double r, std::span<const double> sp,
              std::size_t ap, bool terminated);
  void weighted_update(std::span<const double> s, std::size_t a, double q_now, double qdiff);

  Problem problem_;
  LearnerOptions options_;
  QModel model_;
  std::unique_ptr<Environment> env_;
  std::vector<std::vector<double>> positions_;  ///< possible rule positions, states then action
  std::size_t active_rules_ = 0;                ///< the reference's numofrules
  double epsilon_ = 0.0;
  std::mt19937_64 rng_;
  std::size_t episode_ = 0;
  std::size_t total_steps_ = 0;
  std::vector<std::pair<std::size_t, double>> significant_;
  std::vector<double> point_;
};

/// One greedy episode (learning off) with a frozen rule base, the environment reset with `seed`
/// (the default 0 is the reference's single evaluation run).
[[nodiscard]] EvaluationResult evaluate_greedy(const Problem& problem, const RuleBase& rules,
                                               QOptions q = {}, std::uint64_t seed = 0);

/// Greedy episodes with seeds first_seed, first_seed + 1, … (Gymnasium-style evaluation).
struct EvaluationSummary {
  std::vector<EvaluationResult> episodes;
  double mean_return = 0.0;
  double std_return = 0.0;  ///< population standard deviation
  double min_return = 0.0;
  double max_return = 0.0;
};
[[nodiscard]] EvaluationSummary evaluate_episodes(const Problem& problem, const RuleBase& rules,
                                                  std::size_t episodes, std::uint64_t first_seed,
                                                  QOptions q = {});

}  // namespace ethoarena::friq
