#pragma once
/// @file
/// core/homecare values ↔ the IDL types. Doubles travel bit-exact (CDR), strings within their
/// bounds (room and zone names are at most 40 characters by the scene grammar), so a value that
/// goes out and comes back is the same value — what lets the lock-step run equal the in-process
/// one.

#include <optional>
#include <string_view>

#include "ethoarena/homecare/alert.hpp"
#include "ethoarena/homecare/alert_device.hpp"
#include "ethoarena/homecare/apartment.hpp"
#include "ethoarena/homecare/incident.hpp"
#include "ethoarena/homecare/pioneer.hpp"
#include "ethoarena/homecare/resident.hpp"
#include "ethoarena/homecare/trilateration.hpp"
#include "ethoarena/homecare_dds/topics.hpp"
#include "ethoarena/wire/messages.hpp"

namespace ethoarena::homecare_dds {

[[nodiscard]] Alert to_idl(const homecare::Alert& a);
[[nodiscard]] homecare::Alert from_idl(const Alert& a);
[[nodiscard]] TagFix to_idl(const homecare::Fix& f, std::uint32_t tag);
[[nodiscard]] homecare::Fix from_idl(const TagFix& f);
[[nodiscard]] DeviceCommand to_idl(const homecare::AlertDeviceState& d);
[[nodiscard]] wire::AlertDevice to_wire(const DeviceCommand& d);
[[nodiscard]] IncidentRecord to_idl(const homecare::IncidentRecord& r);
[[nodiscard]] homecare::IncidentRecord from_idl(const IncidentRecord& r);
[[nodiscard]] homecare::Pose2 pose_of(const RobotState& r);

/// An operator's live incident as a command (strings cut to their bounds).
[[nodiscard]] IncidentCommand incident_command(homecare::IncidentKind kind, std::string_view target,
                                               double duration, std::string_view by,
                                               std::uint64_t seq);
/// The longest duration an incident command may ask for [s] (one day).
inline constexpr double kMaxIncidentDuration = 86400.0;
/// A received incident command as the script's spec beginning at `now`. Throws
/// Error(kValidation) saying what is wrong: an unknown kind, a target for another kind than
/// wander, a zone `apartment` does not have, a duration not in [0, kMaxIncidentDuration].
[[nodiscard]] homecare::IncidentSpec incident_from_command(const IncidentCommand& c,
                                                           const homecare::Apartment& apartment,
                                                           double now);

}  // namespace ethoarena::homecare_dds
