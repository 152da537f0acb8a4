#pragma once
/// @file
/// The robot bridge's decisions as pure code (no sockets, no DDS): holonomic velocity from the
/// dog's movement vector with speed and acceleration limits, the command-timeout watchdog, the pose
/// estimate that falls back to odometry when vision loses the robot, the grip/release sequence, and
/// the RobotController that combines them once per cycle. Times are seconds on the caller's
/// monotonic clock.

#include <cstdint>
#include <optional>

#include "ethoarena/wire/messages.hpp"

namespace ethoarena::wire {

/// Angle wrapped to (-pi, pi].
[[nodiscard]] double wrap_angle(double a) noexcept;

struct MotionLimits {
  double max_speed = 0.5;  ///< m/s, norm of (vx, vy)
  double max_omega = 2.0;  ///< rad/s
  double max_accel = 1.5;  ///< m/s², norm of the change of (vx, vy)
  double max_alpha = 6.0;  ///< rad/s²
};

/// A room-frame velocity (vx, vy) and yaw rate as robot-frame velocity, for a robot facing
/// `heading`.
[[nodiscard]] BaseVelocity room_to_robot(double vx_room, double vy_room, double omega,
                                         double heading) noexcept;
/// Inverse of room_to_robot.
[[nodiscard]] BaseVelocity robot_to_room(const BaseVelocity& v, double heading) noexcept;

/// Clamps speed and yaw rate, then limits the change from `previous` over `dt` seconds.
[[nodiscard]] BaseVelocity limit_velocity(const BaseVelocity& wanted, const BaseVelocity& previous,
                                          const MotionLimits& limits, double dt) noexcept;

/// Stops the robot when commands stop: expired() once `timeout` has passed since the last feed().
class CommandWatchdog {
 public:
  explicit CommandWatchdog(double timeout) : timeout_(timeout) {}
  void feed(double now) noexcept { last_ = now; }
  [[nodiscard]] bool expired(double now) const noexcept {
    return !last_ || now - *last_ > timeout_;
  }
  [[nodiscard]] double timeout() const noexcept { return timeout_; }

 private:
  double timeout_;
  std::optional<double> last_;
};

enum class PoseSource : std::uint8_t { kNone, kVision, kOdometry };
[[nodiscard]] const char* to_string(PoseSource source) noexcept;

/// The robot's room pose: vision while it sees the robot; otherwise the robot's odometry carried
/// over into the room frame with the offset measured the last time both were known.
class PoseEstimator {
 public:
  explicit PoseEstimator(double vision_timeout) : vision_timeout_(vision_timeout) {}
  void on_vision(const Pose2& room_pose, double now) noexcept;
  void on_odometry(const Pose2& odometry_pose, double now) noexcept;

  struct Estimate {
    PoseSource source = PoseSource::kNone;
    Pose2 pose;
  };
  [[nodiscard]] Estimate estimate(double now) const noexcept;

 private:
  void update_offset() noexcept;

  double vision_timeout_;
  std::optional<Pose2> vision_;
  double vision_time_ = 0.0;
  std::optional<Pose2> odometry_;
  double odometry_time_ = 0.0;
  /// Room pose of the odometry frame's origin (x, y, rotation).
  std::optional<Pose2> odometry_origin_;
};

/// What the dog brain wants this cycle.
struct DogIntent {
  enum class Action : std::uint8_t { kMove, kFetchToy, kReleaseToy };
  double move_x = 0.0;  ///< movement vector, room frame, m/s
  double move_y = 0.0;
  std::optional<double> face_heading;  ///< room frame; default: face the direction of motion
  Action action = Action::kMove;
  HeadPose head;
  Tail tail;
};

struct GripConfig {
  double grasp_distance = 0.25;      ///< robot centre to toy centre when gripping, m
  double pre_grasp_distance = 0.45;  ///< where the straight final approach starts, m
  double position_tolerance = 0.04;  ///< m
  double heading_tolerance = 0.08;   ///< rad
  double position_gain = 2.0;        ///< 1/s
  double heading_gain = 3.0;         ///< 1/s
  double gripper_timeout = 3.0;      ///< s to wait for the gripper to report open/holding
  double back_off_distance = 0.3;    ///< m to reverse after opening
  int max_attempts = 3;              ///< closes on nothing before giving up
};

enum class GripPhase : std::uint8_t {
  kIdle,
  kApproach,  ///< drive to the pre-grasp pose facing the toy, gripper open
  kAlign,     ///< straight in to grasp distance, heading locked on the toy
  kClose,     ///< base stopped, gripper closing
  kHolding,   ///< toy held
  kOpen,      ///< base stopped, gripper opening
  kBackOff,   ///< reverse away from the released toy
  kFailed,
};
[[nodiscard]] const char* to_string(GripPhase phase) noexcept;

/// Room-frame velocity that drives `current` towards `target` (proportional, re-planned each
/// cycle).
[[nodiscard]] BaseVelocity toward_pose(const Pose2& current, const Pose2& target,
                                       const GripConfig& config,
                                       const MotionLimits& limits) noexcept;

/// The go-to-toy and release sequences. step() is called every cycle with the latest observations
/// and returns the room-frame velocity and gripper command for this cycle.
class GripSequencer {
 public:
  explicit GripSequencer(GripConfig config, MotionLimits limits)
      : config_(config), limits_(limits) {}

