#include "ethoarena/wire/robot_sim.hpp"

#include <algorithm>
#include <cmath>

#include "ethoarena/wire/robot_control.hpp"

namespace ethoarena::wire {

RobotSimulator::RobotSimulator(RobotSimConfig config, double start_time)
    : config_(config),
      now_(start_time),
      last_command_time_(start_time),
      pose_(config.start),
      toy_(config.toy) {}

void RobotSimulator::place_toy(const Pose2& toy) noexcept {
  if (!holding()) toy_ = toy;
}

bool RobotSimulator::toy_in_jaws() const noexcept {
  const double jx = pose_.x + config_.jaw_distance * std::cos(pose_.heading);
  const double jy = pose_.y + config_.jaw_distance * std::sin(pose_.heading);
  return std::hypot(toy_.x - jx, toy_.y - jy) <= config_.jaw_radius;
}

void RobotSimulator::apply(const RobotCommand& command, double now) {
  advance(now);
  ++commands_;
  last_seq_ = command.seq;
  last_command_time_ = now;
  if (command.stop) {
    wanted_ = {};
    target_.reset();
  } else if (const auto* velocity = std::get_if<BaseVelocity>(&command.motion)) {
    wanted_ = *velocity;
    target_.reset();
  } else {
    target_ = std::get<Pose2>(command.motion);
  }
  head_ = command.head;
  tail_ = command.tail;
  if (command.gripper != GripperCommand::kKeep && command.gripper != gripper_goal_) {
    gripper_goal_ = command.gripper;
    gripper_ = GripperState::kMoving;
    gripper_done_at_ = now + config_.gripper_time;
  }
}

void RobotSimulator::advance(double now) {
  while (now_ < now) {
    const double dt = std::min(0.01, now - now_);
    step(dt);
    now_ += dt;
  }
}

void RobotSimulator::step(double dt) {
  if (config_.failsafe_timeout > 0.0 && now_ - last_command_time_ > config_.failsafe_timeout) {
    wanted_ = {};
    target_.reset();
  }
  BaseVelocity wanted = wanted_;
  if (target_) {
    // The firmware's own go-to: proportional in the odometry frame.
    const BaseVelocity room{
        .vx = config_.target_gain * (target_->x - odometry_.x),
        .vy = config_.target_gain * (target_->y - odometry_.y),
        .omega = config_.target_gain * wrap_angle(target_->heading - odometry_.heading)};
    wanted = room_to_robot(room.vx, room.vy, room.omega, odometry_.heading);
  }
  const MotionLimits limits{.max_speed = config_.max_speed,
                            .max_omega = config_.max_omega,
                            .max_accel = config_.max_accel,
                            .max_alpha = config_.max_alpha};
  velocity_ = limit_velocity(wanted, velocity_, limits, dt);
  const BaseVelocity room = robot_to_room(velocity_, pose_.heading);
  pose_.x += room.vx * dt;
  pose_.y += room.vy * dt;
  pose_.heading = wrap_angle(pose_.heading + room.omega * dt);
  const BaseVelocity odo = robot_to_room(velocity_, odometry_.heading);
  odometry_.x += config_.odometry_scale * odo.vx * dt;
  odometry_.y += config_.odometry_scale * odo.vy * dt;
  odometry_.heading = wrap_angle(odometry_.heading + odo.omega * dt);

  if (gripper_ == GripperState::kMoving && now_ + dt >= gripper_done_at_) {
    if (gripper_goal_ == GripperCommand::kOpen) {
      gripper_ = GripperState::kOpen;
    } else {
      gripper_ = toy_in_jaws() ? GripperState::kHolding : GripperState::kClosedEmpty;
    }
  }
  if (gripper_ == GripperState::kHolding) {
    toy_ = {.x = pose_.x + config_.jaw_distance * std::cos(pose_.heading),
            .y = pose_.y + config_.jaw_distance * std::sin(pose_.heading),
            .heading = pose_.heading};
  }
  battery_ = std::max(0.0, battery_ - config_.battery_drain * dt);
}

RobotStatus RobotSimulator::status() {
  return {.seq = ++status_seq_,
          .time_us = static_cast<std::uint64_t>(std::max(0.0, now_) * 1e6),
          .online = true,
          .battery = static_cast<float>(battery_),
          .odometry = odometry_,
          .velocity = velocity_,
          .gripper = gripper_,
          .error_code = 0,
          .error_text = {},
          .last_command_seq = last_seq_};
}

}  // namespace ethoarena::wire
