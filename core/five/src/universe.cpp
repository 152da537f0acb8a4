#include "ethoarena/five/universe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/colon.hpp"
#include "fmt/format.h"

namespace ethoarena::five {

namespace {

[[noreturn]] void invalid(const std::string& what) {
  throw Error(ErrorCategory::kValidation, "universe: " + what);
}

bool spacing_is_uniform(const std::vector<double>& p) {
  if (p.size() < 3) return true;
  const double h = (p.back() - p.front()) / double(p.size() - 1);
  const double tol = 1e-9 * h;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (std::abs((p[i] - p[i - 1]) - h) > tol) return false;
  }
  return true;
}

}  // namespace

Universe::Universe(std::vector<double> points) : points_(std::move(points)) {
  uniform_ = spacing_is_uniform(points_);
  if (points_.size() > 1)
    inv_span_ = double(points_.size() - 1) / (points_.back() - points_.front());
}

Universe Universe::from_points(std::vector<double> points) {
  if (points.empty()) invalid("no points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i])) invalid(fmt::format("point {} is not finite", i + 1));
    if (i > 0 && !(points[i] > points[i - 1])) {
      invalid(fmt::format("points must be strictly increasing (point {} = {} after {})", i + 1,
                          points[i], points[i - 1]));
    }
  }
  return Universe(std::move(points));
}

Universe Universe::colon(double first, double step, double last) {
  auto points = five::colon(first, step, last);
  if (points.empty()) invalid(fmt::format("colon: empty range {}:{}:{}", first, step, last));
  return from_points(std::move(points));
}

Universe Universe::linspace(double first, double last, std::size_t n) {
  if (n == 0) invalid("linspace: no points");
  return from_points(five::linspace(first, last, n));
}

bool Universe::contains(double x) const noexcept {
  return x >= front() && x <= back();
}

std::size_t Universe::align(double x, Alignment how) const {
  if (std::isnan(x)) throw Error(ErrorCategory::kNumeric, "cannot align NaN");
  if (!contains(x)) {
    throw Error(ErrorCategory::kNumeric,
                fmt::format("value {} is outside the universe [{}, {}]", x, front(), back()));
  }
  if (how == Alignment::kFixedResolution && !uniform_) {
    throw Error(ErrorCategory::kValidation,
                "fixed-resolution alignment needs a uniformly spaced universe");
  }
  return align_unchecked(x, how);
}

std::size_t Universe::align_unchecked(double x, Alignment how) const noexcept {
  switch (how) {
    case Alignment::kArgmin:
      return align_argmin(x);
    case Alignment::kBisect:
      return align_bisect(x);
    case Alignment::kFixedResolution:
      return align_fixed(x);
    case Alignment::kAuto:
      return uniform_ ? align_fixed(x) : align_bisect(x);
  }
  return align_argmin(x);
}

std::size_t Universe::align_argmin(double x) const noexcept {
  std::size_t best = 0;
  double best_d = std::abs(points_[0] - x);
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const double d = std::abs(points_[i] - x);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

// From any guess, walk to the first minimum of |U_i - x|. |U_i - x| is non-increasing up to x
// and non-decreasing after it (subtraction is monotone), so this finds argmin's answer.
std::size_t Universe::settle(std::size_t w, double x) const noexcept {
  const std::size_t n = points_.size();
  while (w + 1 < n && std::abs(points_[w + 1] - x) < std::abs(points_[w] - x))
    ++w;
  while (w > 0 && std::abs(points_[w - 1] - x) <= std::abs(points_[w] - x))
    --w;
  return w;
}

std::size_t Universe::align_bisect(double x) const noexcept {
  const auto it = std::lower_bound(points_.begin(), points_.end(), x);
  const auto i = static_cast<std::size_t>(it - points_.begin());
  return settle(i == points_.size() ? i - 1 : i, x);
}

std::size_t Universe::align_fixed(double x) const noexcept {
  const std::size_t n = points_.size();
  if (n == 1 || x >= points_.back()) return settle(n - 1, x);
  // Truncation is floor here: the scaled offset is >= 0 for x in range.
  const double f = (x - points_.front()) * inv_span_;
  const std::size_t w = f <= 0 ? 0 : std::min(static_cast<std::size_t>(f), n - 2);
  // The nearer of the two neighbours without a data-dependent branch (ties: the lower one);
  // settle() only runs when the estimate was off, which rounding makes rare.
  const double dw = std::abs(points_[w] - x);
  const double dn = std::abs(points_[w + 1] - x);
  const std::size_t r = w + static_cast<std::size_t>(dn < dw);
  const double dr = std::min(dn, dw);
  const bool left_ok = r == 0 || std::abs(points_[r - 1] - x) > dr;
  const bool right_ok = r + 1 == n || std::abs(points_[r + 1] - x) >= dr;
  if (left_ok && right_ok) [[likely]]
    return r;
  return settle(r, x);
}

}  // namespace ethoarena::five
