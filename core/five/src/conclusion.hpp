#pragma once
// The conclusion step shared by the reference path and the general (Inf-VE) optimised path:
// from rule distances to y or weights, exactly as FIVEVagConcl / FIVEVagConclWeight.

#include <span>

#include "ethoarena/five/rule_base.hpp"

namespace ethoarena::five::detail {

/// Euclidean norm of per-dimension distances; -sqrt(sum of the negative ones^2) if any is < 0.
[[nodiscard]] double combine_dimension_distances(std::span<const double> d) noexcept;
/// FIVEVagConclWeight semantics into w (same size as rd).
void weights_from_distances(std::span<const double> rd, double lambda, std::span<double> w);
/// FIVEVagConcl from rule distances.
[[nodiscard]] double conclude_from_distances(const RuleBase& rb, std::span<const double> rd);
/// Maps an interpolated vague position back to the consequent universe (clamped to the VE range,
/// so rounding cannot push a convex combination out of it).
[[nodiscard]] double consequent_value(const VagueEnvironment& ve, double vagc);

}  // namespace ethoarena::five::detail
