#pragma once
/// @file
/// The Intelligent Space's own DDS topics (idl/ispace/ispace.idl). Poses and dog commands are the
/// distributed SST's (idl/sst, ethoarena/sst_dds/topics.hpp).

#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/type_registry.hpp"
#include "ispace.h"  // idlc output

namespace ethoarena::ispace_dds {

using VisionStats = ethoarena_ispace_VisionStats;
using RobotState = ethoarena_ispace_RobotState;
using TrackedBody = ethoarena_ispace_TrackedBody;

namespace topics {
inline constexpr const char* kVisionStats = "ethoarena/ispace/vision/stats";
inline constexpr const char* kRobotStatus = "ethoarena/ispace/robot/status";
inline constexpr const char* kSimRobot = "ethoarena/ispace/sim/robot";
/// Ground-truth poses of the simulators (DevicePose), what the vision simulator "films".
inline constexpr const char* kTruth = "ethoarena/ispace/sim/truth";
/// Where the vision adapter publishes observed poses (DevicePose) in deploy/launch/ispace.yaml, and
/// where the arena's Intelligent Space mode reads them by default.
inline constexpr const char* kObservedPose = "ethoarena/ispace/observed_pose";
/// The arena's tracked bodies (TrackedBody).
inline constexpr const char* kTracking = "ethoarena/ispace/arena/tracking";
}  // namespace topics

[[nodiscard]] runtime::QosSpec vision_stats_qos();  ///< kHeartbeat
[[nodiscard]] runtime::QosSpec robot_status_qos();  ///< kState
[[nodiscard]] runtime::QosSpec tracking_qos();      ///< kState

/// Adds VisionStats, RobotState and TrackedBody to a registry (`ethoarena topic echo`).
void add_ispace_types(runtime::TypeRegistry& registry);

}  // namespace ethoarena::ispace_dds

namespace ethoarena::runtime {
template <>
struct TopicType<ethoarena_ispace_VisionStats> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_ispace_VisionStats_desc; }
};
template <>
struct TopicType<ethoarena_ispace_RobotState> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_ispace_RobotState_desc; }
};
template <>
struct TopicType<ethoarena_ispace_TrackedBody> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_ispace_TrackedBody_desc; }
};
}  // namespace ethoarena::runtime
