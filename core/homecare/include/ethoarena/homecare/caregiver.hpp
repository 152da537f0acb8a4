#pragma once
/// @file
/// The caregiver: at their station (a place in the scene), receiving the alerts. A message alone
/// is noticed only sometimes and late (they are busy); the robot's voice is heard when it speaks
/// within earshot; the robot coming to them is never missed. Once they acknowledge, they walk to
/// the resident along the floor plan, check, and the incident is over (the resident is helped).
/// Seeded: same seed, same reactions.

#include <cstdint>
#include <optional>

#include "ethoarena/common/random.hpp"
#include "ethoarena/homecare/alert.hpp"
#include "ethoarena/homecare/apartment.hpp"
#include "ethoarena/homecare/floor_plan.hpp"

namespace ethoarena::homecare {

struct CaregiverSettings {
  double notice_message = 0.5;    ///< probability that a message alone is noticed
  double message_delay_min = 20;  ///< [s]
  double message_delay_max = 120;
  double hearing_range = 4.0;  ///< the robot's voice is heard this close [m]
  double heard_delay_min = 3, heard_delay_max = 10;
  double robot_range = 1.5;  ///< the robot has reached them this close [m]
  double robot_delay_min = 2, robot_delay_max = 6;
  double walk_speed = 1.0;  ///< [m/s]
  double check_time = 20;   ///< at the resident before it is over [s]
};

/// What the caregiver did in one step.
struct CaregiverEvents {
  std::optional<std::uint32_t> acknowledged;  ///< alert id acknowledged now
  bool robot_reached = false;                 ///< the robot reached them now (delivery)
  bool helped = false;                        ///< arrived at the resident now
};

class Caregiver {
 public:
  Caregiver(const Apartment& apartment, CaregiverSettings settings, std::uint64_t seed);

  /// `alert`: the current alert (level kNone / id 0: none); `robot`: the robot's position;
  /// `resident`: where the resident really is (where the caregiver walks to).
  [[nodiscard]] CaregiverEvents step(double t, const Alert& alert, const Vec2& robot,
                                     const Vec2& resident);
  [[nodiscard]] Vec2 station() const { return station_; }

 private:
  const Apartment& apt_;
  CaregiverSettings settings_;
  Random rng_;
  FloorPlan plan_;
  Vec2 station_;
  std::uint32_t alert_id_ = 0;
  double ack_at_ = -1;  ///< planned acknowledgement time (-1: none yet)
  bool acknowledged_ = false;
  bool robot_reached_ = false;
  double arrive_at_ = -1;  ///< at the resident (after acknowledging)
};

}  // namespace ethoarena::homecare
