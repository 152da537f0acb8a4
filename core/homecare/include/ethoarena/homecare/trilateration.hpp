#pragma once
/// @file
/// 3-D trilateration of the neck tag from the beacons' ranges, with outlier rejection, so that the
/// tag's *height* is observable (standing ≈ 1.4 m, sitting ≈ 1 m, lying on the floor ≈ 0.1 m).
///
/// Each range r_i says the tag lies on a sphere of radius r_i around beacon b_i. The position is
/// the least-squares point: minimise Σ (|x − b_i| − r_i)² by Gauss–Newton, started from the
/// previous fix (or, with no track, from the linear solution: subtracting the sphere equations
/// pairwise cancels |x|², leaving a linear system in x; with all beacons at one height it fixes x
/// and y, and z follows from any sphere, taking the root below the ceiling). Outliers (multipath
/// echoes, always too long) are rejected in two ways: while tracking, a range farther than a gate
/// from what the last fix predicts is dropped (the gate grows with the time since that fix); with
/// four or more ranges left, the worst residual is dropped while the fit is poor. Without a track
/// (start, or after a second without a fix) every triple of ranges is tried and the one most other
/// ranges agree with wins; with only three ranges, two consecutive solutions must agree before a
/// track starts. Since an echo is only ever longer than the direct path, a range much *shorter*
/// than a solution predicts contradicts it: a track so contradicted is dropped at once (it was a
/// ghost made of an echo) and the frame acquires afresh; and when no triple has a fourth range
/// agreeing, the one triple that no range contradicts (the others all longer: a beacon whose line
/// of sight is blocked hears a wall's reflection) gives the fix. Ultrasound does not pass walls: a
/// solution is refused when the plan line from a beacon it uses to it crosses a wall (a ghost of
/// an echo, seen "through" a wall). With only two ranges left after the gate (a person lying
/// behind furniture that shadows the other beacons), a recent track goes on at the point nearest
/// to its last fix that both ranges allow (the two spheres leave a circle; the prior picks the
/// point of it) — but only while the tag is still (both ranges as in the last frame, within the
/// noise), since a moving tag drifts along that circle unseen. docs/homecare.md explains the choice
/// of thresholds.

#include <cstdint>
#include <optional>
#include <vector>

#include "ethoarena/homecare/apartment.hpp"
#include "ethoarena/homecare/geometry.hpp"
#include "ethoarena/homecare/ultrasonic.hpp"

namespace ethoarena::homecare {

struct Fix {
  double time = 0;
  Vec3 position = Vec3::Zero();
  int used = 0;    ///< ranges in the solution
  double rms = 0;  ///< residual RMS of the used ranges [m]
};

struct TrilaterationSettings {
  double gate_m = 0.08;  ///< gate at zero age [m]
  /// Growth of the gate per second since the last fix [m/s]: a fall moves the tag down at up to
  /// ≈ 2.5 m/s, its ranges by up to ≈ 0.2 m in a 0.1 s cycle, which the gate must follow.
  double gate_speed = 1.5;
  double max_speed =
      2.5;                ///< a fix implying a faster move than this from the last is refused [m/s]
  double max_rms = 0.05;  ///< a fit with a larger residual RMS is not accepted [m]
  double track_timeout = 1.0;  ///< without a fix for this long, the track is lost [s]
  /// Where the tag can be in the plan (the apartment; `for_apartment` sets it): a solution
  /// farther outside than `area_margin` is no fix (an echo's ghost behind a wall).
  Rect area{-1e9, -1e9, 1e9, 1e9};
  double area_margin = 0.1;  ///< [m]
  double confirm_m = 0.15;   ///< two three-range solutions this close start a track [m]
  /// Plan rectangles no ultrasound passes (`for_apartment`: the apartment's walls).
  std::vector<Rect> walls;
  /// Weight of the last fix in a two-range update (relative to a range's; small: the ranges
  /// decide, the prior only picks the point on their circle).
  double prior_weight = 0.01;
  /// A two-range update needs both ranges within this of the last frame's [m] (3 σ of the
  /// difference of two readings with 1 cm noise: the tag is still).
  double still_m = 0.045;
  double speed_of_sound = kSpeedOfSound;
};

struct TrilaterationCounters {
  std::uint64_t frames = 0;
  std::uint64_t fixes = 0;
  std::uint64_t readings = 0;
  std::uint64_t rejected = 0;   ///< readings dropped as outliers
  std::uint64_t no_fix = 0;     ///< frames without a fix
  std::uint64_t two_range = 0;  ///< fixes from two ranges and the track
};

class Trilaterator {
 public:
  Trilaterator(std::vector<Vec3> beacons, TrilaterationSettings settings = {});
  /// The apartment's beacons, in file order, and its extent as the area.
  [[nodiscard]] static Trilaterator for_apartment(const Apartment& apartment,
                                                  TrilaterationSettings settings = {});
  /// One frame in; a fix out when the frame allows one. Readings naming an unknown beacon are
  /// ignored (counted as rejected).
  [[nodiscard]] std::optional<Fix> update(const RangeFrame& frame);
  [[nodiscard]] const TrilaterationCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const std::optional<Fix>& last() const noexcept { return last_; }

 private:
  struct Obs {
    Vec3 beacon;
    double range;
    std::size_t index = 0;  ///< the beacon's
  };
  /// Within the area (and its margin) in the plan.
  [[nodiscard]] bool inside(const Vec3& x) const;
  /// Inside, and no wall between x and any of the beacons of obs.
  [[nodiscard]] bool plausible(const std::vector<Obs>& obs, const Vec3& x) const;
  /// Every range of obs as in the last frame (within still_m), that frame recent.
  [[nodiscard]] bool still(const std::vector<Obs>& obs, double t) const;
  /// Gauss–Newton from x; returns false when it diverges. rms is the residual RMS of the ranges.
  /// With a prior, the point also pays weight · |x − prior|² (two ranges: the prior picks the
  /// point of their circle).
  [[nodiscard]] static bool refine(const std::vector<Obs>& obs, Vec3& x, double& rms,
                                   const Vec3* prior = nullptr, double weight = 0);
  /// The linear solution (no prior).
  [[nodiscard]] static bool linear(const std::vector<Obs>& obs, Vec3& x);
  /// A fix without a track.
  [[nodiscard]] std::optional<Fix> acquire(const std::vector<Obs>& obs, double t);

  std::vector<Vec3> beacons_;
  TrilaterationSettings settings_;
  TrilaterationCounters counters_;
  std::optional<Fix> last_;
  std::optional<Fix> pending_;
  std::vector<Obs> obs_, kept_;         ///< reused buffers (no allocation per frame)
  std::vector<double> previous_range_;  ///< per beacon: its reading of the last frame (or −1)
  double previous_time_ = -1e9;
};

}  // namespace ethoarena::homecare
