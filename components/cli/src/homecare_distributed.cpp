#include "ethoarena/cli/homecare_distributed.hpp"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "ethoarena/cli/sst_distributed.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare/incident.hpp"
#include "ethoarena/homecare_dds/convert.hpp"
#include "ethoarena/homecare_dds/topics.hpp"
#include "ethoarena/launch/launch_file.hpp"
#include "ethoarena/launch/launcher.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/serialized_writer.hpp"
#include "ethoarena/runtime/writer.hpp"

namespace ethoarena::cli {
namespace fs = std::filesystem;

namespace {

/// A UDP port on 127.0.0.1 that is free now (the kernel's choice).
int free_udp_port() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) throw Error(ErrorCategory::kIo, "cannot create a UDP socket");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0;
  ::close(fd);
  if (!ok) throw Error(ErrorCategory::kIo, "cannot bind a UDP socket on 127.0.0.1");
  return ntohs(a.sin_port);
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items)
    out += (out.empty() ? "" : ",") + i;
  return out;
}

std::string incident_text(const homecare::IncidentSpec& i) {
  const auto t = static_cast<long long>(i.time);
  std::string s = fmt::format("{}@{}:{:02}:{:02}:{:02}", homecare::to_string(i.kind), t / 86400 + 1,
                              t % 86400 / 3600, t % 3600 / 60, t % 60);
  if (!i.target.empty()) s += "/" + i.target;
  return s;
}

/// The simulated seconds of a run (its duration, else its whole days).
double simulated_seconds(const homecare::RunOptions& r) {
  return r.duration_s > 0 ? r.duration_s : r.days * 86400.0;
}

fs::path default_homecare_launch_file() {
  return default_launch_file().parent_path() / "homecare.yaml";
}

}  // namespace

std::map<std::string, std::string> homecare_launch_variables(
    const DistributedHomecareOptions& options) {
  const homecare::RunOptions& r = options.run;
  std::vector<std::string> incidents;
  for (const auto& i : r.incidents)
    incidents.push_back(incident_text(i));
  const int ultrasonic = free_udp_port();
  int robot = free_udp_port();
  while (robot == ultrasonic)
    robot = free_udp_port();
  return {{"seed", std::to_string(r.seed)},
          {"days", std::to_string(r.days)},
          {"timeline_day", std::to_string(r.trace_day)},
          {"duration", fmt::format("{}", r.duration_s)},
          {"scene", r.scene_file.empty() ? "" : fs::absolute(r.scene_file).string()},
          {"model", r.model_file.empty() ? "" : fs::absolute(r.model_file).string()},
          {"incidents", join(incidents)},
          {"scripted", r.scripted ? "true" : "false"},
          {"fail_beacons", join(r.ultrasonic.failed)},
          {"outliers", fmt::format("{}", r.ultrasonic.outlier)},
          {"out", fs::absolute(options.out).string()},
          {"force", options.force ? "true" : "false"},
          {"ultrasonic_port", std::to_string(ultrasonic)},
          {"robot_port", std::to_string(robot)},
          {"speed", fmt::format("{}", options.speed)},
          {"console", options.console},
          {"console_tokens", options.console_tokens.empty()
                                 ? std::string()
                                 : fs::absolute(options.console_tokens).string()}};
}

