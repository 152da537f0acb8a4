#include "ethoarena/launch/launch_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <system_error>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/common/spawn.hpp"
#include "labs_parse.hpp"

namespace ethoarena::launch {
namespace {
namespace fs = std::filesystem;

// fs::absolute without a throw (it may fail on a name the kernel refuses): the path as given.
fs::path absolute_path(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  return ec ? p : a;
}

using detail::at;
using detail::fail;

[[noreturn]] void too_big(const fs::path& file, const YAML::Mark& m, const std::string& message) {
  throw Error(ErrorCategory::kParse, SourceLocation{file.string(), m.line + 1, m.column + 1},
              message);
}

// First pass, on the parser's events (before any tree is built): counts the nodes, so the tree
// built afterwards has at most max_nodes nodes whatever the file's size, and checks that the file
// holds one document.
class EventBudget final : public YAML::EventHandler {
 public:
  EventBudget(const fs::path& file, const LaunchFileLimits& limits)
      : file_(file), limits_(limits) {}
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      too_big(file_, mark, "a launch file holds one YAML document, not several");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { count(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { count(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    count(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    count(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    count(mark);
  }
  void OnMapEnd() override {}

 private:
  void count(const YAML::Mark& mark) {
    if (++nodes_ > limits_.max_nodes) {
      too_big(file_, mark,
              fmt::format("too many YAML nodes (more than {}; a launch file is a few hundred)",
                          limits_.max_nodes));
    }
  }
  const fs::path& file_;
  const LaunchFileLimits& limits_;
  std::size_t documents_ = 0;
  std::size_t nodes_ = 0;
};

// Second pass, on the tree: walks every node as the reader below will, aliases expanded, with a
// budget of visits and a depth limit, so that nothing after it can recurse forever (an anchor
// inside itself) or explode (aliases of aliases: "billion laughs"). Keys must be unique plain
// scalars. After this check the rest of the parser may recurse and convert keys freely.
class StructureCheck {
 public:
  StructureCheck(const fs::path& file, const LaunchFileLimits& limits)
      : file_(file), limits_(limits) {}

  void check(const YAML::Node& node) { visit(node, node.Mark()); }

 private:
  void visit(const YAML::Node& node, const YAML::Mark& where) {
    if (++visits_ > limits_.max_nodes) {
      too_big(file_, where,
              fmt::format("too many YAML nodes once aliases are expanded (more than {}; every "
                          "use of an alias counts its nodes again)",
                          limits_.max_nodes));
    }
    if (!node.IsMap() && !node.IsSequence()) return;
    for (const auto& open : path_) {
      if (open.is(node)) {
        too_big(file_, where, "an alias refers to a node that contains it (recursive anchor)");
      }
    }
    if (path_.size() >= limits_.max_depth) {
      too_big(file_, where,
              fmt::format("lists and mappings nested deeper than {} levels", limits_.max_depth));
    }
    path_.push_back(node);
    if (node.IsSequence()) {
      for (const auto& child : node)
        visit(child, child.Mark().is_null() ? where : child.Mark());
    } else {
      std::set<std::string> keys;
      for (const auto& kv : node) {
        const YAML::Node& key = kv.first;
        if (!key.IsScalar()) {
          too_big(file_, key.Mark().is_null() ? where : key.Mark(),
                  key.IsNull() ? "a mapping key is empty"
                               : "a mapping key must be a plain name, not a list or mapping "
                                 "(complex keys '? …' are not allowed)");
        }
        if (!keys.insert(key.Scalar()).second)
          too_big(file_, key.Mark(), fmt::format("key '{}' is given twice", key.Scalar()));
        // The key's own position: a value that is an alias carries its anchor's position.
        visit(kv.second, key.Mark());
      }
    }
    path_.pop_back();
  }

  const fs::path& file_;
  const LaunchFileLimits& limits_;
  std::size_t visits_ = 0;
  std::vector<YAML::Node> path_;  // the lists and mappings being visited (≤ max_depth)
};

// Parses `text` into one bounded, acyclic YAML tree with unique scalar keys (see above).
YAML::Node load_bounded(const std::string& text, const fs::path& file,
                        const LaunchFileLimits& limits) {
  if (text.size() > limits.max_bytes) {
    throw Error(ErrorCategory::kParse, SourceLocation{file.string()},
                fmt::format("launch file is {} bytes, more than the limit of {} bytes", text.size(),
                            limits.max_bytes));
  }
  YAML::Node root;
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      EventBudget budget(file, limits);
      while (parser.HandleNextDocument(budget)) {
      }
    }
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(ErrorCategory::kParse,
                SourceLocation{file.string(), e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  StructureCheck(file, limits).check(root);
  return root;
}

void check_keys(const fs::path& file, const YAML::Node& map, const std::set<std::string>& allowed,
                const std::string& what) {
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (allowed.count(key) == 0) {
      fail(
          file, kv.first,
          fmt::format("unknown key '{}' in {} (allowed: {})", key, what, fmt::join(allowed, ", ")));
    }
  }
}

std::string scalar(const fs::path& file, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) fail(file, node, fmt::format("{} must be a single value", what));
  return node.Scalar();
}

// Replaces ${name} from `vars`; an unknown name is an error at the node.
std::string substitute(const fs::path& file, const YAML::Node& node, const std::string& text,
                       const std::map<std::string, std::string>& vars) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto start = text.find("${", i);
    if (start == std::string::npos) {
      out += text.substr(i);
      break;
    }
    const auto end = text.find('}', start);
    if (end == std::string::npos) fail(file, node, fmt::format("unterminated '${{' in '{}'", text));
    out += text.substr(i, start - i);
    const std::string name = text.substr(start + 2, end - start - 2);
    const auto it = vars.find(name);
    if (it == vars.end()) {
      fail(file, node,
           fmt::format("variable '${{{}}}' is not set (ethoarena launch --set {}=VALUE)", name,
                       name));
    }
    out += it->second;
    i = end + 1;
  }
  return out;
}

// The scalar of a numeric field with ${…} filled in.
std::string numeric_text(const fs::path& file, const YAML::Node& node, const std::string& what,
                         const std::map<std::string, std::string>& vars) {
  return substitute(file, node, scalar(file, node, what), vars);
}

// A whole number in [lo, hi] (decimal digits, optional '-'); anything else names the range.
int integer(const fs::path& file, const YAML::Node& node, const std::string& what, int lo, int hi,
            const std::map<std::string, std::string>& vars) {
  const std::string text = numeric_text(file, node, what, vars);
  long long v = 0;
  const char* const end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || v < lo || v > hi) {
    fail(file, node,
         fmt::format("{} must be a whole number in {}..{}, got '{}'", what, lo, hi, text));
  }
  return static_cast<int>(v);
}

// Seconds: a finite number in [lo, hi] (lo itself excluded when `lo_open`).
double seconds(const fs::path& file, const YAML::Node& node, const std::string& what, double lo,
               bool lo_open, double hi, const std::map<std::string, std::string>& vars) {
  const std::string text = numeric_text(file, node, what, vars);
  double v = 0.0;
  const char* const begin = text.data() + (text.rfind('+', 0) == 0 ? 1 : 0);
  const char* const end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  const bool in_range = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  if (ec != std::errc() || ptr != end || begin == end || !in_range) {
    fail(file, node,
         fmt::format("{} must be a number of seconds in {}{}..{}, got '{}'", what,
                     lo_open ? "more than " : "", lo, hi, text));
  }
  return v;
}

bool executable(const fs::path& p) {
  std::error_code ec;  // a name too long or a loop in the path is "not found", never a throw
  return ::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p, ec);
}

std::optional<fs::path> find_binary(const std::string& binary, const fs::path& base,
                                    const ParseOptions& o) {
  if (binary.find('/') != std::string::npos) {
    const fs::path p = fs::path(binary).is_absolute() ? fs::path(binary) : base / binary;
    if (executable(p)) return absolute_path(p).lexically_normal();
    return std::nullopt;
  }
  for (const auto& dir : o.search_path) {
    if (executable(dir / binary)) return absolute_path(dir / binary).lexically_normal();
  }
  if (const char* path = std::getenv("PATH")) {
    std::stringstream ss(path);
    for (std::string dir; std::getline(ss, dir, ':');) {
      if (!dir.empty() && executable(fs::path(dir) / binary)) return fs::path(dir) / binary;
    }
  }
  return std::nullopt;
}

// What a user who misspelt a binary wants to see: the components that are there.
std::string components_in(const std::vector<fs::path>& dirs) {
  std::set<std::string> names;
  for (const auto& dir : dirs) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string n = it->path().filename().string();
      if (n.rfind("ethoarena-", 0) == 0 && executable(it->path())) names.insert(n);
    }
  }
  return names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "));
}

