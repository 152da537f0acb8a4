#include "ethoarena/homecare/caregiver.hpp"

#include <algorithm>

namespace ethoarena::homecare {

Caregiver::Caregiver(const Apartment& apartment, CaregiverSettings settings, std::uint64_t seed)
    : apt_(apartment),
      settings_(settings),
      rng_(derive_seed(seed, 31)),
      plan_(apartment, 0.2, true),
      station_(apartment.place(apartment.caregiver_place).at) {}

CaregiverEvents Caregiver::step(double t, const Alert& alert, const Vec2& robot,
                                const Vec2& resident) {
  CaregiverEvents ev;
  if (alert.id != alert_id_) {
    // A new alert: will the message alone be noticed, and when?
    alert_id_ = alert.id;
    acknowledged_ = false;
    robot_reached_ = false;
    arrive_at_ = -1;
    const bool notice = rng_.chance(settings_.notice_message);
    const double delay = rng_.uniform(settings_.message_delay_min, settings_.message_delay_max);
    ack_at_ = alert.id != 0 && notice ? t + delay : -1;
  }
  if (alert.id == 0) return ev;
  if (alert.level == AlertLevel::kNone) {
    // Over before anyone came (e.g. the resident left the zone by themselves).
    ack_at_ = -1;
    arrive_at_ = -1;
    return ev;
  }
  const double d = (robot - station_).norm();
  if (!acknowledged_) {
    if (alert.level >= AlertLevel::kSound && d <= settings_.hearing_range) {
      const double a = t + rng_.uniform(settings_.heard_delay_min, settings_.heard_delay_max);
      ack_at_ = ack_at_ < 0 ? a : std::min(ack_at_, a);
    }
    if (!robot_reached_ && d <= settings_.robot_range) {
      robot_reached_ = true;
      ev.robot_reached = true;
      const double a = t + rng_.uniform(settings_.robot_delay_min, settings_.robot_delay_max);
      ack_at_ = ack_at_ < 0 ? a : std::min(ack_at_, a);
    }
    if (ack_at_ >= 0 && t >= ack_at_) {
      acknowledged_ = true;
      ev.acknowledged = alert.id;
      const auto path = plan_.path(station_, resident);
      double len = 0;
      for (std::size_t i = 1; i < path.size(); ++i)
        len += (path[i] - path[i - 1]).norm();
      if (path.empty()) len = (resident - station_).norm();
      arrive_at_ = t + len / settings_.walk_speed + settings_.check_time;
    }
  }
  if (acknowledged_ && arrive_at_ >= 0 && t >= arrive_at_) {
    ev.helped = true;
    arrive_at_ = -1;
  }
  return ev;
}

}  // namespace ethoarena::homecare