DistributedHomecareResult run_distributed_homecare(const DistributedHomecareOptions& options) {
  if (options.out.empty())
    throw Error(ErrorCategory::kUsage,
                "distributed home-care run: an output directory is required");
  const fs::path out = fs::absolute(options.out);
  const fs::path logs =
      out.parent_path() / fmt::format(".{}.logs-{}", out.filename().string(), ::getpid());
  launch::ParseOptions parse;
  parse.search_path = {options.bin_dir.empty() ? executable_dir() : options.bin_dir};
  parse.variables = homecare_launch_variables(options);
  launch::LaunchSpec spec = launch::parse_launch_file(
      options.launch_file.empty() ? default_homecare_launch_file() : options.launch_file, parse);
  spec.domain = options.domain;
  // The operator console is optional: without --console its component is left out.
  if (options.console.empty())
    std::erase_if(spec.components,
                  [](const launch::ComponentSpec& c) { return c.name == "console"; });
  fs::create_directories(out.parent_path());
  fs::remove_all(logs);
  fs::create_directories(logs);
  launch::LaunchOptions run;
  run.verbosity = 1;
  run.log_dir = logs;
  run.log = [file = logs / "launch.log", verbose = options.verbose](const std::string& line) {
    std::ofstream(file, std::ios::app) << line << '\n';
    if (verbose) std::fprintf(stderr, "%s\n", line.c_str());
  };
  run.fail_on_start_error = true;
  run.on_failure = [quiet = options.quiet](const std::string& failure) {
    if (!quiet) std::fprintf(stderr, "homecare: %s\n", failure.c_str());
  };
  std::error_code ec;
  const auto before = fs::last_write_time(out / "report.json", ec);
  const bool had_report = !ec;
  const auto started = std::chrono::steady_clock::now();
  launch::Launcher launcher(std::move(spec), std::move(run));
  launcher.start();
  auto limit = std::chrono::duration_cast<std::chrono::seconds>(std::chrono::minutes(10));
  if (options.speed > 0) {
    const double simulated = simulated_seconds(options.run);
    limit += std::chrono::seconds(static_cast<long long>(std::ceil(simulated / options.speed)));
  }
  const launch::LaunchResult r = launcher.run(limit);
  DistributedHomecareResult result;
  result.exit_code = r.exit_code;
  result.failures = r.failures;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const auto after = fs::last_write_time(out / "report.json", ec);
  result.report = !ec && !(had_report && after == before);
  // The logs join the report directory (or are all there is of a failed run).
  fs::create_directories(out);
  fs::remove_all(out / "logs");
  fs::rename(logs, out / "logs");
  if (!result.report) {
    const LaunchFailure failure = failed_launch(r, result.exit_code, out, out / "logs");
    result.exit_code = failure.exit_code;
    result.failures.push_back(failure.message);
    std::fprintf(stderr, "homecare: %s\n", result.failures.back().c_str());
  }
  return result;
}

int send_incident(const IncidentRequest& request, bool quiet) {
  if (!std::isfinite(request.duration) || request.duration < 0 ||
      request.duration > homecare_dds::kMaxIncidentDuration)
    throw Error(ErrorCategory::kUsage,
                fmt::format("homecare incident: --duration must be in [0, {}] s",
                            homecare_dds::kMaxIncidentDuration));
  if (!request.target.empty() && request.kind != homecare::IncidentKind::kWander)
    throw Error(ErrorCategory::kUsage, "homecare incident: --zone is for a wander only");
  const runtime::Participant participant(runtime::DomainOptions{.domain_id = request.domain});
  const runtime::Topic<homecare_dds::IncidentCommand> topic(participant,
                                                            homecare_dds::topics::incident_command);
  const runtime::Writer<homecare_dds::IncidentCommand> writer(topic);
  const auto wait = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(request.wait_s));
  if (!runtime::wait_for_readers(std::vector<dds_entity_t>{writer.handle()}, wait)) {
    std::fprintf(stderr,
                 "homecare incident: no resident reads %s on DDS domain %d (waited %.1f s); "
                 "nothing sent\n",
                 homecare_dds::topics::incident_command.name, request.domain, request.wait_s);
    return exit_code::kFailure;
  }
  const auto seq = static_cast<std::uint64_t>(::getpid());
  writer.write(homecare_dds::incident_command(request.kind, request.target, request.duration,
                                              request.by, seq));
  if (!writer.wait_for_acks(wait)) {
    std::fprintf(stderr, "homecare incident: the resident did not acknowledge within %.1f s\n",
                 request.wait_s);
    return exit_code::kFailure;
  }
  if (!quiet)
    std::printf("sent %s (command %llu) to the resident on DDS domain %d\n",
                homecare::to_string(request.kind), static_cast<unsigned long long>(seq),
                request.domain);
  return exit_code::kOk;
}

}  // namespace ethoarena::cli
