#include "ethoarena/cli/sst_distributed.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ethoarena/common/error.hpp"
#include "ethoarena/launch/launch_file.hpp"
#include "ethoarena/runtime/participant.hpp"

namespace ethoarena::cli {
namespace fs = std::filesystem;

namespace {
// The components the observer found lost during the run (report.json's `degraded` section).
std::vector<std::string> report_losses(const fs::path& report) {
  std::vector<std::string> out;
  try {
    std::ifstream in(report);
    const auto j = nlohmann::json::parse(in);
    if (!j.contains("degraded")) return out;
    for (const auto& c : j.at("degraded").at("components")) {
      out.push_back(
          fmt::format("component '{}' lost from {:.1f} s to {:.1f} s ({}): {}",
                      c.at("component").get<std::string>(), c.at("from").at("sim_s").get<double>(),
                      c.at("to").at("sim_s").get<double>(), c.at("until").get<std::string>(),
                      c.at("reason").get<std::string>()));
    }
  } catch (const nlohmann::json::exception& e) {
    out.push_back(fmt::format("report.json does not parse: {}", e.what()));
  }
  return out;
}
}  // namespace

fs::path default_launch_file() {
  if (const char* dir = std::getenv("ETHOARENA_LAUNCH_DIR"); dir != nullptr && *dir != '\0') {
    return fs::path(dir) / "sst.yaml";
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.parent_path();
         dir = dir.parent_path()) {
      if (fs::exists(dir / "deploy" / "launch" / "sst.yaml"))
        return dir / "deploy" / "launch" / "sst.yaml";
    }
  }
  return fs::path(ETHOARENA_LAUNCH_DIR) / "sst.yaml";
}

int sst_run_domain(int requested) {
  if (requested >= 0) return requested;
  if (const auto env = runtime::domain_from_environment()) return *env;
  return 200 + static_cast<int>(::getpid() % 32);
}

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error(ErrorCategory::kIo, "cannot read /proc/self/exe");
  return exe.parent_path();
}

std::map<std::string, std::string> sst_launch_variables(const DistributedSstOptions& options,
                                                        const fs::path& frames_dir) {
  const char* clock = options.realtime ? "realtime" : "lockstep";
  return {{"seed", std::to_string(options.scene.seed)},
          {"scenario", options.scene.scenario},
          {"profile", options.scene.profile},
          {"model", options.scene.model},
          {"room", options.scene.room},
          {"out", fs::absolute(options.out).string()},
          {"frames_out", options.frames ? frames_dir.string() : std::string()},
          {"frame_rate", fmt::format("{}", options.frame_rate)},
          {"clock", clock},
          {"sync", clock},
          {"console", options.console},
          {"console_tokens", options.console_tokens.empty()
                                 ? std::string()
                                 : fs::absolute(options.console_tokens).string()}};
}

SstLaunch::SstLaunch(const DistributedSstOptions& options) : options_(options) {
  if (options_.out.empty())
    throw Error(ErrorCategory::kUsage, "distributed SST: an output directory is required");
  const fs::path out = fs::absolute(options_.out);
  const fs::path parent = out.parent_path();
  // Frames and logs are written next to the report directory and join it at the end: the
  // observer commits the report directory as a whole.
  frames_dir_ = parent / fmt::format(".{}.frames-{}", out.filename().string(), ::getpid());
  log_dir_ = parent / fmt::format(".{}.logs-{}", out.filename().string(), ::getpid());

  launch::ParseOptions parse;
  parse.search_path = {options_.bin_dir.empty() ? executable_dir() : options_.bin_dir};
  parse.variables = sst_launch_variables(options_, frames_dir_);
  const fs::path file = options_.launch_file.empty() ? default_launch_file() : options_.launch_file;
  launch::LaunchSpec spec = launch::parse_launch_file(file, parse);
  spec.domain = options_.domain;  // private to this run
  // The operator console is optional: without --console its component is left out.
  if (options_.console.empty()) {
    std::erase_if(spec.components,
                  [](const launch::ComponentSpec& c) { return c.name == "console"; });
  }
  for (auto& c : spec.components) {
    if (const auto ns = options_.netns.find(c.name); ns != options_.netns.end())
      c.wrapper = {"ip", "netns", "exec", ns->second};
    if (const auto cfg = options_.dds_config.find(c.name); cfg != options_.dds_config.end())
      c.env["CYCLONEDDS_URI"] = "file://" + fs::absolute(cfg->second).string();
  }

  // Only a valid launch file leaves anything on disk.
  fs::create_directories(parent);
  fs::remove_all(frames_dir_);
  fs::remove_all(log_dir_);
  fs::create_directories(log_dir_);
  launch::LaunchOptions run;
  // The components write only into their log files, never to the terminal: keep everything there
  // (their parameters included). What reaches the terminal is decided below (quiet, verbose).
  run.verbosity = 1;
  run.log_dir = log_dir_;
  run.log = [log = log_dir_ / "launch.log", verbose = options_.verbose](const std::string& line) {
    std::ofstream(log, std::ios::app) << line << '\n';
    if (verbose) std::fprintf(stderr, "%s\n", line.c_str());
  };
  // A component that fails at start (bad input) fails the run with its own error, even one that
  // may be lost later (dog_brain: required: false). Needs the heartbeats to know "at start".
  run.fail_on_start_error = options_.netns.empty();
  run.on_failure = [quiet = options_.quiet](const std::string& failure) {
    if (!quiet) std::fprintf(stderr, "sst: %s\n", failure.c_str());
  };
  // In other network namespaces the components cannot reach this process's participant.
  run.watch_heartbeats = options_.netns.empty();
  launcher_ = std::make_unique<launch::Launcher>(std::move(spec), std::move(run));
}

