#pragma once
/// @file
/// `ethoarena homecare run --distributed`: the home-care system as separate processes — a launch of
/// deploy/launch/homecare.yaml (or $ETHOARENA_LAUNCH_DIR/homecare.yaml) on a private DDS domain in
/// lock-step (or lock-step paced by the wall clock: `--realtime`), with the run's options as its
/// variables. The monitor writes the same report directory
/// as the in-process run; the components' logs join it in `logs/`.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ethoarena/homecare/incident.hpp"
#include "ethoarena/homecare/monitoring_run.hpp"

namespace ethoarena::cli {

struct DistributedHomecareOptions {
  homecare::RunOptions run;           ///< as for the in-process run
  std::filesystem::path out;          ///< report directory
  bool force = false;                 ///< --force (the CLI checked the directory already)
  int domain = 0;                     ///< DDS domain id of the run
  std::filesystem::path launch_file;  ///< empty: the default homecare.yaml
  std::filesystem::path bin_dir;      ///< empty: the directory of the running executable
  /// > 0: real time, this many simulated seconds per wall-clock second (the monitor paces the
  /// lock-step ticks by the runtime's real-time clock); 0: lock-step as fast as possible.
  double speed = 0;
  std::string console;                   ///< HOST:PORT of the operator console (empty: none)
  std::filesystem::path console_tokens;  ///< its token file (empty: local operator only)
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

/// `ethoarena homecare incident KIND`: one operator's incident for the resident of a running
/// distributed home-care run (ethoarena/homecare/incident_command).
struct IncidentRequest {
  homecare::IncidentKind kind = homecare::IncidentKind::kFall;
  std::string target;   ///< wander: the zone (empty: the first zone)
  double duration = 0;  ///< 0: the kind's default
  int domain = 0;       ///< the run's DDS domain id
  double wait_s = 10;   ///< how long to wait for the resident's reader
  std::string by = "ethoarena homecare incident";
};

/// Publishes `request` as one IncidentCommand once a resident reads the topic and waits until it
/// acknowledged the sample. Returns 0, or 1 when no resident matched within `wait_s` (nothing was
/// sent) or it did not acknowledge.
[[nodiscard]] int send_incident(const IncidentRequest& request, bool quiet);

/// Runs the launch to its end (10 minutes at most; in real time the run's wall time and 10
/// minutes).
[[nodiscard]] DistributedHomecareResult run_distributed_homecare(
    const DistributedHomecareOptions& options);

}  // namespace ethoarena::cli
