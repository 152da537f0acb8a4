#include "ethoarena/security/documents.hpp"

#include <fmt/format.h>

#include <ctime>

namespace ethoarena::security {
namespace {

std::string topics(const std::vector<std::string>& patterns) {
  std::string out;
  for (const auto& p : patterns)
    out += fmt::format("<topic>{}</topic>", p);
  return out;
}

}  // namespace

bool valid_topic_pattern(const std::string& s) {
  if (s.empty() || s.size() > 256) return false;
  for (const char c : s)
    if (c < ' ' || c == '<' || c == '>' || c == '&' || c == '"' || c == '\'' || c == 127)
      return false;
  return true;
}

std::string xml_time(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  ::gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::string governance_xml() {
  // Element order as in the OMG schema (omg_shared_ca_governance.xsd).
  return R"(<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="https://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string permissions_xml(const Grant& g) {
  std::string rule;
  if (!g.publish.empty())
    rule += fmt::format(
        "<publish><topics>{}</topics><partitions><partition>*</partition>"
        "</partitions></publish>",
        topics(g.publish));
  if (!g.subscribe.empty())
    rule += fmt::format(
        "<subscribe><topics>{}</topics><partitions><partition>*</partition>"
        "</partitions></subscribe>",
        topics(g.subscribe));
  return fmt::format(
      R"(<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="https://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="{}">
      <subject_name>{}</subject_name>
      <validity><not_before>{}</not_before><not_after>{}</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        {}
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)",
      g.name, g.subject, g.not_before, g.not_after, rule);
}

std::vector<std::string> role_writes(launch::LabRole role) {
  using launch::LabRole;
  // Every component: its heartbeat and, in lock-step, its acks.
  std::vector<std::string> w{"ethoarena/heartbeat", "ethoarena/clock/ack"};
  switch (role) {
    case LabRole::kArena:
      // The pose in both versions while v1 is deprecated (docs/interop.md, type evolution).
      w.insert(w.end(),
               {"ethoarena/clock/tick", "ethoarena/sst/world", "ethoarena/sst/pose",
                "ethoarena/sst/v2/pose", "ethoarena/sst/frame", "ethoarena/sst/device/world"});
      break;
    case LabRole::kBrain:
      w.insert(w.end(),
               {"ethoarena/sst/dog/command", "ethoarena/sst/dog/state", "ethoarena/sst/dog/info"});
      break;
    case LabRole::kDevice:
      w.insert(w.end(), {"ethoarena/sst/device/intent", "ethoarena/sst/device/state"});
      break;
    case LabRole::kObserver:
      // The ethologist watches and steers: observer output, operator commands, live profile.
      w.insert(w.end(), {"ethoarena/sst/observer/*", "ethoarena/sst/device/operator",
                         "ethoarena/sst/dog/profile"});
      break;
    case LabRole::kReader:
      return {};
  }
  return w;
}

std::vector<std::string> role_reads(launch::LabRole) {
  return {"ethoarena/*"};
}

}  // namespace ethoarena::security
