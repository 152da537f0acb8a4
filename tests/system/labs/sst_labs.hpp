#pragma once
// The distributed SST split over three labs on the WAN test bed (lab_bed.hpp): the arena and the
// observer in lab "arena", the dog brain in "brain", the owner, stranger and toy in "devices",
// as deploy/launch/sst-labs.yaml says; each lab's components on the Cyclone configuration the
// labs section gives them (unicast peers, no multicast; DDS Security with the lab's certificate).
#include <gtest/gtest.h>  // sst_test_support.hpp uses ::testing::TempDir

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "ethoarena/launch/launch_file.hpp"
#include "ethoarena/security/documents.hpp"
#include "ethoarena/security/pki.hpp"
#include "lab_bed.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::testing {

inline std::filesystem::path brief_scenario() {
  return std::filesystem::path(ETHOARENA_SOURCE_DIR) / "tests" / "data" / "labs" / "brief.scenario";
}

inline void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

/// A security directory with the three labs of sst-labs.yaml, their default roles.
inline void make_lab_pki(const std::filesystem::path& dir) {
  security::init_authority(dir);
  const std::map<std::string, std::vector<launch::LabRole>> roles = {
      {"arena", {launch::LabRole::kArena, launch::LabRole::kObserver}},
      {"brain", {launch::LabRole::kBrain}},
      {"devices", {launch::LabRole::kDevice}}};
  for (const auto& [lab, rs] : roles) {
    security::LabRequest r;
    r.name = lab;
    for (const auto role : rs)
      for (auto& t : security::role_writes(role))
        r.may_write.push_back(t);
    r.may_read = security::role_reads(rs.front());
    security::add_lab(dir, r);
  }
}

/// Options of a distributed SST over the bed's labs: deploy/launch/sst-labs.yaml with the bed's
/// addresses, every component in its lab's namespace on its lab's Cyclone configuration (written
/// to `work`). `pki` empty: no security.
inline cli::DistributedSstOptions labs_options(const LabBed& bed, int domain,
                                               const std::filesystem::path& work,
                                               const std::filesystem::path& pki) {
  namespace fs = std::filesystem;
  fs::create_directories(work);
  std::string text =
      read_file(fs::path(ETHOARENA_SOURCE_DIR) / "deploy" / "launch" / "sst-labs.yaml");
  replace_all(text, "${arena_address}", bed.lab("arena").address);
  replace_all(text, "${brain_address}", bed.lab("brain").address);
  replace_all(text, "${devices_address}", bed.lab("devices").address);
  replace_all(text, "${security_dir}", pki.empty() ? (work / "none").string() : pki.string());
  if (pki.empty()) replace_all(text, "security: true", "security: false");
  const fs::path file = work / "sst-labs.yaml";
  std::ofstream(file) << text;

  cli::DistributedSstOptions o = standard_options(domain, work / "out");
  o.scene.scenario = brief_scenario().string();
  o.launch_file = file;
  o.frames = false;
  o.frame_rate = 0;
  launch::ParseOptions p;
  p.resolve_binaries = false;
  p.check_parameters = false;
  p.variables = cli::sst_launch_variables(o, work / "frames");
  const launch::LaunchSpec spec = launch::parse_launch_file(file, p);
  // Every lab of the bed is a peer (a lab without components of this file, e.g. a remote
  // recorder's, belongs in the labs section too: the others must know its address).
  launch::Deployment peers = *spec.deployment;
  for (const auto& l : bed.labs())
    if (peers.lab(l.name) == nullptr) peers.labs.push_back({.name = l.name, .address = l.address});
  for (const auto& lab : spec.deployment->labs) {
    const std::string security_xml =
        pki.empty() ? std::string() : security::cyclone_security_xml(pki, lab.name);
    // The TUN device of the bed is `wan0` in every lab namespace.
    launch::LabSpec pinned = lab;
    pinned.interface = "wan0";
    const fs::path config = work / (lab.name + ".xml");
    std::ofstream(config) << launch::cyclone_lab_config(peers, pinned, security_xml);
    for (const auto& c : lab.components) {
      o.netns[c] = bed.lab(lab.name).netns;
      o.dds_config[c] = config;
    }
  }
  return o;
}

}  // namespace ethoarena::testing
