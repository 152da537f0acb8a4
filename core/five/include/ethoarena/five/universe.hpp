#pragma once
/// @file
/// A universe of discourse: the increasing list of discrete points on which FIVE aligns every value
/// (docs/five.md, alignment). Two alignment algorithms give identical indices:
/// the reference argmin over all points (O(n), dissertation eq. 32) and the fixed-resolution
/// formula (O(1), eq. 33: floor + neighbour comparison). Ties go to the lower index.

#include <cstddef>
#include <span>
#include <vector>

namespace ethoarena::five {

/// How a value is aligned to a universe point. All give the same index (ties to the lower index).
enum class Alignment {
  kArgmin,           ///< reference: |U - P| over every point, first minimum (O(n))
  kBisect,           ///< binary search plus neighbour check (O(log n)), any grid
  kFixedResolution,  ///< eq. 33: floor estimate plus neighbour check (O(1)); uniform grids only
  kAuto,             ///< kFixedResolution on uniform grids, kBisect otherwise
};

class Universe {
 public:
  /// The points of MATLAB's `first:step:last` (five::colon, bit-compatible with the reference
  /// toolbox). Throws ethoarena::Error (kValidation) for a step that is not > 0 or an empty range.
  [[nodiscard]] static Universe colon(double first, double step, double last);
  /// n points from first to last (five::linspace, MATLAB's linspace).
  [[nodiscard]] static Universe linspace(double first, double last, std::size_t n);
  /// Arbitrary grid. Throws ethoarena::Error (kValidation) unless the points are finite and
  /// strictly increasing (at least one point).
  [[nodiscard]] static Universe from_points(std::vector<double> points);

  [[nodiscard]] std::size_t size() const noexcept { return points_.size(); }
  [[nodiscard]] double front() const noexcept { return points_.front(); }
  [[nodiscard]] double back() const noexcept { return points_.back(); }
  [[nodiscard]] double operator[](std::size_t i) const noexcept { return points_[i]; }
  [[nodiscard]] const std::vector<double>& points() const noexcept { return points_; }
  /// True when the spacing is uniform to 1e-9 relative (fixed-resolution alignment allowed).
  [[nodiscard]] bool is_uniform() const noexcept { return uniform_; }
  /// front() <= x <= back() (false for NaN).
  [[nodiscard]] bool contains(double x) const noexcept;

  /// Index of the point nearest to x, ties to the lower index. Throws ethoarena::Error (kNumeric)
  /// for NaN, infinite or out-of-range x, and (kValidation) for kFixedResolution on a
  /// non-uniform grid.
  [[nodiscard]] std::size_t align(double x, Alignment how = Alignment::kAuto) const;
  /// align() without checks; x must satisfy contains(x).
  [[nodiscard]] std::size_t align_unchecked(double x, Alignment how) const noexcept;
  /// The aligned point itself: points()[align(x)].
  [[nodiscard]] double snap(double x, Alignment how = Alignment::kAuto) const {
    return points_[align(x, how)];
  }

 private:
  explicit Universe(std::vector<double> points);
  [[nodiscard]] std::size_t align_argmin(double x) const noexcept;
  [[nodiscard]] std::size_t align_bisect(double x) const noexcept;
  [[nodiscard]] std::size_t align_fixed(double x) const noexcept;
  [[nodiscard]] std::size_t settle(std::size_t guess, double x) const noexcept;

  std::vector<double> points_;
  bool uniform_ = false;
  double inv_span_ = 0;  ///< (n - 1) / (back - front)
};

}  // namespace ethoarena::five
