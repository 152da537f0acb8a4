#include "ethoarena/system/sst_distributed.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "ethoarena/common/error.hpp"
#include "ethoarena/system/launch_file.hpp"

namespace ethoarena::system {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

struct SstLaunch::Loaded {
  LaunchFile file;
};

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

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error(ErrorCategory::kIo, "cannot read /proc/self/exe");
  return exe.parent_path();
}

SstLaunch::SstLaunch(const DistributedSstOptions& options) : options_(options) {
  if (options_.out.empty())
    throw Error(ErrorCategory::kUsage, "distributed SST: an output directory is required");
  const fs::path out = fs::absolute(options_.out);
  const fs::path parent = out.parent_path();
  fs::create_directories(parent);
  frames_dir_ = parent / fmt::format(".{}.frames-{}", out.filename().string(), ::getpid());
  log_dir_ = parent / fmt::format(".{}.logs-{}", out.filename().string(), ::getpid());
  fs::remove_all(frames_dir_);
  fs::create_directories(log_dir_);
  bin_dir_ = options_.bin_dir.empty() ? executable_dir() : options_.bin_dir;
  const bool rt = options_.realtime;
  variables_ = {{"seed", std::to_string(options_.seed)},
                {"scenario", options_.scenario},
                {"profile", options_.profile},
                {"model", options_.model},
                {"out", out.string()},
                {"frames_out", options_.frames ? frames_dir_.string() : std::string()},
                {"frame_rate", fmt::format("{}", options_.frame_rate)},
                {"clock", rt ? "realtime" : "lockstep"},
                {"sync", rt ? "realtime" : "lockstep"}};
  const fs::path file = options_.launch_file.empty() ? default_launch_file() : options_.launch_file;
  loaded_ = std::make_shared<Loaded>(Loaded{LaunchFile::load(file, variables_)});
  launch_name_ = loaded_->file.name;
}

ProcessSpec SstLaunch::spec_for(const std::string& name) const {
  const LaunchFile& lf = loaded_->file;
  const auto it = std::find_if(lf.components.begin(), lf.components.end(),
                               [&](const LaunchComponent& c) { return c.name == name; });
  if (it == lf.components.end())
    throw Error(ErrorCategory::kUsage, fmt::format("no component '{}'", name));
  ProcessSpec spec;
  spec.name = it->name;
  spec.executable = bin_dir_ / it->executable;
  spec.args = it->args;
  spec.args.insert(spec.args.end(), {std::string("--name"), it->name});
  if (!it->clock.empty()) spec.args.insert(spec.args.end(), {std::string("--clock"), it->clock});
  for (const auto& [k, v] : it->params)
    spec.args.insert(spec.args.end(), {std::string("--param"), k + "=" + v});
  spec.env["ETHOARENA_DOMAIN"] = std::to_string(options_.domain);
  fs::path config = lf.dds_config;
  if (const auto c = options_.dds_config.find(name); c != options_.dds_config.end())
    config = c->second;
  if (!config.empty()) spec.env["CYCLONEDDS_URI"] = "file://" + config.string();
  spec.log = log_dir_ / (name + ".log");
  if (const auto ns = options_.netns.find(name); ns != options_.netns.end())
    spec.netns = ns->second;
  return spec;
}

void SstLaunch::start() {
  loaded_->file.validate(bin_dir_);
  started_ = std::chrono::steady_clock::now();
  for (const auto& c : loaded_->file.components)
    group_.start(spec_for(c.name));
}

void SstLaunch::start_component(const std::string& name) {
  group_.start(spec_for(name));
}

void SstLaunch::report(const std::string& line) {
  result_.failures.push_back(line);
  if (!options_.quiet) std::fprintf(stderr, "launch %s: %s\n", launch_name_.c_str(), line.c_str());
}

std::optional<ProcessExit> SstLaunch::supervise(std::chrono::milliseconds timeout) {
  auto exit = group_.wait_any(timeout);
  if (!exit) return exit;
  result_.exits.push_back(*exit);
  if (exit->name == loaded_->file.main) {
    main_done_ = true;
    main_code_ = exit->code;
  }
  if (exit->code != 0) report(exit->describe());
  return exit;
}

DistributedSstResult SstLaunch::wait(std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::optional<std::chrono::steady_clock::time_point> drain_deadline;
  if (loaded_->file.main.empty()) main_done_ = true;
  while (!group_.running().empty()) {
    if (main_done_ && !drain_deadline) {
      // The others end by themselves after the final tick; give them a moment.
      drain_deadline = std::chrono::steady_clock::now() + 15s;
    }
    auto until = drain_deadline.value_or(deadline);
    if (until > deadline) until = deadline;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        until - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      report(fmt::format("stopping {} still running after {}", fmt::join(group_.running(), ", "),
                         main_done_ ? "the end of the run" : "the time limit"));
      for (const auto& e : group_.stop_all())
        result_.exits.push_back(e);
      if (!main_done_) main_code_ = exit_code::kSoftware;
      break;
    }
    (void)supervise(left);
  }
  DistributedSstResult result = result_;
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  result.exit_code =
      main_code_ != 0 ? main_code_ : (result.failures.empty() ? 0 : exit_code::kFailure);
  // Frames and logs join the report directory the observer committed.
  const fs::path out = fs::absolute(options_.out);
  if (fs::exists(out)) {
    if (fs::exists(frames_dir_)) {
      fs::remove_all(out / "frames");
      fs::rename(frames_dir_, out / "frames");
    }
    fs::remove_all(out / "logs");
    fs::rename(log_dir_, out / "logs");
  } else if (result.exit_code == 0) {
    result.exit_code = exit_code::kSoftware;
    result.failures.push_back(
        fmt::format("no report was written to {} (logs in {})", out.string(), log_dir_.string()));
  }
  return result;
}

DistributedSstResult run_distributed_sst(const DistributedSstOptions& options) {
  SstLaunch launch(options);
  launch.start();
  return launch.wait(options.realtime ? std::chrono::seconds(3600) : std::chrono::seconds(600));
}

}  // namespace ethoarena::system
