#include <fmt/format.h>

#include <cmath>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/homecare_dds/convert.hpp"
#include "ethoarena/runtime/runtime_types.hpp"

namespace ethoarena::homecare_dds {

using runtime::bounded_view;
using runtime::copy_bounded;

Alert to_idl(const homecare::Alert& a) {
  Alert out{};
  out.id = a.id;
  out.raised = a.raised;
  out.time = a.time;
  out.level = static_cast<std::uint8_t>(a.level);
  out.reason = static_cast<std::uint8_t>(a.reason);
  copy_bounded(out.room, a.room);
  copy_bounded(out.zone, a.zone);
  out.x = a.where.x();
  out.y = a.where.y();
  out.acknowledged = a.acknowledged;
  copy_bounded(out.text, a.id == 0 ? std::string() : a.text());
  return out;
}

homecare::Alert from_idl(const Alert& a) {
  homecare::Alert out;
  out.id = a.id;
  out.raised = a.raised;
  out.time = a.time;
  out.level = static_cast<homecare::AlertLevel>(std::min<std::uint8_t>(a.level, 3));
  out.reason = static_cast<homecare::AlertReason>(std::min<std::uint8_t>(a.reason, 2));
  out.room = std::string(bounded_view(a.room));
  out.zone = std::string(bounded_view(a.zone));
  out.where = {a.x, a.y};
  out.acknowledged = a.acknowledged;
  return out;
}

TagFix to_idl(const homecare::Fix& f, std::uint32_t tag) {
  TagFix out{};
  out.tag = tag;
  out.time = f.time;
  out.x = f.position.x();
  out.y = f.position.y();
  out.z = f.position.z();
  out.used = static_cast<std::uint8_t>(std::clamp(f.used, 0, 255));
  out.rms = f.rms;
  return out;
}

homecare::Fix from_idl(const TagFix& f) {
  return {.time = f.time, .position = {f.x, f.y, f.z}, .used = f.used, .rms = f.rms};
}

DeviceCommand to_idl(const homecare::AlertDeviceState& d) {
  DeviceCommand out{};
  out.left_ear_deg = d.left_ear_deg;
  out.right_ear_deg = d.right_ear_deg;
  out.led = static_cast<std::uint8_t>(d.led);
  out.led_on = d.led_on;
  copy_bounded(out.speech, d.speech);
  return out;
}

wire::AlertDevice to_wire(const DeviceCommand& d) {
  return {.left_ear_deg = d.left_ear_deg,
          .right_ear_deg = d.right_ear_deg,
          .led = std::min<std::uint32_t>(d.led, 4),
          .led_on = d.led_on,
          .speech = std::string(bounded_view(d.speech))};
}

IncidentRecord to_idl(const homecare::IncidentRecord& r) {
  IncidentRecord out{};
  out.kind = static_cast<std::uint8_t>(r.spec.kind);
  out.scheduled = r.spec.time;
  copy_bounded(out.target, r.spec.target);
  out.duration = r.spec.duration;
  out.start = r.start;
  out.end = r.end;
  out.helped = r.helped;
  copy_bounded(out.room, r.room);
  copy_bounded(out.zone, r.zone);
  out.x = r.at.x();
  out.y = r.at.y();
  return out;
}

homecare::IncidentRecord from_idl(const IncidentRecord& r) {
  homecare::IncidentRecord out;
  out.spec.kind =
      static_cast<homecare::IncidentKind>(std::min<int>(r.kind, homecare::kIncidentKinds - 1));
  out.spec.time = r.scheduled;
  out.spec.target = std::string(bounded_view(r.target));
  out.spec.duration = r.duration;
  out.start = r.start;
  out.end = r.end;
  out.helped = r.helped;
  out.room = std::string(bounded_view(r.room));
  out.zone = std::string(bounded_view(r.zone));
  out.at = {r.x, r.y};
  return out;
}

homecare::Pose2 pose_of(const RobotState& r) {
  return {r.x, r.y, r.theta};
}

IncidentCommand incident_command(homecare::IncidentKind kind, std::string_view target,
                                 double duration, std::string_view by, std::uint64_t seq) {
  IncidentCommand out{};
  out.seq = seq;
  out.kind = static_cast<std::uint8_t>(kind);
  copy_bounded(out.target, target);
  out.duration = duration;
  copy_bounded(out.by, by);
  return out;
}

homecare::IncidentSpec incident_from_command(const IncidentCommand& c,
                                             const homecare::Apartment& apartment, double now) {
  const auto bad = [&](const std::string& what) {
    return Error(ErrorCategory::kValidation, fmt::format("incident command {} from '{}': {}", c.seq,
                                                         printable(bounded_view(c.by)), what));
  };
  if (c.kind >= homecare::kIncidentKinds)
    throw bad(fmt::format("unknown kind {} (0 fall, 1 wander, 2 inactive)", c.kind));
  homecare::IncidentSpec spec;
  spec.kind = static_cast<homecare::IncidentKind>(c.kind);
  spec.time = now;
  spec.target = std::string(bounded_view(c.target));
  if (!spec.target.empty()) {
    if (spec.kind != homecare::IncidentKind::kWander)
      throw bad(fmt::format("a {} has no target (got '{}')", homecare::to_string(spec.kind),
                            printable(spec.target)));
    bool known = false;
    std::string zones;
    for (const auto& z : apartment.zones) {
      known = known || z.name == spec.target;
      zones += (zones.empty() ? "" : ", ") + z.name;
    }
    if (!known)
      throw bad(fmt::format("no forbidden zone '{}' (zones: {})", printable(spec.target), zones));
  }
  if (!std::isfinite(c.duration) || c.duration < 0 || c.duration > kMaxIncidentDuration)
    throw bad(fmt::format("duration {} s is not in [0, {}]", c.duration, kMaxIncidentDuration));
  spec.duration = c.duration;
  return spec;
}

}  // namespace ethoarena::homecare_dds