  void start_fetch(double now) noexcept;
  void start_release(double now) noexcept;
  void cancel() noexcept { phase_ = GripPhase::kIdle; }

  struct Output {
    BaseVelocity room_velocity;  ///< room frame (vx, vy) and omega
    GripperCommand gripper = GripperCommand::kKeep;
  };
  /// `toy` is the observed toy position (nullopt when vision does not see it).
  [[nodiscard]] Output step(double now, const Pose2& robot, const std::optional<Pose2>& toy,
                            GripperState gripper);

  [[nodiscard]] GripPhase phase() const noexcept { return phase_; }
  [[nodiscard]] bool active() const noexcept {
    return phase_ != GripPhase::kIdle && phase_ != GripPhase::kHolding &&
           phase_ != GripPhase::kFailed;
  }

 private:
  void enter(GripPhase phase, double now) noexcept {
    phase_ = phase;
    phase_since_ = now;
  }

  GripConfig config_;
  MotionLimits limits_;
  GripPhase phase_ = GripPhase::kIdle;
  double phase_since_ = 0.0;
  int attempts_ = 0;
  Pose2 release_pose_;
};

struct ControllerConfig {
  MotionLimits limits;
  GripConfig grip;
  double command_timeout = 0.5;        ///< s without a dog command → stop
  double vision_timeout = 0.3;         ///< s without a vision pose → odometry
  double turn_speed_threshold = 0.05;  ///< below this speed the robot keeps its heading
  double heading_gain = 3.0;
};

/// Counters the bridge reports.
struct ControllerState {
  PoseSource pose_source = PoseSource::kNone;
  Pose2 pose;
  GripPhase grip_phase = GripPhase::kIdle;
  bool timed_out = true;
};

/// One robot command per cycle from the latest dog intent and observations.
class RobotController {
 public:
  explicit RobotController(ControllerConfig config);

  void on_intent(const DogIntent& intent, double now);
  /// Forgets the current intent (the caller refused a bad command): tick() stops the robot at once,
  /// as after a command timeout, until the next on_intent().
  void drop_intent() noexcept { intent_.reset(); }
  void on_vision_robot(const Pose2& room_pose, double now) noexcept {
    estimator_.on_vision(room_pose, now);
  }
  void on_vision_toy(const Pose2& room_pose, double now) noexcept;
  void on_status(const RobotStatus& status, double now) noexcept;

  /// The command for this cycle (`seq`/`time_us` are left for the caller).
  [[nodiscard]] RobotCommand tick(double now);
  /// The command to send on shutdown: stop the base, keep everything else still.
  [[nodiscard]] static RobotCommand stop_command() noexcept;

  [[nodiscard]] const ControllerState& state() const noexcept { return state_; }

 private:
  ControllerConfig config_;
  CommandWatchdog watchdog_;
  PoseEstimator estimator_;
  GripSequencer grip_;
  std::optional<DogIntent> intent_;
  std::optional<Pose2> toy_;
  double toy_time_ = 0.0;
  GripperState gripper_ = GripperState::kUnknown;
  BaseVelocity last_velocity_;
  std::optional<double> last_tick_;
  ControllerState state_;
};

}  // namespace ethoarena::wire
