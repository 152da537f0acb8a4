#include "ethoarena/friq/learner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ethoarena/common/error.hpp"

namespace ethoarena::friq {

namespace {

double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// The problem's action values index the environment's Discrete action space.
void check_action_count(const Problem& problem, const Environment& env) {
  const Discrete space = env.action_space();
  if (space.n < 0 || static_cast<std::size_t>(space.n) != problem.action.values.size()) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("{}: {} action values for an action space Discrete({})", problem.name,
                            problem.action.values.size(), space.n));
  }
}

void check_reward(double reward, std::size_t step) {
  if (std::isnan(reward)) {
    throw Error(ErrorCategory::kNumeric,
                fmt::format("environment returned a NaN reward at step {}", step));
  }
}

}  // namespace

RuleBase initial_rule_base(const Problem& problem) {
  const std::size_t dims = problem.antecedent_count();
  if (dims == 0 || dims > 20)
    throw Error(ErrorCategory::kValidation, "problem needs 1..20 antecedents");
  RuleBase rules(dims);
  std::vector<double> row(dims);
  for (std::size_t code = 0; code < (std::size_t{1} << dims); ++code) {
    for (std::size_t d = 0; d < dims; ++d) {
      const auto& values = problem.dimension(d).values;
      const bool high = ((code >> (dims - 1 - d)) & 1U) != 0;
      row[d] = high ? values.back() : values.front();
    }
    rules.append(row, problem.parameters.initial_q);
  }
  return rules;
}

double snap_to_possible_position(double obs, std::vector<double>& positions, double epsilon) {
  const std::size_t n = positions.size();
  std::size_t j = n;  // first position with obs < position
  for (std::size_t i = 0; i < n; ++i) {
    if (obs < positions[i]) {
      j = i;
      break;
    }
  }
  if (j == 0) return positions.front();
  if (j == n) return positions.back();
  const std::size_t lo = j - 1;
  const double gap = std::abs(positions[j] - positions[lo]);
  const double start = gap / 4 + positions[lo];
  const double stop = gap / 4 * 3 + positions[lo];
  if (epsilon <= gap / 2 && start <= obs && obs <= stop) {
    const double mid = positions[lo] + gap / 2;
    positions.insert(positions.begin() + static_cast<std::ptrdiff_t>(j), mid);
    return mid;
  }
  const double below = obs - positions[lo];
  const double above = positions[j] - obs;
  return below < above ? positions[lo] : positions[j];
}

FriqLearner::FriqLearner(Problem problem, LearnerOptions options)
    : FriqLearner(problem, options, initial_rule_base(problem)) {}

FriqLearner::FriqLearner(Problem problem, LearnerOptions options, const RuleBase& initial)
    : problem_(std::move(problem)),
      options_(options),
      model_(make_q_model(problem_, initial, options.q)),
      env_(problem_.environment()),
      epsilon_(options.epsilon),
      rng_(options.seed) {
  if (!(options_.epsilon >= 0 && options_.epsilon <= 1)) {
    throw Error(ErrorCategory::kValidation, "epsilon must lie in [0, 1]");
  }
  check_action_count(problem_, *env_);
  for (const auto& dim : problem_.states)
    positions_.push_back(dim.values);
  positions_.push_back(problem_.action.values);
  active_rules_ = model_.size();
}

std::size_t FriqLearner::select_action(std::span<const double> state) {
  if (epsilon_ > 0 && uniform01(rng_) < epsilon_) {
    return static_cast<std::size_t>(rng_() % problem_.action.values.size());
  }
  return model_.best_action(state);
}

void FriqLearner::weighted_update(std::span<const double> s, std::size_t a, double q_now,
                                  double qdiff) {
  model_.significant_weights(s, problem_.action.values[a], options_.weight_threshold, significant_);
  const std::size_t limit = options_.exclude_newest_rule ? active_rules_ : model_.size();
  for (const auto& [k, w] : significant_) {
    if (k >= limit) break;
    const double updated =
        options_.update == UpdateForm::kReference ? q_now + qdiff * w : model_.q(k) + qdiff * w;
    model_.set_q(k, updated);
  }
}

void FriqLearner::update(std::span<const double> s, std::size_t a, double r,
                         std::span<const double> sp, std::size_t ap, bool terminated) {
  const LearningParameters& p = problem_.parameters;
  const double q_now = model_.evaluate(s, problem_.action.values[a]);
  const bool bootstrap = p.bootstrap_terminal || !terminated;
  const double q_p = bootstrap ? model_.evaluate(sp, problem_.action.values[ap]) : 0.0;
  const double qdiff = p.alpha * (r + p.gamma * q_p - q_now);
  if (std::isnan(qdiff)) throw Error(ErrorCategory::kNumeric, "Q update is NaN (empty rule base?)");
  if (qdiff > p.qdiff_pos_boundary || qdiff < p.qdiff_neg_boundary) {
    const std::size_t states = problem_.state_count();
    point_.resize(states + 1);
    for (std::size_t d = 0; d < states; ++d) {
      point_[d] =
          snap_to_possible_position(s[d], positions_[d], problem_.states[d].insertion_epsilon);
    }
    point_[states] = snap_to_possible_position(problem_.action.values[a], positions_[states],
                                               problem_.action.insertion_epsilon);
    const std::span<const double> state_part = std::span<const double>(point_).first(states);
    const double q_new = model_.evaluate(state_part, point_[states]) + qdiff;
    active_rules_ = model_.size();
    if (!model_.find_rule(state_part, point_[states])) {
      model_.add_rule(state_part, point_[states], q_new);
      if (!options_.exclude_newest_rule) active_rules_ = model_.size();
      return;
    }
  }
  weighted_update(s, a, q_now, qdiff);
}

