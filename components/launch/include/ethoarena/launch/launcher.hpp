#pragma once
/// @file
/// Runs a LaunchSpec: every component as a child process in its own process group, watched through
/// its exit and its heartbeat; restarts by policy; on a failure, on SIGINT/SIGTERM or when every
/// `wait: true` component is done, stops them all (SIGTERM, then SIGKILL after the grace period).

#include <functional>
#include <string>

#include "ethoarena/launch/launch_file.hpp"

namespace ethoarena::launch {

struct LaunchResult {
  int exit_code = 0;   ///< 0 done/stopped, 1 a component failed
  std::string failed;  ///< the component that failed, if any
  std::string reason;  ///< why ("exited with code 3", "heartbeat lost", …)
};

/// Runs until done; `log` receives one line per event (default: stderr).
[[nodiscard]] LaunchResult run_launch(const LaunchSpec& spec,
                                      const std::function<void(const std::string&)>& log = {});

}  // namespace ethoarena::launch
