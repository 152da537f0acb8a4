#pragma once
/// @file
/// Derivative-free minimisation in a box: the Nelder–Mead simplex method (Nelder & Mead 1965, with
/// the standard coefficients reflection 1, expansion 2, contraction ½, shrink ½, as in Lagarias et
/// al. 1998), points clamped into [lower, upper]. Debian ships no small C++ library for this; the
/// fit of a dog's profile (sst fit) needs only a few dozen evaluations of a noisy-but-seeded
/// objective.

#include <cstddef>
#include <functional>
#include <vector>

namespace ethoarena::sst {

struct NelderMeadOptions {
  std::vector<double> lower, upper;  ///< the box (same size as x0)
  double initial_step = 0.2;         ///< simplex edge along each axis
  std::size_t max_evaluations = 200;
  double tolerance = 1e-4;  ///< stop when the simplex's values and extent both fall below it
};

struct NelderMeadResult {
  std::vector<double> x;
  double value = 0;
  std::size_t evaluations = 0;
  bool converged = false;
};

/// Minimises f from x0. Deterministic: the same f and options give the same steps.
[[nodiscard]] NelderMeadResult nelder_mead(
    const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
    const NelderMeadOptions& options);

}  // namespace ethoarena::sst
