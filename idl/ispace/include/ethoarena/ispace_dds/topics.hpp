#pragma once
/// @file
/// The Intelligent Space's own DDS topics (idl/ispace/ispace.idl). Poses and dog commands are the
/// distributed SST's (idl/sst, ethoarena/sst_dds/topics.hpp).

#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ispace.h"  // idlc output

namespace ethoarena::ispace_dds {

using VisionStats = ethoarena_ispace_VisionStats;
using RobotState = ethoarena_ispace_RobotState;

namespace topics {
inline constexpr const char* kVisionStats = "ethoarena/ispace/vision/stats";
inline constexpr const char* kRobotStatus = "ethoarena/ispace/robot/status";
inline constexpr const char* kSimRobot = "ethoarena/ispace/sim/robot";
/// Ground-truth poses of the simulators (DevicePose), what the vision simulator "films".
inline constexpr const char* kTruth = "ethoarena/ispace/sim/truth";
}  // namespace topics

[[nodiscard]] runtime::QosSpec vision_stats_qos();  ///< kHeartbeat
[[nodiscard]] runtime::QosSpec robot_status_qos();  ///< kState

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
}  // namespace ethoarena::runtime