// Runs `binary --describe` and returns its stdout (empty on failure).
std::optional<std::string> describe(const fs::path& binary) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return std::nullopt;
  pid_t pid = 0;
  try {
    pid = ethoarena::spawn({.argv = {binary.string(), "--describe"},
                            .env = current_environment(),
                            .error_output = "/dev/null",
                            .stdout_fd = fds[1]});
  } catch (const Error&) {
    ::close(fds[0]);
    ::close(fds[1]);
    return std::nullopt;
  }
  ::close(fds[1]);
  std::string out;
  char buf[4096];
  pollfd p{fds[0], POLLIN, 0};
  // --describe answers before touching DDS; 10 s is generous.
  while (::poll(&p, 1, 10000) > 0) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  ::kill(pid, SIGKILL);  // no-op when it already exited
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return out;
}

RestartPolicy restart_policy(const fs::path& file, const YAML::Node& node) {
  const std::string s = scalar(file, node, "restart");
  if (s == "never" || s == "no") return RestartPolicy::kNever;
  if (s == "on-failure") return RestartPolicy::kOnFailure;
  if (s == "always") return RestartPolicy::kAlways;
  fail(file, node, fmt::format("restart must be never, on-failure or always, got '{}'", s));
}

// `--describe` output per binary: sst.yaml starts the same binary three times.
using DescribeCache = std::map<fs::path, std::optional<nlohmann::json>>;

