#pragma once
/// @file
/// The Intelligent Space binaries take a few device flags of their own (`--listen ADDR:PORT`,
/// `--map FILE`, `--serial /dev/ttyX`, …) besides the runtime's common command line. This rewrites
/// each such flag into the runtime's `--param name=value`, so both spellings work and parameters
/// are printed.

#include <map>
#include <string>
#include <vector>

namespace ethoarena::ispace_io {

/// `flags` maps a flag ("--listen") to the parameter it sets ("listen"). Accepts "--flag value" and
/// "--flag=value"; everything else is passed through unchanged.
[[nodiscard]] inline std::vector<std::string> rewrite_device_flags(
    int argc, char** argv, const std::map<std::string, std::string>& flags) {
  std::vector<std::string> out;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto eq = arg.find('=');
    const std::string flag = arg.substr(0, eq);
    const auto it = i == 0 ? flags.end() : flags.find(flag);
    if (it == flags.end()) {
      out.push_back(arg);
      continue;
    }
    std::string value;
    if (eq != std::string::npos) {
      value = arg.substr(eq + 1);
    } else if (i + 1 < argc) {
      value = argv[++i];
    }
    out.emplace_back("--param");
    out.push_back(it->second + "=" + value);
  }
  return out;
}

/// argv-style pointers into `args` (valid while `args` lives).
[[nodiscard]] inline std::vector<char*> to_argv(std::vector<std::string>& args) {
  std::vector<char*> out;
  for (std::string& a : args)
    out.push_back(a.data());
  out.push_back(nullptr);
  return out;
}

}  // namespace ethoarena::ispace_io
