#include "ethoarena/five/colon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "fmt/format.h"

namespace ethoarena::five {

// The algorithm MATLAB documents for its colon operator (see docs/five.md): count the intervals,
// fix the end point, then fill the vector from both ends so that it is symmetric.
std::vector<double> colon(double a, double d, double b) {
  if (!std::isfinite(a) || !std::isfinite(d) || !std::isfinite(b)) {
    throw Error(ErrorCategory::kValidation, "colon: non-finite bound or step");
  }
  if (!(d > 0))
    throw Error(ErrorCategory::kValidation, fmt::format("colon: step must be > 0 (got {})", d));
  if (b < a) return {};
  if (a == b) return {a};
  const double eps = std::numeric_limits<double>::epsilon();
  const double tol = 2.0 * eps * std::max(std::abs(a), std::abs(b));
  double n_real = 0;
  if (a == std::floor(a) && d == 1) {
    n_real = std::floor(b) - a;
  } else if (a == std::floor(a) && d == std::floor(d)) {
    const double q = std::floor(a / d);
    const double r = a - q * d;
    n_real = std::floor((b - r) / d) - q;
  } else {
    n_real = std::round((b - a) / d);
    if (a + n_real * d - b > tol) n_real -= 1;
  }
  if (n_real > 1e8) throw Error(ErrorCategory::kValidation, "colon: more than 1e8 values");
  const auto n = static_cast<std::size_t>(n_real);
  double c = a + n_real * d;
  if (c - b > -tol) c = b;
  std::vector<double> v(n + 1);
  for (std::size_t k = 0; k <= n / 2; ++k) {
    v[k] = a + double(k) * d;
    v[n - k] = c - double(k) * d;
  }
  if (n % 2 == 0) v[n / 2] = (a + c) / 2;
  return v;
}

// MATLAB's linspace.m: n1 = n - 1, y = d1 + ((0:n1) .* (d2 - d1)) ./ n1 (evaluated left to right,
// so k * (d2 - d1) is rounded before the division), with the two overflow branches of linspace.m,
// then y(1) = d1 and y(end) = d2 (all d1 when d1 == d2). n = 1 gives d2.
std::vector<double> linspace(double d1, double d2, std::size_t n) {
  if (n == 0) return {};
  if (n == 1) return {d2};
  std::vector<double> v(n);
  const double n1 = double(n - 1);
  const double span = d2 - d1;
  if (std::isinf(span * (n1 - 1))) {
    if (std::isinf(span)) {  // opposite signs overflow
      for (std::size_t k = 0; k < n; ++k)
        v[k] = d1 + (d2 / n1) * double(k) - (d1 / n1) * double(k);
    } else {
      const double step = span / n1;
      for (std::size_t k = 0; k < n; ++k)
        v[k] = d1 + double(k) * step;
    }
  } else {
    for (std::size_t k = 0; k < n; ++k)
      v[k] = d1 + (double(k) * span) / n1;
  }
  if (d1 == d2) {
    std::fill(v.begin(), v.end(), d1);
  } else {
    v.front() = d1;
    v.back() = d2;
  }
  return v;
}

}  // namespace ethoarena::five
