#include "ethoarena/friq/universe.hpp"

#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"

namespace ethoarena::friq {

std::vector<double> matlab_colon(double a, double d, double b) {
  if (!(d != 0.0) || !std::isfinite(a) || !std::isfinite(b) || !std::isfinite(d)) {
    throw Error(ErrorCategory::kValidation, "colon range needs finite bounds and a non-zero step");
  }
  if ((b - a) / d < 0) return {};
  const double eps = std::numeric_limits<double>::epsilon();
  // MATLAB tolerates a few ulps so that 0:0.1:1 has 11 elements.
  const double ratio = (b - a) / d;
  const auto n = static_cast<std::size_t>(std::floor(ratio + ratio * 3 * eps + 3 * eps));
  double end = a + static_cast<double>(n) * d;
  if (std::abs(b - end) <= 3 * eps * std::max(std::abs(a), std::abs(b))) end = b;
  std::vector<double> out(n + 1);
  const std::size_t half = n / 2;
  for (std::size_t k = 0; k <= half; ++k)
    out[k] = a + static_cast<double>(k) * d;
  for (std::size_t k = 0; k <= half; ++k)
    out[n - k] = end - static_cast<double>(k) * d;
  if (n % 2 == 0) out[half] = (a + end) / 2;
  return out;
}

std::vector<double> matlab_linspace(double a, double b, std::size_t n) {
  std::vector<double> out;
  if (n == 0) return out;
  if (n == 1) return {b};
  out.reserve(n);
  const double step = (b - a) / static_cast<double>(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k)
    out.push_back(a + static_cast<double>(k) * step);
  out.push_back(b);
  return out;
}

Universe::Universe(std::vector<double> points, double scaling)
    : points_(std::move(points)), scaling_(scaling) {
  if (points_.size() < 2)
    throw Error(ErrorCategory::kValidation, "a universe needs 2 points or more");
  if (!(scaling_ > 0) || !std::isfinite(scaling_)) {
    throw Error(ErrorCategory::kValidation, "universe scaling must be finite and positive");
  }
  ve_.resize(points_.size());
  ve_[0] = 0.0;
  for (std::size_t j = 0; j + 1 < points_.size(); ++j) {
    if (!(points_[j + 1] > points_[j])) {
      throw Error(ErrorCategory::kValidation, "universe points must be increasing");
    }
    // Trapezoidal integral of a constant scaling function, as FIVEGVagEnv computes it.
    ve_[j + 1] = ve_[j] + (points_[j + 1] - points_[j]) * (scaling_ + scaling_) / 2;
  }
}

std::size_t Universe::align(double x) const {
  const double u0 = points_.front();
  const double un = points_.back();
  const std::size_t n = points_.size();
  if (!(x >= u0 && x <= un)) {
    throw Error(ErrorCategory::kNumeric, "value " + std::to_string(x) + " outside the universe [" +
                                             std::to_string(u0) + ", " + std::to_string(un) + "]");
  }
  if (x == un) return n - 1;
  const double w_real = std::floor((x - u0) / (un - u0) * static_cast<double>(n - 1));
  std::size_t w = w_real <= 0 ? 0 : static_cast<std::size_t>(w_real);
  if (w >= n - 1) w = n - 2;
  return std::abs(points_[w] - x) <= std::abs(points_[w + 1] - x) ? w : w + 1;
}

}  // namespace ethoarena::friq
