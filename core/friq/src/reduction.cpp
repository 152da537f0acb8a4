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

}  // namespace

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
  throw Error(ErrorCategory::kValidation, "unknown reduction strategy '" + std::string(name) +
                                              "' (known: min-q, max-q, group)");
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

  const EvaluationResult full = evaluate_greedy(problem, current, options.q);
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
      const EvaluationResult r = evaluate_greedy(problem, candidate, options.q);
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
