#pragma once
/// @file
/// Plan geometry of the home-care scene: metres, x to the right and y up in the plan view, z up
/// from the floor; axis-aligned rectangles for rooms, furniture and zones; clock times of day.

#include <Eigen/Core>
#include <cmath>
#include <string>

namespace ethoarena::homecare {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

inline constexpr double kDay = 86400.0;  ///< seconds in a day

/// An axis-aligned rectangle [x0, x1] × [y0, y1] (x0 ≤ x1, y0 ≤ y1).
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  [[nodiscard]] bool contains(const Vec2& p) const {
    return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1;
  }
  [[nodiscard]] Vec2 centre() const { return {(x0 + x1) / 2, (y0 + y1) / 2}; }
  [[nodiscard]] double width() const { return x1 - x0; }
  [[nodiscard]] double depth() const { return y1 - y0; }
  /// Distance from p to the rectangle (0 inside).
  [[nodiscard]] double distance(const Vec2& p) const {
    const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
    const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
    return std::hypot(dx, dy);
  }
  /// Whether the segment a → b touches the rectangle (Liang–Barsky: clip the segment's parameter
  /// range [0, 1] by the four half-planes; it meets the rectangle if anything is left).
  [[nodiscard]] bool meets_segment(const Vec2& a, const Vec2& b) const {
    double lo = 0, hi = 1;
    const Vec2 d = b - a;
    const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
    const double q[4] = {a.x() - x0, x1 - a.x(), a.y() - y0, y1 - a.y()};
    for (int i = 0; i < 4; ++i) {
      if (p[i] == 0) {
        if (q[i] < 0) return false;  // parallel and outside this side
        continue;
      }
      const double r = q[i] / p[i];
      if (p[i] < 0) {
        lo = std::max(lo, r);
      } else {
        hi = std::min(hi, r);
      }
      if (lo > hi) return false;
    }
    return true;
  }
};

/// A daily window [from, to) in seconds after midnight; from > to wraps over midnight.
struct DailyWindow {
  double from = 0;
  double to = kDay;
  [[nodiscard]] bool contains(double time_of_day) const {
    return from <= to ? (time_of_day >= from && time_of_day < to)
                      : (time_of_day >= from || time_of_day < to);
  }
};

/// Seconds after midnight of an absolute simulation time (day 0 starts at t = 0, midnight).
[[nodiscard]] inline double time_of_day(double t) {
  return t - std::floor(t / kDay) * kDay;
}
/// "d1 07:05:03" for t in seconds (days numbered from 1).
[[nodiscard]] std::string clock_text(double t);

}  // namespace ethoarena::homecare
