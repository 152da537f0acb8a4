#pragma once
/// @file
/// The robot base: a Pioneer3-DX, a differential drive (two driven wheels on one axle and a
/// castor). Its state is a pose (x, y, heading θ) and it moves only along its heading: forward
/// speed v and turn rate ω, never sideways. With wheel speeds v_l, v_r and axle track L,
///     v = (v_r + v_l) / 2,   ω = (v_r − v_l) / L,
/// and the pose integrates ẋ = v·cos θ, ẏ = v·sin θ, θ̇ = ω (exactly along an arc for constant
/// v, ω over a step). Commands are limited like the real base: speed, turn rate and their
/// accelerations, and each wheel's speed (a fast turn leaves less forward speed).

#include "ethoarena/homecare/geometry.hpp"

namespace ethoarena::homecare {

/// Pioneer3-DX figures (the manufacturer's; the speeds capped for indoor use).
struct PioneerLimits {
  double track = 0.33;          ///< axle track L [m] (wheel centres)
  double radius = 0.26;         ///< circumscribed radius of the body [m] (455 × 381 mm)
  double max_speed = 0.7;       ///< forward, indoors [m/s] (hardware 1.2)
  double max_reverse = 0.2;     ///< [m/s]
  double max_turn = 1.75;       ///< [rad/s] (hardware 5.2)
  double max_accel = 0.5;       ///< [m/s²]
  double max_turn_accel = 2.0;  ///< [rad/s²]
  double max_wheel = 0.8;       ///< per wheel [m/s]
};

/// The radius the base collides with (its bumpers): a little less than the circumscribed one,
/// which the path planning keeps clear.
[[nodiscard]] inline double bumper_radius(const PioneerLimits& l) {
  return l.radius - 0.04;
}

struct Pose2 {
  double x = 0, y = 0, theta = 0;
  [[nodiscard]] Vec2 position() const { return {x, y}; }
};

struct DriveCommand {
  double v = 0;  ///< forward speed [m/s]
  double w = 0;  ///< turn rate [rad/s], counter-clockwise positive
};

struct WheelSpeeds {
  double left = 0, right = 0;  ///< [m/s]
};

class DiffDrive {
 public:
  explicit DiffDrive(Pose2 start = {}, PioneerLimits limits = {});

  /// Applies the command for dt under the limits. `blocked(p)` true means the body cannot be at p
  /// (a wall): the base then stops where it is (a bumper), and `bumped()` turns true until it
  /// moves.
  template <class Blocked>
  void step(DriveCommand cmd, double dt, const Blocked& blocked) {
    const Pose2 before = pose_;
    advance(cmd, dt);
    bumped_ = blocked(pose_.position());
    if (bumped_) {
      pose_ = before;
      pose_.theta = wrap(pose_.theta + velocity_.w * dt);  // turning on the spot is always possible
      velocity_.v = 0;
    }
  }
  void step(DriveCommand cmd, double dt) {
    step(cmd, dt, [](const Vec2&) { return false; });
  }
  /// Applies the command for dt, moving the body with `sweep(from, to)`: it returns how far along
  /// the straight chord from `from` to `to` the body gets (`to` when free) and whether something
  /// stopped it. Stopped: the base ends there, its forward speed zero, and `bumped()` is true;
  /// its heading still turns (a round body turns on the spot). The chord is the arc's to within
  /// its sagitta (about 1.5 mm for a 0.1 s step at full speed and turn rate).
  template <class Sweep>
  void step_swept(DriveCommand cmd, double dt, const Sweep& sweep) {
    const Pose2 before = pose_;
    advance(cmd, dt);
    bumped_ = false;
    if (pose_.x == before.x && pose_.y == before.y) return;
    const auto [reached, blocked] = sweep(before.position(), pose_.position());
    if (!blocked) return;
    bumped_ = true;
    pose_.x = reached.x();
    pose_.y = reached.y();
    velocity_.v = 0;
  }

  [[nodiscard]] const Pose2& pose() const noexcept { return pose_; }
  void set_pose(const Pose2& p) noexcept { pose_ = p; }
  [[nodiscard]] const DriveCommand& velocity() const noexcept { return velocity_; }
  [[nodiscard]] WheelSpeeds wheels() const;
  [[nodiscard]] static DriveCommand from_wheels(const WheelSpeeds& w, double track);
  [[nodiscard]] const PioneerLimits& limits() const noexcept { return limits_; }
  [[nodiscard]] bool bumped() const noexcept { return bumped_; }
  /// The limited command actually applied (speed and turn clamped, wheel limits).
  [[nodiscard]] DriveCommand limit(DriveCommand cmd) const;
  [[nodiscard]] static double wrap(double angle);

 private:
  void advance(DriveCommand cmd, double dt);
  Pose2 pose_;
  PioneerLimits limits_;
  DriveCommand velocity_;
  bool bumped_ = false;
};

}  // namespace ethoarena::homecare
