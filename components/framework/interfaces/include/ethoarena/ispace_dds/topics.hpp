#pragma once
/// @file
/// The Intelligent Space's own DDS topics (idl/ispace/ispace.idl). Poses and dog commands are the
/// distributed SST's (idl/sst, ethoarena/sst_dds/topics.hpp).

#include <vector>

#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/type_registry.hpp"
#include "ispace.h"  // idlc output

namespace ethoarena::ispace_dds {

using VisionStats = ethoarena_ispace_VisionStats;
using RobotState = ethoarena_ispace_RobotState;
using TrackedBody = ethoarena_ispace_TrackedBody;

/// The contract of every Intelligent Space topic (name, type, QoS). DevicePose topics use the SST's
/// pose type (ethoarena/sst_dds/topics.hpp).
namespace topics {
using runtime::preset;
using runtime::TopicKind;
using runtime::TopicSpec;
/// The vision adapter's statistics, keyed by adapter: heartbeat-like.
inline constexpr TopicSpec<VisionStats> vision_stats{"ethoarena/ispace/vision/stats",
                                                     preset(TopicKind::kHeartbeat)};
inline constexpr TopicSpec<RobotState> robot_status{"ethoarena/ispace/robot/status",
                                                    preset(TopicKind::kState)};
/// The robot simulator's own state (RobotState).
inline constexpr TopicSpec<RobotState> sim_robot{"ethoarena/ispace/sim/robot",
                                                 preset(TopicKind::kState)};
/// The arena's tracked bodies.
inline constexpr TopicSpec<TrackedBody> tracking{"ethoarena/ispace/arena/tracking",
                                                 preset(TopicKind::kState)};
/// Names of DevicePose topics: ground-truth poses of the simulators (what the vision simulator
/// "films"), and where the vision adapter publishes observed poses in deploy/launch/ispace.yaml
/// (the arena's Intelligent Space mode reads them there by default). Their QoS is the SST pose's.
inline constexpr const char* kTruth = "ethoarena/ispace/sim/truth";
inline constexpr const char* kObservedPose = "ethoarena/ispace/observed_pose";
/// The vision adapter's DevicePoseV2 topic next to it (sst_dds::v2_topic; the SST pose's QoS).
inline constexpr const char* kObservedPoseV2 = "ethoarena/ispace/v2/observed_pose";
}  // namespace topics


/// Every Intelligent Space topic with its contract (the recorder's table, `ethoarena record`): the
/// four above and the two DevicePose topics with the SST pose's QoS.
[[nodiscard]] const std::vector<runtime::AnyTopicSpec>& all_topics();

/// Adds VisionStats, RobotState and TrackedBody to a registry (`ethoarena topic echo`).
void add_ispace_types(runtime::TypeRegistry& registry);

}  // namespace ethoarena::ispace_dds

ETHOARENA_TOPIC_TYPE(ethoarena_ispace_VisionStats);
ETHOARENA_TOPIC_TYPE(ethoarena_ispace_RobotState);
ETHOARENA_TOPIC_TYPE(ethoarena_ispace_TrackedBody);
