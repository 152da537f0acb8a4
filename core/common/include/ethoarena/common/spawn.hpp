#pragma once
/// @file
/// Starting a child process: one posix_spawn with the settings every child of ours needs.
///
/// - **Nothing inherited but 0–2.** Cyclone's sockets are not close-on-exec; without closing every
///   descriptor above stderr a child would keep its parent's DDS ports bound after the parent
///   ended.
/// - **Signals at their defaults.** The child starts with no signal blocked and SIGINT/SIGTERM at
///   their default actions, whatever the parent (or a DDS thread of it) had blocked or ignored, so
///   it can be stopped the usual way.
/// - Output to files (truncated or appended), to a descriptor (a pipe), or inherited; optionally an
///   own process group (a launcher that decides itself when its children stop).

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace ethoarena {

/// What to start and how.
struct SpawnDef {
  /// argv[0] is the program: a path, or a name looked up in $PATH when `search_path`.
  std::vector<std::string> argv;
  /// The child's whole environment (current_environment() gives this process's, to change).
  std::map<std::string, std::string> env;
  /// stdout — and stderr unless `error_output` is set — go to this file (created; an existing file
  /// is truncated, or appended to with `append`). Empty: inherited from this process.
  std::filesystem::path output;
  /// stderr to a file of its own (same flags as `output`).
  std::filesystem::path error_output;
  bool append = false;
  /// Instead of `output`: this descriptor becomes the child's stdout (e.g. a pipe's write end).
  int stdout_fd = -1;
  bool own_process_group = false;
  bool search_path = false;
};

/// This process's environment as a map (for SpawnDef::env).
[[nodiscard]] std::map<std::string, std::string> current_environment();

/// Starts the child and returns its pid. Throws Error (kRuntime) naming the program and the
/// reason when it cannot be started.
[[nodiscard]] pid_t spawn(const SpawnDef& def);

}  // namespace ethoarena
