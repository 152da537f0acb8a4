// `ethoarena launch FILE.yaml`: thin wrapper over components/framework/launch. Owned by the runtime area.
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>

#include "cli_context.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/launch/launcher.hpp"
#include "labs_commands.hpp"

namespace ethoarena::cli {
namespace {
std::filesystem::path own_bin_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}
}  // namespace

void add_launch_commands(CLI::App& app, Context& context) {
  auto* cmd = app.add_subcommand(
      "launch", "Start the components of a YAML launch file, watch them, stop them all");
  auto file = std::make_shared<std::string>();
  auto check_only = std::make_shared<bool>(false);
  auto domain = std::make_shared<std::optional<int>>();
  auto vars = std::make_shared<std::vector<std::string>>();
  auto assignments = std::make_shared<std::vector<std::string>>();
  auto show_args = std::make_shared<bool>(false);
  auto lab = std::make_shared<std::string>();
  auto print_config = std::make_shared<bool>(false);
  cmd->add_option("file", *file, "Launch file (see docs/launch.md)")->required();
  cmd->add_option("assignments", *assignments,
                  "Argument values as ROS 2 launch takes them: NAME:=VALUE (same as --set)");
  cmd->add_flag("--check", *check_only,
                "Validate the file (binaries, parameters, arguments with their defaults) and exit");
  cmd->add_flag("--show-args,-s", *show_args,
                "List the file's arguments (args:) with their defaults and descriptions, and exit");
  cmd->add_option("--domain", *domain, "Override the file's DDS domain id");
  cmd->add_option("--set", *vars, "Value for ${NAME} in the file: NAME=VALUE (repeatable)");
  cmd->add_option("--lab", *lab, "Start only this lab's components (the file's labs: section)");
  cmd->add_flag("--print-dds-config", *print_config,
                "With --lab: print the lab's Cyclone DDS configuration (for CYCLONEDDS_URI) and exit");
  cmd->footer(
      "A file's `args:` section declares its ${NAME} arguments with defaults (--show-args lists "
      "them). Exit code: 0 when done or stopped by SIGINT/SIGTERM, 1 when a component failed, "
      "65 for an invalid launch file, 2 for an undeclared argument.");
  cmd->callback([=, &context] {
    // The launcher forwards its components' output; a reader that goes away (`… | head -3`) must
    // not kill it with SIGPIPE and leave its components unsupervised: writes just fail.
    std::signal(SIGPIPE, SIG_IGN);
    launch::ParseOptions options;
    if (const auto dir = own_bin_dir(); !dir.empty()) options.search_path.push_back(dir);
    if (*show_args) {
      std::fputs(launch::describe_arguments(launch::read_launch_arguments(*file)).c_str(), stdout);
      return;
    }
    for (const auto& v : *vars) {
      const auto eq = v.find('=');
      if (eq == std::string::npos || eq == 0) {
        throw Error(ErrorCategory::kUsage, "--set expects NAME=VALUE, got '" + v + "'");
      }
      options.variables[v.substr(0, eq)] = v.substr(eq + 1);
    }
    for (const auto& v : *assignments) {
      const auto eq = v.find(":=");
      if (eq == std::string::npos || eq == 0) {
        throw Error(ErrorCategory::kUsage, "expected NAME:=VALUE after the launch file, got '" + v +
                                               "' (or --set NAME=VALUE)");
      }
      options.variables[v.substr(0, eq)] = v.substr(eq + 2);
    }
    auto spec = launch::parse_launch_file(*file, options);
    if (*domain) spec.domain = **domain;
    if (*check_only) {
      check_deployment(spec, context);
      if (!context.quiet())
        std::printf("%s: %zu components OK\n", file->c_str(), spec.components.size());
      return;
    }
    if (*print_config) {
      if (lab->empty()) throw Error(ErrorCategory::kUsage, "--print-dds-config needs --lab NAME");
      std::printf("%s\n", lab_spec(spec, *lab).dds_config.value_or("").c_str());
      return;
    }
    if (!lab->empty()) {
      context.exit_code = run_lab_launch(spec, *lab, context);
      return;
    }
    launch::LaunchOptions run;
    run.verbosity = context.verbosity;
    const auto result = launch::run_launch(spec, run);
    context.exit_code = result.exit_code;
  });
}

}  // namespace ethoarena::cli
