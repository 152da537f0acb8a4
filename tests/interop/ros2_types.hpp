#pragma once
/// @file
/// ROS 2 messages as ROS 2's rmw layers put them on DDS, written by hand from the message
/// definitions (builtin_interfaces, std_msgs, geometry_msgs, sensor_msgs, tf2_msgs, rosgraph_msgs
/// of ROS 2 Humble, and idl/ros2/msg for ethoarena_msgs): DDS type `pkg::msg::dds_::Type_`, classic
/// CDR in field order (what rosidl_typesupport_fastrtps serialises). Nothing here comes from
/// ethoarena's IDL or code.

#include <cstdint>
#include <string>
#include <vector>

#include "cdr_io.hpp"

namespace interop::ros2 {

struct Time {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  [[nodiscard]] double seconds() const { return sec + nanosec * 1e-9; }
};
template <class Ar>
void io(Ar& ar, Time& v) {
  ar(v.sec), ar(v.nanosec);
}

struct Header {
  Time stamp;
  std::string frame_id;
};
template <class Ar>
void io(Ar& ar, Header& v) {
  ar(v.stamp), ar(v.frame_id);
}

struct Vector3 {
  double x = 0, y = 0, z = 0;
};
template <class Ar>
void io(Ar& ar, Vector3& v) {
  ar(v.x), ar(v.y), ar(v.z);
}

struct Quaternion {
  double x = 0, y = 0, z = 0, w = 1;
};
template <class Ar>
void io(Ar& ar, Quaternion& v) {
  ar(v.x), ar(v.y), ar(v.z), ar(v.w);
}

struct PoseStamped {
  static constexpr const char* kTypeName = "geometry_msgs::msg::dds_::PoseStamped_";
  Header header;
  Vector3 position;  // geometry_msgs/Point: x, y, z
  Quaternion orientation;
};
template <class Ar>
void io(Ar& ar, PoseStamped& v) {
  ar(v.header), ar(v.position), ar(v.orientation);
}

struct TransformStamped {
  Header header;
  std::string child_frame_id;
  Vector3 translation;
  Quaternion rotation;
};
template <class Ar>
void io(Ar& ar, TransformStamped& v) {
  ar(v.header), ar(v.child_frame_id), ar(v.translation), ar(v.rotation);
}

struct TFMessage {
  static constexpr const char* kTypeName = "tf2_msgs::msg::dds_::TFMessage_";
  std::vector<TransformStamped> transforms;
};
template <class Ar>
void io(Ar& ar, TFMessage& v) {
  ar(v.transforms);
}

struct CompressedImage {
  static constexpr const char* kTypeName = "sensor_msgs::msg::dds_::CompressedImage_";
  Header header;
  std::string format;
  std::vector<std::uint8_t> data;
};
template <class Ar>
void io(Ar& ar, CompressedImage& v) {
  ar(v.header), ar(v.format), ar(v.data);
}

struct Image {
  static constexpr const char* kTypeName = "sensor_msgs::msg::dds_::Image_";
  Header header;
  std::uint32_t height = 0, width = 0;
  std::string encoding;
  std::uint8_t is_bigendian = 0;
  std::uint32_t step = 0;
  std::vector<std::uint8_t> data;
};
template <class Ar>
void io(Ar& ar, Image& v) {
  ar(v.header), ar(v.height), ar(v.width), ar(v.encoding), ar(v.is_bigendian), ar(v.step);
  ar(v.data);
}

struct Clock {
  static constexpr const char* kTypeName = "rosgraph_msgs::msg::dds_::Clock_";
  Time clock;
};
template <class Ar>
void io(Ar& ar, Clock& v) {
  ar(v.clock);
}

// ---- ethoarena_msgs (idl/ros2/msg) --------------------------------------------------------------

struct DogState {
  static constexpr const char* kTypeName = "ethoarena_msgs::msg::dds_::DogState_";
  std::string id;
  std::uint64_t tick = 0, step = 0;
  double time = 0;
  std::vector<double> states;
};
template <class Ar>
void io(Ar& ar, DogState& v) {
  ar(v.id), ar(v.tick), ar(v.step), ar(v.time), ar(v.states);
}

struct NamedValue {
  std::string name;
  double value = 0;
};
template <class Ar>
void io(Ar& ar, NamedValue& v) {
  ar(v.name), ar(v.value);
}

struct DogInfo {
  static constexpr const char* kTypeName = "ethoarena_msgs::msg::dds_::DogInfo_";
  std::string id, profile_name, profile_file;
  double anxiety = 0, acceptance = 0, attachment = 0;
  std::vector<NamedValue> secondary;
  std::vector<std::string> state_names;
};
template <class Ar>
void io(Ar& ar, DogInfo& v) {
  ar(v.id), ar(v.profile_name), ar(v.profile_file), ar(v.anxiety), ar(v.acceptance);
  ar(v.attachment), ar(v.secondary), ar(v.state_names);
}

struct ObserverEvent {
  static constexpr const char* kTypeName = "ethoarena_msgs::msg::dds_::ObserverEvent_";
  std::uint64_t step = 0;
  double time = 0;
  std::int32_t episode = 0;
  std::string behaviour;
  bool contact_owner = false, contact_stranger = false;
};
template <class Ar>
void io(Ar& ar, ObserverEvent& v) {
  ar(v.step), ar(v.time), ar(v.episode), ar(v.behaviour), ar(v.contact_owner);
  ar(v.contact_stranger);
}

struct ObserverSummary {
  static constexpr const char* kTypeName = "ethoarena_msgs::msg::dds_::ObserverSummary_";
  std::uint64_t steps = 0;
  double duration = 0;
  std::string report_json;
};
template <class Ar>
void io(Ar& ar, ObserverSummary& v) {
  ar(v.steps), ar(v.duration), ar(v.report_json);
}

struct OperatorCommand {
  static constexpr const char* kTypeName = "ethoarena_msgs::msg::dds_::OperatorCommand_";
  std::string id;
  std::uint64_t seq = 0;
  std::string command;
};
template <class Ar>
void io(Ar& ar, OperatorCommand& v) {
  ar(v.id), ar(v.seq), ar(v.command);
}

}  // namespace interop::ros2
