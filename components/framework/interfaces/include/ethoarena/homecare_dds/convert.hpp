#pragma once
/// @file
/// core/homecare values ↔ the IDL types. Doubles travel bit-exact (CDR), strings within their
/// bounds (room and zone names are at most 40 characters by the scene grammar), so a value that
/// goes out and comes back is the same value — what lets the lock-step run equal the in-process
/// one.

#include <optional>

#include "ethoarena/homecare/alert.hpp"
#include "ethoarena/homecare/alert_device.hpp"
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

}  // namespace ethoarena::homecare_dds
