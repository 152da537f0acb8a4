#pragma once
/// @file
/// A declarative launch file (YAML): the components of a distributed run, their parameters, clock,
/// domain and DDS config. `${name}` in any string is replaced by a variable of the launch (seed,
/// scenario, out, …); an unknown variable, key, component or parameter is an error naming
/// file:line:col. Example (deploy/launch/sst.yaml):
///
///     launch: sst
///     dds_config: ../cyclonedds/loopback.xml      # relative to the launch file
///     main: arena                                 # the run ends when this component exits
///     components:
///       - name: dog_brain
///         executable: ethoarena-dog-brain
///         clock: ${clock}
///         params: {seed: ${seed}, profile: ${profile}}
///       - name: owner
///         executable: ethoarena-cyberdevice
///         args: [--role, owner, --id, owner]

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ethoarena/common/error.hpp"

namespace ethoarena::system {

struct LaunchComponent {
  std::string name;
  std::string executable;
  std::vector<std::string> args;
  std::string clock;  ///< "" = the component's default
  std::vector<std::pair<std::string, std::string>> params;
  std::map<std::string, SourceLocation> param_locations;
  bool required = false;  ///< its failure fails the whole run
  SourceLocation where;
};

struct LaunchFile {
  std::string name;
  std::filesystem::path file;
  std::filesystem::path dds_config;  ///< absolute, or empty
  std::string main;
  std::vector<LaunchComponent> components;

  /// Parses `text`; `variables` fill `${…}`. Throws ethoarena::Error (parse/validation).
  [[nodiscard]] static LaunchFile parse(const std::string& text, const std::filesystem::path& file,
                                        const std::map<std::string, std::string>& variables);
  [[nodiscard]] static LaunchFile load(const std::filesystem::path& file,
                                       const std::map<std::string, std::string>& variables);

  /// Checks every executable exists in `bin_dir` and every parameter is declared by it (asks the
  /// component with `--help`). Throws ethoarena::Error (validation) naming file:line:col.
  void validate(const std::filesystem::path& bin_dir) const;
};

/// The parameter names a component declares, from its `--help` output.
[[nodiscard]] std::vector<std::string> declared_parameters(const std::filesystem::path& executable);

}  // namespace ethoarena::system