SstLaunch::~SstLaunch() = default;

void SstLaunch::start() {
  started_ = std::chrono::steady_clock::now();
  launcher_->start();
}

DistributedSstResult SstLaunch::wait(std::chrono::seconds time_limit) {
  if (started_ == std::chrono::steady_clock::time_point{}) start();
  // A report left by an earlier run into the same directory must not pass for this run's.
  const fs::path out = fs::absolute(options_.out);
  std::error_code ec;
  const auto before = fs::last_write_time(out / "report.json", ec);
  const bool had_report = !ec;
  if (options_.progress) {
    // Supervised in steps of a second, with progress between them; run() then only finishes.
    const auto deadline = std::chrono::steady_clock::now() + time_limit;
    while (!launcher_->outcome() && std::chrono::steady_clock::now() < deadline) {
      (void)launcher_->supervise(std::chrono::milliseconds(1000));
      options_.progress(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count());
    }
  }
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      started_ + time_limit - std::chrono::steady_clock::now());
  const launch::LaunchResult r = launcher_->run(std::max(left, std::chrono::milliseconds(0)));
  DistributedSstResult result;
  result.exit_code = r.exit_code;
  result.failures = r.failures;
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  // Frames and logs join the report directory the observer committed.
  const auto after = fs::last_write_time(out / "report.json", ec);
  result.report = !ec && !(had_report && after == before);
  if (result.report) {
    if (fs::exists(frames_dir_)) {
      fs::remove_all(out / "frames");
      fs::rename(frames_dir_, out / "frames");
    }
    fs::remove_all(out / "logs");
    fs::rename(log_dir_, out / "logs");
    log_dir_ = out / "logs";
    // A degraded report (the run lost a component) is never a success, even where the launcher
    // saw no failure (e.g. a component not heard from at the end).
    result.degraded = report_losses(out / "report.json");
    for (const auto& loss : result.degraded) {
      if (!options_.quiet) std::fprintf(stderr, "sst: degraded run: %s\n", loss.c_str());
    }
    if (!result.degraded.empty() && result.exit_code == exit_code::kOk) {
      result.exit_code = exit_code::kFailure;
      result.failures.push_back("the report is degraded: " + result.degraded.front());
    }
  } else {
    fs::remove_all(frames_dir_);
    // The logs of a failed run are what the user needs: visible in out/logs, nothing hidden left.
    fs::create_directories(out);
    fs::remove_all(out / "logs");
    fs::rename(log_dir_, out / "logs");
    log_dir_ = out / "logs";
    const LaunchFailure failure = failed_launch(r, result.exit_code, out, log_dir_);
    result.exit_code = failure.exit_code;
    result.failures.push_back(failure.message);
    // An error: printed also with -q (which keeps only results and errors).
    std::fprintf(stderr, "sst: %s\n", result.failures.back().c_str());
  }
  return result;
}

LaunchFailure failed_launch(const launch::LaunchResult& r, int code, const fs::path& out,
                            const fs::path& logs) {
  if (r.start_error_code != 0) {
    // A component failed at start (e.g. its model file does not parse): its own error line and
    // exit code are the run's, as they would be in process.
    return {r.start_error_code, fmt::format("'{}' failed at start: {}", r.failed,
                                            r.start_error.empty() ? r.reason : r.start_error)};
  }
  if (r.signal != 0) {
    // Interrupted (Ctrl-C): the shell's convention, 128 + the signal.
    return {128 + r.signal, fmt::format("stopped by {} before the end: no report (logs in {})",
                                        ::strsignal(r.signal), logs.string())};
  }
  return {code == exit_code::kOk ? exit_code::kSoftware : code,
          fmt::format("no report was written to {} (logs in {})", out.string(), logs.string())};
}

DistributedSstResult run_distributed_sst(const DistributedSstOptions& options) {
  SstLaunch launch(options);
  launch.start();
  return launch.wait(options.realtime ? std::chrono::seconds(3600) : std::chrono::seconds(600));
}

}  // namespace ethoarena::cli
