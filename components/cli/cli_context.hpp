#pragma once
/// @file
/// What every `ethoarena <verb>` subcommand shares: verbosity and the exit code it reports.
/// Each area registers its verbs in its own `*_commands.cpp`; main.cpp only wires them together.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <utility>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/sst/scene_inputs.hpp"

namespace ethoarena::cli {

struct Context {
  int verbosity = 0;  ///< -1 with -q, 0 by default, > 0 with -v (repeatable)
  int exit_code = 0;  ///< set by the subcommand that ran

  [[nodiscard]] bool quiet() const noexcept { return verbosity < 0; }
  [[nodiscard]] bool verbose() const noexcept { return verbosity > 0; }
};

/// `--force` of every verb with `--out DIR` (docs/safety.md, "Output directories").
inline CLI::Option* add_force_flag(CLI::App& cmd, bool& force) {
  return cmd.add_flag("--force", force,
                      "Replace --out even if it is a non-empty directory not written by ethoarena");
}

/// What every verb with `--out DIR` calls before its job runs: throws ethoarena::Error (kUsage,
/// exit 2) naming the path and the reason when `dir` may not be written, and returns the policy to
/// write it with (the marker names `verb`).
inline OutputPolicy checked_output(const std::string& dir, std::string verb, bool force) {
  OutputPolicy policy{.verb = std::move(verb), .force = force};
  check_output_dir(dir, policy);
  return policy;
}

/// `ethoarena topic …`, `ethoarena component …` (components/framework/runtime)
void add_runtime_commands(CLI::App& app, Context& context);
/// `ethoarena launch FILE.yaml` (components/framework/launch)
void add_launch_commands(CLI::App& app, Context& context);
/// `ethoarena five …` (core/five)
void add_five_commands(CLI::App& app, Context& context);
/// `ethoarena friq …` (core/friq)
void add_friq_commands(CLI::App& app, Context& context);
/// `ethoarena sst …` (core/sst in process, and the distributed run)
void add_sst_commands(CLI::App& app, Context& context);
/// `ethoarena sst bench --distributed` (after add_sst_commands: it joins `sst`)
void add_sst_bench_command(CLI::App& app, Context& context);
/// `ethoarena homecare …` (core/homecare in process; src/homecare_commands.cpp)
void add_homecare_commands(CLI::App& app, Context& context);
/// `ethoarena sst population` (core/sst population.hpp; src/sst_population.cpp)
void add_sst_population_command(CLI::App& sst, Context& context);
/// `ethoarena sst fit` (core/sst fit.hpp; src/sst_fit.cpp)
void add_sst_fit_command(CLI::App& sst, Context& context);
/// `ethoarena launch|record|replay` (distributed system)
void add_system_commands(CLI::App& app, Context& context);
/// `ethoarena security …` (components/framework/security; labs)
void add_security_commands(CLI::App& app, Context& context);

/// What `ethoarena sst run` without --inprocess asks of the distributed system (system_commands.cpp).
struct DistributedSstRequest {
  sst::SceneInputs scene;  ///< with defaults filled in
  std::string out;
  bool realtime = false;
  double frame_rate = 1.0;
  int domain = -1;      ///< -1: a private one
  OutputPolicy output;  ///< how `out` may be replaced (checked_output)
  std::string console;  ///< HOST:PORT of the operator console (empty: none)
  std::string console_tokens;  ///< its token file (empty: local operator only)
};
/// Runs the SST as separate processes (deploy/launch/sst.yaml); returns the exit code.
int run_sst_distributed(const DistributedSstRequest& request, Context& context);

}  // namespace ethoarena::cli
