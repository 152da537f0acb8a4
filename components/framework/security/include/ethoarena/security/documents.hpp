#pragma once
/// @file
/// The XML documents of DDS Security for ethoarena labs (OMG DDS Security 1.1, 9.4.1.2–3): the
/// governance (the same for every lab) and a lab's permissions grant, and the default topic
/// permissions of each lab role (docs/labs.md, "Roles").

#include <chrono>
#include <string>
#include <vector>

#include "ethoarena/launch/labs.hpp"

namespace ethoarena::security {

/// Domains 0..230 (the most Cyclone 0.10's access-control parser accepts): no unauthenticated
/// participants, join access control, discovery and liveliness encrypted, and for every topic read
/// and write access control with metadata and data encrypted.
[[nodiscard]] std::string governance_xml();

struct Grant {
  std::string name;                    ///< the lab
  std::string subject;                 ///< RFC 2253 subject of its identity certificate
  std::string not_before;              ///< CCYY-MM-DDThh:mm:ss (UTC)
  std::string not_after;               ///< likewise
  std::vector<std::string> publish;    ///< topic patterns
  std::vector<std::string> subscribe;  ///< topic patterns
};
/// One grant, default DENY.
[[nodiscard]] std::string permissions_xml(const Grant& grant);

/// What a role writes by default (topic patterns), including the runtime's heartbeat and
/// lock-step ack every component publishes; and what it reads ("ethoarena/*" for all roles).
[[nodiscard]] std::vector<std::string> role_writes(launch::LabRole role);
[[nodiscard]] std::vector<std::string> role_reads(launch::LabRole role);

/// "2026-12-18T07:15:00" for a time point (UTC).
[[nodiscard]] std::string xml_time(std::chrono::system_clock::time_point t);

/// True when `s` is a topic pattern we accept in a grant: 1..256 characters, no XML specials.
[[nodiscard]] bool valid_topic_pattern(const std::string& s);

}  // namespace ethoarena::security
