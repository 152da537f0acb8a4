#pragma once
/// @file
/// The Intelligent Space binaries take a few device flags of their own (`--listen ADDR:PORT`,
/// `--map FILE`, `--serial /dev/ttyX`, …) besides the runtime's common command line. This rewrites
/// each such flag into the runtime's `--param name=value`, so both spellings work and parameters
/// are printed.

#include <map>
#include <set>
#include <string>
#include <vector>

namespace ethoarena::ispace_io {

/// `flags` maps a flag ("--listen") to the parameter it sets ("listen"). Accepts "--flag value" and
/// "--flag=value"; everything else is passed through unchanged. A flag in `repeatable` may be given
/// several times: its values are joined with commas into one parameter (`--allow A --allow B` sets
/// `allow=A,B`).
[[nodiscard]] inline std::vector<std::string> rewrite_device_flags(
    int argc, char** argv, const std::map<std::string, std::string>& flags,
    const std::set<std::string>& repeatable = {}) {
  std::vector<std::string> out;
  std::map<std::string, std::size_t> first_of;  // repeatable flag -> index of its "name=value"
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
    if (repeatable.count(flag) != 0) {
      const auto seen = first_of.find(flag);
      if (seen != first_of.end()) {
        out[seen->second] += "," + value;
        continue;
      }
      first_of[flag] = out.size() + 1;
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
