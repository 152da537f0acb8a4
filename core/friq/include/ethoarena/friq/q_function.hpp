#pragma once
/// @file
/// The action-value model Q(s, a) that FRIQ-learning updates: core/five's `five::QModel` (the one
/// Q model; constant scaling per dimension, one VE per state dimension and the action), behind a
/// small interface in the learner's terms (rules as antecedent rows, actions as indices).
/// QModel caches, per observed quantised state, the Shepard weights of every (rule, action) pair;
/// an appended rule extends the cached rows in place (sums stay in rule order, so cached and
/// uncached results are bit-identical), removing one drops the cache.
/// Semantics (design five.md sections 4-8): exact hit (distance exactly 0) -> mean q of the hit
/// rules, weight 1 each; otherwise Shepard with lambda = number of antecedents.

#include <cstddef>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "ethoarena/friq/rule_base.hpp"

namespace ethoarena::friq {

struct Problem;

class QApproximator {
 public:
  virtual ~QApproximator() = default;

  [[nodiscard]] virtual std::size_t size() const = 0;
  [[nodiscard]] virtual double q(std::size_t k) const = 0;
  virtual void set_q(std::size_t k, double q) = 0;
  /// Index of the rule with exactly these antecedents (state values then action value), or size().
  [[nodiscard]] virtual std::size_t find(std::span<const double> antecedents) const = 0;
  /// Appends a rule at the end.
  virtual void append(std::span<const double> antecedents, double q) = 0;

  /// Q(s, a) with `action` an index into the problem's action list.
  [[nodiscard]] virtual double evaluate(std::span<const double> state, std::size_t action) = 0;
  /// Q at an arbitrary antecedent point (state values then action value).
  [[nodiscard]] virtual double evaluate_point(std::span<const double> antecedents) = 0;
  /// First maximum of Q(s, a_v) over the action list; its value goes to `value`.
  virtual std::size_t best_action(std::span<const double> state, double& value) = 0;
  /// dQ/dq_k at (s, a) for every rule (normalised Shepard weights, or 1 for each exact hit).
  virtual void weights(std::span<const double> state, std::size_t action,
                       std::vector<double>& out) = 0;
  /// The (rule, weight) pairs of weights() with weight > threshold, in rule order.
  virtual void significant_weights(std::span<const double> state, std::size_t action,
                                   double threshold,
                                   std::vector<std::pair<std::size_t, double>>& out) = 0;

  /// The current rule base (antecedents then q, rule order kept).
  [[nodiscard]] virtual RuleBase rules() const = 0;
};

struct QOptions {
  bool cache = true;  ///< QModel's per-state weight cache (results are identical without it)
};

/// A five::QModel of `rules` for `problem`. Throws ethoarena::Error (kValidation) when the rule
/// base has the wrong number of antecedents.
[[nodiscard]] std::unique_ptr<QApproximator> make_q_model(const Problem& problem,
                                                          const RuleBase& rules,
                                                          QOptions options = {});

}  // namespace ethoarena::friq
