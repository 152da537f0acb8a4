#include <string>
#include <vector>

#include "ethoarena/homecare/alert.hpp"
#include "ethoarena/homecare/alert_device.hpp"
#include "ethoarena/homecare/incident.hpp"
#include "ethoarena/homecare_dds/topics.hpp"

namespace ethoarena::homecare_dds {
namespace {
/// The names of enum values 0 … n-1 as core/homecare spells them (to_string).
template <class E>
std::vector<std::string> enum_names(int n) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i)
    out.emplace_back(homecare::to_string(static_cast<E>(i)));
  return out;
}
}  // namespace

const std::vector<runtime::AnyTopicSpec>& all_topics() {
  static const std::vector<runtime::AnyTopicSpec> table{
      runtime::erased(topics::alert),
      runtime::erased(topics::alert_ack),
      runtime::erased(topics::fix),
      runtime::erased(topics::robot),
      runtime::erased(topics::ultrasonic_stats),
      runtime::erased(topics::incident_command),
  };
  return table;
}

void add_homecare_types(runtime::TypeRegistry& registry) {
  using runtime::JsonFields;
  registry.add(JsonFields<Alert>{}
                   .value("id", &Alert::id)
                   .value("raised", &Alert::raised)
                   .value("time", &Alert::time)
                   .names("level", &Alert::level, enum_names<homecare::AlertLevel>(4))
                   .names("reason", &Alert::reason, enum_names<homecare::AlertReason>(3))
                   .value("room", &Alert::room)
                   .value("zone", &Alert::zone)
                   .value("x", &Alert::x)
                   .value("y", &Alert::y)
                   .value("acknowledged", &Alert::acknowledged)
                   .value("text", &Alert::text));
  registry.add(JsonFields<AlertAck>{}
                   .value("id", &AlertAck::id)
                   .value("time", &AlertAck::time)
                   .value("by", &AlertAck::by));
  registry.add(JsonFields<TagFix>{}
                   .value("tag", &TagFix::tag)
                   .value("time", &TagFix::time)
                   .value("x", &TagFix::x)
                   .value("y", &TagFix::y)
                   .value("z", &TagFix::z)
                   .value("used", &TagFix::used)
                   .value("rms", &TagFix::rms));
  registry.add(JsonFields<RobotState>{}
                   .value("time", &RobotState::time)
                   .value("x", &RobotState::x)
                   .value("y", &RobotState::y)
                   .value("theta", &RobotState::theta)
                   .value("v", &RobotState::v)
                   .value("w", &RobotState::w)
                   .value("left_ear_deg", &RobotState::left_ear_deg)
                   .value("right_ear_deg", &RobotState::right_ear_deg)
                   .names("led", &RobotState::led, enum_names<homecare::LedColour>(5))
                   .value("led_on", &RobotState::led_on)
                   .value("speech", &RobotState::speech));
  registry.add(JsonFields<UltrasonicStats>{}
                   .value("component", &UltrasonicStats::component)
                   .value("received", &UltrasonicStats::received)
                   .value("accepted", &UltrasonicStats::accepted)
                   .value("malformed", &UltrasonicStats::malformed)
                   .value("truncated", &UltrasonicStats::truncated)
                   .value("oversized", &UltrasonicStats::oversized)
                   .value("wrong_magic", &UltrasonicStats::wrong_magic)
                   .value("wrong_version", &UltrasonicStats::wrong_version)
                   .value("wrong_kind", &UltrasonicStats::wrong_kind)
                   .value("refused_source", &UltrasonicStats::refused_source)
                   .value("out_of_order", &UltrasonicStats::out_of_order)
                   .value("unknown_tag", &UltrasonicStats::unknown_tag)
                   .value("fixes", &UltrasonicStats::fixes)
                   .value("rejected_readings", &UltrasonicStats::rejected_readings));
  registry.add(JsonFields<IncidentCommand>{}
                   .value("seq", &IncidentCommand::seq)
                   .names("kind", &IncidentCommand::kind,
                          enum_names<homecare::IncidentKind>(homecare::kIncidentKinds))
                   .value("target", &IncidentCommand::target)
                   .value("duration", &IncidentCommand::duration)
                   .value("by", &IncidentCommand::by));
}

}  // namespace ethoarena::homecare_dds
