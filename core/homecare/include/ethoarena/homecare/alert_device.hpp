#pragma once
/// @file
/// The alert device on the robot (a Nabaztag-like rabbit): two ears that rotate, a coloured LED
/// and a voice. How each alert level is expressed — calm and readable from across a room:
///   no alert, day : ears half up (60°), LED green           | night: ears down, LED off
///   notify        : ears up (90°), LED yellow
///   sound         : ears up, LED orange blinking (1 Hz), speaks the alert text
///   deliver       : ears wag ±30° at 1 Hz, LED red blinking (2 Hz), speaks "Please come: …"
/// The ears and LED are the ethological part: like a dog's ears and tail, an owner reads the
/// level at a glance before any words are spoken.

#include <string>

#include "ethoarena/homecare/alert.hpp"

namespace ethoarena::homecare {

enum class LedColour : std::uint8_t { kOff = 0, kGreen = 1, kYellow = 2, kOrange = 3, kRed = 4 };
[[nodiscard]] const char* to_string(LedColour c) noexcept;

struct AlertDeviceState {
  double left_ear_deg = 60;  ///< 0 = down, 90 = up
  double right_ear_deg = 60;
  LedColour led = LedColour::kGreen;
  bool led_on = true;  ///< false in the dark half of a blink
  std::string speech;  ///< what it is saying now (empty = silent)
  friend bool operator==(const AlertDeviceState&, const AlertDeviceState&) = default;
};

/// The device state for the current alert (level kNone: no alert) at time t.
[[nodiscard]] AlertDeviceState express(const Alert& alert, double t, bool night);

}  // namespace ethoarena::homecare