EpisodeRecord FriqLearner::run_episode(bool learn) {
  ++episode_;
  EpisodeRecord record;
  record.episode = episode_;
  record.epsilon = epsilon_;
  const std::size_t rules_before = model_.size();
  const std::vector<double> q_before(model_.qs().begin(), model_.qs().end());

  Observation s = env_->reset(options_.seed + episode_).observation;
  const std::int64_t first_action = env_->action_space().start;
  std::size_t a = select_action(s);
  for (;;) {
    const StepResult step = env_->step(first_action + static_cast<std::int64_t>(a));
    ++record.steps;
    check_reward(step.reward, record.steps);
    record.reward += step.reward;
    Observation sp = problem_.quantise(step.observation);
    const std::size_t ap = select_action(sp);
    if (learn) update(s, a, step.reward, sp, ap, step.terminated);
    s = std::move(sp);
    a = ap;
    if (step.terminated || step.truncated) break;
  }
  total_steps_ += record.steps;
  record.rules = model_.size();
  if (record.rules == rules_before) {
    for (std::size_t k = 0; k < rules_before; ++k) {
      record.max_q_change = std::max(record.max_q_change, std::abs(model_.q(k) - q_before[k]));
    }
  } else {
    record.max_q_change = std::nan("");
  }
  if (learn && epsilon_ > 0) {
    epsilon_ = std::max(epsilon_ * problem_.parameters.epsilon_decay,
                        std::min(epsilon_, problem_.parameters.epsilon_min));
  }
  return record;
}

ConstructionResult FriqLearner::construct(
    const std::function<void(const EpisodeRecord&)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  ConstructionResult result;
  const std::size_t cap = options_.max_episodes.value_or(problem_.parameters.max_episodes);
  const LearningParameters& p = problem_.parameters;
  for (std::size_t e = 0; e < cap; ++e) {
    const EpisodeRecord record = run_episode(true);
    result.episodes.push_back(record);
    if (progress) progress(record);
    if (result.episodes.size() >= 2) {
      const EpisodeRecord& prev = result.episodes[result.episodes.size() - 2];
      const bool same = prev.rules == record.rules && prev.steps == record.steps &&
                        record.reward > p.reward_good_above && prev.reward == record.reward;
      if (same && record.max_q_change < p.qdiff_final_tolerance) {
        if (!result.converged) result.converged_episode = record.episode;
        result.converged = true;
        if (options_.stop_on_convergence) break;
      }
    }
  }
  result.rules = rules_of(model_);
  result.total_steps = total_steps_;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

namespace {

EvaluationResult greedy_episode(const Problem& problem, const QModel& model, Environment& env,
                                std::uint64_t seed) {
  EvaluationResult result;
  Observation s = env.reset(seed).observation;
  const std::int64_t first_action = env.action_space().start;
  std::size_t a = model.best_action(s);
  for (;;) {
    const StepResult step = env.step(first_action + static_cast<std::int64_t>(a));
    ++result.steps;
    check_reward(step.reward, result.steps);
    result.reward += step.reward;
    const Observation sp = problem.quantise(step.observation);
    a = model.best_action(sp);
    if (step.terminated || step.truncated) {
      result.terminated = step.terminated;
      result.truncated = step.truncated;
      result.info = step.info;
      break;
    }
  }
  return result;
}

}  // namespace

EvaluationSummary evaluate_episodes(const Problem& problem, const RuleBase& rules,
                                    std::size_t episodes, std::uint64_t first_seed, QOptions q) {
  const QModel model = make_q_model(problem, rules, q);
  const auto env = problem.environment();
  check_action_count(problem, *env);
  EvaluationSummary summary;
  double sum = 0;
  for (std::size_t e = 0; e < episodes; ++e) {
    summary.episodes.push_back(greedy_episode(problem, model, *env, first_seed + e));
    sum += summary.episodes.back().reward;
  }
  if (episodes == 0) return summary;
  summary.mean_return = sum / double(episodes);
  double ss = 0;
  summary.min_return = summary.max_return = summary.episodes.front().reward;
  for (const auto& r : summary.episodes) {
    ss += (r.reward - summary.mean_return) * (r.reward - summary.mean_return);
    summary.min_return = std::min(summary.min_return, r.reward);
    summary.max_return = std::max(summary.max_return, r.reward);
  }
  summary.std_return = std::sqrt(ss / double(episodes));
  return summary;
}

EvaluationResult evaluate_greedy(const Problem& problem, const RuleBase& rules, QOptions q,
                                 std::uint64_t seed) {
  const QModel model = make_q_model(problem, rules, q);
  const auto env = problem.environment();
  check_action_count(problem, *env);
  return greedy_episode(problem, model, *env, seed);
}

}  // namespace ethoarena::friq
