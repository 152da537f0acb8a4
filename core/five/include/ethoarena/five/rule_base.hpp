#pragma once
/// @file
/// A FIVE rule base (universes, vague environments and rules; docs/five.md): one vague environment
/// per antecedent dimension, an optional vague environment of the consequent, and rules `[a_1 ...
/// a_m, b]` whose antecedents are crisp core positions or NaN ("don't care").

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "ethoarena/five/vague_environment.hpp"

namespace ethoarena::five {

class RuleBase {
 public:
  /// Singleton consequents when `consequent` is empty, else consequents in their own VE.
  explicit RuleBase(std::vector<VagueEnvironment> antecedents,
                    std::optional<VagueEnvironment> consequent = std::nullopt);

  /// Appends a rule; returns its index. Antecedents must number dims() and be NaN or inside their
  /// universe; a VE consequent must lie inside its universe; singleton consequents must be finite.
  /// Violations throw ethoarena::Error (kValidation / kNumeric).
  std::size_t add_rule(std::span<const double> antecedents, double consequent);
  /// Replaces the consequent of rule k (same checks as add_rule).
  void set_consequent(std::size_t k, double consequent);
  /// Removes rule k (later rules move down by one).
  void remove_rule(std::size_t k);

  [[nodiscard]] std::size_t dims() const noexcept { return antecedents_.size(); }
  [[nodiscard]] std::size_t size() const noexcept { return consequents_.size(); }
  [[nodiscard]] bool empty() const noexcept { return consequents_.empty(); }
  /// Antecedents of rule k (dims() values, row-major storage).
  [[nodiscard]] std::span<const double> antecedents(std::size_t k) const noexcept {
    return {values_.data() + k * dims(), dims()};
  }
  [[nodiscard]] double consequent(std::size_t k) const noexcept { return consequents_[k]; }
  [[nodiscard]] const std::vector<double>& consequents() const noexcept { return consequents_; }

  [[nodiscard]] const VagueEnvironment& antecedent_ve(std::size_t i) const noexcept {
    return antecedents_[i];
  }
  [[nodiscard]] const std::vector<VagueEnvironment>& antecedent_ves() const noexcept {
    return antecedents_;
  }
  [[nodiscard]] const std::optional<VagueEnvironment>& consequent_ve() const noexcept {
    return consequent_;
  }

  /// Shepard exponent; default = dims() (docs/five.md).
  [[nodiscard]] double lambda() const noexcept { return lambda_ ? *lambda_ : double(dims()); }
  /// Sets lambda (> 0, finite; else kValidation).
  void set_lambda(double lambda);

  /// Throws ethoarena::Error (kValidation) unless x has dims() values (NaN allowed = don't care),
  /// and (kNumeric) for infinite or out-of-universe values.
  void check_observation(std::span<const double> x) const;

 private:
  void check_rule(std::span<const double> antecedents, double consequent) const;

  std::vector<VagueEnvironment> antecedents_;
  std::optional<VagueEnvironment> consequent_;
  std::vector<double> values_;
  std::vector<double> consequents_;
  std::optional<double> lambda_;
};

}  // namespace ethoarena::five
