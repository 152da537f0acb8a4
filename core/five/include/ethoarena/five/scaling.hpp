#pragma once
/// @file
/// Scaling functions (docs/five.md): from fuzzy-set definitions to s(x) sampled on a universe.
/// A set is described by its core position and the absolute slopes of its flanks ("PSC" rows
/// `[P, S]` or `[P, Sl, Sr]`); MATLAB trimf/trapmf definitions convert to such rows.

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "ethoarena/five/universe.hpp"

namespace ethoarena::five {

/// One PSC row: core position with left and right scaling values (flank slopes |dmu/dx|).
struct ScalingPoint {
  double core = 0;
  double left = 0;
  double right = 0;
  /// `[P, S]`: the same value on both sides.
  [[nodiscard]] static ScalingPoint symmetric(double core, double s) { return {core, s, s}; }
  friend bool operator==(const ScalingPoint&, const ScalingPoint&) = default;
};

/// trimf [a b c] -> [b, 1/(b-a), 1/(c-b)]; a vertical flank (zero width) gets +Inf.
[[nodiscard]] ScalingPoint from_trimf(double a, double b, double c);
/// trapmf [a b c d] -> [b, 1/(b-a), 0] and [c, 0, 1/(d-c)] (two triangles, dissertation Fig. 7).
[[nodiscard]] std::array<ScalingPoint, 2> from_trapmf(double a, double b, double c, double d);

/// s(u) for every point of `u` (FIVEGScFunc). Linear between consecutive cores by default; with
/// `nls` (> 0) the non-linear mode (docs/five.md). The points are stably sorted by core first.
/// An empty list is an error (ethoarena::Error kValidation); negative or NaN slopes too.
[[nodiscard]] std::vector<double> scaling_function(const Universe& u,
                                                   std::span<const ScalingPoint> points,
                                                   std::optional<double> nls = std::nullopt);
/// A constant scaling function (scalar PSC).
[[nodiscard]] std::vector<double> constant_scaling(const Universe& u, double s);

/// Point-wise merge with a fuzzy observation's scaling function (FIVEMergeScF):
/// s = s1*s2/(s1+s2); Inf -> the other; both 0 -> 0; NaN -> the other. Negative values and
/// different lengths are errors (kValidation).
[[nodiscard]] std::vector<double> merge_scaling(std::span<const double> s1,
                                                std::span<const double> s2);

}  // namespace ethoarena::five
