#pragma once
/// @file
/// Small descriptive statistics for the observer's figures over many runs (sweeps, populations):
/// mean, standard deviation, quantiles, Spearman's rank correlation, the 1-Wasserstein distance of
/// two samples, the Beta distribution function and its inverse. Plain functions over
/// std::vector<double>; empty input gives NaN.

#include <vector>

namespace ethoarena::sst {

[[nodiscard]] double mean(const std::vector<double>& x);
/// Sample standard deviation (n − 1); 0 for one value.
[[nodiscard]] double standard_deviation(const std::vector<double>& x);
/// Quantile q ∈ [0, 1] by linear interpolation between order statistics (R's type 7).
[[nodiscard]] double quantile(std::vector<double> x, double q);
/// Spearman's ρ between x and y (average ranks for ties); 0 when either is constant.
[[nodiscard]] double spearman(const std::vector<double>& x, const std::vector<double>& y);
/// 1-Wasserstein (earth mover's) distance between the empirical distributions of a and b.
[[nodiscard]] double wasserstein1(std::vector<double> a, std::vector<double> b);
/// The Beta(a, b) distribution function at x (the regularised incomplete beta function, by its
/// continued fraction; Numerical Recipes 6.4). a, b > 0.
[[nodiscard]] double beta_cdf(double x, double a, double b);
/// Its inverse: the x with beta_cdf(x, a, b) = u (Newton steps inside a bisection bracket). A
/// population fit draws its dogs' factors as beta_quantile of fixed uniforms, so the same dogs move
/// smoothly with a, b.
[[nodiscard]] double beta_quantile(double u, double a, double b);

}  // namespace ethoarena::sst
