#pragma once
/// @file
/// The DDS topics of the distributed Strange Situation Test: C types generated from
/// idl/sst/sst.idl and one TopicSpec (name + QoS) per topic. Every SST component and tool goes
/// through these constants, so writers and readers of a topic always agree on name, type and QoS.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/type_registry.hpp"
#include "sst.h"  // idlc output

namespace ethoarena::sst_dds {

using WorldUpdate = ethoarena_sst_WorldUpdate;
using Phase = ethoarena_sst_Phase;  ///< ethoarena_sst_PHASE_INITIAL, _DECISION, _FINAL
using View = ethoarena_sst_View;
using DevicePose = ethoarena_sst_DevicePose;
/// Version 2 of DevicePose: simulation time and capture (epoch) time, each named.
using DevicePoseV2 = ethoarena_sst_v2_DevicePose;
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
using ClockControl = ethoarena_sst_ClockControl;

/// The contract of every SST topic: name, type and QoS (docs/distributed.md, "Topics"). Components
/// use them as `runtime::Writer<DevicePose> w{participant, topics::pose};`.
namespace topics {
using runtime::preset;
using runtime::TopicKind;
using runtime::TopicSpec;
using runtime::with_depth;

/// The arena's world updates: reliable keep-last 8 transient-local, lock-step readers never lose one.
inline constexpr TopicSpec<WorldUpdate> world{"ethoarena/sst/world",
                                              with_depth(preset(TopicKind::kState), 8)};
/// Lock-step: the world updates the scripted devices need, the same samples as `world` but only
/// on the ticks some device is waited for (after its horizon) and the first and last
/// (docs/runtime.md, "Horizons"); same QoS.
inline constexpr TopicSpec<WorldUpdate> device_world{"ethoarena/sst/device/world",
                                                     with_depth(preset(TopicKind::kState), 8)};
inline constexpr TopicSpec<DevicePose> pose{"ethoarena/sst/pose", preset(TopicKind::kState)};
/// The same poses as DevicePoseV2, published next to v1 during the deprecation window.
inline constexpr TopicSpec<DevicePoseV2> pose_v2{"ethoarena/sst/v2/pose",
                                                 preset(TopicKind::kState)};
/// One command per step: keep-last 8.
inline constexpr TopicSpec<DogCommand> dog_command{"ethoarena/sst/dog/command",
                                                   with_depth(preset(TopicKind::kCommand), 8)};
inline constexpr TopicSpec<DogState> dog_state{"ethoarena/sst/dog/state", preset(TopicKind::kState)};
inline constexpr TopicSpec<DogProfile> dog_profile{"ethoarena/sst/dog/profile",
                                                   preset(TopicKind::kParameter)};
inline constexpr TopicSpec<DogInfo> dog_info{"ethoarena/sst/dog/info", preset(TopicKind::kParameter)};
/// Reliable keep-all volatile without lifespan: intents are never dropped.
inline constexpr TopicSpec<DeviceIntent> device_intent{
    "ethoarena/sst/device/intent", runtime::without_lifespan(with_depth(preset(TopicKind::kCommand), 0))};
inline constexpr TopicSpec<DeviceState> device_state{"ethoarena/sst/device/state",
                                                     preset(TopicKind::kState)};
inline constexpr TopicSpec<OperatorCommand> operator_command{
    "ethoarena/sst/device/operator", with_depth(preset(TopicKind::kCommand), 16)};
inline constexpr TopicSpec<ObserverEvent> observer_event{"ethoarena/sst/observer/event",
                                                         preset(TopicKind::kState)};
inline constexpr TopicSpec<ObserverSummary> observer_summary{"ethoarena/sst/observer/summary",
                                                             preset(TopicKind::kParameter)};
inline constexpr TopicSpec<Frame> frame{"ethoarena/sst/frame", preset(TopicKind::kFrame)};
/// The operator console's pause / step / speed of a real-time run; the arena obeys the newest.
inline constexpr TopicSpec<ClockControl> clock_control{"ethoarena/sst/clock/control",
                                                       preset(TopicKind::kParameter)};
}  // namespace topics

/// Every SST topic: name, DDS type descriptor and QoS (for the recorder and `topic echo`).
using TopicEntry = runtime::AnyTopicSpec;
[[nodiscard]] const std::vector<TopicEntry>& all_topics();
/// The entry of a topic name, or nullptr.
[[nodiscard]] const TopicEntry* find_topic(std::string_view name);

/// Adds the SST types (with JSON printers) to a registry.
void add_sst_types(runtime::TypeRegistry& registry);

/// The v2 topic of a v1 topic name: "v2/" before its last segment ("ethoarena/sst/pose" →
/// "ethoarena/sst/v2/pose"), the naming docs/interop.md prescribes for a changed type.
[[nodiscard]] std::string v2_topic(std::string_view v1);

/// A v1 pose as v2 with its two clocks: `sim_time` (s on the writer's simulation clock) and
/// `capture_time_ns` (ns since the Unix epoch).
[[nodiscard]] DevicePoseV2 to_v2(const DevicePose& pose, double sim_time,
                                 std::int64_t capture_time_ns) noexcept;

/// A C string field as a string_view (bounded strings are char arrays).
template <std::size_t N>
[[nodiscard]] std::string_view view(const char (&field)[N]) noexcept {
  return runtime::bounded_view(field);
}

}  // namespace ethoarena::sst_dds

ETHOARENA_TOPIC_TYPE(ethoarena_sst_WorldUpdate);
ETHOARENA_TOPIC_TYPE(ethoarena_sst_DevicePose);
ETHOARENA_TOPIC_TYPE(ethoarena_sst_v2_DevicePose);
ETHOARENA_TOPIC_TYPE(ethoarena_sst_DogCommand);
ETHOARENA_TOPIC_TYPE(ethoarena_sst_DogInfo);
ETHOARENA_TOPIC_TYPE(ethoarena_sst_DogState);
ETHOARENA_TOPIC_TYPE(ethoarena_sst_DogProfile);
ETHOARENA_TOPIC_TYPE(ethoarena_sst_DeviceIntent);
ETHOARENA_TOPIC_TYPE(ethoarena_sst_DeviceState);
ETHOARENA_TOPIC_TYPE(ethoarena_sst_OperatorCommand);
ETHOARENA_TOPIC_TYPE(ethoarena_sst_ObserverEvent);
ETHOARENA_TOPIC_TYPE(ethoarena_sst_ObserverSummary);
ETHOARENA_TOPIC_TYPE(ethoarena_sst_Frame);
ETHOARENA_TOPIC_TYPE(ethoarena_sst_ClockControl);
