#pragma once
/// @file
/// Plain C++ values of the Intelligent Space wire messages (idl/wire/*.proto). Components and the
/// controller logic work on these; only the codec (packet.hpp) sees the generated protobuf classes.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace ethoarena::wire {

/// A planar pose: metres and radians (counter-clockwise from +x).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
  friend bool operator==(const Pose2&, const Pose2&) = default;
};

/// One tagged object the positioning system saw.
struct TaggedObject {
  std::uint32_t id = 0;
  Pose2 pose;
  float confidence = 1.0F;
  friend bool operator==(const TaggedObject&, const TaggedObject&) = default;
};

/// One vision datagram.
struct VisionFrame {
  std::uint64_t seq = 0;
  std::uint64_t capture_time_us = 0;
  std::vector<TaggedObject> objects;
  friend bool operator==(const VisionFrame&, const VisionFrame&) = default;
};

/// Base velocity in the robot frame: vx forward, vy left, omega counter-clockwise.
struct BaseVelocity {
  double vx = 0.0;
  double vy = 0.0;
  double omega = 0.0;
  friend bool operator==(const BaseVelocity&, const BaseVelocity&) = default;
};

struct HeadPose {
  double pan = 0.0;
  double tilt = 0.0;
  double roll = 0.0;
  friend bool operator==(const HeadPose&, const HeadPose&) = default;
};

struct Tail {
  double wag_rate_hz = 0.0;
  double length = 0.0;
  friend bool operator==(const Tail&, const Tail&) = default;
};

enum class GripperCommand : std::uint8_t { kKeep = 0, kOpen = 1, kClose = 2 };
enum class GripperState : std::uint8_t {
  kUnknown = 0,
  kOpen = 1,
  kMoving = 2,
  kClosedEmpty = 3,
  kHolding = 4
};

[[nodiscard]] const char* to_string(GripperState state) noexcept;

/// A base motion: a velocity (robot frame) or a target pose (odometry frame).
using Motion = std::variant<BaseVelocity, Pose2>;

struct RobotCommand {
  std::uint64_t seq = 0;
  std::uint64_t time_us = 0;
  Motion motion = BaseVelocity{};
  HeadPose head;
  GripperCommand gripper = GripperCommand::kKeep;
  Tail tail;
  bool stop = false;
  friend bool operator==(const RobotCommand&, const RobotCommand&) = default;
};

struct RobotStatus {
  std::uint64_t seq = 0;
  std::uint64_t time_us = 0;
  bool online = false;
  float battery = 0.0F;
  Pose2 odometry;
  BaseVelocity velocity;
  GripperState gripper = GripperState::kUnknown;
  std::uint32_t error_code = 0;
  std::string error_text;
  std::uint64_t last_command_seq = 0;
  friend bool operator==(const RobotStatus&, const RobotStatus&) = default;
};

/// One beacon's reading of the ultrasonic positioning system (idl/wire/ultrasonic.proto).
struct UltrasonicReading {
  std::uint32_t beacon = 0;  ///< index of the beacon in the scene's beacon list
  std::uint32_t tof_us = 0;  ///< time of flight [µs]
  friend bool operator==(const UltrasonicReading&, const UltrasonicReading&) = default;
};

/// One measurement cycle (one burst of one neck tag).
struct UltrasonicFrame {
  std::uint64_t seq = 0;
  std::uint64_t time_us = 0;
  std::uint32_t tag = 0;
  std::vector<UltrasonicReading> readings;
  friend bool operator==(const UltrasonicFrame&, const UltrasonicFrame&) = default;
};

/// The home-care robot's alert device (ears, LED, voice; idl/wire/pioneer.proto).
struct AlertDevice {
  double left_ear_deg = 0.0;
  double right_ear_deg = 0.0;
  std::uint32_t led = 0;  ///< 0 off, 1 green, 2 yellow, 3 orange, 4 red
  bool led_on = false;
  std::string speech;
  friend bool operator==(const AlertDevice&, const AlertDevice&) = default;
};

/// A command to the Pioneer3-DX base: forward speed and turn rate (never sideways).
struct PioneerCommand {
  std::uint64_t seq = 0;
  std::uint64_t time_us = 0;
  double v = 0.0;
  double w = 0.0;
  double step_s = 0.0;  ///< > 0: lock-step, step this long and answer; 0: real time
  AlertDevice device;
  bool stop = false;
  friend bool operator==(const PioneerCommand&, const PioneerCommand&) = default;
};

struct PioneerStatus {
  std::uint64_t seq = 0;
  std::uint64_t time_us = 0;
  double x = 0.0, y = 0.0, theta = 0.0;
  double v = 0.0, w = 0.0;
  bool bumped = false;
  bool stopped_by_silence = false;
  std::uint64_t last_command_seq = 0;
  AlertDevice device;
  friend bool operator==(const PioneerStatus&, const PioneerStatus&) = default;
};

}  // namespace ethoarena::wire
