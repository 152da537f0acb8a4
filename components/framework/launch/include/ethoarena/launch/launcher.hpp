#pragma once
/// @file
/// Runs a LaunchSpec: every component as a child process in its own process group, watched through
/// its exit (pidfd) and its heartbeat; restarts by policy; on a failure of a required component, on
/// SIGINT/SIGTERM or when every `wait: true` component is done, stops them all (SIGTERM, then
/// SIGKILL after the grace period).
///
/// `run_launch` is the whole job (`ethoarena launch`). `Launcher` is the same supervisor in steps,
/// for programs and tests that act on the components while they run (kill one, start it again):
/// @code
///   Launcher launcher(spec, {.log_dir = "logs"});
///   launcher.start();
///   launcher.kill("dog_brain", SIGKILL);
///   for (auto exits = launcher.supervise(5s); …)   // sees the exit, records the failure
///   launcher.start_component("dog_brain");
///   const LaunchResult result = launcher.run();     // to the end
/// @endcode

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/launch/launch_file.hpp"

namespace ethoarena::launch {

struct LaunchResult {
  int exit_code = 0;   ///< 0 done/stopped, 1 a component failed, 70 the time limit passed
  std::string failed;  ///< the first component that failed, if any
  std::string reason;  ///< why it ended ("done", "exited with code 3", "heartbeat lost", …)
  std::vector<std::string> failures;  ///< every failure: "component 'x' killed by signal 9 (…)"
  int signal = 0;  ///< the signal (SIGINT, SIGTERM) that stopped the launch, if one did
  /// With LaunchOptions::fail_on_start_error: the exit code of the component that failed at start
  /// (0: none did) and the last line it printed (its own error, e.g. "file:12: …").
  int start_error_code = 0;
  std::string start_error;
};

struct LaunchOptions {
  /// One line per launcher event ("launch: started 'pong' (pid 12)"); default: stderr, unless
  /// `verbosity` is negative (then only the final "launch: FAILED: …" lines are printed).
  std::function<void(const std::string&)> log;
  /// -1 quiet, 0 normal, > 0 verbose (`ethoarena -q|-v launch`): passed to every component in
  /// $ETHOARENA_VERBOSITY (a component prints its parameters only when verbose, nothing but
  /// errors when quiet).
  int verbosity = 0;
  /// Called once per failure as it happens ("component 'x' exited with code 1"), also when the
  /// component is not required and the launch carries on.
  std::function<void(const std::string&)> on_failure;
  /// Each component's stdout and stderr go to `log_dir/<name>.log` (appended to on a restart);
  /// empty: they share the launcher's.
  std::filesystem::path log_dir;
  /// Watch heartbeats (startup timeout, hung processes). A running component whose heartbeat is
  /// dead — none for five of the periods it announces — is hung and killed; a stale one (a shorter
  /// silence: paused, overloaded) is only logged ("is silent", "is heard again"). Off only where
  /// the launcher cannot reach the components over DDS (e.g. they run in other network
  /// namespaces); exits are always watched.
  bool watch_heartbeats = true;
  /// A component that exits with a non-zero code before its heartbeat ever said `active` (it
  /// failed at start: a bad input file, a usage error) ends the launch at once, required or not
  /// and whatever its restart policy; LaunchResult then names its exit code and its last output
  /// line (from `log_dir`). Needs watch_heartbeats.
  bool fail_on_start_error = false;
};

/// One component exit seen by a supervision step.
struct ComponentExit {
  std::string name;    ///< qualified name
  bool ok = false;     ///< exited with 0 and the launcher did not kill it
  std::string reason;  ///< "exited with code 3", "killed by signal 9 (Killed)", …
  int code = -1;       ///< its exit code (-1: killed by a signal)
  /// It exited non-zero before its heartbeat said `active` (heartbeats watched only).
  bool at_start = false;
};

class Launcher {
 public:
  /// Blocks SIGINT/SIGTERM in the calling thread (a watcher thread turns them into a stop) and
  /// joins the spec's domain to watch heartbeats. Construct it before other DDS participants
  /// where the launcher should own the signals.
  explicit Launcher(LaunchSpec spec, LaunchOptions options = {});
  ~Launcher();  ///< stops whatever still runs
  Launcher(const Launcher&) = delete;
  Launcher& operator=(const Launcher&) = delete;

  /// Starts every component, in file order. Throws Error (kRuntime) if one cannot be spawned.
  void start();
  /// Starts one component (by qualified name) that is not running, e.g. after it failed.
  void start_component(const std::string& name);
  /// Sends `signal` to a running component's process; false if it does not run.
  bool kill(const std::string& name, int signal);
  [[nodiscard]] bool running(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> running() const;

  /// One supervision step: waits up to `timeout` for something to happen (an exit, a signal, a
  /// heartbeat verdict) and handles it — restart policy, failure, done. Returns the exits seen.
  std::vector<ComponentExit> supervise(std::chrono::milliseconds timeout);
  /// Set once the launch has ended (done, failed, signalled); `run` then only stops.
  [[nodiscard]] const std::optional<LaunchResult>& outcome() const noexcept;
  /// Starts everything unless start() was called (a component that ended since is not started
  /// again), supervises until the launch ends or `time_limit` passes, stops everything, returns
  /// why.
  LaunchResult run(std::optional<std::chrono::milliseconds> time_limit = std::nullopt);
  /// SIGTERM to every running component's process group, SIGKILL after the grace period.
  void stop();

  [[nodiscard]] const std::vector<std::string>& failures() const noexcept;
  [[nodiscard]] const LaunchSpec& spec() const noexcept;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Starts, supervises and stops a whole launch (what `ethoarena launch FILE` does).
[[nodiscard]] LaunchResult run_launch(const LaunchSpec& spec, const LaunchOptions& options = {});

}  // namespace ethoarena::launch
