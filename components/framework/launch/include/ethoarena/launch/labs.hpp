#pragma once
/// @file
/// Labs: one run split over several sites (docs/labs.md). A launch file's `labs:` section maps its
/// components to labs, each with the address its host is reached at across the wide-area network
/// and the DDS settings that follow from it:
/// @code
///   labs:
///     arena:   {address: 10.78.0.1, role: [arena, observer], components: [arena, observer]}
///     brain:   {address: 10.78.0.2, role: brain,  components: [dog_brain]}
///     devices: {address: 10.78.0.3, role: device, components: [owner, stranger, toy],
///               interface: wan0}
///   security: true            # DDS Security (docs/labs.md "Certificates"); default false
///   security_dir: ../pki      # the `ethoarena security init --out` directory; default ./security
/// @endcode
/// No multicast crosses labs: every lab's Cyclone DDS configuration (cyclone_lab_config) lists all
/// labs' addresses as unicast peers, with automatic participant indices, so the ports a lab must
/// open are known per domain (lab_ports).
///
/// Parsing is part of the launch-file parser (bounded, file:line:col errors, fuzzed).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/common/error.hpp"

namespace ethoarena::launch {

/// What a lab may publish and subscribe to when security is on (its signed permissions).
enum class LabRole {
  kArena,     ///< the world and its frames; reads everything
  kBrain,     ///< the dog's command, state and info; reads the world and the profile
  kDevice,    ///< device intents and states; reads the world and operator commands
  kObserver,  ///< reads everything, writes only its own observer topics
  kReader     ///< reads everything, writes nothing (a remote recorder or console)
};

struct LabSpec {
  std::string name;       ///< [A-Za-z0-9_-], 1..64 characters (a directory and certificate name)
  std::string address;    ///< IPv4 address of the lab's host on the wide-area network
  std::string interface;  ///< network interface name; empty: the one holding `address`
  /// What it may publish with security on (`role: arena` or `role: [arena, observer]`); none
  /// given: reader.
  std::vector<LabRole> roles;
  std::vector<std::string> components;  ///< qualified component names, in the file's order
  SourceLocation where;
};

/// The labs section of a launch file.
struct Deployment {
  std::vector<LabSpec> labs;
  bool security = false;
  std::filesystem::path security_dir;  ///< absolute; `security_dir:`, default <file dir>/security
  /// Participants one lab's host may run on a domain (its components, the launcher, a few CLI
  /// tools): Cyclone's MaxAutoParticipantIndex + 1; decides the ports (lab_ports).
  int max_participants = 0;
  SourceLocation where;

  [[nodiscard]] const LabSpec* lab(const std::string& name) const;
  /// The lab a component (qualified name) belongs to.
  [[nodiscard]] const LabSpec* lab_of(const std::string& component) const;
};

inline constexpr std::size_t kMaxLabs = 64;
inline constexpr int kMinParticipantsPerLab = 8;  ///< room for the launcher and CLI tools

[[nodiscard]] std::string to_string(LabRole role);
[[nodiscard]] std::optional<LabRole> lab_role(const std::string& text);

/// The UDP ports a lab's host receives DDS traffic on for `domain` (Cyclone DDS's defaults: base
/// 7400 + 250 × domain; unicast discovery at +10 + 2i, unicast data at +11 + 2i for participant
/// index i in 0..max_participants-1). A lab's firewall admits UDP from the other labs' addresses
/// to [first, last].
struct PortRange {
  int first = 0;
  int last = 0;
};
[[nodiscard]] PortRange lab_ports(int domain, const Deployment& deployment);

/// Cyclone's loss repair between labs (docs/labs.md, "Lock-step across labs"): a reader learns
/// that a sample was lost only from the writer's next heartbeat (Cyclone: every 100 ms while data
/// is unacknowledged) and, when that heartbeat needs no answer, asks for it after its NackDelay
/// (100 ms). A lock-step tick sends one sample per writer and waits for it, so each loss on the
/// tick's path cost up to 200 ms + one round trip; with heartbeats every 20 ms (10 ms at the
/// soonest) and a NackDelay of 10 ms it costs ≈ 30 ms + one round trip.
inline constexpr std::string_view kWanRepairXml =
    "<Internal><HeartbeatInterval min=\"5ms\" minsched=\"10ms\">20ms</HeartbeatInterval>"
    "<NackDelay>10ms</NackDelay></Internal>";

/// The Cyclone DDS configuration (XML, usable as CYCLONEDDS_URI) of a lab's processes: its
/// interface (by name, else by address), multicast off, every lab's address as a unicast peer,
/// automatic participant indices, a wide-area lease, the loss repair (kWanRepairXml), and
/// `security_xml` (a `<Security>` element, empty: none) inside the domain.
[[nodiscard]] std::string cyclone_lab_config(const Deployment& deployment, const LabSpec& lab,
                                             const std::string& security_xml = {});

struct LaunchSpec;

/// `ethoarena launch FILE --lab NAME`: the spec with only that lab's components, every one of
/// them (and the launcher's own participant) on the lab's Cyclone configuration. Throws Error
/// (kUsage) when the file has no labs or no lab NAME (naming the labs it has).
[[nodiscard]] LaunchSpec lab_launch(const LaunchSpec& spec, const std::string& lab,
                                    const std::string& security_xml = {});

}  // namespace ethoarena::launch
