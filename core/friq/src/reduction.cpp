#include "ethoarena/friq/reduction.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ethoarena/common/error.hpp"
#include "ethoarena/friq/learner.hpp"

namespace ethoarena::friq {

namespace {

/// Untested rule indices ordered by |q| (ascending or descending), ties by index.
std::vector<std::size_t> candidates(const RuleBase& current, const std::vector<bool>& tested,
                                    bool ascending) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < current.size(); ++k) {
    if (!tested[k]) order.push_back(k);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double qa = std::abs(current.q(a));
    const double qb = std::abs(current.q(b));
    return ascending ? qa < qb : qa > qb;
  });
  return order;
}

// Greedy episodes with seeds 0 .. episodes-1: mean reward, largest step count. One episode is
// exactly evaluate_greedy.
EvaluationResult evaluate_episodes(const Problem& problem, const RuleBase& rules,
                                   const ReductionOptions& options) {
  EvaluationResult total = evaluate_greedy(problem, rules, options.q, 0);
  for (std::size_t e = 1; e < options.episodes; ++e) {
    const EvaluationResult r = evaluate_greedy(problem, rules, options.q, e);
    total.reward += r.reward;
    total.steps = std::max(total.steps, r.steps);
  }
  if (options.episodes > 1) total.reward /= static_cast<double>(options.episodes);
  return total;
}

}  // namespace

std::vector<std::size_t> CellRemovalStrategy::propose(const RuleBase& current,
                                                      const std::vector<bool>& tested) {
  const std::size_t n = current.antecedent_count();
  if (n == 0) return {};
  struct Cell {
    std::vector<double> state;
    std::vector<std::size_t> rules;
    double lo = 0, hi = 0, max_abs = 0;
  };
  std::vector<Cell> cells;
  for (std::size_t k = 0; k < current.size(); ++k) {
    const auto a = current.antecedents(k);
    std::vector<double> state(a.begin(), a.end() - 1);
    auto it =
        std::find_if(cells.begin(), cells.end(), [&](const Cell& c) { return c.state == state; });
    const double q = current.q(k);
    if (it == cells.end()) {
      cells.push_back({std::move(state), {k}, q, q, std::abs(q)});
    } else {
      it->rules.push_back(k);
      it->lo = std::min(it->lo, q);
      it->hi = std::max(it->hi, q);
      it->max_abs = std::max(it->max_abs, std::abs(q));
    }
  }
  const Cell* best = nullptr;
  for (const Cell& c : cells) {
    if (std::find(kept_cells_.begin(), kept_cells_.end(), c.state) != kept_cells_.end()) continue;
    if (std::all_of(c.rules.begin(), c.rules.end(), [&](std::size_t k) { return tested[k]; })) {
      continue;
    }
    if (best == nullptr || c.hi - c.lo < best->hi - best->lo ||
        (c.hi - c.lo == best->hi - best->lo && c.max_abs < best->max_abs)) {
      best = &c;
    }
  }
  if (best != nullptr) {
    last_cell_ = best->state;
    return best->rules;
  }
  last_cell_.clear();
  auto order = candidates(current, tested, true);
  if (order.empty()) return {};
  return {order.front()};
}

void CellRemovalStrategy::feedback(bool accepted) {
  if (!accepted && !last_cell_.empty()) kept_cells_.push_back(last_cell_);
}

std::vector<std::size_t> MinAbsQStrategy::propose(const RuleBase& current,
                                                  const std::vector<bool>& tested) {
  auto order = candidates(current, tested, true);
  if (order.empty()) return {};
  return {order.front()};
}

std::vector<std::size_t> MaxAbsQStrategy::propose(const RuleBase& current,
                                                  const std::vector<bool>& tested) {
  auto order = candidates(current, tested, false);
  if (order.empty()) return {};
  return {order.front()};
}

