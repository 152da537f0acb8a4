#pragma once
/// @file
/// FRIQ-learning's action-state value model Q(s, a) on FIVE (docs/friq.md, "The Q model"): rules
/// "If s_1 = S_k1 ... and a = A_k Then Q = q_k" with singleton consequents q_k and
/// lambda = state dims + 1 by default.
///
/// Optimised for the FRIQ loop: rule antecedents are aligned once (VE values cached, structure of
/// arrays); for an observed state the state part of every rule distance is computed once and
/// reused for every action (dissertation 4.3); the weights of all actions of a rule are computed
/// together (one row of SIMD lanes over the shared action grid) in an AVX-512 / AVX2 / baseline
/// kernel picked at run time. Without cached weights, rules sharing their state antecedents share
/// their few distinct weights (QModelOptions::group_weights): the full cart-pole grid needs 4 320
/// inverse powers instead of 47 628. Weights depend only on antecedents, so the (rule, action)
/// weights of recently seen quantised states are cached; an appended rule adds one row in place, a
/// removed one drops the cache, changing q keeps it valid. Every sum runs over the rules in
/// order (one running sum per action), so cached, cold and single-action results are bit-identical.
///
/// The distance and weight arithmetic is FIVE's (ethoarena/five/kernels.hpp); this class owns the
/// rule caches, the state groups and the weight cache. Semantics (same as five::reference::conclude
/// / five::reference::weights on the equivalent five::RuleBase, see to_rule_base()): exact hit
/// (distance exactly 0) -> Q = mean of the hit rules' q, weights 1 for each hit rule and 0
/// elsewhere; otherwise Shepard. NaN antecedents (rules) and NaN state values (observations) are
/// "don't care". An empty model gives Q = NaN and best_action() = 0. Not safe for concurrent calls
/// on one object (scratch buffers, weight cache).

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "ethoarena/five/kernels.hpp"
#include "ethoarena/five/rule_base.hpp"

namespace ethoarena::friq {

struct QModelOptions {
  /// Shepard exponent; empty = number of antecedents (state dims + 1).
  std::optional<double> lambda;
  /// Memory for cached per-state weights (0 disables the cache).
  std::size_t weight_cache_bytes = std::size_t{64} << 20;
  five::Alignment alignment = five::Alignment::kAuto;
  /// Kernel version (see five::Kernel).
  five::Kernel kernel = five::Kernel::kAuto;
  /// Uncached action values of rules that share their state antecedents use one weight per
  /// (state group, distinct squared action difference) instead of one per (rule, action); the
  /// results are bit-identical either way (off: for comparisons).
  bool group_weights = true;
};

class QModel {
 public:
  /// `actions`: the action list (values inside the action universe), in the order best_action()
  /// scans. All VEs must be finite (no Inf scaling): kValidation otherwise.
  QModel(std::vector<five::VagueEnvironment> state_ves, five::VagueEnvironment action_ve,
         std::vector<double> actions, QModelOptions options = {});
  QModel(const QModel&);
  QModel& operator=(const QModel&);
  QModel(QModel&&) noexcept;
  QModel& operator=(QModel&&) noexcept;
  ~QModel();

  [[nodiscard]] std::size_t state_dims() const noexcept;
  [[nodiscard]] std::size_t size() const noexcept;
  [[nodiscard]] double lambda() const noexcept;
  [[nodiscard]] const std::vector<double>& actions() const noexcept;
  [[nodiscard]] const five::VagueEnvironment& state_ve(std::size_t i) const noexcept;
  [[nodiscard]] const five::VagueEnvironment& action_ve() const noexcept;

  /// Appends a rule (incremental: caches grow, nothing is rebuilt); returns its index.
  std::size_t add_rule(std::span<const double> state, double action, double q);
  /// Removes rule k (later rules move down).
  void remove_rule(std::size_t k);
  [[nodiscard]] double q(std::size_t k) const noexcept;
  void set_q(std::size_t k, double q);
  [[nodiscard]] std::span<const double> qs() const noexcept;
  [[nodiscard]] std::span<const double> state_of(std::size_t k) const noexcept;
  [[nodiscard]] double action_of(std::size_t k) const noexcept;
  /// The first rule whose antecedents equal (state, action) exactly (NaN matches NaN, -0 matches
  /// 0), if any; a hash look-up.
  [[nodiscard]] std::optional<std::size_t> find_rule(std::span<const double> state,
                                                     double action) const;

  /// Q~(s, a). Throws ethoarena::Error for wrong dims (kValidation) or out-of-universe (kNumeric).
  [[nodiscard]] double evaluate(std::span<const double> state, double action) const;
  /// dQ~/dq_k at (s, a) for every rule: exact hits 1 each (unnormalised), else normalised Shepard
  /// weights; all NaN when there is no valid conclusion.
  [[nodiscard]] std::vector<double> weights(std::span<const double> state, double action) const;
  void weights(std::span<const double> state, double action, std::span<double> out) const;
  /// The (rule, weight) pairs of weights() with weight > threshold, in rule order (FRIQ's update
  /// set, threshold 0.05); the same values as filtering weights(), without a division per rule.
  void significant_weights(std::span<const double> state, double action, double threshold,
                           std::vector<std::pair<std::size_t, double>>& out) const;
  /// Q~(s, a_v) for every action v, into out (actions().size() values).
  void action_values(std::span<const double> state, std::span<double> out) const;
  /// Index into actions() of the first maximum of Q~(s, a_v); NaN values never win; 0 if all
  /// are NaN.
  [[nodiscard]] std::size_t best_action(std::span<const double> state) const;

  /// Drops the weight cache (it is also dropped automatically on insertion/removal).
  void clear_weight_cache() const;
  /// The equivalent plain rule base (state dims then the action dim), for the reference path.
  [[nodiscard]] five::RuleBase to_rule_base() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ethoarena::friq
