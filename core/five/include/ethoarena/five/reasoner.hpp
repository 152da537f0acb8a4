#pragma once
/// @file
/// The optimised FIVE reasoner: same contract and results as five::reference (bit-identical rule
/// distances; conclusions within 1e-12 relative), but
/// - each rule's antecedents are aligned once and their VE values cached (antecedent caching),
/// - observations are aligned in O(1) on uniform grids (fixed resolution) or O(log n),
/// - distances are computed over a structure-of-arrays cache by a kernel that is compiled for
///   AVX-512, AVX2 and baseline x86-64 and picked at run time,
/// - rules can be added or changed without rebuilding anything.
///
/// Not safe for concurrent calls on one object (it keeps scratch buffers); copy it per thread.

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "ethoarena/five/kernels.hpp"
#include "ethoarena/five/rule_base.hpp"

namespace ethoarena::five {

struct ReasonerOptions {
  Alignment alignment = Alignment::kAuto;  ///< for observations (rules are aligned once)
  Kernel kernel = Kernel::kAuto;
};

class Reasoner {
 public:
  explicit Reasoner(RuleBase rule_base, ReasonerOptions options = {});
  Reasoner(const Reasoner&);
  Reasoner& operator=(const Reasoner&);
  Reasoner(Reasoner&&) noexcept;
  Reasoner& operator=(Reasoner&&) noexcept;
  ~Reasoner();

  /// The conclusion y(x) (FIVEVagConcl). NaN = no valid conclusion. NaN entries of x = don't care.
  [[nodiscard]] double conclude(std::span<const double> x) const;
  /// dy/dq_k for every rule (FIVEVagConclWeight): exact hits 1 each, else normalised Shepard
  /// weights; all NaN when there is no valid conclusion.
  [[nodiscard]] std::vector<double> weights(std::span<const double> x) const;
  /// weights() into a caller buffer of size() values.
  void weights(std::span<const double> x, std::span<double> out) const;
  /// Rule distances (FIVERuleDist), bit-identical to the reference.
  [[nodiscard]] std::vector<double> rule_distances(std::span<const double> x) const;

  /// Incremental insertion: the caches grow by one rule. Returns the rule index.
  std::size_t add_rule(std::span<const double> antecedents, double consequent);
  void set_consequent(std::size_t k, double consequent);

  [[nodiscard]] const RuleBase& rule_base() const noexcept;
  /// The kernel version in use ("avx512", "avx2" or "baseline").
  [[nodiscard]] const char* kernel_name() const noexcept;
  [[nodiscard]] std::size_t size() const noexcept { return rule_base().size(); }
  [[nodiscard]] std::size_t dims() const noexcept { return rule_base().dims(); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ethoarena::five
