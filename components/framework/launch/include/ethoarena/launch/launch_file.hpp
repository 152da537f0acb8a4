#pragma once
/// @file
/// A launch file (YAML, see docs/launch.md): the components of one run, their parameters and
/// restart policies, the DDS domain and config. Parsing checks everything that can be checked
/// before starting anything — unknown keys, binaries that do not exist, parameters a component
/// does not declare (asked from the binary with `--describe`) — and names file:line:col.
///
/// Parsing is bounded whatever the input (LaunchFileLimits): the file's size, the number of YAML
/// nodes, the nesting depth and the nodes visited through aliases are limited, so a recursive
/// anchor or a "billion laughs" file is an error at its file:line:col, not a crash or a memory
/// blow-up. Keys must be plain scalars and unique; numeric fields are checked against their
/// documented ranges (docs/launch.md).

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/launch/labs.hpp"

namespace ethoarena::launch {

enum class RestartPolicy { kNever, kOnFailure, kAlways };

struct Parameter {
  std::string key;
  std::string value;
  SourceLocation where;
};

struct ComponentSpec {
  std::string name;
  std::string ns;
  std::string binary;                 ///< as written
  std::filesystem::path binary_path;  ///< resolved
  std::vector<std::string> args;
  std::vector<Parameter> params;
  RestartPolicy restart = RestartPolicy::kNever;
  int max_restarts = 3;
  bool wait = false;     ///< the launch is done when every `wait: true` component exited with 0
  bool required = true;  ///< false: its failure is logged, the others keep running
  SourceLocation where;
  /// Set by programs that launch a spec, not by the file: a command the component runs under
  /// (e.g. `ip netns exec NS`, looked up in $PATH) and variables added to its environment (e.g. its
  /// own CYCLONEDDS_URI).
  std::vector<std::string> wrapper;
  std::map<std::string, std::string> env;

  /// The heartbeat key ("<ns>/<name>" or "<name>").
  [[nodiscard]] std::string qualified_name() const { return ns.empty() ? name : ns + "/" + name; }
};

/// One entry of the launch file's `args:` section (as `DeclareLaunchArgument` in ROS 2 launch):
/// a name usable as `${name}`, its default (none: it must be given) and what it means.
///     args:
///       seed: 1                                        # default only
///       clock: {default: lockstep, description: "lockstep or realtime"}
///       out: {description: "report directory"}         # required
struct LaunchArgument {
  std::string name;
  std::optional<std::string> default_value;
  std::string description;
  SourceLocation where;
};

/// Longest argument name accepted in `args:` (docs/launch.md, "Arguments").
inline constexpr std::size_t kMaxArgumentName = 64;

struct LaunchSpec {
  std::filesystem::path file;
  std::vector<LaunchArgument> args;  ///< the `args:` section, in file order
  std::string name;                  ///< optional `launch:` name
  std::optional<int> domain;
  std::optional<std::string> dds_config;  ///< a CYCLONEDDS_URI value (file:// URI or XML)
  double grace_period_s = 3.0;            ///< SIGTERM → SIGKILL
  double startup_timeout_s = 10.0;        ///< first heartbeat after start
  std::vector<ComponentSpec> components;
  std::optional<Deployment> deployment;  ///< the `labs:` section (labs.hpp), if any
};

/// Bounds on what a launch file may hold (docs/launch.md, "Limits"). Real launch files are a few
/// KB with a few hundred nodes.
struct LaunchFileLimits {
  std::size_t max_bytes = 256 * 1024;  ///< size of the file (or text)
  /// YAML nodes (scalars, lists, mappings, aliases) in the document, and nodes visited while
  /// reading it: a node reached through an alias counts again each time.
  std::size_t max_nodes = 20000;
  std::size_t max_depth = 32;  ///< nesting of lists and mappings
};

/// Accepted ranges of the numeric fields (inclusive). Errors name the field and its range.
inline constexpr int kMaxDomainId = 232;               ///< `domain`: 0..232 (Cyclone DDS)
inline constexpr double kMaxGracePeriodS = 3600.0;     ///< `grace_period`: 0..3600 s
inline constexpr double kMaxStartupTimeoutS = 3600.0;  ///< `startup_timeout`: > 0 .. 3600 s
inline constexpr int kMaxRestarts = 1000;              ///< `max_restarts`: 0..1000

struct ParseOptions {
  /// Where bare binary names are looked up first (then $PATH); usually the ethoarena bin dir.
  std::vector<std::filesystem::path> search_path;
  /// Ask each binary for its parameters (`--describe`) and reject unknown ones.
  bool check_parameters = true;
  /// Values for `${name}` in the file (`ethoarena launch --set name=value`); an unset one is an
  /// error.
  std::map<std::string, std::string> variables;
  /// Look each binary up (search_path, $PATH) and reject one that is not there. False: the
  /// binary is taken as written (binary_path = binary); used by the fuzz target.
  bool resolve_binaries = true;
  LaunchFileLimits limits;
};

/// The parameters `binary` declares (`binary --describe`). Throws Error (kValidation) if it does
/// not describe itself (not an ethoarena component).
[[nodiscard]] std::vector<std::string> declared_parameters(const std::filesystem::path& binary);

/// Throws Error (kParse for malformed YAML or a file over the limits, kValidation for wrong
/// content, kIo for a missing file). Never throws anything else for bad input.
[[nodiscard]] LaunchSpec parse_launch_file(const std::filesystem::path& file,
                                           const ParseOptions& options);
[[nodiscard]] LaunchSpec parse_launch_text(const std::string& text,
                                           const std::filesystem::path& file,
                                           const ParseOptions& options);

/// Only the `args:` section of a launch file (`ethoarena launch FILE --show-args`): nothing is
/// substituted or looked up, so it works before any value is known. Errors as parse_launch_file.
[[nodiscard]] std::vector<LaunchArgument> read_launch_arguments(
    const std::filesystem::path& file, const LaunchFileLimits& limits = {});
/// The `--show-args` text: one block per argument with its description and default (or
/// "required").
[[nodiscard]] std::string describe_arguments(const std::vector<LaunchArgument>& args);

}  // namespace ethoarena::launch