std::vector<std::size_t> GroupRemovalStrategy::propose(const RuleBase& current,
                                                       const std::vector<bool>& tested) {
  auto order = candidates(current, tested, true);
  if (order.empty()) return {};
  if (group_ == 0) group_ = std::max<std::size_t>(1, order.size() / 2);
  last_ = std::min(group_, order.size());
  order.resize(last_);
  std::sort(order.begin(), order.end());
  return order;
}

void GroupRemovalStrategy::feedback(bool accepted) {
  if (accepted) {
    group_ = std::max<std::size_t>(1, last_ * 2);
  } else {
    group_ = std::max<std::size_t>(1, last_ / 2);
  }
}

std::unique_ptr<ReductionStrategy> make_reduction_strategy(std::string_view name) {
  if (name == "min-q") return std::make_unique<MinAbsQStrategy>();
  if (name == "max-q") return std::make_unique<MaxAbsQStrategy>();
  if (name == "group") return std::make_unique<GroupRemovalStrategy>();
  if (name == "cell") return std::make_unique<CellRemovalStrategy>();
  throw Error(ErrorCategory::kValidation, "unknown reduction strategy '" + std::string(name) +
                                              "' (known: min-q, max-q, group, cell)");
}

ReductionResult reduce_rule_base(const Problem& problem, const RuleBase& rules,
                                 ReductionStrategy& strategy, const ReductionOptions& options,
                                 const std::function<void(const ReductionEvaluation&)>& progress) {
  if (std::isnan(options.tolerance) || options.tolerance < 0) {
    throw Error(ErrorCategory::kValidation, "reduction tolerance must be >= 0");
  }
  if (rules.empty()) throw Error(ErrorCategory::kValidation, "cannot reduce an empty rule base");
  ReductionResult result;
  RuleBase current = rules;
  std::vector<bool> tested(current.size(), false);

  const EvaluationResult full = evaluate_episodes(problem, current, options);
  const std::size_t step_bound = options.reference_steps.value_or(full.steps);
  double prev_reward = full.reward;
  result.reward = full.reward;
  result.steps = full.steps;
  ReductionEvaluation first{1, current.size(), full.steps, full.reward, true, 0, 0.0};
  result.evaluations.push_back(first);
  if (progress) progress(first);

  for (;;) {
    std::vector<std::size_t> proposal = strategy.propose(current, tested);
    if (proposal.empty()) break;
    std::sort(proposal.begin(), proposal.end());
    proposal.erase(std::unique(proposal.begin(), proposal.end()), proposal.end());
    RuleBase candidate = current;
    for (auto it = proposal.rbegin(); it != proposal.rend(); ++it)
      candidate.erase(*it);
    ReductionEvaluation ev;
    ev.evaluation = result.evaluations.size() + 1;
    ev.rules = candidate.size();
    ev.removed = proposal.size();
    ev.removed_q = current.q(proposal.front());
    bool accepted = false;
    if (!candidate.empty()) {
      const EvaluationResult r = evaluate_episodes(problem, candidate, options);
      ev.steps = r.steps;
      ev.reward = r.reward;
      accepted = r.reward > problem.parameters.reward_good_above && r.steps <= step_bound &&
                 std::abs(prev_reward - r.reward) <= options.tolerance;
    }
    ev.accepted = accepted;
    if (accepted) {
      current = std::move(candidate);
      std::vector<bool> kept;
      for (std::size_t k = 0, p = 0; k < tested.size(); ++k) {
        if (p < proposal.size() && proposal[p] == k) {
          ++p;
          continue;
        }
        kept.push_back(tested[k]);
      }
      tested = std::move(kept);
      prev_reward = ev.reward;
      result.reward = ev.reward;
      result.steps = ev.steps;
    } else if (proposal.size() == 1) {
      tested[proposal.front()] = true;
    }
    strategy.feedback(accepted);
    result.evaluations.push_back(ev);
    if (progress) progress(ev);
  }
  result.rules = std::move(current);
  return result;
}

}  // namespace ethoarena::friq
