#pragma once
/// @file
/// The DDS topics of the distributed home-care system: C types generated from
/// idl/homecare/homecare.idl and one TopicSpec (name + QoS) per topic (docs/homecare.md,
/// "Distributed"). Every home-care process goes through these constants.

#include <vector>

#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/type_registry.hpp"
#include "homecare.h"  // idlc output

namespace ethoarena::homecare_dds {

using Alert = ethoarena_homecare_Alert;
using AlertAck = ethoarena_homecare_AlertAck;
using TagFix = ethoarena_homecare_TagFix;
using RobotState = ethoarena_homecare_RobotState;
using DriveCommand = ethoarena_homecare_DriveCommand;
using DeviceCommand = ethoarena_homecare_DeviceCommand;
using IncidentRecord = ethoarena_homecare_IncidentRecord;
using TickView = ethoarena_homecare_TickView;
using ResidentStep = ethoarena_homecare_ResidentStep;
using FixStep = ethoarena_homecare_FixStep;
using BrainStep = ethoarena_homecare_BrainStep;
using RobotStep = ethoarena_homecare_RobotStep;
using CaregiverStep = ethoarena_homecare_CaregiverStep;
using UltrasonicStats = ethoarena_homecare_UltrasonicStats;
using IncidentCommand = ethoarena_homecare_IncidentCommand;

/// TickView::phase.
inline constexpr std::uint8_t kPhaseInitial = 0;
inline constexpr std::uint8_t kPhaseStep = 1;
inline constexpr std::uint8_t kPhaseFinal = 2;

namespace topics {
using runtime::preset;
using runtime::TopicKind;
using runtime::TopicSpec;
using runtime::with_depth;

/// Every part's answer of one tick: reliable keep-all volatile, no lifespan (never dropped).
inline constexpr auto kStepQos =
    runtime::without_lifespan(with_depth(preset(TopicKind::kCommand), 0));

/// The monitor's view before each lock-step tick: reliable keep-last 8, transient-local.
inline constexpr TopicSpec<TickView> tick{"ethoarena/homecare/tick",
                                          with_depth(preset(TopicKind::kState), 8)};
inline constexpr TopicSpec<ResidentStep> resident_step{"ethoarena/homecare/step/resident",
                                                       kStepQos};
inline constexpr TopicSpec<FixStep> fix_step{"ethoarena/homecare/step/fix", kStepQos};
inline constexpr TopicSpec<BrainStep> brain_step{"ethoarena/homecare/step/brain", kStepQos};
inline constexpr TopicSpec<RobotStep> robot_step{"ethoarena/homecare/step/robot", kStepQos};
inline constexpr TopicSpec<CaregiverStep> caregiver_step{"ethoarena/homecare/step/caregiver",
                                                         kStepQos};

/// The public topics (a phone-style client, a remote lab, `ethoarena topic echo`).
/// Alerts on every change, keyed by id; late joiners get the newest of each.
inline constexpr TopicSpec<Alert> alert{"ethoarena/homecare/alert", preset(TopicKind::kState)};
inline constexpr TopicSpec<AlertAck> alert_ack{"ethoarena/homecare/alert/ack",
                                               with_depth(preset(TopicKind::kCommand), 16)};
inline constexpr TopicSpec<TagFix> fix{"ethoarena/homecare/fix", preset(TopicKind::kState)};
inline constexpr TopicSpec<RobotState> robot{"ethoarena/homecare/robot", preset(TopicKind::kState)};
inline constexpr TopicSpec<UltrasonicStats> ultrasonic_stats{"ethoarena/homecare/ultrasonic/stats",
                                                             preset(TopicKind::kState)};
/// An operator's live incident for the resident: reliable keep-last 16, volatile, no lifespan (a
/// busy resident still gets it).
inline constexpr TopicSpec<IncidentCommand> incident_command{
    "ethoarena/homecare/incident_command",
    runtime::without_lifespan(with_depth(preset(TopicKind::kCommand), 16))};
}  // namespace topics

/// The public home-care topics above with their contracts (the recorder's table, `ethoarena
/// record`, `topic pub`): alert, alert ack, fix, robot, ultrasonic stats, incident command.
[[nodiscard]] const std::vector<runtime::AnyTopicSpec>& all_topics();

/// Adds the JSON fields of the public home-care types (`ethoarena topic echo/pub`).
void add_homecare_types(runtime::TypeRegistry& registry);

}  // namespace ethoarena::homecare_dds

ETHOARENA_TOPIC_TYPE(ethoarena_homecare_Alert);
ETHOARENA_TOPIC_TYPE(ethoarena_homecare_AlertAck);
ETHOARENA_TOPIC_TYPE(ethoarena_homecare_TagFix);
ETHOARENA_TOPIC_TYPE(ethoarena_homecare_RobotState);
ETHOARENA_TOPIC_TYPE(ethoarena_homecare_TickView);
ETHOARENA_TOPIC_TYPE(ethoarena_homecare_ResidentStep);
ETHOARENA_TOPIC_TYPE(ethoarena_homecare_FixStep);
ETHOARENA_TOPIC_TYPE(ethoarena_homecare_BrainStep);
ETHOARENA_TOPIC_TYPE(ethoarena_homecare_RobotStep);
ETHOARENA_TOPIC_TYPE(ethoarena_homecare_CaregiverStep);
ETHOARENA_TOPIC_TYPE(ethoarena_homecare_UltrasonicStats);
ETHOARENA_TOPIC_TYPE(ethoarena_homecare_IncidentCommand);
