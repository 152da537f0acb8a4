#pragma once
/// @file
/// An alert of the monitoring system, as the caregiver (and any remote client of the alert topic)
/// receives it. One alert lives from being raised until the situation is over; its level only
/// escalates: notify (a message; the robot's LED and ears show it) → sound (the robot speaks) →
/// deliver (the robot drives to the caregiver). The caregiver acknowledges an alert by its id.

#include <cstdint>
#include <string>

#include "ethoarena/homecare/geometry.hpp"

namespace ethoarena::homecare {

enum class AlertLevel : std::uint8_t { kNone = 0, kNotify = 1, kSound = 2, kDeliver = 3 };
[[nodiscard]] const char* to_string(AlertLevel l) noexcept;

/// What the system believes is wrong (from the observation that raised the alert), most urgent
/// first: a more urgent reason supersedes an open alert of a less urgent one (a new alert).
enum class AlertReason : std::uint8_t { kLyingOnFloor = 0, kForbiddenZone = 1, kInactivity = 2 };
[[nodiscard]] const char* to_string(AlertReason r) noexcept;

struct Alert {
  std::uint32_t id = 0;                  ///< 1, 2, … per run; 0 = no alert
  double raised = 0;                     ///< when it was raised [s]
  double time = 0;                       ///< time of this update [s]
  AlertLevel level = AlertLevel::kNone;  ///< kNone: the alert is closed (situation over)
  AlertReason reason = AlertReason::kLyingOnFloor;
  std::string room;
  std::string zone;  ///< kForbiddenZone: which
  Vec2 where = Vec2::Zero();
  bool acknowledged = false;
  /// The sentence the robot speaks and the message shows, e.g. "The resident may have fallen in
  /// the kitchen."
  [[nodiscard]] std::string text() const;
};

}  // namespace ethoarena::homecare
