#pragma once
/// @file
/// Discrete, uniformly spaced universes with a constant scaling function, as FRIQ-learning sets up
/// FIVE (design five.md sections 3, 4 and 9): the vague environment is the running sum of
/// (u[j+1] - u[j]) * s, and points are aligned to the universe with the fixed-resolution rule
/// (floor plus a neighbour comparison, exact ties to the lower index).

#include <cstddef>
#include <vector>

namespace ethoarena::friq {

/// MATLAB's colon operator `a:d:b`, built symmetrically (first half a + k*d, second half
/// b - (n-k)*d, the middle of an even count (a+b)/2), so that values such as -0.3999999999999999 in
/// -1:0.1:1 come out bit-identical to the reference.
[[nodiscard]] std::vector<double> matlab_colon(double a, double d, double b);

/// MATLAB's `linspace(a, b, n)`.
[[nodiscard]] std::vector<double> matlab_linspace(double a, double b, std::size_t n);

/// One antecedent universe of the FRIQ FIVE model.
class Universe {
 public:
  /// `points` must be increasing and uniformly spaced (at least 2); `scaling` > 0.
  Universe(std::vector<double> points, double scaling);

  /// Index of the universe point nearest `x` (fixed-resolution alignment, ties to the lower
  /// index). Throws ethoarena::Error (kNumeric) for NaN or a value outside the universe.
  [[nodiscard]] std::size_t align(double x) const;
  /// Vague-environment value of the point nearest `x`.
  [[nodiscard]] double vague(double x) const { return ve_[align(x)]; }

  [[nodiscard]] const std::vector<double>& points() const noexcept { return points_; }
  [[nodiscard]] const std::vector<double>& vague_environment() const noexcept { return ve_; }
  [[nodiscard]] double scaling() const noexcept { return scaling_; }
  [[nodiscard]] double lo() const noexcept { return points_.front(); }
  [[nodiscard]] double hi() const noexcept { return points_.back(); }

 private:
  std::vector<double> points_;
  std::vector<double> ve_;
  double scaling_;
};

}  // namespace ethoarena::friq
