#pragma once
/// @file
/// Child processes started together and stopped together: each with its own log file, watched
/// through pidfds (no polling loops with sleeps). Destroying the group terminates what still runs
/// (SIGTERM, then SIGKILL after a grace period).

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ethoarena::system {

struct ProcessSpec {
  std::string name;
  std::filesystem::path executable;
  std::vector<std::string> args;
  std::map<std::string, std::string> env;  ///< added to (or replacing in) the parent's environment
  std::filesystem::path log;               ///< stdout and stderr; empty = inherit
  /// Run under `ip netns exec NS` (network namespace), empty = the current one.
  std::string netns;
};

struct ProcessExit {
  std::string name;
  int code = 0;  ///< exit code, or 128 + signal
  bool signalled = false;
  int signal = 0;
  [[nodiscard]] std::string describe() const;
};

class ProcessGroup {
 public:
  ProcessGroup() = default;
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  /// Starts a process; throws ethoarena::Error (io) if it cannot be spawned.
  void start(const ProcessSpec& spec);
  /// Waits until some child exits (nullopt on timeout). Each exit is reported once.
  [[nodiscard]] std::optional<ProcessExit> wait_any(std::chrono::milliseconds timeout);
  /// Sends `signal` to one child (by name), if it runs.
  bool kill(const std::string& name, int signal);
  [[nodiscard]] bool running(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> running() const;
  /// SIGTERM to all, wait up to `grace`, then SIGKILL; returns the exits seen.
  std::vector<ProcessExit> stop_all(
      std::chrono::milliseconds grace = std::chrono::milliseconds(3000));

 private:
  struct Child {
    std::string name;
    pid_t pid = -1;
    int pidfd = -1;
  };
  ProcessExit reap(Child& child);
  std::vector<Child> children_;
};

}  // namespace ethoarena::system
