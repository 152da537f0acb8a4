#include "ethoarena/homecare/alert.hpp"

#include <fmt/format.h>

#include <cmath>

#include "ethoarena/homecare/alert_device.hpp"

namespace ethoarena::homecare {

const char* to_string(AlertLevel l) noexcept {
  switch (l) {
    case AlertLevel::kNone:
      return "none";
    case AlertLevel::kNotify:
      return "notify";
    case AlertLevel::kSound:
      return "sound";
    case AlertLevel::kDeliver:
      return "deliver";
  }
  return "?";
}

const char* to_string(AlertReason r) noexcept {
  switch (r) {
    case AlertReason::kLyingOnFloor:
      return "lying_on_floor";
    case AlertReason::kForbiddenZone:
      return "forbidden_zone";
    case AlertReason::kInactivity:
      return "inactivity";
  }
  return "?";
}

const char* to_string(LedColour c) noexcept {
  switch (c) {
    case LedColour::kOff:
      return "off";
    case LedColour::kGreen:
      return "green";
    case LedColour::kYellow:
      return "yellow";
    case LedColour::kOrange:
      return "orange";
    case LedColour::kRed:
      return "red";
  }
  return "?";
}

std::string Alert::text() const {
  switch (reason) {
    case AlertReason::kLyingOnFloor:
      return fmt::format("The resident may have fallen in the {}.", room);
    case AlertReason::kForbiddenZone:
      return fmt::format("The resident is at the {} ({}).", zone, room);
    case AlertReason::kInactivity:
      return fmt::format("The resident has not moved for a long time in the {}.", room);
  }
  return {};
}

AlertDeviceState express(const Alert& alert, double t, bool night) {
  AlertDeviceState s;
  const double phase = t - std::floor(t);  // 1 Hz
  switch (alert.level) {
    case AlertLevel::kNone:
      if (night) {
        s.left_ear_deg = s.right_ear_deg = 0;
        s.led = LedColour::kOff;
        s.led_on = false;
      }
      break;
    case AlertLevel::kNotify:
      s.left_ear_deg = s.right_ear_deg = 90;
      s.led = LedColour::kYellow;
      break;
    case AlertLevel::kSound:
      s.left_ear_deg = s.right_ear_deg = 90;
      s.led = LedColour::kOrange;
      s.led_on = phase < 0.5;
      s.speech = alert.text();
      break;
    case AlertLevel::kDeliver: {
      const double wag = 30 * std::sin(2 * 3.14159265358979323846 * phase);
      s.left_ear_deg = 90 + wag;
      s.right_ear_deg = 90 - wag;
      s.led = LedColour::kRed;
      s.led_on = std::fmod(phase, 0.5) < 0.25;
      s.speech = "Please come: " + alert.text();
      break;
    }
  }
  return s;
}

}  // namespace ethoarena::homecare
