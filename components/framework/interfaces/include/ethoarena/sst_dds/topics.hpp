#pragma once
/// @file
/// The DDS topics of the distributed Strange Situation Test: C types generated from
/// idl/sst/sst.idl, their topic names and the QoS preset each uses. Every SST component and tool
/// goes through this table, so writers and readers of a topic always agree on name, type and QoS.

#include <string_view>
#include <vector>

#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/type_registry.hpp"
#include "sst.h"  // idlc output

namespace ethoarena::sst_dds {

using WorldUpdate = ethoarena_sst_WorldUpdate;
using View = ethoarena_sst_View;
using DevicePose = ethoarena_sst_DevicePose;
using DogCommand = ethoarena_sst_DogCommand;
using DogState = ethoarena_sst_DogState;
using DogProfile = ethoarena_sst_DogProfile;
using DogInfo = ethoarena_sst_DogInfo;
using NamedValue = ethoarena_sst_NamedValue;
using HumanAction = ethoarena_sst_HumanAction;
using DeviceIntent = ethoarena_sst_DeviceIntent;
using DeviceState = ethoarena_sst_DeviceState;
using OperatorCommand = ethoarena_sst_OperatorCommand;
using ObserverEvent = ethoarena_sst_ObserverEvent;
using ObserverSummary = ethoarena_sst_ObserverSummary;
using Frame = ethoarena_sst_Frame;

namespace topics {
inline constexpr const char* kWorld = "ethoarena/sst/world";
inline constexpr const char* kPose = "ethoarena/sst/pose";
inline constexpr const char* kDogCommand = "ethoarena/sst/dog/command";
inline constexpr const char* kDogState = "ethoarena/sst/dog/state";
inline constexpr const char* kDogProfile = "ethoarena/sst/dog/profile";
inline constexpr const char* kDogInfo = "ethoarena/sst/dog/info";
inline constexpr const char* kDeviceIntent = "ethoarena/sst/device/intent";
inline constexpr const char* kDeviceState = "ethoarena/sst/device/state";
inline constexpr const char* kOperator = "ethoarena/sst/device/operator";
inline constexpr const char* kObserverEvent = "ethoarena/sst/observer/event";
inline constexpr const char* kObserverSummary = "ethoarena/sst/observer/summary";
inline constexpr const char* kFrame = "ethoarena/sst/frame";
}  // namespace topics

/// QoS of each topic (see docs/distributed.md for why).
[[nodiscard]] runtime::QosSpec
world_qos();  ///< reliable keep-last 8 transient-local: lock-step readers never lose one
[[nodiscard]] runtime::QosSpec pose_qos();         ///< kState
[[nodiscard]] runtime::QosSpec dog_command_qos();  ///< kCommand, keep-last 8 (one per step)
[[nodiscard]] runtime::QosSpec dog_state_qos();    ///< kState
[[nodiscard]] runtime::QosSpec dog_profile_qos();  ///< kParameter
[[nodiscard]] runtime::QosSpec dog_info_qos();     ///< kParameter
[[nodiscard]] runtime::QosSpec
device_intent_qos();  ///< reliable keep-all volatile: intents are never dropped
[[nodiscard]] runtime::QosSpec device_state_qos();      ///< kState
[[nodiscard]] runtime::QosSpec operator_qos();          ///< kCommand, keep-last 16
[[nodiscard]] runtime::QosSpec observer_event_qos();    ///< kState
[[nodiscard]] runtime::QosSpec observer_summary_qos();  ///< kParameter
[[nodiscard]] runtime::QosSpec frame_qos();             ///< kFrame

/// Every SST topic: name, DDS type descriptor and QoS (for the recorder and `topic echo`).
struct TopicEntry {
  const char* name;
  const dds_topic_descriptor_t* descriptor;
  runtime::QosSpec qos;
};
[[nodiscard]] const std::vector<TopicEntry>& all_topics();
/// The entry of a topic name, or nullptr.
[[nodiscard]] const TopicEntry* find_topic(std::string_view name);

/// Adds the SST types (with JSON printers) to a registry.
void add_sst_types(runtime::TypeRegistry& registry);

/// A C string field as a string_view (bounded strings are char arrays).
template <std::size_t N>
[[nodiscard]] std::string_view view(const char (&field)[N]) noexcept {
  std::size_t n = 0;
  while (n < N && field[n] != '\0')
    ++n;
  return {field, n};
}

}  // namespace ethoarena::sst_dds

namespace ethoarena::runtime {
template <>
struct TopicType<ethoarena_sst_WorldUpdate> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_sst_WorldUpdate_desc; }
};
template <>
struct TopicType<ethoarena_sst_DevicePose> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_sst_DevicePose_desc; }
};
template <>
struct TopicType<ethoarena_sst_DogCommand> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_sst_DogCommand_desc; }
};
template <>
struct TopicType<ethoarena_sst_DogInfo> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_sst_DogInfo_desc; }
};
template <>
struct TopicType<ethoarena_sst_DogState> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_sst_DogState_desc; }
};
template <>
struct TopicType<ethoarena_sst_DogProfile> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_sst_DogProfile_desc; }
};
template <>
struct TopicType<ethoarena_sst_DeviceIntent> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_sst_DeviceIntent_desc; }
};
template <>
struct TopicType<ethoarena_sst_DeviceState> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_sst_DeviceState_desc; }
};
template <>
struct TopicType<ethoarena_sst_OperatorCommand> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_sst_OperatorCommand_desc; }
};
template <>
struct TopicType<ethoarena_sst_ObserverEvent> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_sst_ObserverEvent_desc; }
};
template <>
struct TopicType<ethoarena_sst_ObserverSummary> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_sst_ObserverSummary_desc; }
};
template <>
struct TopicType<ethoarena_sst_Frame> {
  static const dds_topic_descriptor_t& descriptor() { return ethoarena_sst_Frame_desc; }
};
}  // namespace ethoarena::runtime
