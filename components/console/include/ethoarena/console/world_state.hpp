#pragma once
/// @file
/// What the console knows of the running test, built from the DDS samples it receives: the latest
/// outside view (dog pose, head, tail; people; toy), the episode and phase, the automaton's states,
/// the dog's profile, the devices' modes, the observer's current class and its running seconds per
/// class in the current episode, and the event log (entries, exits, episode changes, profile and
/// mode changes, …). state() is the JSON of GET /api/state and of the WebSocket "state" message
/// (docs/console.md, "State"). Not thread-safe (the console guards it).

#include <cstdint>
#include <deque>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/sst/room.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::console {

/// One line of the event log.
struct Event {
  double time = 0;  ///< simulated seconds (the latest view's time when it happened)
  std::string
      kind;  ///< "episode", "entry", "exit", "profile", "mode", "command", "component", "run"
  std::string text;  ///< e.g. "owner leaves the room"
};
[[nodiscard]] nlohmann::json to_json(const Event& e);

/// Device ids of the dog, the owner, the stranger and the toy on the pose topic.
struct DeviceIds {
  std::string dog = "dog";
  std::string owner = "owner";
  std::string stranger = "stranger";
  std::string toy = "toy";
};

class WorldState {
 public:
  /// Events kept for new clients.
  static constexpr std::size_t kEventLog = 200;

  explicit WorldState(sst::Room room = {}, DeviceIds ids = {});

  /// A world update (`source_ns`: its DDS source time stamp, wall clock). Returns the events it
  /// caused (also appended to the log).
  std::vector<Event> on_world(const sst_dds::WorldUpdate& update, std::int64_t source_ns);
  /// An authoritative device pose (published after each World step, so newer than the last world
  /// update's view): positions, headings and velocities in state() come from here. `source_ns` as
  /// for on_world.
  void on_pose(const sst_dds::DevicePose& pose, std::int64_t source_ns);
  void on_dog_state(const sst_dds::DogState& state);
  std::vector<Event> on_dog_info(const sst_dds::DogInfo& info);
  std::vector<Event> on_device_state(const sst_dds::DeviceState& state);
  std::vector<Event> on_observer_event(const sst_dds::ObserverEvent& event);
  std::vector<Event> on_summary(const sst_dds::ObserverSummary& summary);
  /// An event from elsewhere (commands, components lost or back); appended and returned.
  Event add_event(std::string kind, std::string text);

  /// The state as JSON (without the console's own sections: claims, clock, recording, server).
  [[nodiscard]] nlohmann::json state() const;
  /// Sequence number of the latest world update taken (0: none yet).
  [[nodiscard]] std::uint64_t updates() const noexcept { return updates_; }
  [[nodiscard]] const std::deque<Event>& events() const noexcept { return events_; }
  /// The report of the finished run (report.json text), empty while it runs.
  [[nodiscard]] const std::string& report() const noexcept { return report_; }
  [[nodiscard]] const sst::Room& room() const noexcept { return room_; }
  [[nodiscard]] double time() const noexcept { return view_ ? view_->time : 0.0; }
  /// The dog's profile as last announced by the dog brain (DogInfo), if any.
  [[nodiscard]] std::optional<std::array<double, 3>> profile() const;

 private:
  Event& push(std::string kind, std::string text);

  sst::Room room_;
  DeviceIds ids_;
  std::optional<sst_dds::View> view_;
  std::int32_t episode_ = 0;
  std::string phase_ = "waiting";
  std::uint64_t updates_ = 0;
  std::int64_t source_ns_ = 0;
  std::map<std::string, sst_dds::DevicePose> poses_;  ///< by device id
  std::vector<std::string> state_names_;
  std::vector<double> states_;
  std::optional<std::size_t> anxiety_index_;
  nlohmann::json profile_;
  std::map<std::string, nlohmann::json> devices_;  ///< id → {mode, current_action}
  // observer
  std::string observer_class_ = "-";
  bool contact_owner_ = false;
  bool contact_stranger_ = false;
  std::int32_t observer_episode_ = 0;
  double observer_last_time_ = -1;
  std::map<std::string, double> class_seconds_;
  std::string report_;
  std::deque<Event> events_;
};

}  // namespace ethoarena::console
