#pragma once
// Internal to the launch-file parser: node locations and errors, and the reader of a launch
// file's `labs:`, `security:` and `security_dir:` (labs.hpp) once its components are known.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <string>

#include "ethoarena/launch/launch_file.hpp"

namespace ethoarena::launch::detail {

/// The file:line:col of a YAML node.
inline SourceLocation at(const std::filesystem::path& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return SourceLocation{file.string(), m.line + 1, m.column + 1};
}

/// A validation error at a node.
[[noreturn]] inline void fail(const std::filesystem::path& file, const YAML::Node& node,
                              const std::string& message) {
  throw Error(ErrorCategory::kValidation, at(file, node), message);
}

/// A scalar's text with `${…}` filled in (the parser's own rule), or an Error at the node.
using ScalarReader = std::function<std::string(const YAML::Node&, const std::string& what)>;

/// The top-level keys this part of the parser owns.
inline constexpr const char* kLabKeys[] = {"labs", "security", "security_dir"};

/// Reads the labs section of `root` into spec.deployment (nothing when there is no `labs:`).
/// Throws Error (kValidation) at file:line:col for anything wrong.
void read_labs(const YAML::Node& root, const std::filesystem::path& file, LaunchSpec& spec,
               const ScalarReader& value);

}  // namespace ethoarena::launch::detail
