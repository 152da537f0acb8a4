#pragma once
/// @file
/// `ethoarena homecare run --distributed`: the home-care system as separate processes — a launch of
/// deploy/launch/homecare.yaml (or $ETHOARENA_LAUNCH_DIR/homecare.yaml) on a private DDS domain in
/// lock-step, with the run's options as its variables. The monitor writes the same report directory
/// as the in-process run; the components' logs join it in `logs/`.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ethoarena/homecare/monitoring_run.hpp"

namespace ethoarena::cli {

struct DistributedHomecareOptions {
  homecare::RunOptions run;           ///< as for the in-process run
  std::filesystem::path out;          ///< report directory
  bool force = false;                 ///< --force (the CLI checked the directory already)
  int domain = 0;                     ///< DDS domain id of the run
  std::filesystem::path launch_file;  ///< empty: the default homecare.yaml
  std::filesystem::path bin_dir;      ///< empty: the directory of the running executable
  bool quiet = false;
  bool verbose = false;  ///< every launcher event on stderr (always in logs/launch.log)
};

struct DistributedHomecareResult {
  int exit_code = 0;  ///< 0 ok, 1 a component failed, 70 no report / time limit, 128+N signal N
  std::vector<std::string> failures;
  bool report = false;  ///< the monitor wrote this run's report
  double wall_s = 0.0;
};

/// The `${…}` values of homecare.yaml for `options` (two free UDP ports on 127.0.0.1 included).
[[nodiscard]] std::map<std::string, std::string> homecare_launch_variables(
    const DistributedHomecareOptions& options);

/// Runs the launch to its end (10 minutes at most).
[[nodiscard]] DistributedHomecareResult run_distributed_homecare(
    const DistributedHomecareOptions& options);

}  // namespace ethoarena::cli
