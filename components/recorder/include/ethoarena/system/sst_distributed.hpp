#pragma once
/// @file
/// The Strange Situation Test as separate processes: starts the components of a launch file
/// (deploy/launch/sst.yaml by default) on a private DDS domain, watches them, reports every
/// component that dies, and stops them all at the end. Produces the same report directory as
/// `ethoarena sst run --inprocess` plus `frames/` (PNG) and `logs/` (one log per component).

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/system/process_group.hpp"

namespace ethoarena::system {

struct DistributedSstOptions {
  std::string scenario;  ///< as given to the in-process run (the report names it verbatim)
  std::string profile;
  std::string model;
  std::uint64_t seed = 1;
  std::filesystem::path out;          ///< report directory (replaced when the run succeeds)
  bool frames = true;                 ///< write PNG frames to out/frames
  double frame_rate = 1.0;            ///< frames per simulated second
  bool realtime = false;              ///< wall-clock instead of lock-step
  int domain = 0;                     ///< DDS domain id of the run
  std::filesystem::path launch_file;  ///< empty: default_launch_file()
  std::filesystem::path bin_dir;      ///< empty: the directory of the running executable
  /// Per component: a network namespace to run it in (tests with namespaces as hosts).
  std::map<std::string, std::string> netns;
  /// Per component: replaces the launch file's DDS config (e.g. pinned to a namespace's interface).
  std::map<std::string, std::filesystem::path> dds_config;
  bool quiet = false;
};

struct DistributedSstResult {
  int exit_code = 0;
  std::vector<ProcessExit> exits;
  std::vector<std::string> failures;  ///< "dog_brain killed by signal 9 (Killed)", …
  double wall_s = 0.0;
};

/// deploy/launch/sst.yaml of the source tree (or $ETHOARENA_LAUNCH_DIR/sst.yaml).
[[nodiscard]] std::filesystem::path default_launch_file();
/// The directory of the running executable (where the component binaries are).
[[nodiscard]] std::filesystem::path executable_dir();

/// A group of components started from a launch file; the caller supervises (tests kill and
/// restart components through it).
class SstLaunch {
 public:
  explicit SstLaunch(const DistributedSstOptions& options);
  /// Starts every component (validates the launch file first; throws ethoarena::Error).
  void start();
  /// (Re)starts one component as the launch file describes it.
  void start_component(const std::string& name);
  /// One supervision step: waits up to `timeout` for a component to exit and reports it (stderr,
  /// failures()) if it failed.
  std::optional<ProcessExit> supervise(std::chrono::milliseconds timeout);
  /// Supervises until the main component and everything else ended (or `timeout`); then moves the
  /// frames and logs into `out` and returns.
  DistributedSstResult wait(std::chrono::seconds timeout);
  [[nodiscard]] const std::vector<std::string>& failures() const noexcept {
    return result_.failures;
  }
  [[nodiscard]] ProcessGroup& processes() noexcept { return group_; }
  [[nodiscard]] const std::filesystem::path& log_dir() const noexcept { return log_dir_; }

 private:
  [[nodiscard]] ProcessSpec spec_for(const std::string& name) const;
  DistributedSstOptions options_;
  std::map<std::string, std::string> variables_;
  std::filesystem::path frames_dir_;
  std::filesystem::path log_dir_;
  std::filesystem::path bin_dir_;
  std::string launch_name_;
  struct Loaded;
  std::shared_ptr<Loaded> loaded_;
  ProcessGroup group_;
  std::chrono::steady_clock::time_point started_{};
  DistributedSstResult result_;
  bool main_done_ = false;
  int main_code_ = 0;
  void report(const std::string& line);
};

/// Runs the whole test and waits for it (the `ethoarena sst run` distributed path).
[[nodiscard]] DistributedSstResult run_distributed_sst(const DistributedSstOptions& options);

}  // namespace ethoarena::system
