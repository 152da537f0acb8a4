#include "ethoarena/five/vague_environment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "fmt/format.h"

namespace ethoarena::five {

VagueEnvironment::VagueEnvironment(Universe u, std::vector<double> scaling)
    : universe_(std::move(u)), scaling_(std::move(scaling)) {
  if (scaling_.size() != universe_.size()) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("vague environment: {} scaling values for a {}-point universe",
                            scaling_.size(), universe_.size()));
  }
  for (std::size_t i = 0; i < scaling_.size(); ++i) {
    if (std::isnan(scaling_[i]) || scaling_[i] < 0) {
      throw Error(ErrorCategory::kValidation,
                  fmt::format("vague environment: scaling value {} at point {} is not >= 0",
                              scaling_[i], i + 1));
    }
  }
  infinite_ = std::any_of(scaling_.begin(), scaling_.end(), [](double s) { return std::isinf(s); });
  const std::size_t n = universe_.size();
  values_.assign(n, 0.0);
  if (infinite_) {
    values_[0] = -1;
    for (std::size_t j = 1; j < n; ++j) {
      values_[j] = (universe_[j] - universe_[j - 1]) * (scaling_[j - 1] + scaling_[j]) / 2;
    }
  } else {
    for (std::size_t j = 1; j < n; ++j) {
      values_[j] =
          values_[j - 1] + (universe_[j] - universe_[j - 1]) * (scaling_[j - 1] + scaling_[j]) / 2;
    }
  }
}

VagueEnvironment VagueEnvironment::from_points(Universe u, std::span<const ScalingPoint> points,
                                               std::optional<double> nls) {
  auto s = scaling_function(u, points, nls);
  return VagueEnvironment(std::move(u), std::move(s));
}

VagueEnvironment VagueEnvironment::constant(Universe u, double s) {
  auto sc = constant_scaling(u, s);
  return VagueEnvironment(std::move(u), std::move(sc));
}

double VagueEnvironment::distance_between(std::size_t i, std::size_t j) const noexcept {
  const std::size_t lo = std::min(i, j);
  const std::size_t hi = std::max(i, j);
  if (!infinite_) return values_[hi] - values_[lo];
  double sum = 0;
  double inf_segments = 0;
  for (std::size_t k = lo + 1; k <= hi; ++k) {
    sum += values_[k];
    if (std::isinf(values_[k])) inf_segments += 1;
  }
  return std::isinf(sum) ? -inf_segments : sum;
}

double VagueEnvironment::distance(double p1, double p2, Alignment how) const {
  if (std::isnan(p1) || std::isnan(p2)) return 0;
  return distance_between(universe_.align(p1, how), universe_.align(p2, how));
}

double VagueEnvironment::vague_position(double p, Alignment how) const {
  return distance(universe_.front(), p, how);
}

double VagueEnvironment::value_of(double vp) const {
  if (std::isnan(vp)) throw Error(ErrorCategory::kNumeric, "vague position is NaN");
  const std::size_t n = universe_.size();
  if (!infinite_) {
    if (vp < 0 || vp > values_.back()) {
      throw Error(ErrorCategory::kNumeric,
                  fmt::format("vague position {} is outside [0, {}]", vp, values_.back()));
    }
    std::size_t best = 0;
    double best_d = std::abs(values_[0] - vp);
    for (std::size_t j = 1; j < n; ++j) {
      const double d = std::abs(values_[j] - vp);
      if (d < best_d) {
        best_d = d;
        best = j;
      }
    }
    return universe_[best];
  }
  std::size_t i = 0;
  if (vp < 0) {
    // Walk forward counting Inf segments until the marker is used up.
    double v = vp;
    for (i = 1; i < n && v < 0; ++i) {
      if (std::isinf(values_[i])) v += 1;
      if (v >= 0) break;
    }
    return universe_[std::min(i, n - 1)];
  }
  double cum = 0;
  double prev = 0;
  for (i = 1; i < n; ++i) {
    prev = cum;
    cum += values_[i];
    if (cum >= vp) break;
  }
  if (i >= n) return universe_[n - 1];
  if (std::abs(prev - vp) < std::abs(cum - vp)) --i;
  return universe_[i];
}

std::vector<double> VagueEnvironment::membership(double p) const {
  std::size_t c = universe_.align(p, Alignment::kAuto);
  if (p > universe_[c] && c + 1 < universe_.size()) ++c;  // as the toolbox (for plotting)
  std::vector<double> mu(universe_.size());
  for (std::size_t i = 0; i < mu.size(); ++i) {
    const double d = distance_between(i, c);
    mu[i] = d < 0 ? 0.0 : std::max(0.0, 1.0 - d);
  }
  return mu;
}

}  // namespace ethoarena::five
