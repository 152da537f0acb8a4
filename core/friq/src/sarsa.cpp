#include "ethoarena/friq/sarsa.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "ethoarena/common/error.hpp"

namespace ethoarena::friq {

namespace {

double sign(double v) {
  return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0);
}

/// The state list (lexicographic, last dimension fastest) and how raw values are pre-mapped.
struct StateList {
  std::vector<std::vector<double>> grids;
  std::vector<bool> use_sign;
  std::vector<double> rows;  // states x dims
  std::size_t dims = 0;

  void build() {
    dims = grids.size();
    std::size_t count = 1;
    for (const auto& g : grids)
      count *= g.size();
    rows.assign(count * dims, 0.0);
    for (std::size_t s = 0; s < count; ++s) {
      std::size_t rest = s;
      for (std::size_t d = dims; d-- > 0;) {
        rows[s * dims + d] = grids[d][rest % grids[d].size()];
        rest /= grids[d].size();
      }
    }
  }
  [[nodiscard]] std::size_t size() const { return dims == 0 ? 0 : rows.size() / dims; }

  /// Martin's DiscretizeState: first entry of minimum Euclidean distance.
  [[nodiscard]] std::size_t index(const Observation& raw) const {
    if (raw.size() != dims) throw Error(ErrorCategory::kValidation, "observation size mismatch");
    std::vector<double> x(raw);
    for (std::size_t d = 0; d < dims; ++d) {
      if (std::isnan(x[d])) throw Error(ErrorCategory::kNumeric, "NaN observation");
      if (use_sign[d]) x[d] = sign(x[d]);
    }
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    const std::size_t n = size();
    for (std::size_t s = 0; s < n; ++s) {
      double sum = 0;
      for (std::size_t d = 0; d < dims; ++d) {
        const double diff = rows[s * dims + d] - x[d];
        sum += diff * diff;
      }
      const double dist = std::sqrt(sum);
      if (dist < best_d) {
        best_d = dist;
        best = s;
      }
    }
    return best;
  }
};

std::size_t greedy(const std::vector<double>& q, std::size_t s, std::size_t actions) {
  std::size_t best = 0;
  for (std::size_t a = 1; a < actions; ++a) {
    if (q[s * actions + a] > q[s * actions + best]) best = a;
  }
  return best;
}

}  // namespace

SarsaResult run_discrete_sarsa(const Problem& problem, const SarsaOptions& options) {
  StateList list;
  std::unique_ptr<Environment> env;
  if (problem.table_baseline) {
    list.grids = problem.table_baseline->grids;
    list.use_sign = problem.table_baseline->use_sign;
    env =
        std::make_unique<TimeLimit>(problem.table_baseline->make_environment(options.martin_start),
                                    problem.parameters.max_steps);
  } else {
    for (const auto& dim : problem.states)
      list.grids.push_back(dim.values);
    list.use_sign.assign(list.grids.size(), false);
    env = problem.environment();
  }
  list.build();
  SarsaResult result;
  result.states = list.size();
  result.actions = static_cast<std::size_t>(env->action_space().n);
  const std::int64_t first_action = env->action_space().start;
  const std::size_t actions = result.actions;
  result.q.assign(result.states * actions, 0.0);
  std::mt19937_64 rng(options.seed);
  double epsilon = options.epsilon;
  auto select = [&](std::size_t s) {
    if (epsilon > 0 && static_cast<double>(rng() >> 11) * 0x1.0p-53 < epsilon) {
      return static_cast<std::size_t>(rng() % actions);
    }
    return greedy(result.q, s, actions);
  };
  for (std::size_t episode = 1; episode <= options.max_episodes; ++episode) {
    EpisodeRecord record;
    record.episode = episode;
    record.epsilon = epsilon;
    record.rules = result.q.size();
    Observation x = env->reset(options.seed + episode).observation;
    std::size_t s = list.index(x);
    std::size_t a = select(s);
    bool truncated = false;
    bool terminated = false;
    for (;;) {
      const StepResult step = env->step(first_action + static_cast<std::int64_t>(a));
      ++record.steps;
      if (std::isnan(step.reward))
        throw Error(ErrorCategory::kNumeric, "environment returned a NaN reward");
      record.reward += step.reward;
      const std::size_t sp = list.index(step.observation);
      const std::size_t ap = select(sp);
      double& qsa = result.q[s * actions + a];
      qsa = qsa + options.alpha * (step.reward + options.gamma * result.q[sp * actions + ap] - qsa);
      s = sp;
      a = ap;
      if (step.terminated || step.truncated) {
        truncated = step.truncated;
        terminated = step.terminated;
        break;
      }
    }
    result.episodes.push_back(record);
    if (epsilon > 0) epsilon *= problem.parameters.epsilon_decay;
    const bool success = problem.success == Success::kReachGoal ? terminated : truncated;
    if (success && !result.first_success) {
      result.first_success = episode;
      if (options.stop_at_first_success) break;
    }
  }
  return result;
}

}  // namespace ethoarena::friq