std::optional<nlohmann::json> declared_json(const fs::path& binary, DescribeCache& cache) {
  if (const auto it = cache.find(binary); it != cache.end()) return it->second;
  std::optional<nlohmann::json> declared;
  if (const auto text = describe(binary)) {
    try {
      declared = nlohmann::json::parse(*text).at("parameters");
    } catch (const std::exception&) {
      declared.reset();
    }
  }
  cache[binary] = declared;
  return declared;
}

ComponentSpec parse_component(const fs::path& file, const YAML::Node& node, const ParseOptions& o,
                              DescribeCache& cache) {
  if (!node.IsMap())
    fail(file, node, "a component must be a mapping (name, binary, args, params, restart, …)");
  check_keys(file, node,
             {"name", "namespace", "binary", "executable", "args", "params", "restart",
              "max_restarts", "wait", "required", "clock"},
             "a component");
  const auto value = [&](const YAML::Node& n, const std::string& what) {
    return substitute(file, n, scalar(file, n, what), o.variables);
  };
  ComponentSpec c;
  c.where = at(file, node);
  if (!node["name"]) fail(file, node, "component without 'name'");
  // `executable` is the same as `binary` (the spelling of deploy/launch/sst.yaml).
  const YAML::Node binary_node = node["binary"] ? node["binary"] : node["executable"];
  if (!binary_node) fail(file, node, "component without 'binary'");
  c.name = value(node["name"], "name");
  if (node["namespace"]) c.ns = value(node["namespace"], "namespace");
  c.binary = value(binary_node, "binary");
  const auto path = o.resolve_binaries ? find_binary(c.binary, absolute_path(file).parent_path(), o)
                                       : std::optional<fs::path>(c.binary);
  if (!path) {
    std::string dirs;
    for (const auto& d : o.search_path)
      dirs += d.string() + ", ";
    fail(file, binary_node,
         fmt::format("component '{}': binary '{}' not found (looked in {}and $PATH; components "
                     "there: {})",
                     c.name, c.binary, dirs, components_in(o.search_path)));
  }
  c.binary_path = *path;
  if (const auto args = node["args"]) {
    if (!args.IsSequence()) fail(file, args, "args must be a list");
    for (const auto& a : args)
      c.args.push_back(value(a, "an argument"));
  }
  if (const auto clock = node["clock"]) {
    const std::string mode = value(clock, "clock");
    if (mode != "realtime" && mode != "lockstep")
      fail(file, clock, "clock must be realtime or lockstep");
    c.args.insert(c.args.end(), {"--clock", mode});
  }
  if (const auto params = node["params"]) {
    if (!params.IsMap()) fail(file, params, "params must be a mapping of name: value");
    std::function<void(const YAML::Node&, const std::string&)> flatten =
        [&](const YAML::Node& map, const std::string& prefix) {
          for (const auto& kv : map) {
            const std::string key = prefix + kv.first.as<std::string>();
            if (kv.second.IsMap()) {
              flatten(kv.second, key + ".");
            } else {
              c.params.push_back(
                  Parameter{key, value(kv.second, "parameter '" + key + "'"), at(file, kv.first)});
            }
          }
        };
    flatten(params, "");
  }
  if (const auto r = node["restart"]) c.restart = restart_policy(file, r);
  if (const auto m = node["max_restarts"])
    c.max_restarts = integer(file, m, "max_restarts", 0, kMaxRestarts, o.variables);
  const auto flag = [&](const char* key, bool& out) {
    if (const auto n = node[key]) {
      const std::string s = value(n, key);
      if (s != "true" && s != "false") fail(file, n, fmt::format("{} must be true or false", key));
      out = s == "true";
    }
  };
  flag("wait", c.wait);
  flag("required", c.required);
  if (o.check_parameters && o.resolve_binaries) {
    const auto declared = declared_json(c.binary_path, cache);
    if (!declared) {
      fail(file, binary_node,
           fmt::format("component '{}': '{}' did not describe its parameters (is it an "
                       "ethoarena component? `{} --describe` failed)",
                       c.name, c.binary_path.string(), c.binary_path.filename().string()));
    }
    for (const auto& p : c.params) {
      if (!declared->contains(p.key)) {
        std::vector<std::string> known;
        for (const auto& [k, v] : declared->items())
          known.push_back(k);
        throw Error(ErrorCategory::kValidation, p.where,
                    fmt::format("component '{}' has no parameter '{}' (known: {})", c.name, p.key,
                                known.empty() ? std::string("none")
                                              : fmt::format("{}", fmt::join(known, ", "))));
      }
    }
  }
  return c;
}

}  // namespace

