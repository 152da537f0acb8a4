#pragma once
/// @file
/// The resident's day routine: a list of activities with their clock times (each lasts until the
/// next one starts) and occasional events (with a probability, at a random time in a window: a
/// bathroom visit at night, checking the mailbox at the front door). Each day the times are
/// jittered by the seed, so no two days are the same. Read from the scene file (scene_file.hpp).

#include <string>
#include <vector>

#include "ethoarena/common/error.hpp"

namespace ethoarena::homecare {

/// How the resident holds the neck tag: the posture sets its height above the floor or furniture.
enum class Posture { kStand, kSit, kLie, kWalkAround };
[[nodiscard]] const char* to_string(Posture p) noexcept;

struct Activity {
  double start = 0;   ///< seconds after midnight
  double jitter = 0;  ///< ± seconds, uniform
  std::string place;  ///< a named place (Apartment::places); ignored for kWalkAround
  Posture posture = Posture::kStand;
  SourceLocation where;
};

struct OccasionalEvent {
  double probability = 0;  ///< per day
  double from = 0;         ///< window, seconds after midnight (from > to wraps over midnight)
  double to = 0;
  std::string place;
  Posture posture = Posture::kStand;
  double duration = 60;  ///< seconds
  SourceLocation where;
};

struct Routine {
  std::vector<Activity> activities;  ///< sorted by start
  std::vector<OccasionalEvent> events;
};

}  // namespace ethoarena::homecare
