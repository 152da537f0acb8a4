#pragma once
/// @file
/// Decremental rule-base reduction (dissertation 3.5; reference FRIQ_reduction.m, docs/friq.md).
/// Every evaluation is one greedy episode with learning off. A strategy proposes rules to remove;
/// the driver keeps the removal iff total reward > reward_good_above, steps <= the constructed
/// base's steps and |previous accepted reward - reward|
/// <= tolerance (0 = the dissertation's strict "exact reward match", infinity = "positive reward is
/// enough"); otherwise the rules are restored and, for a single-rule proposal, marked as tested.

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/friq/problem.hpp"
#include "ethoarena/friq/q_function.hpp"
#include "ethoarena/friq/rule_base.hpp"

namespace ethoarena::friq {

/// Chooses what to try removing next.
class ReductionStrategy {
 public:
  virtual ~ReductionStrategy() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Indices into `current` to remove together; empty = finished. `tested[k]` marks rules that
  /// were tried alone and had to stay.
  [[nodiscard]] virtual std::vector<std::size_t> propose(const RuleBase& current,
                                                         const std::vector<bool>& tested) = 0;
  /// Whether the last proposal was kept.
  virtual void feedback(bool accepted) = 0;
};

/// The dissertation's strategy: the untested rule with the smallest |q| (first on ties).
class MinAbsQStrategy final : public ReductionStrategy {
 public:
  [[nodiscard]] std::string name() const override { return "min-q"; }
  std::vector<std::size_t> propose(const RuleBase& current,
                                   const std::vector<bool>& tested) override;
  void feedback(bool) override {}
};

/// The untested rule with the largest |q| first.
class MaxAbsQStrategy final : public ReductionStrategy {
 public:
  [[nodiscard]] std::string name() const override { return "max-q"; }
  std::vector<std::size_t> propose(const RuleBase& current,
                                   const std::vector<bool>& tested) override;
  void feedback(bool) override {}
};

/// Group removal (the dissertation's future work): try the g untested rules of smallest |q| at
/// once, starting with g = half of them; halve g on failure, double it on success; a failing
/// single rule is marked tested.
class GroupRemovalStrategy final : public ReductionStrategy {
 public:
  [[nodiscard]] std::string name() const override { return "group"; }
  std::vector<std::size_t> propose(const RuleBase& current,
                                   const std::vector<bool>& tested) override;
  void feedback(bool accepted) override;

 private:
  std::size_t group_ = 0;  // 0 = not started
  std::size_t last_ = 0;
};

/// Cell removal (the dissertation's future work, our design): a cell is the set of rules that
/// share their state antecedents (all the actions learned at one state point); removing it takes
/// that state point out of the policy, which FIVE then interpolates from the neighbouring cells.
/// Cells are tried whole, the one whose q values differ least between its actions first (it
/// discriminates least between the actions), ties by the smaller max |q|, then by position; a cell
/// that has to stay is not tried again. When every cell has been tried, the untested rules are
/// tried one at a time, smallest |q| first (as min-q).
class CellRemovalStrategy final : public ReductionStrategy {
 public:
  [[nodiscard]] std::string name() const override { return "cell"; }
  std::vector<std::size_t> propose(const RuleBase& current,
                                   const std::vector<bool>& tested) override;
  void feedback(bool accepted) override;

 private:
  std::vector<std::vector<double>> kept_cells_;  // cells tried that had to stay
  std::vector<double> last_cell_;                // the cell of the last proposal (empty: a rule)
};

/// "min-q", "max-q", "group" or "cell"; throws ethoarena::Error (kValidation) otherwise.
[[nodiscard]] std::unique_ptr<ReductionStrategy> make_reduction_strategy(std::string_view name);

struct ReductionOptions {
  double tolerance = 0.0;  ///< reward tolerance; infinity = lenient
  /// Step bound; default = the steps of the full base's evaluation.
  std::optional<std::size_t> reference_steps;
  QOptions q;
  /// Greedy episodes per evaluation, with reset seeds 0, 1, …; reward = their mean, steps = their
  /// largest count. 1 = the reference's single episode (evaluate_greedy).
  std::size_t episodes = 1;
};

struct ReductionEvaluation {
  std::size_t evaluation = 0;  ///< 1-based; 1 = the full base
  std::size_t rules = 0;       ///< rules in the evaluated base
  std::size_t steps = 0;
  double reward = 0.0;
  bool accepted = false;    ///< the removal was kept (true for evaluation 1)
  std::size_t removed = 0;  ///< how many rules this evaluation tried to remove
  double removed_q = 0.0;   ///< q of the first rule tried
};

struct ReductionResult {
  RuleBase rules;
  std::vector<ReductionEvaluation> evaluations;
  double reward = 0.0;  ///< reward of the last accepted base
  std::size_t steps = 0;
};

[[nodiscard]] ReductionResult reduce_rule_base(
    const Problem& problem, const RuleBase& rules, ReductionStrategy& strategy,
    const ReductionOptions& options = {},
    const std::function<void(const ReductionEvaluation&)>& progress = {});

}  // namespace ethoarena::friq
