#pragma once
// Shared by the distributed SST tests (tests/integration/sst, tests/system/sst_netns): the standard
// inputs, the in-process report they must reproduce, and a DDS participant on a test domain.
#include <filesystem>
#include <string>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/sst/in_process_run.hpp"
#include "ethoarena/sst/report.hpp"
#include "ethoarena/cli/sst_distributed.hpp"

namespace ethoarena::testing {

inline std::filesystem::path scenes() {
  return std::filesystem::path(ETHOARENA_SOURCE_DIR) / "scenes" / "sst";
}
inline std::filesystem::path loopback_config() {
  return std::filesystem::path(ETHOARENA_SOURCE_DIR) / "deploy" / "cyclonedds" / "loopback.xml";
}

inline cli::DistributedSstOptions standard_options(int domain,
                                                      const std::filesystem::path& out) {
  cli::DistributedSstOptions o;
  o.scene = {.scenario = (scenes() / "standard.scenario").string(),
             .profile = (scenes() / "profiles" / "typical.profile").string(),
             .model = (scenes() / "dog.model").string(),
             .seed = 1};
  o.out = out;
  o.domain = domain;
  o.bin_dir = ETHOARENA_BIN_DIR;
  o.launch_file = std::filesystem::path(ETHOARENA_SOURCE_DIR) / "deploy" / "launch" / "sst.yaml";
  o.quiet = true;
  return o;
}

/// report.json of the in-process run with the same scenario, model, profile and seed as `o`,
/// written to `dir`.
inline std::string in_process_report(const cli::DistributedSstOptions& o,
                                     const std::filesystem::path& dir) {
  sst::InProcessRun run(sst::run_options(o.scene));
  sst::write_report(run.run(), dir);
  return read_file(dir / "report.json");
}

inline runtime::Participant test_participant(int domain) {
  runtime::DomainOptions d;
  d.domain_id = domain;
  d.config = "file://" + loopback_config().string();
  return runtime::Participant(d);
}

inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("ethoarena_sst_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace ethoarena::testing
