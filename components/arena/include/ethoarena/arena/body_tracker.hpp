#pragma once
/// @file
/// One tracked body of the Intelligent Space mode: the observed poses of a device (the vision
/// adapter's DevicePose samples) in, the pose and velocity the arena sets the body to out. No DDS:
/// the arena feeds it and a test can drive it with any sequence of observations and clocks.
///
/// Two clocks, on purpose. The fit uses the *capture* times the positioning system stamps its
/// packets with, so jitter in delivery does not become velocity noise. Freshness uses *our* clock
/// (when a sample arrived), because the positioning system's clock is not ours: a body is stale
/// when nothing arrived for `timeout_s`, whatever the packets claim.
///
/// Position noise of a camera system (≈ 1 cm at 30 Hz) differentiated frame to frame is ≈ 0.4 m/s
/// of velocity noise, more than the observer's 0.3 m/s line between standing and moving. So the
/// estimate is a least-squares line through the samples of the last `window_s` seconds, evaluated
/// at the newest sample: no lag for steady motion, and the slope is the velocity. Samples spanning
/// less than `min_span_s` (just after the body appeared) give no velocity yet: the body is taken
/// to stand.

#include <cstdint>
#include <deque>
#include <optional>

#include "ethoarena/sst/room.hpp"

namespace ethoarena::arena {

struct TrackerConfig {
  double window_s = 0.3;    ///< samples (by capture time) the fit uses
  double timeout_s = 0.5;   ///< no sample arrived for this long (our clock): stale
  double restart_s = 1.0;   ///< capture time going back by more than this: the sender restarted
  double min_span_s = 0.1;  ///< shortest time span of the window that gives a velocity
};

/// What the tracker knows about its body.
enum class TrackState : std::uint8_t { kWaiting = 0, kFresh = 1, kStale = 2 };
[[nodiscard]] const char* to_string(TrackState s) noexcept;

struct TrackEstimate {
  sst::Vec2 position = sst::Vec2::Zero();
  double heading = 0.0;
  sst::Vec2 velocity = sst::Vec2::Zero();  ///< zero while stale: the body is held
};

struct TrackCounters {
  std::uint64_t received = 0;      ///< samples taken
  std::uint64_t rejected = 0;      ///< not finite
  std::uint64_t out_of_order = 0;  ///< capture time not after the newest sample's
  std::uint64_t restarts = 0;      ///< capture time jumped back (window cleared)
  std::uint64_t stale_events = 0;  ///< fresh → stale transitions
};

class BodyTracker {
 public:
  explicit BodyTracker(TrackerConfig config = {}) : config_(config) {}

  /// An observed pose captured at `capture_s` (sender's clock) that arrived at `arrival_s` (ours).
  /// Returns false when the sample is not used (counted).
  bool observe(double capture_s, const sst::Vec2& position, double heading, double arrival_s);

  /// Advances the state to `now_s` (our clock); returns the new state when it changed.
  std::optional<TrackState> update(double now_s);

  [[nodiscard]] TrackState state() const noexcept { return state_; }
  /// The pose to set the body to; nullopt before the first observation.
  [[nodiscard]] std::optional<TrackEstimate> estimate() const;
  /// Seconds since the newest sample arrived at `now_s`; nullopt before the first.
  [[nodiscard]] std::optional<double> age(double now_s) const;
  [[nodiscard]] const TrackCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const TrackerConfig& config() const noexcept { return config_; }

 private:
  struct Sample {
    double capture;
    sst::Vec2 position;
    double heading;
  };
  void refit();

  TrackerConfig config_;
  std::deque<Sample> window_;
  std::optional<double> last_arrival_;
  TrackState state_ = TrackState::kWaiting;
  TrackEstimate fit_;
  TrackCounters counters_;
};

}  // namespace ethoarena::arena
