#include "ethoarena/system/launch_file.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <set>
#include <sstream>

#include "ethoarena/common/staged_output.hpp"

namespace ethoarena::system {
namespace {

SourceLocation at(const std::filesystem::path& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return {file.string(), m.line + 1, m.column + 1};
}

std::string substitute(const std::string& text, const std::map<std::string, std::string>& vars,
                       const SourceLocation& where) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto open = text.find("${", i);
    if (open == std::string::npos) {
      out += text.substr(i);
      break;
    }
    const auto close = text.find('}', open);
    if (close == std::string::npos) throw Error(ErrorCategory::kParse, where, "unterminated '${'");
    out += text.substr(i, open - i);
    const std::string name = text.substr(open + 2, close - open - 2);
    const auto it = vars.find(name);
    if (it == vars.end()) {
      std::vector<std::string> known;
      for (const auto& [k, v] : vars)
        known.push_back(k);
      throw Error(
          ErrorCategory::kValidation, where,
          fmt::format("unknown variable '${{{}}}' (known: {})", name, fmt::join(known, ", ")));
    }
    out += it->second;
    i = close + 1;
  }
  return out;
}

std::string scalar(const YAML::Node& node, const std::filesystem::path& file,
                   const std::map<std::string, std::string>& vars, const std::string& what) {
  if (!node.IsScalar())
    throw Error(ErrorCategory::kParse, at(file, node), what + ": expected a value");
  return substitute(node.Scalar(), vars, at(file, node));
}

void check_keys(const YAML::Node& map, const std::set<std::string>& allowed,
                const std::filesystem::path& file, const std::string& what) {
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (allowed.count(key) == 0) {
      throw Error(
          ErrorCategory::kValidation, at(file, kv.first),
          fmt::format("{}: unknown key '{}' (known: {})", what, key, fmt::join(allowed, ", ")));
    }
  }
}

}  // namespace

LaunchFile LaunchFile::parse(const std::string& text, const std::filesystem::path& file,
                             const std::map<std::string, std::string>& variables) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(ErrorCategory::kParse, {file.string(), e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  if (!root.IsMap())
    throw Error(ErrorCategory::kParse, SourceLocation{file.string()}, "expected a mapping");
  check_keys(root, {"launch", "dds_config", "main", "components"}, file, "launch file");
  LaunchFile lf;
  lf.file = file;
  if (root["launch"]) lf.name = scalar(root["launch"], file, variables, "launch");
  if (root["dds_config"]) {
    std::filesystem::path p = scalar(root["dds_config"], file, variables, "dds_config");
    if (p.is_relative()) p = file.parent_path() / p;
    lf.dds_config = std::filesystem::weakly_canonical(p);
  }
  if (root["main"]) lf.main = scalar(root["main"], file, variables, "main");
  const YAML::Node comps = root["components"];
  if (!comps || !comps.IsSequence() || comps.size() == 0) {
    throw Error(ErrorCategory::kValidation, comps ? at(file, comps) : SourceLocation{file.string()},
                "'components' must be a non-empty list");
  }
  std::set<std::string> names;
  for (const auto& c : comps) {
    if (!c.IsMap())
      throw Error(ErrorCategory::kParse, at(file, c), "component: expected a mapping");
    check_keys(c, {"name", "executable", "args", "clock", "params", "required"}, file, "component");
    LaunchComponent lc;
    lc.where = at(file, c);
    if (!c["name"] || !c["executable"]) {
      throw Error(ErrorCategory::kValidation, lc.where,
                  "component: 'name' and 'executable' are required");
    }
    lc.name = scalar(c["name"], file, variables, "name");
    lc.executable = scalar(c["executable"], file, variables, "executable");
    if (!names.insert(lc.name).second) {
      throw Error(ErrorCategory::kValidation, lc.where,
                  fmt::format("component '{}' listed twice", lc.name));
    }
    if (const auto args = c["args"]) {
      if (!args.IsSequence())
        throw Error(ErrorCategory::kParse, at(file, args), "args: expected a list");
      for (const auto& a : args)
        lc.args.push_back(scalar(a, file, variables, "args"));
    }
    if (c["clock"]) {
      lc.clock = scalar(c["clock"], file, variables, "clock");
      if (lc.clock != "realtime" && lc.clock != "lockstep") {
        throw Error(ErrorCategory::kValidation, at(file, c["clock"]),
                    fmt::format("clock '{}': expected realtime or lockstep", lc.clock));
      }
    }
    if (c["required"]) lc.required = c["required"].as<bool>();
    if (const auto params = c["params"]) {
      if (!params.IsMap())
        throw Error(ErrorCategory::kParse, at(file, params), "params: expected a mapping");
      for (const auto& kv : params) {
        const std::string key = kv.first.Scalar();
        lc.params.emplace_back(key, scalar(kv.second, file, variables, key));
        lc.param_locations[key] = at(file, kv.first);
      }
    }
    lf.components.push_back(std::move(lc));
  }
  if (!lf.main.empty() && names.count(lf.main) == 0) {
    throw Error(ErrorCategory::kValidation, at(file, root["main"]),
                fmt::format("main component '{}' is not listed", lf.main));
  }
  return lf;
}

LaunchFile LaunchFile::load(const std::filesystem::path& file,
                            const std::map<std::string, std::string>& variables) {
  return parse(read_file(file), file, variables);
}

std::vector<std::string> declared_parameters(const std::filesystem::path& executable) {
  const std::string command = fmt::format("'{}' --help 2>&1", executable.string());
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe)
    throw Error(ErrorCategory::kIo, fmt::format("cannot run {} --help", executable.string()));
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe.get()) != nullptr)
    output += buffer.data();
  std::vector<std::string> names;
  std::istringstream lines(output);
  std::string line;
  bool in_params = false;
  while (std::getline(lines, line)) {
    if (line.rfind("Parameters", 0) == 0) {
      in_params = true;
      continue;
    }
    if (!in_params) continue;
    if (line.rfind("  ", 0) != 0) break;
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    names.push_back(line.substr(2, eq - 2));
  }
  return names;
}

void LaunchFile::validate(const std::filesystem::path& bin_dir) const {
  std::vector<std::string> known;
  for (const auto& e : std::filesystem::directory_iterator(bin_dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("ethoarena-", 0) == 0) known.push_back(n);
  }
  std::sort(known.begin(), known.end());
  for (const auto& c : components) {
    const auto exe = bin_dir / c.executable;
    if (std::find(known.begin(), known.end(), c.executable) == known.end()) {
      throw Error(ErrorCategory::kValidation, c.where,
                  fmt::format("component '{}': unknown executable '{}' (known in {}: {})", c.name,
                              c.executable, bin_dir.string(), fmt::join(known, ", ")));
    }
    if (c.params.empty()) continue;
    const auto declared = declared_parameters(exe);
    for (const auto& [key, value] : c.params) {
      if (std::find(declared.begin(), declared.end(), key) == declared.end()) {
        throw Error(ErrorCategory::kValidation, c.param_locations.at(key),
                    fmt::format("component '{}': unknown parameter '{}' (known: {})", c.name, key,
                                fmt::join(declared, ", ")));
      }
    }
  }
}

}  // namespace ethoarena::system
