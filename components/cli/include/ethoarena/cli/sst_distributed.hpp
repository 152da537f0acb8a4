#pragma once
/// @file
/// The Strange Situation Test as separate processes: fills in the variables of a launch file
/// (deploy/launch/sst.yaml by default) and runs it with the launcher of components/framework/launch on a
/// private DDS domain — heartbeats watched, every failure reported, all stopped at the end.
/// Produces the same report directory as `ethoarena sst run --inprocess` plus `frames/` (PNG) and
/// `logs/` (one log per component and the launcher's own, launch.log).

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ethoarena/launch/launcher.hpp"
#include "ethoarena/sst/scene_inputs.hpp"

namespace ethoarena::cli {

struct DistributedSstOptions {
  sst::SceneInputs scene;             ///< scenario, profile, model, seed (as `sst run --inprocess`)
  std::filesystem::path out;          ///< report directory (replaced when the run succeeds)
  bool frames = true;                 ///< write PNG frames to out/frames
  double frame_rate = 1.0;            ///< frames per simulated second
  bool realtime = false;              ///< wall-clock instead of lock-step
  int domain = 0;                     ///< DDS domain id of the run
  std::filesystem::path launch_file;  ///< empty: default_launch_file()
  std::filesystem::path bin_dir;      ///< empty: the directory of the running executable
  /// Per component: a network namespace to run it in (tests with namespaces as hosts). The
  /// launcher then cannot see heartbeats and watches exits only.
  std::map<std::string, std::string> netns;
  /// Per component: replaces the launch file's DDS config (e.g. pinned to a namespace's interface).
  std::map<std::string, std::filesystem::path> dds_config;
  /// HOST:PORT of the operator console (the launch file's `console` component); empty: the
  /// component is left out of the run.
  std::string console;
  std::string console_tokens;  ///< the console's token file (empty: none)
  /// Called about once a second while the run lasts, with the wall-clock seconds since its start
  /// (`sst run --realtime` shows progress with it); empty: none.
  std::function<void(double elapsed_s)> progress;
  bool quiet = false;    ///< no failure lines on stderr
  bool verbose = false;  ///< every launcher event on stderr (always in logs/launch.log)
};

struct DistributedSstResult {
  int exit_code = 0;  ///< 0 ok, 1 a component failed, 70 no report / time limit, 128+N signal N
  std::vector<std::string> failures;  ///< "component 'dog_brain' killed by signal 9 (Killed)", …
  bool report = false;                ///< the observer wrote this run's report to `out`
  /// The report's `degraded` section, one line per lost component (empty: a complete run). A
  /// degraded run exits 1 even where the launcher saw no failure.
  std::vector<std::string> degraded;
  double wall_s = 0.0;
};

/// deploy/launch/sst.yaml of the source tree (or $ETHOARENA_LAUNCH_DIR/sst.yaml).
[[nodiscard]] std::filesystem::path default_launch_file();
/// The DDS domain of a distributed run: `requested` (`--domain`) when it is not negative, else
/// $ETHOARENA_DOMAIN when set (Error kUsage if it is not 0..232), else a private one
/// (200 + pid % 32) so that concurrent runs and other demos never mix.
[[nodiscard]] int sst_run_domain(int requested);
/// The directory of the running executable (where the component binaries are).
[[nodiscard]] std::filesystem::path executable_dir();
/// The `${…}` values an SST launch file may use, for `options` (seed, scenario, profile, model,
/// out, frames_out, frame_rate, clock, sync, console, console_tokens).
[[nodiscard]] std::map<std::string, std::string> sst_launch_variables(
    const DistributedSstOptions& options, const std::filesystem::path& frames_dir);

/// Why a launch that wrote no report failed, and its exit code: a component that failed at start
/// gives its own exit code and error line; a signal N gives 128 + N; otherwise `code` (70 when it
/// was 0). Shared by the distributed SST and home-care runs.
struct LaunchFailure {
  int exit_code = 0;
  std::string message;
};
[[nodiscard]] LaunchFailure failed_launch(const launch::LaunchResult& result, int code,
                                          const std::filesystem::path& out,
                                          const std::filesystem::path& logs);

/// One distributed run. The constructor parses and validates the launch file (binaries,
/// parameters: Error naming file:line:col) before anything starts; tests act on the running
/// components through launcher().
class SstLaunch {
 public:
  explicit SstLaunch(const DistributedSstOptions& options);
  ~SstLaunch();
  SstLaunch(const SstLaunch&) = delete;
  SstLaunch& operator=(const SstLaunch&) = delete;

  /// Starts every component.
  void start();
  [[nodiscard]] launch::Launcher& launcher() noexcept { return *launcher_; }
  /// Runs to the end (or `time_limit`), stops everything, moves frames and logs into `out`.
  DistributedSstResult wait(std::chrono::seconds time_limit);
  /// Where the component logs are while the run lasts (they move to out/logs at the end).
  [[nodiscard]] const std::filesystem::path& log_dir() const noexcept { return log_dir_; }

 private:
  DistributedSstOptions options_;
  std::filesystem::path frames_dir_;
  std::filesystem::path log_dir_;
  std::unique_ptr<launch::Launcher> launcher_;
  std::chrono::steady_clock::time_point started_{};
};

/// Runs the whole test and waits for it (the `ethoarena sst run` distributed path).
[[nodiscard]] DistributedSstResult run_distributed_sst(const DistributedSstOptions& options);

}  // namespace ethoarena::cli
