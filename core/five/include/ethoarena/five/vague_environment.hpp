#pragma once
/// @file
/// Vague environment of one dimension (docs/five.md): the cumulative trapezoidal integral of
/// the scaling function over the universe, or, when some s is +Inf, the per-segment areas with
/// an "infinite" flag. Scaled distances, value-of-vague-position and membership reconstruction.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "ethoarena/five/scaling.hpp"
#include "ethoarena/five/universe.hpp"

namespace ethoarena::five {

class VagueEnvironment {
 public:
  /// From a scaling function sampled on `u` (FIVEGVagEnv). Sizes must match; s >= 0 or +Inf.
  VagueEnvironment(Universe u, std::vector<double> scaling);
  /// From set definitions (FIVEGScFunc + FIVEGVagEnv).
  [[nodiscard]] static VagueEnvironment from_points(Universe u,
                                                    std::span<const ScalingPoint> points,
                                                    std::optional<double> nls = std::nullopt);
  /// Constant scaling s (FRIQ state and action dimensions).
  [[nodiscard]] static VagueEnvironment constant(Universe u, double s);

  [[nodiscard]] const Universe& universe() const noexcept { return universe_; }
  [[nodiscard]] const std::vector<double>& scaling() const noexcept { return scaling_; }
  /// MATLAB's VE row: cumulative (finite case, values()[0] == 0) or -1 flag followed by segment
  /// areas (infinite case).
  [[nodiscard]] const std::vector<double>& values() const noexcept { return values_; }
  /// True for the Inf-flag form.
  [[nodiscard]] bool is_infinite() const noexcept { return infinite_; }

  /// Scaled distance between universe indices i and j (docs/five.md, scaled distance). Negative =
  /// infinite, its magnitude the number of Inf segments in between.
  [[nodiscard]] double distance_between(std::size_t i, std::size_t j) const noexcept;
  /// FIVEVagDist in one dimension: 0 if either is NaN; otherwise aligns both points. Throws
  /// ethoarena::Error (kNumeric) for infinite or out-of-universe points.
  [[nodiscard]] double distance(double p1, double p2, Alignment how = Alignment::kArgmin) const;
  /// Vague position of p: distance(front, p) (used for consequents with a VE).
  [[nodiscard]] double vague_position(double p, Alignment how = Alignment::kArgmin) const;
  /// FIVEValVag: the universe point whose vague position is nearest to vp. Throws (kNumeric) for
  /// vp outside [0, VE_n] in the finite case or NaN.
  [[nodiscard]] double value_of(double vp) const;
  /// FIVEVagMemb: mu(u_i) = max(0, 1 - distance(u_i, p)) for every universe point (Inf -> 0).
  [[nodiscard]] std::vector<double> membership(double p) const;

 private:
  Universe universe_;
  std::vector<double> scaling_;
  std::vector<double> values_;
  bool infinite_ = false;
};

}  // namespace ethoarena::five
