#pragma once
/// @file
/// The observer of dissertation 5.4: it sees only the World's outside view (positions, headings,
/// head, tail, toy, who is in the room) — never the automaton — and codes the dog's behaviour as an
/// ethologist would (definitions and thresholds in docs/sst.md):
///  - one activity class per step, exclusive, by priority playing > standing at the door >
///    running in circles > exploring > passive;
///  - contact with the owner / the stranger (close and looking at the person, bouts ≥ 1 s);
///  - proximity (near owner, stranger, door, toy);
///  - separation scores after each exit and greeting scores after each entry;
///  - a per-episode summary.

#include <string>
#include <vector>

#include "ethoarena/sst/room.hpp"
#include "ethoarena/sst/scenario.hpp"
#include "ethoarena/sst/world.hpp"

namespace ethoarena::sst {

enum class Activity { kPlaying = 0, kDoor, kExploring, kPassive, kCircling };
[[nodiscard]] const char* to_string(Activity a) noexcept;

struct ObserverSettings {
  double moving_speed = 0.3;      ///< exploring needs more, standing at the door less [m/s]
  double contact_distance = 0.9;  ///< centre to centre, about one body length [m]
  double contact_angle_deg = 40;  ///< the person must be within ± this of the dog's head direction
  double contact_min_s = 1.0;     ///< bouts shorter than this are not contact
  double near_distance = 1.0;     ///< proximity to a person [m]
  double near_toy = 0.5;
  double door_zone = 1.0;  ///< side of the square zone in front of the door [m]
  double door_facing_deg = 60;
  double greeting_window_s = 25;  ///< after an entry
  double follow_window_s = 6;     ///< after an exit
};

/// What the observer codes at one step.
struct Frame {
  double time = 0.0;
  int episode = 0;
  Activity activity = Activity::kPassive;
  bool contact_owner = false;
  bool contact_stranger = false;
  bool circling = false;  ///< the class is kCircling
};

/// Greeting after a person enters (reunion with the owner, or the stranger's entry).
struct GreetingScore {
  Role who = Role::kOwner;
  double entry_s = 0.0;
  int approach = 0;       ///< 0 none, 1 late (≤ window), 2 within 12 s, 3 immediate (≤ 5 s)
  int enthusiasm = 0;     ///< 0 avoids, 1 passive, 2 friendly, 3 very excited, intense contact
  double tail = 0.0;      ///< 0, 1.5 or 3
  double latency_s = -1;  ///< to come within near_distance; -1 = did not approach
  bool contact_reached = false;
  double contact_s = 0.0;  ///< contact within the window
  [[nodiscard]] double total() const noexcept { return approach + enthusiasm + tail; }
};

/// Separation after a person leaves.
struct SeparationScore {
  Role who = Role::kOwner;
  double exit_s = 0.0;
  int follows = 0;  ///< near the door for ≥ half of the follow window after the exit (0/1)
  double follow_latency_s = -1;
  double door_s = 0.0;  ///< from the exit to the end of the episode
  double passive_s = 0.0;
  double circling_s = 0.0;          ///< coded running in circles (class), from the exit on
  double near_door_window_s = 0.0;  ///< time near the door within the follow window
};

struct EpisodeSummary {
  int episode = 0;
  std::string label;
  double start_s = 0.0;
  double duration_s = 0.0;
  std::vector<std::string> present;  ///< humans in the room for most of the episode
  double playing_s = 0, exploring_s = 0, door_s = 0, passive_s = 0;
  double contact_owner_s = 0, contact_stranger_s = 0;
  double near_owner_s = 0, near_stranger_s = 0, near_door_s = 0, near_toy_s = 0;
  double circling_s = 0;  ///< the class running in circles (exclusive with the four above)
  double play_with_owner_s = 0, play_with_stranger_s = 0;
  /// Tail carriage and wagging as ethologists code them: tail low (height < 0.5, lowered or
  /// tucked), tail high (> 0.75), wagging (≥ 0.7 Hz, the greeting's "wags" threshold).
  double tail_low_s = 0, tail_high_s = 0, wagging_s = 0;
  /// Tail position on the ethogram's 1–5 scale (1 tucked < 0.3, 2 low < 0.5, 3 horizontal < 0.7,
  /// 4 high < 0.85, 5 erect), integrated over the episode (seconds × score; / duration = mean).
  double tail_position_s = 0;
  /// Approaches: the dog comes within the near distance of the person after having been more
  /// than 1.5 m away (so staying close counts once).
  int approaches_owner = 0, approaches_stranger = 0;
  std::vector<GreetingScore> greetings;
  std::vector<SeparationScore> separations;
};

class Observer {
 public:
  Observer(Room room, std::vector<EpisodeMark> episodes, double duration,
           ObserverSettings settings = {});

  /// Codes one step of length dt ending at view.time.
  const Frame& observe(const Snapshot& view, double dt);
  [[nodiscard]] const std::vector<Frame>& frames() const noexcept { return frames_; }
  /// The per-episode summary of everything observed so far.
  [[nodiscard]] std::vector<EpisodeSummary> summary() const;
  [[nodiscard]] const ObserverSettings& settings() const noexcept { return settings_; }

 private:
  [[nodiscard]] std::size_t episode_index(double t) const;
  [[nodiscard]] bool circling_now(const Snapshot& view);

  Room room_;
  std::vector<EpisodeMark> marks_;
  double duration_;
  ObserverSettings settings_;
  std::vector<Frame> frames_;
  std::vector<EpisodeSummary> episodes_;
  std::vector<std::array<double, kHumanCount>> presence_;  ///< seconds present per episode
  std::array<bool, kHumanCount> was_in_{};
  std::array<double, kHumanCount> bout_{};
  std::array<bool, kHumanCount> close_{};  ///< within the near distance since the last approach
  struct OpenGreeting {
    std::size_t episode;
    std::size_t index;
    double near_tail_sum = 0, near_time = 0, distance_sum = 0, time = 0;
  };
  std::vector<OpenGreeting> greetings_;
  struct OpenSeparation {
    std::size_t episode;
    std::size_t index;
  };
  std::vector<OpenSeparation> separations_;
  struct Sample {
    double time, direction;
    Vec2 position;
  };
  std::vector<Sample> recent_;  ///< motion of the last seconds, for circling
  bool first_look_ = true;
};

}  // namespace ethoarena::sst
