#include "ethoarena/homecare/pioneer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ethoarena::homecare {

DiffDrive::DiffDrive(Pose2 start, PioneerLimits limits) : pose_(start), limits_(limits) {}

double DiffDrive::wrap(double a) {
  constexpr double kPi = std::numbers::pi;
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

WheelSpeeds DiffDrive::wheels() const {
  return {velocity_.v - velocity_.w * limits_.track / 2,
          velocity_.v + velocity_.w * limits_.track / 2};
}

DriveCommand DiffDrive::from_wheels(const WheelSpeeds& w, double track) {
  return {(w.right + w.left) / 2, (w.right - w.left) / track};
}

DriveCommand DiffDrive::limit(DriveCommand cmd) const {
  if (!std::isfinite(cmd.v)) cmd.v = 0;
  if (!std::isfinite(cmd.w)) cmd.w = 0;
  cmd.v = std::clamp(cmd.v, -limits_.max_reverse, limits_.max_speed);
  cmd.w = std::clamp(cmd.w, -limits_.max_turn, limits_.max_turn);
  // Wheel limit: scale both wheels down together, keeping the arc's curvature.
  const double half = cmd.w * limits_.track / 2;
  const double peak = std::max(std::abs(cmd.v - half), std::abs(cmd.v + half));
  if (peak > limits_.max_wheel) {
    const double s = limits_.max_wheel / peak;
    cmd.v *= s;
    cmd.w *= s;
  }
  return cmd;
}

void DiffDrive::advance(DriveCommand cmd, double dt) {
  cmd = limit(cmd);
  const double dv =
      std::clamp(cmd.v - velocity_.v, -limits_.max_accel * dt, limits_.max_accel * dt);
  const double dw =
      std::clamp(cmd.w - velocity_.w, -limits_.max_turn_accel * dt, limits_.max_turn_accel * dt);
  velocity_ = limit({velocity_.v + dv, velocity_.w + dw});
  const double v = velocity_.v, w = velocity_.w;
  const double th = pose_.theta;
  if (std::abs(w) < 1e-9) {
    pose_.x += v * dt * std::cos(th);
    pose_.y += v * dt * std::sin(th);
  } else {
    // Exact arc of radius v/ω.
    pose_.x += v / w * (std::sin(th + w * dt) - std::sin(th));
    pose_.y -= v / w * (std::cos(th + w * dt) - std::cos(th));
  }
  pose_.theta = wrap(th + w * dt);
}

}  // namespace ethoarena::homecare