namespace {

// `args:` (LaunchArgument): a mapping of names to a default (a scalar), to nothing (required), or
// to {default, description}. Its own function: the rest of the file only sees the variables.
std::vector<LaunchArgument> read_arguments(const YAML::Node& root, const fs::path& file) {
  std::vector<LaunchArgument> out;
  const YAML::Node section = root["args"];
  if (!section || section.IsNull()) return out;
  if (!section.IsMap())
    fail(file, section,
         "args must be a mapping of name: default (or name: {default, description})");
  for (const auto& kv : section) {
    LaunchArgument a;
    a.name = kv.first.Scalar();
    a.where = at(file, kv.first);
    const bool valid_name =
        !a.name.empty() && a.name.size() <= kMaxArgumentName &&
        std::all_of(a.name.begin(), a.name.end(),
                    [](char ch) {
                      return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_';
                    }) &&
        std::isdigit(static_cast<unsigned char>(a.name.front())) == 0;
    if (!valid_name) {
      fail(file, kv.first,
           fmt::format("argument name '{}' must be letters, digits and '_' (not first a digit), at "
                       "most {} characters",
                       printable(a.name.substr(0, kMaxArgumentName + 1)), kMaxArgumentName));
    }
    const YAML::Node& v = kv.second;
    if (v.IsScalar()) {
      a.default_value = v.Scalar();
    } else if (v.IsMap()) {
      check_keys(file, v, {"default", "description"}, fmt::format("argument '{}'", a.name));
      if (const auto d = v["default"]; d && !d.IsNull())
        a.default_value = scalar(file, d, fmt::format("the default of argument '{}'", a.name));
      if (const auto d = v["description"]; d && !d.IsNull())
        a.description = scalar(file, d, fmt::format("the description of argument '{}'", a.name));
    } else if (!v.IsNull()) {
      fail(
          file, v,
          fmt::format("argument '{}' must be a default value or {{default, description}}", a.name));
    }
    out.push_back(std::move(a));
  }
  return out;
}

// The variables of a launch: --set values over the declared defaults. Where the file declares
// arguments, a value for an undeclared one is a mistake (a typo would silently be ignored).
std::map<std::string, std::string> argument_values(const std::vector<LaunchArgument>& args,
                                                   const fs::path& file,
                                                   const std::map<std::string, std::string>& set) {
  std::map<std::string, std::string> vars;
  for (const auto& a : args) {
    if (a.default_value) vars[a.name] = *a.default_value;
  }
  if (!args.empty()) {
    for (const auto& entry : set) {
      const std::string& name = entry.first;  // a plain reference: clang 14 cannot capture bindings
      const bool declared = std::any_of(args.begin(), args.end(),
                                        [&](const LaunchArgument& a) { return a.name == name; });
      if (!declared) {
        std::vector<std::string> names;
        for (const auto& a : args)
          names.push_back(a.name);
        throw Error(ErrorCategory::kUsage, SourceLocation{file.string()},
                    fmt::format("no argument '{}' in the launch file (its arguments: {}; "
                                "`ethoarena launch {} --show-args`)",
                                printable(name), fmt::join(names, ", "), file.string()));
      }
    }
  }
  for (const auto& [name, value] : set)
    vars[name] = value;
  return vars;
}

}  // namespace

