#pragma once
/// @file
/// The arena's ROS 2 face (docs/interop.md, "ROS 2 face"): C types generated from
/// idl/ros2_dds/ros2_dds.idl (ROS 2's own DDS type names, `pkg::msg::dds_::Type_`) and one
/// TopicSpec per topic, named as ROS 2 maps its topics to DDS (`/x` is DDS topic `rt/x`). QoS as
/// ROS 2 tools expect: reliable keep-last 10 volatile ("default"), latched topics transient-local.
/// A reliable writer also serves best-effort readers (rviz2's sensor-data profile). Targets using
/// it link ethoarena_idl_ros2 as well as ethoarena_interfaces.

#include <string>
#include <string_view>

#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ros2_dds.h"  // idlc output

namespace ethoarena::ros2_dds {

using Time = builtin_interfaces_msg_dds__Time_;
using Header = std_msgs_msg_dds__Header_;
using PoseStamped = geometry_msgs_msg_dds__PoseStamped_;
using TransformStamped = geometry_msgs_msg_dds__TransformStamped_;
using TFMessage = tf2_msgs_msg_dds__TFMessage_;
using CompressedImage = sensor_msgs_msg_dds__CompressedImage_;
using Image = sensor_msgs_msg_dds__Image_;
using Clock = rosgraph_msgs_msg_dds__Clock_;
using DogState = ethoarena_msgs_msg_dds__DogState_;
using DogInfo = ethoarena_msgs_msg_dds__DogInfo_;
using NamedValue = ethoarena_msgs_msg_dds__NamedValue_;
using ObserverEvent = ethoarena_msgs_msg_dds__ObserverEvent_;
using ObserverSummary = ethoarena_msgs_msg_dds__ObserverSummary_;
using OperatorCommand = ethoarena_msgs_msg_dds__OperatorCommand_;

namespace topics {
using runtime::QosSpec;
using runtime::TopicSpec;

/// ROS 2's default profile: reliable, keep-last 10, volatile.
inline constexpr QosSpec kRosDefault{.reliable = true, .depth = 10};
/// ROS 2's latched ("transient local") profile.
inline constexpr QosSpec kRosLatched{.reliable = true, .depth = 1, .transient_local = true};
/// tf2's listener profile: keep-last 100.
inline constexpr QosSpec kRosTf{.reliable = true, .depth = 100};

/// `/clock`: simulated time, so ROS 2 nodes with use_sim_time follow the arena's World.
inline constexpr TopicSpec<Clock> clock{"rt/clock", QosSpec{.reliable = true, .depth = 1}};
/// `/tf`: the room frame to every device's frame (child_frame_id = device id).
inline constexpr TopicSpec<TFMessage> tf{"rt/tf", kRosTf};
/// `/ethoarena/sst/pose/<id>`: one PoseStamped topic per device, frame_id the room frame.
inline constexpr std::string_view kPosePrefix = "rt/ethoarena/sst/pose/";
inline constexpr QosSpec kPose = kRosDefault;
[[nodiscard]] inline std::string pose_topic(std::string_view device_id) {
  return std::string(kPosePrefix) + std::string(device_id);
}
/// `/ethoarena/sst/frame` (raw rgb8) and `/ethoarena/sst/frame/compressed` (JPEG), as
/// image_transport names a raw image and its compressed transport.
inline constexpr TopicSpec<Image> frame_raw{"rt/ethoarena/sst/frame", kRosDefault};
inline constexpr TopicSpec<CompressedImage> frame_compressed{"rt/ethoarena/sst/frame/compressed",
                                                             kRosDefault};
inline constexpr TopicSpec<DogState> dog_state{"rt/ethoarena/sst/dog/state", kRosDefault};
inline constexpr TopicSpec<DogInfo> dog_info{"rt/ethoarena/sst/dog/info", kRosLatched};
inline constexpr TopicSpec<ObserverEvent> observer_event{"rt/ethoarena/sst/observer/event",
                                                         kRosDefault};
inline constexpr TopicSpec<ObserverSummary> observer_summary{"rt/ethoarena/sst/observer/summary",
                                                             kRosLatched};
/// ROS 2 -> arena: operator commands, forwarded to ethoarena/sst/device/operator.
inline constexpr TopicSpec<OperatorCommand> operator_command{"rt/ethoarena/sst/device/operator",
                                                             kRosDefault};
}  // namespace topics

}  // namespace ethoarena::ros2_dds

ETHOARENA_TOPIC_TYPE(geometry_msgs_msg_dds__PoseStamped_);
ETHOARENA_TOPIC_TYPE(tf2_msgs_msg_dds__TFMessage_);
ETHOARENA_TOPIC_TYPE(sensor_msgs_msg_dds__CompressedImage_);
ETHOARENA_TOPIC_TYPE(sensor_msgs_msg_dds__Image_);
ETHOARENA_TOPIC_TYPE(rosgraph_msgs_msg_dds__Clock_);
ETHOARENA_TOPIC_TYPE(ethoarena_msgs_msg_dds__DogState_);
ETHOARENA_TOPIC_TYPE(ethoarena_msgs_msg_dds__DogInfo_);
ETHOARENA_TOPIC_TYPE(ethoarena_msgs_msg_dds__ObserverEvent_);
ETHOARENA_TOPIC_TYPE(ethoarena_msgs_msg_dds__ObserverSummary_);
ETHOARENA_TOPIC_TYPE(ethoarena_msgs_msg_dds__OperatorCommand_);
