// The labs part of `ethoarena launch` (labs_commands.hpp). Owned by the labs area.
#include "labs_commands.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <map>
#include <set>

#include "ethoarena/common/error.hpp"
#include "ethoarena/launch/labs.hpp"
#include "ethoarena/launch/launcher.hpp"
#include "ethoarena/runtime/heartbeat.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/security/pki.hpp"

namespace ethoarena::cli {

void check_deployment(const launch::LaunchSpec& spec, const Context& context) {
  if (!spec.deployment) return;
  const launch::Deployment& d = *spec.deployment;
  const int domain = spec.domain.value_or(0);
  const launch::PortRange ports = launch::lab_ports(domain, d);
  std::vector<std::string> problems;
  for (const auto& lab : d.labs) {
    if (!context.quiet()) {
      std::vector<std::string> roles;
      for (const auto r : lab.roles)
        roles.push_back(launch::to_string(r));
      std::printf("lab %s at %s (%s): %s; open UDP %d-%d from the other labs (domain %d)\n",
                  lab.name.c_str(), lab.address.c_str(),
                  fmt::format("{}", fmt::join(roles, "+")).c_str(),
                  fmt::format("{}", fmt::join(lab.components, ", ")).c_str(), ports.first,
                  ports.last, domain);
    }
    if (d.security) {
      for (auto& p : security::check_lab(d.security_dir, lab.name))
        problems.push_back(fmt::format("lab '{}': {}", lab.name, p));
    }
  }
  if (d.security && domain > 230) {
    problems.push_back(fmt::format(
        "domain {}: a secured deployment uses domains 0..230 (Cyclone's access control)", domain));
  }
  if (d.security) {
    try {
      (void)security::plugin_dir();
    } catch (const Error& e) {
      problems.push_back(e.what());
    }
  }
  if (!problems.empty()) {
    throw Error(ErrorCategory::kValidation, SourceLocation{spec.file.string()},
                fmt::format("deployment check failed:\n  {}", fmt::join(problems, "\n  ")));
  }
}

launch::LaunchSpec lab_spec(const launch::LaunchSpec& spec, const std::string& lab) {
  std::string security_xml;
  if (spec.deployment && spec.deployment->security && spec.deployment->lab(lab) != nullptr) {
    if (const auto problems = security::check_lab(spec.deployment->security_dir, lab);
        !problems.empty()) {
      throw Error(
          ErrorCategory::kValidation, SourceLocation{spec.file.string()},
          fmt::format("lab '{}' cannot join securely:\n  {}", lab, fmt::join(problems, "\n  ")));
    }
    security_xml = security::cyclone_security_xml(spec.deployment->security_dir, lab);
  }
  return launch::lab_launch(spec, lab, security_xml);
}

int run_lab_launch(const launch::LaunchSpec& whole, const std::string& lab, const Context& context,
                   std::chrono::seconds remind) {
  launch::LaunchSpec spec = lab_spec(whole, lab);
  // The other labs' components, by lab.
  std::map<std::string, std::set<std::string>> missing;
  for (const auto& l : whole.deployment->labs) {
    if (l.name == lab) continue;
    missing[l.name].insert(l.components.begin(), l.components.end());
  }
  const auto log = [&](const std::string& line) {
    if (!context.quiet()) std::fprintf(stderr, "%s\n", line.c_str());
  };
  launch::Launcher launcher(spec);
  // The launcher's own participant watches this lab's heartbeats; this one the others'.
  runtime::Participant participant(
      runtime::DomainOptions{.domain_id = spec.domain, .config = spec.dds_config});
  runtime::HeartbeatMonitor monitor(participant);
  launcher.start();
  log(fmt::format("launch: lab '{}' started {} component(s); waiting for {} other lab(s)", lab,
                  spec.components.size(), missing.size()));
  auto next_reminder = std::chrono::steady_clock::now() + remind;
  while (!missing.empty() && !launcher.outcome()) {
    (void)launcher.supervise(std::chrono::milliseconds(200));
    std::set<std::string> heard;
    for (const auto& peer : monitor.snapshot())
      heard.insert(peer.ns.empty() ? peer.name : peer.ns + "/" + peer.name);
    for (auto it = missing.begin(); it != missing.end();) {
      std::erase_if(it->second, [&](const std::string& c) { return heard.count(c) != 0; });
      if (it->second.empty()) {
        log(fmt::format("launch: lab '{}' is here", it->first));
        it = missing.erase(it);
      } else {
        ++it;
      }
    }
    if (!missing.empty() && std::chrono::steady_clock::now() >= next_reminder) {
      for (const auto& [name, components] : missing)
        log(fmt::format("launch: still waiting for lab '{}' ({} not heard yet)", name,
                        fmt::join(components, ", ")));
      next_reminder += remind;
    }
  }
  if (missing.empty()) {
    log("launch: every lab is here");
  } else {
    for (const auto& [name, components] : missing)
      log(fmt::format("launch: the launch ended before lab '{}' was heard ({})", name,
                      fmt::join(components, ", ")));
  }
  return launcher.run().exit_code;
}

}  // namespace ethoarena::cli
