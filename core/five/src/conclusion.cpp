#include "conclusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace ethoarena::five::detail {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double combine_dimension_distances(std::span<const double> d) noexcept {
  double pos = 0;
  double neg = 0;
  bool any_neg = false;
  for (const double v : d) {
    if (v < 0) {
      any_neg = true;
      neg += v * v;
    } else {
      pos += v * v;
    }
  }
  return any_neg ? -std::sqrt(neg) : std::sqrt(pos);
}

void weights_from_distances(std::span<const double> rd, double lambda, std::span<double> w) {
  bool hit = false;
  bool any_pos = false;
  for (const double r : rd) {
    hit = hit || r == 0;
    any_pos = any_pos || r > 0;
  }
  if (hit) {
    for (std::size_t k = 0; k < rd.size(); ++k)
      w[k] = rd[k] == 0 ? 1.0 : 0.0;
    return;
  }
  double sum = 0;
  for (std::size_t k = 0; k < rd.size(); ++k) {
    const double r = (any_pos && rd[k] < 0) ? kInf : std::abs(rd[k]);
    w[k] = 1.0 / std::pow(r, lambda);
    sum += w[k];
  }
  if (sum == 0 || std::isnan(sum)) {
    std::fill(w.begin(), w.end(), kNaN);
    return;
  }
  for (auto& v : w)
    v /= sum;
}

double consequent_value(const VagueEnvironment& ve, double vagc) {
  if (std::isnan(vagc)) return kNaN;
  if (!ve.is_infinite()) vagc = std::clamp(vagc, 0.0, ve.values().back());
  return ve.value_of(vagc);
}

double conclude_from_distances(const RuleBase& rb, std::span<const double> rd) {
  const std::size_t n = rd.size();
  const auto& cve = rb.consequent_ve();
  std::vector<double> v;
  bool any_vneg = false;
  if (cve) {
    v.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      v[k] = cve->vague_position(rb.consequent(k));
      any_vneg = any_vneg || v[k] < 0;
    }
  }
  const bool hit = std::any_of(rd.begin(), rd.end(), [](double r) { return r == 0; });
  if (hit) {
    bool any_hit_vneg = false;
    if (cve) {
      for (std::size_t k = 0; k < n; ++k)
        any_hit_vneg = any_hit_vneg || (rd[k] == 0 && v[k] < 0);
    }
    double sum = 0;
    double count = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (rd[k] != 0) continue;
      if (cve) {
        if (any_hit_vneg && v[k] > 0) continue;
        sum += v[k];
      } else {
        sum += rb.consequent(k);
      }
      count += 1;
    }
    const double mean = sum / count;
    return cve ? consequent_value(*cve, mean) : mean;
  }
  const bool any_pos = std::any_of(rd.begin(), rd.end(), [](double r) { return r > 0; });
  const double lambda = rb.lambda();
  double num = 0;
  double den = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (cve && any_vneg && v[k] > 0) continue;
    const double r = (any_pos && rd[k] < 0) ? kInf : std::abs(rd[k]);
    const double w = 1.0 / std::pow(r, lambda);
    num += w * (cve ? v[k] : rb.consequent(k));
    den += w;
  }
  if (den == 0 || std::isnan(den)) return kNaN;
  const double y = num / den;
  return cve ? consequent_value(*cve, y) : y;
}

}  // namespace ethoarena::five::detail
