#pragma once
/// @file
/// The arena's Intelligent Space mode without DDS. The bodies named by the `tracked` parameter
/// (device ids: "dog", "owner", …) follow the poses a positioning system observes — the vision
/// adapter's DevicePose samples — instead of being simulated; every other body keeps its physics,
/// and the arena keeps publishing the one authoritative World, so the dog brain and the observer
/// see real bodies and simulated ones alike.
///
/// Per tracked body a BodyTracker smooths the observations. Before each World step `apply` tells
/// the World where each tracked body goes (sst::World::move_tracked); a body whose observations
/// stopped
/// (`timeout_s`) is held at its last pose with zero velocity until they come back. `update`
/// reports every change of state once, as a log line, so a lost tag is visible, never fatal.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/arena/body_tracker.hpp"
#include "ethoarena/sst/world.hpp"

namespace ethoarena::arena {

struct TrackedDevice {
  std::string id;  ///< device id on the observed-pose topic
  sst::Body body;
};

/// Parses the `tracked` parameter ("dog" or "dog, owner"; empty: none) against the arena's device
/// ids in sst::Body order (dog, owner, stranger, toy). Throws ethoarena::Error (kValidation) naming
/// an unknown or repeated id and the known ones.
[[nodiscard]] std::vector<TrackedDevice> parse_tracked(const std::string& list,
                                                       const std::array<std::string, 4>& ids);

class TrackedBodies {
 public:
  TrackedBodies(std::vector<TrackedDevice> devices, TrackerConfig config);

  [[nodiscard]] bool empty() const noexcept { return entries_.empty(); }
  [[nodiscard]] const std::vector<TrackedDevice>& devices() const noexcept { return devices_; }

  /// Puts every tracked body of `world` under outside control.
  void attach(sst::World& world) const;

  /// An observed pose (capture time on the sender's clock, arrival on ours). Devices that are not
  /// tracked are ignored. Returns whether the sample was used.
  bool observe(std::string_view id, double capture_s, const sst::Vec2& position, double heading,
               double arrival_s);

  /// Advances every tracker to `now_s`; returns one log line per change of state.
  [[nodiscard]] std::vector<std::string> update(double now_s);

  /// Tells `world` where each tracked body is at the end of its next step (the newest estimate;
  /// a stale body stays where it is, a body never observed keeps its start pose).
  void apply(sst::World& world) const;

  /// True once every tracked body was observed at least once.
  [[nodiscard]] bool all_observed() const;
  /// Ids of the tracked bodies not observed yet.
  [[nodiscard]] std::vector<std::string> unobserved() const;

  struct Status {
    std::string id;
    TrackState state = TrackState::kWaiting;
    std::optional<double> age_s;
    std::optional<TrackEstimate> estimate;
    TrackCounters counters;
  };
  [[nodiscard]] std::vector<Status> status(double now_s) const;

 private:
  struct Entry {
    BodyTracker tracker;
    double stale_since = 0.0;
  };
  std::vector<TrackedDevice> devices_;
  std::vector<Entry> entries_;  ///< parallel to devices_
};

}  // namespace ethoarena::arena
