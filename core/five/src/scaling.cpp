#include "ethoarena/five/scaling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "fmt/format.h"

namespace ethoarena::five {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double slope(double width) {
  return width == 0 ? kInf : 1.0 / width;
}

[[noreturn]] void invalid(const std::string& what) {
  throw Error(ErrorCategory::kValidation, "scaling: " + what);
}

// Non-linear interpolation between two cores (FIVEGScFunc with NLS; docs/five.md).
double nonlinear(double u, double p1, double p2, double s1, double s2, double c) {
  const double d = p2 - p1;
  const double w = std::abs(s1 - s2);
  if (std::isinf(w)) {
    // Inf at one core: the finite value on the open side, Inf exactly at the Inf core.
    if (std::isinf(s1)) return u == p1 ? s1 : s2;
    return u == p2 ? s2 : s1;
  }
  const double denom = std::pow(d + 1, c * w) - 1;
  if (denom == 0) return s1;
  if (s1 > s2) return s2 + w * (std::pow((d + 1) / (u - p1 + 1), c * w) - 1) / denom;
  return s1 + w * (std::pow((d + 1) / (p2 - u + 1), c * w) - 1) / denom;
}

}  // namespace

ScalingPoint from_trimf(double a, double b, double c) {
  if (!(a <= b && b <= c)) invalid(fmt::format("trimf needs a <= b <= c (got {} {} {})", a, b, c));
  return {b, slope(b - a), slope(c - b)};
}

std::array<ScalingPoint, 2> from_trapmf(double a, double b, double c, double d) {
  if (!(a <= b && b <= c && c <= d)) {
    invalid(fmt::format("trapmf needs a <= b <= c <= d (got {} {} {} {})", a, b, c, d));
  }
  return {ScalingPoint{b, slope(b - a), 0.0}, ScalingPoint{c, 0.0, slope(d - c)}};
}

std::vector<double> constant_scaling(const Universe& u, double s) {
  if (std::isnan(s) || s < 0) invalid(fmt::format("scaling value must be >= 0 (got {})", s));
  return std::vector<double>(u.size(), s);
}

std::vector<double> scaling_function(const Universe& u, std::span<const ScalingPoint> points,
                                     std::optional<double> nls) {
  if (points.empty()) invalid("no scaling points");
  for (const auto& p : points) {
    if (!std::isfinite(p.core) || std::isnan(p.left) || std::isnan(p.right) || p.left < 0 ||
        p.right < 0) {
      invalid(fmt::format("bad scaling point [{}, {}, {}]", p.core, p.left, p.right));
    }
  }
  if (nls && !(*nls > 0)) invalid("NLS must be > 0");
  std::vector<ScalingPoint> psc(points.begin(), points.end());
  std::stable_sort(psc.begin(), psc.end(),
                   [](const ScalingPoint& x, const ScalingPoint& y) { return x.core < y.core; });
  std::vector<double> s(u.size());
  const std::size_t np = psc.size();
  std::size_t p = 0;  // first row with core > u (rows before it have core <= u)
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double x = u[i];
    while (p < np && psc[p].core <= x)
      ++p;
    if (p == 0) {
      s[i] = psc[0].left;
    } else if (p == np) {
      const auto& last = psc[np - 1];
      s[i] = (np > 1 && i + 1 == u.size() && x == last.core) ? last.left : last.right;
    } else {
      const auto& a = psc[p - 1];
      const auto& b = psc[p];
      const double s1 = a.right;
      const double s2 = b.left;
      if (s1 == s2) {
        s[i] = s1;
      } else if (nls) {
        s[i] = nonlinear(x, a.core, b.core, s1, s2, *nls);
      } else if (std::isinf(s1) || std::isinf(s2)) {
        s[i] = x == a.core ? s1 : s2;  // an Inf flank only at its core (linear limit)
      } else {
        s[i] = s1 + (s2 - s1) * (x - a.core) / (b.core - a.core);
      }
    }
  }
  return s;
}

std::vector<double> merge_scaling(std::span<const double> s1, std::span<const double> s2) {
  if (s1.size() != s2.size()) {
    invalid(fmt::format("merge of scaling functions of different sizes ({} and {})", s1.size(),
                        s2.size()));
  }
  std::vector<double> out(s1.size());
  for (std::size_t i = 0; i < s1.size(); ++i) {
    const double a = s1[i];
    const double b = s2[i];
    if (a < 0 || b < 0) invalid(fmt::format("negative scaling value at point {}", i + 1));
    if (std::isnan(a)) {
      out[i] = b;
    } else if (std::isnan(b)) {
      out[i] = a;
    } else if (std::isinf(a)) {
      out[i] = b;
    } else if (std::isinf(b)) {
      out[i] = a;
    } else if (a == 0 && b == 0) {
      out[i] = 0;
    } else {
      out[i] = a * b / (a + b);
    }
  }
  return out;
}

}  // namespace ethoarena::five
