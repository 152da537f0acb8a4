#include "ethoarena/launch/labs.hpp"

#include <arpa/inet.h>
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "ethoarena/launch/launch_file.hpp"
#include "labs_parse.hpp"

namespace ethoarena::launch {
namespace {
namespace fs = std::filesystem;

using detail::fail;

bool plain_name(const std::string& s) {
  return !s.empty() && s.size() <= 64 && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

bool interface_name(const std::string& s) {
  // Linux: at most 15 bytes, no '/', no whitespace.
  return !s.empty() && s.size() <= 15 && std::all_of(s.begin(), s.end(), [](char c) {
    return c > ' ' && c < 127 && c != '/' && c != '<' && c != '>' && c != '&' && c != '"' &&
           c != '\'';
  });
}

bool ipv4(const std::string& s) {
  in_addr a{};
  return s.size() <= 15 && ::inet_pton(AF_INET, s.c_str(), &a) == 1;
}

constexpr const char* kLabFields = "address, interface, role, components";

}  // namespace

std::string to_string(LabRole role) {
  switch (role) {
    case LabRole::kArena:
      return "arena";
    case LabRole::kBrain:
      return "brain";
    case LabRole::kDevice:
      return "device";
    case LabRole::kObserver:
      return "observer";
    case LabRole::kReader:
      return "reader";
  }
  return "reader";
}

std::optional<LabRole> lab_role(const std::string& text) {
  for (const LabRole r :
       {LabRole::kArena, LabRole::kBrain, LabRole::kDevice, LabRole::kObserver, LabRole::kReader})
    if (to_string(r) == text) return r;
  return std::nullopt;
}

const LabSpec* Deployment::lab(const std::string& name) const {
  for (const auto& l : labs)
    if (l.name == name) return &l;
  return nullptr;
}

const LabSpec* Deployment::lab_of(const std::string& component) const {
  for (const auto& l : labs)
    if (std::find(l.components.begin(), l.components.end(), component) != l.components.end())
      return &l;
  return nullptr;
}

PortRange lab_ports(int domain, const Deployment& deployment) {
  const int base = 7400 + 250 * domain;
  return {base + 10, base + 11 + 2 * (deployment.max_participants - 1)};
}

std::string cyclone_lab_config(const Deployment& d, const LabSpec& lab,
                               const std::string& security_xml) {
  std::string peers;
  for (const auto& l : d.labs)
    peers += fmt::format("<Peer Address=\"{}\"/>", l.address);
  const std::string nic = lab.interface.empty()
                              ? fmt::format("<NetworkInterface address=\"{}\"/>", lab.address)
                              : fmt::format("<NetworkInterface name=\"{}\"/>", lab.interface);
  // Lease 10 s: a wide-area hiccup of a few seconds (docs/labs.md, "Lab drop-out") does not make
  // the labs forget each other; components still see a silent peer through its heartbeat.
  // Participant announcements (SPDP) every second instead of Cyclone's 30 s: one lost to the WAN,
  // or one a secured participant refused because it came before the local participant was ready
  // ("Remote secure participant … not allowed"), is repeated within a second, not half a minute.
  // Loss repair (kWanRepairXml): a lost sample is asked for after the writer's next heartbeat.
  return fmt::format(
      "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain Id=\"any\"><General><Interfaces>{}"
      "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
      "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>{}"
      "</MaxAutoParticipantIndex><Peers>{}</Peers><LeaseDuration>10s</LeaseDuration>"
      "<SPDPInterval>1s</SPDPInterval></Discovery>{}{}</Domain></CycloneDDS>",
      nic, d.max_participants - 1, peers, kWanRepairXml, security_xml);
}

LaunchSpec lab_launch(const LaunchSpec& spec, const std::string& name,
                      const std::string& security_xml) {
  if (!spec.deployment)
    throw Error(ErrorCategory::kUsage, SourceLocation{spec.file.string()},
                "--lab: the launch file has no 'labs' section");
  const LabSpec* lab = spec.deployment->lab(name);
  if (lab == nullptr) {
    std::vector<std::string> names;
    for (const auto& l : spec.deployment->labs)
      names.push_back(l.name);
    throw Error(ErrorCategory::kUsage, SourceLocation{spec.file.string()},
                fmt::format("--lab: no lab '{}' (labs: {})", name, fmt::join(names, ", ")));
  }
  LaunchSpec out = spec;
  out.components.clear();
  const std::string config = cyclone_lab_config(*spec.deployment, *lab, security_xml);
  for (const auto& c : spec.components) {
    if (spec.deployment->lab_of(c.qualified_name()) != lab) continue;
    out.components.push_back(c);
    out.components.back().env["CYCLONEDDS_URI"] = config;
  }
  out.dds_config = config;
  return out;
}

namespace detail {

void read_labs(const YAML::Node& root, const fs::path& file, LaunchSpec& spec,
               const ScalarReader& value) {
  const YAML::Node labs = root["labs"];
  if (!labs) {
    for (const char* key : {"security", "security_dir"})
      if (root[key]) fail(file, root[key], fmt::format("'{}' needs a 'labs' section", key));
    return;
  }
  if (!labs.IsMap() || labs.size() == 0)
    fail(file, labs, "'labs' must be a mapping of lab name: {address, role, components}");
  if (labs.size() > kMaxLabs)
    fail(file, labs, fmt::format("at most {} labs, got {}", kMaxLabs, labs.size()));
  Deployment d;
  d.where = detail::at(file, labs);
  std::set<std::string> known;
  for (const auto& c : spec.components)
    known.insert(c.qualified_name());
  std::map<std::string, std::string> owner;  // component → lab
  std::set<std::string> addresses;
  std::size_t most = 0;
  for (const auto& kv : labs) {
    LabSpec lab;
    lab.name = value(kv.first, "a lab name");
    lab.where = detail::at(file, kv.first);
    if (!plain_name(lab.name))
      fail(file, kv.first,
           fmt::format("lab name '{}' must be 1..64 letters, digits, '_' or '-'", lab.name));
    const YAML::Node& n = kv.second;
    if (!n.IsMap())
      fail(file, n, fmt::format("lab '{}' must be a mapping ({})", lab.name, kLabFields));
    for (const auto& field : n) {
      const std::string key = field.first.Scalar();
      if (key != "address" && key != "interface" && key != "role" && key != "components")
        fail(file, field.first,
             fmt::format("unknown key '{}' in lab '{}' (allowed: {})", key, lab.name, kLabFields));
    }
    if (!n["address"]) fail(file, n, fmt::format("lab '{}' without 'address'", lab.name));
    lab.address = value(n["address"], "address");
    if (!ipv4(lab.address))
      fail(file, n["address"],
           fmt::format("lab '{}': address must be an IPv4 address (A.B.C.D), got '{}'", lab.name,
                       lab.address));
    if (!addresses.insert(lab.address).second)
      fail(file, n["address"], fmt::format("address {} is used by two labs", lab.address));
    if (const auto i = n["interface"]) {
      lab.interface = value(i, "interface");
      if (!interface_name(lab.interface))
        fail(file, i,
             fmt::format("lab '{}': interface must be a network interface name (1..15 "
                         "characters), got '{}'",
                         lab.name, lab.interface));
    }
    if (const auto r = n["role"]) {
      std::vector<YAML::Node> items;
      if (r.IsSequence()) {
        for (const auto& i : r)
          items.push_back(i);
      } else {
        items.push_back(r);
      }
      for (const auto& i : items) {
        const auto role = lab_role(value(i, "role"));
        if (!role)
          fail(file, i,
               fmt::format("lab '{}': a role is arena, brain, device, observer or reader",
                           lab.name));
        if (std::find(lab.roles.begin(), lab.roles.end(), *role) == lab.roles.end())
          lab.roles.push_back(*role);
      }
    }
    if (lab.roles.empty()) lab.roles.push_back(LabRole::kReader);
    const YAML::Node components = n["components"];
    if (!components || !components.IsSequence())
      fail(file, components ? components : n,
           fmt::format("lab '{}' needs 'components', a list of component names", lab.name));
    for (const auto& c : components) {
      const std::string name = value(c, "a component name");
      if (known.count(name) == 0)
        fail(file, c, fmt::format("lab '{}': no component '{}' in components", lab.name, name));
      if (const auto [it, fresh] = owner.emplace(name, lab.name); !fresh)
        fail(file, c,
             fmt::format("component '{}' is in two labs ('{}' and '{}')", name, it->second,
                         lab.name));
      lab.components.push_back(name);
    }
    most = std::max(most, lab.components.size());
    if (d.lab(lab.name) != nullptr)
      fail(file, kv.first, fmt::format("lab '{}' is given twice", lab.name));
    d.labs.push_back(std::move(lab));
  }
  for (const auto& c : spec.components) {
    if (owner.count(c.qualified_name()) == 0)
      fail(file, labs,
           fmt::format("component '{}' is in no lab (every component runs in one lab)",
                       c.qualified_name()));
  }
  d.max_participants = static_cast<int>(most) + kMinParticipantsPerLab;
  if (const auto s = root["security"]) {
    const std::string v = value(s, "security");
    if (v != "true" && v != "false") fail(file, s, "security must be true or false");
    d.security = v == "true";
  }
  const fs::path base = fs::absolute(file).parent_path();
  d.security_dir = base / "security";
  if (const auto s = root["security_dir"]) {
    const std::string v = value(s, "security_dir");
    if (v.empty() || v.size() > 4096) fail(file, s, "security_dir must be a directory path");
    d.security_dir = (fs::path(v).is_absolute() ? fs::path(v) : base / v).lexically_normal();
  }
  spec.deployment = std::move(d);
}

}  // namespace detail
}  // namespace ethoarena::launch
