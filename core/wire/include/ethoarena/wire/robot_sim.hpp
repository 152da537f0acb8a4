#pragma once
/// @file
/// A simulated "MOGI robi" for tests and demos: holonomic base with acceleration limits, odometry
/// with a scale error, a gripper that takes time to move and holds the toy only if the toy is in
/// its jaws, a battery, and the firmware's own failsafe (stop when no command arrives for a while).

#include <optional>

#include "ethoarena/wire/messages.hpp"

namespace ethoarena::wire {

struct RobotSimConfig {
  Pose2 start;  ///< room pose at t = 0 (odometry starts at 0, 0, 0)
  Pose2 toy{.x = 1.5, .y = 0.0, .heading = 0.0};
  double max_speed = 0.6;         ///< m/s
  double max_omega = 2.5;         ///< rad/s
  double max_accel = 2.0;         ///< m/s²
  double max_alpha = 8.0;         ///< rad/s²
  double odometry_scale = 1.02;   ///< wheel odometry over-reads by 2 %
  double gripper_time = 0.4;      ///< s to open or close
  double jaw_distance = 0.25;     ///< robot centre to jaw centre, m
  double jaw_radius = 0.06;       ///< toy centre must lie this close to the jaw centre to be held
  double failsafe_timeout = 2.0;  ///< s without a command → stop; 0 disables
  double battery_drain = 1e-4;    ///< fraction per second
  double target_gain = 2.0;       ///< 1/s, for target-pose commands
};

class RobotSimulator {
 public:
  /// `start_time` is the caller's clock reading that corresponds to the start pose.
  explicit RobotSimulator(RobotSimConfig config, double start_time = 0.0);

  /// A command arrived at time `now` (seconds).
  void apply(const RobotCommand& command, double now);
  /// Advances the dynamics to `now` in steps of at most 10 ms.
  void advance(double now);

  /// The status report to send now (numbers them).
  [[nodiscard]] RobotStatus status();

  [[nodiscard]] const Pose2& pose() const noexcept { return pose_; }  ///< true room pose
  [[nodiscard]] const Pose2& toy() const noexcept { return toy_; }
  [[nodiscard]] const BaseVelocity& velocity() const noexcept {
    return velocity_;
  }  ///< robot frame
  [[nodiscard]] GripperState gripper() const noexcept { return gripper_; }
  [[nodiscard]] bool holding() const noexcept { return gripper_ == GripperState::kHolding; }
  [[nodiscard]] const HeadPose& head() const noexcept { return head_; }
  [[nodiscard]] const Tail& tail() const noexcept { return tail_; }
  [[nodiscard]] std::uint64_t commands() const noexcept { return commands_; }
  /// Moves the toy (a person picked it up or threw it); ignored while the robot holds it.
  void place_toy(const Pose2& toy) noexcept;

 private:
  void step(double dt);
  [[nodiscard]] bool toy_in_jaws() const noexcept;

  RobotSimConfig config_;
  double now_ = 0.0;
  double last_command_time_ = 0.0;
  Pose2 pose_;
  Pose2 odometry_;
  Pose2 toy_;
  BaseVelocity velocity_;
  BaseVelocity wanted_;
  std::optional<Pose2> target_;  ///< odometry frame
  GripperState gripper_ = GripperState::kOpen;
  GripperCommand gripper_goal_ = GripperCommand::kOpen;
  double gripper_done_at_ = 0.0;
  HeadPose head_;
  Tail tail_;
  double battery_ = 1.0;
  std::uint64_t commands_ = 0;
  std::uint64_t last_seq_ = 0;
  std::uint64_t status_seq_ = 0;
};

}  // namespace ethoarena::wire