std::string describe_arguments(const std::vector<LaunchArgument>& args) {
  if (args.empty()) return "This launch file declares no arguments.\n";
  std::string out = "Arguments (set with --set NAME=VALUE or NAME:=VALUE):\n";
  for (const auto& a : args) {
    out += fmt::format("\n    '{}':\n", a.name);
    if (!a.description.empty()) out += fmt::format("        {}\n", a.description);
    out += a.default_value ? fmt::format("        (default: '{}')\n", *a.default_value)
                           : std::string("        (required)\n");
  }
  return out;
}

namespace {

LaunchSpec read_body(const YAML::Node& root, const fs::path& file, const ParseOptions& options,
                     LaunchSpec spec);

LaunchSpec read_spec(const YAML::Node& root, const fs::path& file, const ParseOptions& options) {
  if (!root.IsMap())
    throw Error(ErrorCategory::kParse, at(file, root),
                "a launch file is a mapping with 'components'");
  std::set<std::string> top_keys{"launch",     "args",         "domain",
                                 "dds_config", "grace_period", "startup_timeout",
                                 "main",       "components"};
  top_keys.insert(std::begin(detail::kLabKeys), std::end(detail::kLabKeys));
  check_keys(file, root, top_keys, "the launch file");
  LaunchSpec spec;
  spec.file = file;
  spec.args = read_arguments(root, file);
  // From here on ${…} are the --set values over the declared defaults.
  ParseOptions with_args = options;
  with_args.variables = argument_values(spec.args, file, options.variables);
  return read_body(root, file, with_args, std::move(spec));
}

LaunchSpec read_body(const YAML::Node& root, const fs::path& file, const ParseOptions& options,
                     LaunchSpec spec) {
  if (const auto n = root["launch"]) spec.name = scalar(file, n, "launch");
  if (const auto d = root["domain"]) {
    spec.domain = integer(file, d, "domain", 0, kMaxDomainId, options.variables);
  }
  if (const auto c = root["dds_config"]) {
    const std::string s = substitute(file, c, scalar(file, c, "dds_config"), options.variables);
    if (s.rfind("file://", 0) == 0 || s.rfind("<", 0) == 0) {
      spec.dds_config = s;
    } else {
      const fs::path p =
          fs::path(s).is_absolute() ? fs::path(s) : absolute_path(file).parent_path() / s;
      std::error_code ec;  // e.g. ENAMETOOLONG: reported like a missing file, never thrown
      if (!fs::exists(p, ec) || ec) {
        fail(file, c,
             fmt::format("dds_config '{}' does not exist{}", p.string(),
                         ec ? fmt::format(" ({})", ec.message()) : std::string{}));
      }
      spec.dds_config = "file://" + absolute_path(p).lexically_normal().string();
    }
  }
  if (const auto g = root["grace_period"])
    spec.grace_period_s =
        seconds(file, g, "grace_period", 0.0, false, kMaxGracePeriodS, options.variables);
  if (const auto s = root["startup_timeout"])
    spec.startup_timeout_s =
        seconds(file, s, "startup_timeout", 0.0, true, kMaxStartupTimeoutS, options.variables);
  const auto components = root["components"];
  if (!components || !components.IsSequence() || components.size() == 0) {
    fail(file, components ? components : root, "'components' must be a non-empty list");
  }
  std::set<std::string> names;
  DescribeCache cache;
  for (const auto& node : components) {
    auto c = parse_component(file, node, options, cache);
    if (!names.insert(c.qualified_name()).second) {
      fail(file, node["name"],
           fmt::format("component name '{}' is used twice", c.qualified_name()));
    }
    spec.components.push_back(std::move(c));
  }
  // `main: NAME` (sst.yaml): the launch is done when that component is.
  if (const auto m = root["main"]) {
    const std::string main = scalar(file, m, "main");
    const auto it =
        std::find_if(spec.components.begin(), spec.components.end(),
                     [&](const ComponentSpec& c) { return c.qualified_name() == main; });
    if (it == spec.components.end())
      fail(file, m, fmt::format("main component '{}' is not in components", main));
    it->wait = true;
  }
  detail::read_labs(root, file, spec, [&](const YAML::Node& n, const std::string& what) {
    return substitute(file, n, scalar(file, n, what), options.variables);
  });
  return spec;
}

}  // namespace

