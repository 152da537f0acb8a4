#pragma once
/// @file
/// The reference path: a literal port of the MATLAB toolbox functions (FIVEVagDist, FIVERuleDist,
/// FIVEVagConcl, FIVEVagConclWeight) with argmin alignment and no caching. Slow by design: every
/// optimised path is tested against it.
///
/// Bad input: observations with the wrong count throw ethoarena::Error (kValidation); infinite or
/// out-of-universe values throw (kNumeric); NaN observation values are "don't care". An empty
/// rule base, or one where every rule is infinitely far, gives NaN ("no valid conclusion").

#include <span>
#include <vector>

#include "ethoarena/five/rule_base.hpp"

namespace ethoarena::five::reference {

/// FIVERuleDist: one scaled distance per rule; negative = infinite (Inf-marker semantics).
[[nodiscard]] std::vector<double> rule_distances(const RuleBase& rb, std::span<const double> x,
                                                 Alignment how = Alignment::kArgmin);
/// Normalised Shepard weights from rule distances (FIVEVagConclWeight semantics: exact hits get
/// 1 each, unnormalised). All NaN when there is no valid conclusion.
[[nodiscard]] std::vector<double> weights_from_distances(std::span<const double> rd, double lambda);
/// FIVEVagConcl.
[[nodiscard]] double conclude(const RuleBase& rb, std::span<const double> x,
                              Alignment how = Alignment::kArgmin);
/// FIVEVagConclWeight: dy/dq_k.
[[nodiscard]] std::vector<double> weights(const RuleBase& rb, std::span<const double> x,
                                          Alignment how = Alignment::kArgmin);

}  // namespace ethoarena::five::reference
