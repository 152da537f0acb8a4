#include "ethoarena/wire/robot_control.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ethoarena::wire {
namespace {

double norm(double x, double y) noexcept {
  return std::hypot(x, y);
}

/// Room pose of `local` expressed in a frame whose origin sits at `origin`.
Pose2 compose(const Pose2& origin, const Pose2& local) noexcept {
  const double c = std::cos(origin.heading);
  const double s = std::sin(origin.heading);
  return {.x = origin.x + c * local.x - s * local.y,
          .y = origin.y + s * local.x + c * local.y,
          .heading = wrap_angle(origin.heading + local.heading)};
}

}  // namespace

double wrap_angle(double a) noexcept {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

BaseVelocity room_to_robot(double vx_room, double vy_room, double omega, double heading) noexcept {
  const double c = std::cos(heading);
  const double s = std::sin(heading);
  return {.vx = c * vx_room + s * vy_room, .vy = -s * vx_room + c * vy_room, .omega = omega};
}

BaseVelocity robot_to_room(const BaseVelocity& v, double heading) noexcept {
  const double c = std::cos(heading);
  const double s = std::sin(heading);
  return {.vx = c * v.vx - s * v.vy, .vy = s * v.vx + c * v.vy, .omega = v.omega};
}

BaseVelocity limit_velocity(const BaseVelocity& wanted, const BaseVelocity& previous,
                            const MotionLimits& limits, double dt) noexcept {
  BaseVelocity v = wanted;
  if (!std::isfinite(v.vx) || !std::isfinite(v.vy) || !std::isfinite(v.omega)) return {};
  const double speed = norm(v.vx, v.vy);
  if (speed > limits.max_speed) {
    v.vx *= limits.max_speed / speed;
    v.vy *= limits.max_speed / speed;
  }
  v.omega = std::clamp(v.omega, -limits.max_omega, limits.max_omega);
  dt = std::max(dt, 0.0);
  const double dvx = v.vx - previous.vx;
  const double dvy = v.vy - previous.vy;
  const double dv = norm(dvx, dvy);
  const double max_dv = limits.max_accel * dt;
  if (dv > max_dv) {
    v.vx = previous.vx + dvx * max_dv / dv;
    v.vy = previous.vy + dvy * max_dv / dv;
  }
  const double max_dw = limits.max_alpha * dt;
  v.omega = previous.omega + std::clamp(v.omega - previous.omega, -max_dw, max_dw);
  return v;
}

const char* to_string(PoseSource source) noexcept {
  switch (source) {
    case PoseSource::kNone:
      return "none";
    case PoseSource::kVision:
      return "vision";
    case PoseSource::kOdometry:
      return "odometry";
  }
  return "?";
}

void PoseEstimator::on_vision(const Pose2& room_pose, double now) noexcept {
  vision_ = room_pose;
  vision_time_ = now;
  update_offset();
}

void PoseEstimator::on_odometry(const Pose2& odometry_pose, double now) noexcept {
  odometry_ = odometry_pose;
  odometry_time_ = now;
  update_offset();
}

void PoseEstimator::update_offset() noexcept {
  // Only pair observations taken close together (one cycle), or the offset absorbs the motion in
  // between.
  const double pair_window = std::min(0.06, vision_timeout_);
  if (!vision_ || !odometry_ || std::abs(vision_time_ - odometry_time_) > pair_window) return;
  const double rotation = wrap_angle(vision_->heading - odometry_->heading);
  const double c = std::cos(rotation);
  const double s = std::sin(rotation);
  odometry_origin_ = Pose2{.x = vision_->x - (c * odometry_->x - s * odometry_->y),
                           .y = vision_->y - (s * odometry_->x + c * odometry_->y),
                           .heading = rotation};
}

PoseEstimator::Estimate PoseEstimator::estimate(double now) const noexcept {
  if (vision_ && now - vision_time_ <= vision_timeout_) return {PoseSource::kVision, *vision_};
  if (odometry_ && odometry_origin_ && now - odometry_time_ <= 4.0 * vision_timeout_ + 1.0) {
    return {PoseSource::kOdometry, compose(*odometry_origin_, *odometry_)};
  }
  return {};
}

const char* to_string(GripPhase phase) noexcept {
  switch (phase) {
    case GripPhase::kIdle:
      return "idle";
    case GripPhase::kApproach:
      return "approach";
    case GripPhase::kAlign:
      return "align";
    case GripPhase::kClose:
      return "close";
    case GripPhase::kHolding:
      return "holding";
    case GripPhase::kOpen:
      return "open";
    case GripPhase::kBackOff:
      return "back-off";
    case GripPhase::kFailed:
      return "failed";
  }
  return "?";
}

BaseVelocity toward_pose(const Pose2& current, const Pose2& target, const GripConfig& config,
                         const MotionLimits& limits) noexcept {
  double vx = config.position_gain * (target.x - current.x);
  double vy = config.position_gain * (target.y - current.y);
  const double speed = norm(vx, vy);
  if (speed > limits.max_speed) {
    vx *= limits.max_speed / speed;
    vy *= limits.max_speed / speed;
  }
  const double omega =
      std::clamp(config.heading_gain * wrap_angle(target.heading - current.heading),
                 -limits.max_omega, limits.max_omega);
  return {.vx = vx, .vy = vy, .omega = omega};
}

void GripSequencer::start_fetch(double now) noexcept {
  attempts_ = 0;
  enter(GripPhase::kApproach, now);
}

void GripSequencer::start_release(double now) noexcept {
  enter(GripPhase::kOpen, now);
}

GripSequencer::Output GripSequencer::step(double now, const Pose2& robot,
                                          const std::optional<Pose2>& toy, GripperState gripper) {
  const double in_phase = now - phase_since_;
  switch (phase_) {
    case GripPhase::kIdle:
    case GripPhase::kHolding:
    case GripPhase::kFailed:
      return {};
    case GripPhase::kApproach:
    case GripPhase::kAlign: {
      if (!toy)
        return {.room_velocity = {}, .gripper = GripperCommand::kOpen};  // wait until seen again
      const double dx = toy->x - robot.x;
      const double dy = toy->y - robot.y;
      const double distance = std::max(norm(dx, dy), 1e-9);
      const double face = std::atan2(dy, dx);
      const double stand_off =
          phase_ == GripPhase::kApproach ? config_.pre_grasp_distance : config_.grasp_distance;
      const Pose2 target{.x = toy->x - dx / distance * stand_off,
                         .y = toy->y - dy / distance * stand_off,
                         .heading = face};
      const bool there = std::abs(distance - stand_off) <= config_.position_tolerance &&
                         std::abs(wrap_angle(face - robot.heading)) <= config_.heading_tolerance;
      if (there) {
        if (phase_ == GripPhase::kApproach) {
          enter(GripPhase::kAlign, now);
        } else {
          enter(GripPhase::kClose, now);
          return {.room_velocity = {}, .gripper = GripperCommand::kClose};
        }
      }
      return {.room_velocity = toward_pose(robot, target, config_, limits_),
              .gripper = GripperCommand::kOpen};
    }
    case GripPhase::kClose:
      if (gripper == GripperState::kHolding) {
        enter(GripPhase::kHolding, now);
        return {};
      }
      if (gripper == GripperState::kClosedEmpty || in_phase > config_.gripper_timeout) {
        ++attempts_;
        enter(attempts_ >= config_.max_attempts ? GripPhase::kFailed : GripPhase::kApproach, now);
        return {.room_velocity = {}, .gripper = GripperCommand::kOpen};
      }
      return {.room_velocity = {}, .gripper = GripperCommand::kClose};
    case GripPhase::kOpen:
      if (gripper == GripperState::kOpen || in_phase > config_.gripper_timeout) {
        release_pose_ = robot;
        enter(GripPhase::kBackOff, now);
      }
      return {.room_velocity = {}, .gripper = GripperCommand::kOpen};
    case GripPhase::kBackOff: {
      if (norm(robot.x - release_pose_.x, robot.y - release_pose_.y) >= config_.back_off_distance) {
        enter(GripPhase::kIdle, now);
        return {};
      }
      const double speed = std::min(0.2, limits_.max_speed);
      return {.room_velocity = {.vx = -speed * std::cos(robot.heading),
                                .vy = -speed * std::sin(robot.heading),
                                .omega = 0.0},
              .gripper = GripperCommand::kOpen};
    }
  }
  return {};
}

RobotController::RobotController(ControllerConfig config)
    : config_(config),
      watchdog_(config.command_timeout),
      estimator_(config.vision_timeout),
      grip_(config.grip, config.limits) {}

void RobotController::on_intent(const DogIntent& intent, double now) {
  watchdog_.feed(now);
  const GripPhase phase = grip_.phase();
  switch (intent.action) {
    case DogIntent::Action::kFetchToy:
      if (phase == GripPhase::kIdle) grip_.start_fetch(now);
      break;
    case DogIntent::Action::kReleaseToy:
      if (phase == GripPhase::kHolding || phase == GripPhase::kApproach ||
          phase == GripPhase::kAlign || phase == GripPhase::kClose) {
        grip_.start_release(now);
      }
      break;
    case DogIntent::Action::kMove:
      // The dog gave up the toy: abandon a fetch in progress, but finish a release and keep
      // holding.
      if (phase == GripPhase::kApproach || phase == GripPhase::kAlign ||
          phase == GripPhase::kFailed) {
        grip_.cancel();
      }
      break;
  }
  intent_ = intent;
}

void RobotController::on_vision_toy(const Pose2& room_pose, double now) noexcept {
  toy_ = room_pose;
  toy_time_ = now;
}

void RobotController::on_status(const RobotStatus& status, double now) noexcept {
  estimator_.on_odometry(status.odometry, now);
  gripper_ = status.gripper;
}

RobotCommand RobotController::stop_command() noexcept {
  RobotCommand command;
  command.motion = BaseVelocity{};
  command.stop = true;
  return command;
}

RobotCommand RobotController::tick(double now) {
  const double dt = last_tick_ ? std::clamp(now - *last_tick_, 0.0, 0.5) : 0.0;
  last_tick_ = now;
  const PoseEstimator::Estimate estimate = estimator_.estimate(now);
  state_.pose_source = estimate.source;
  state_.pose = estimate.pose;
  state_.timed_out = watchdog_.expired(now) || !intent_;
  if (state_.timed_out) {
    // The dog brain is gone: stop at once (no ramp) and abandon a fetch; a held toy stays held.
    if (grip_.active()) grip_.cancel();
    state_.grip_phase = grip_.phase();
    last_velocity_ = {};
    return stop_command();
  }
  RobotCommand command;
  command.head = intent_->head;
  command.tail = intent_->tail;
  if (estimate.source == PoseSource::kNone) {
    state_.grip_phase = grip_.phase();
    last_velocity_ = {};
    command.stop = true;
    command.motion = BaseVelocity{};
    return command;
  }
  const Pose2& pose = estimate.pose;
  BaseVelocity room;
  if (grip_.active()) {
    const std::optional<Pose2> toy =
        (toy_ && now - toy_time_ <= 3.0 * config_.vision_timeout) ? toy_ : std::nullopt;
    const GripSequencer::Output out = grip_.step(now, pose, toy, gripper_);
    room = out.room_velocity;
    command.gripper = out.gripper;
  } else {
    room.vx = intent_->move_x;
    room.vy = intent_->move_y;
    std::optional<double> face = intent_->face_heading;
    if (!face && norm(room.vx, room.vy) > config_.turn_speed_threshold)
      face = std::atan2(room.vy, room.vx);
    room.omega = face ? config_.heading_gain * wrap_angle(*face - pose.heading) : 0.0;
  }
  state_.grip_phase = grip_.phase();
  const BaseVelocity wanted = room_to_robot(room.vx, room.vy, room.omega, pose.heading);
  last_velocity_ = limit_velocity(wanted, last_velocity_, config_.limits, dt);
  command.motion = last_velocity_;
  return command;
}

}  // namespace ethoarena::wire