LaunchSpec parse_launch_text(const std::string& text, const fs::path& file,
                             const ParseOptions& options) {
  const YAML::Node root = load_bounded(text, file, options.limits);
  try {
    return read_spec(root, file, options);
  } catch (const YAML::Exception& e) {
    // Not expected after load_bounded's checks; still bad input (exit 65), never a crash.
    throw Error(ErrorCategory::kParse,
                SourceLocation{file.string(), e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
}

std::vector<std::string> declared_parameters(const fs::path& binary) {
  DescribeCache cache;
  const auto declared = declared_json(binary, cache);
  if (!declared) {
    throw Error(
        ErrorCategory::kValidation,
        fmt::format("'{}' did not describe its parameters (`--describe` failed)", binary.string()));
  }
  std::vector<std::string> names;
  for (const auto& [k, v] : declared->items())
    names.push_back(k);
  return names;
}

namespace {
// The file's text, at most limits.max_bytes + 1 bytes of it (load_bounded refuses more).
std::string read_bounded(const fs::path& file, const LaunchFileLimits& limits) {
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw Error(ErrorCategory::kIo, SourceLocation{file.string()},
                "is a directory, not a launch file");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw Error(ErrorCategory::kIo, SourceLocation{file.string()}, "cannot read launch file");
  // Read at most one byte past the limit: a huge file is refused without reading it whole.
  std::string text(limits.max_bytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad())
    throw Error(ErrorCategory::kIo, SourceLocation{file.string()}, "cannot read launch file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}
}  // namespace

LaunchSpec parse_launch_file(const fs::path& file, const ParseOptions& options) {
  return parse_launch_text(read_bounded(file, options.limits), file, options);
}

std::vector<LaunchArgument> read_launch_arguments(const fs::path& file,
                                                  const LaunchFileLimits& limits) {
  const YAML::Node root = load_bounded(read_bounded(file, limits), file, limits);
  try {
    if (!root.IsMap())
      throw Error(ErrorCategory::kParse, at(file, root),
                  "a launch file is a mapping with 'components'");
    return read_arguments(root, file);
  } catch (const YAML::Exception& e) {
    throw Error(ErrorCategory::kParse,
                SourceLocation{file.string(), e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
}

}  // namespace ethoarena::launch
