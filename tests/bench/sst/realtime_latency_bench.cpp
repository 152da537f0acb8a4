// sst_realtime_latency_bench: sense -> decide -> act latency of the distributed SST in real-time
// mode, next to raw Cyclone DDS (ddsperf ping/pong) at the same rate, both in this run.
//
// The real ethoarena-arena, -dog-brain and the owner/stranger/toy cyberdevices run as processes in
// real-time mode on a private domain. This process subscribes to the world updates and the dog
// commands like any other participant: latency = arrival here of the command for step k minus the
// source timestamp of the decision view of step k (the arena's write). That is one DDS hop to the
// dog brain, its automaton step, and one hop back: the same shape as ddsperf's round trip, which
// runs afterwards (ping at the arena's control rate, 400-byte samples, the same loopback config).
//
//   sst_realtime_latency_bench [--seconds S] [--domain D] [--out FILE.json]
#include <dds/dds.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/waitset.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "ethoarena/testing/process.hpp"

namespace {

using namespace ethoarena;
using Clock = std::chrono::steady_clock;
using testing::Bin;
using testing::Process;

struct Options {
  double seconds = 30;
  int domain = 77;
  std::string out;
};

int usage(const char* self) {
  std::fprintf(stderr, "usage: %s [--seconds S] [--domain D] [--out FILE.json]\n", self);
  return 2;
}

struct Stats {
  std::size_t count = 0;
  double median = 0;
  double p90 = 0;
  double p99 = 0;
  double max = 0;
};

Stats stats_of(std::vector<double> v) {
  Stats s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * double(v.size())))];
  };
  s.median = at(0.5);
  s.p90 = at(0.9);
  s.p99 = at(0.99);
  s.max = v.back();
  return s;
}

// The last lines of every component's stderr, for a failure message.
std::string tails(const testing::TempDir& dir) {
  std::string out;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    if (e.path().extension() != ".err") continue;
    std::vector<std::string> lines;
    std::ifstream in(e.path());
    for (std::string l; std::getline(in, l);)
      lines.push_back(l);
    out += e.path().filename().string() + ":\n";
    for (std::size_t i = lines.size() > 5 ? lines.size() - 5 : 0; i < lines.size(); ++i)
      out += "  " + lines[i] + "\n";
  }
  return out;
}

struct SstLatencies {
  std::vector<double> total;        // view written -> command here
  std::vector<double> view_hop;     // view written -> view here
  std::vector<double> command_hop;  // command written -> command here
};

// The SST components in real time; latencies in microseconds.
SstLatencies measure_sst(const Options& o, const testing::TempDir& dir) {
  const std::map<std::string, std::string> env = {{"CYCLONEDDS_URI", testing::LoopbackUri()},
                                                  {"ETHOARENA_DOMAIN", std::to_string(o.domain)}};
  const auto start = [&](const std::string& label, const std::string& name,
                         std::vector<std::string> args) {
    args.insert(args.begin(), Bin(name));
    args.push_back("--clock");
    args.push_back("realtime");
    return std::make_unique<Process>(args, env, dir.path(), label);
  };
  runtime::DomainOptions domain;
  domain.domain_id = o.domain;
  domain.config = testing::LoopbackUri();
  const runtime::Participant participant(domain);
  const runtime::Topic<sst_dds::WorldUpdate> world(participant, sst_dds::topics::world);
  const runtime::Topic<sst_dds::DogCommand> command(participant, sst_dds::topics::dog_command);
  const runtime::Reader<sst_dds::WorldUpdate> world_reader(world);
  const runtime::Reader<sst_dds::DogCommand> command_reader(command);
  runtime::WaitSet waitset(participant);
  waitset.attach_reader(world_reader.handle(), 1);
  waitset.attach_reader(command_reader.handle(), 2);

  std::vector<std::unique_ptr<Process>> procs;
  procs.push_back(start("dog_brain", "ethoarena-dog-brain", {}));
  for (const std::string role : {"owner", "stranger", "toy"}) {
    procs.push_back(start(role, "ethoarena-cyberdevice", {"--role", role, "--id", role}));
  }
  procs.push_back(
      start("arena", "ethoarena-arena", {"--param", "sync=realtime", "--param", "frame_rate=0"}));

  std::map<std::uint64_t, dds_time_t> view_written;  // decision step -> arena's write time
  SstLatencies latencies;
  // The window opens with the first decision view: the arena first waits for every component.
  const auto startup_deadline = Clock::now() + std::chrono::seconds(60);
  auto end = startup_deadline;
  bool started = false;
  auto next_progress = Clock::now() + std::chrono::seconds(5);
  while (Clock::now() < end) {
    (void)waitset.wait(std::chrono::milliseconds(200));
    for (const auto& s : world_reader.take(16)) {
      if (!s.valid() || !s->has_decision) continue;
      if (!started) {
        started = true;
        end = Clock::now() +
              std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.seconds));
      }
      view_written[s->decision.step] = s.info().source_timestamp;
      latencies.view_hop.push_back(double(dds_time() - s.info().source_timestamp) / 1000.0);
    }
    for (const auto& s : command_reader.take(16)) {
      if (!s.valid()) continue;
      const dds_time_t now = dds_time();
      const auto it = view_written.find(s->step);
      if (it == view_written.end()) continue;
      latencies.total.push_back(double(now - it->second) / 1000.0);
      latencies.command_hop.push_back(double(now - s.info().source_timestamp) / 1000.0);
      view_written.erase(view_written.begin(), std::next(it));
    }
    if (Clock::now() >= next_progress) {
      std::fprintf(stderr, "  sst: %zu steps measured\n", latencies.total.size());
      next_progress += std::chrono::seconds(5);
    }
    for (auto& p : procs) {
      if (!p->running()) {
        throw std::runtime_error("a component ended early:\n" + tails(dir));
      }
    }
  }
  for (auto& p : procs)
    (void)p->stop();
  if (!started) throw std::runtime_error("the arena sent no decision view in 60 s:\n" + tails(dir));
  return latencies;
}

// ddsperf ping/pong at the arena's control rate; returns ddsperf's per-second round-trip medians
// and maxima in microseconds (ddsperf prints no individual samples).
std::pair<std::vector<double>, std::vector<double>> measure_ddsperf(const Options& o, double rate,
                                                                    const std::string& mode,
                                                                    const testing::TempDir& dir) {
  const std::map<std::string, std::string> env = {{"CYCLONEDDS_URI", testing::LoopbackUri()}};
  const std::string seconds = fmt::format("{}", int(o.seconds) + 2);
  const std::string domain = std::to_string(o.domain + 1);
  Process pong({"/usr/bin/ddsperf", "-i", domain, "-D", seconds, "pong", mode}, env, dir.path(),
               "ddsperf-pong-" + mode);
  Process ping({"/usr/bin/ddsperf", "-i", domain, "-D", fmt::format("{}", int(o.seconds)), "ping",
                fmt::format("{}Hz", rate), "size", "400", mode},
               env, dir.path(), "ddsperf-ping-" + mode);
  if (!ping.wait(std::chrono::duration_cast<std::chrono::milliseconds>(
          std::chrono::duration<double>(o.seconds + 20)))) {
    throw std::runtime_error("ddsperf ping did not finish");
  }
  (void)pong.stop();
  const std::regex line(R"(size 400 .* 50% ([0-9.]+)us .* max ([0-9.]+)us cnt)");
  std::vector<double> medians;
  std::vector<double> maxima;
  std::ifstream in(dir.path() / ("ddsperf-ping-" + mode + ".out"));
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_search(l, m, line)) {
      medians.push_back(std::stod(m[1]));
      maxima.push_back(std::stod(m[2]));
    }
  }
  return {medians, maxima};
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      (void)usage(argv[0]);
      return 0;
    }
    if (i + 1 >= argc) return usage(argv[0]);
    if (a == "--seconds") {
      o.seconds = std::stod(argv[++i]);
    } else if (a == "--domain") {
      o.domain = std::stoi(argv[++i]);
    } else if (a == "--out") {
      o.out = argv[++i];
    } else {
      return usage(argv[0]);
    }
  }
  try {
    const testing::TempDir dir;
    constexpr double kRate = 10.0;  // the arena's control rate (dt = 0.1 s)
    std::fprintf(stderr, "sst real-time run, %.0f s ...\n", o.seconds);
    const SstLatencies measured = measure_sst(o, dir);
    const Stats sst = stats_of(measured.total);
    const Stats view_hop = stats_of(measured.view_hop);
    const Stats command_hop = stats_of(measured.command_hop);
    struct Baseline {
      std::string mode;
      std::vector<double> medians;
      std::vector<double> maxima;
    };
    std::vector<Baseline> baselines;
    // waitset: the way our components take data (their main thread waits); listener: ddsperf's
    // default, taken on Cyclone's receive thread (one thread switch less per hop).
    for (const std::string mode : {"waitset", "listener"}) {
      std::fprintf(stderr, "ddsperf ping %.0f Hz %s, %.0f s ...\n", kRate, mode.c_str(), o.seconds);
      auto [medians, maxima] = measure_ddsperf(o, kRate, mode, dir);
      if (medians.empty()) {
        std::fprintf(stderr, "ddsperf %s gave no samples\n%s", mode.c_str(), tails(dir).c_str());
        return 1;
      }
      baselines.push_back({mode, std::move(medians), std::move(maxima)});
    }
    if (sst.count == 0) {
      std::fprintf(stderr, "no sense-decide-act samples\n%s", tails(dir).c_str());
      return 1;
    }
    std::printf("| path (%.0f Hz, loopback config) | samples | median | p90 | p99 | max |\n",
                kRate);
    std::printf("|---|---:|---:|---:|---:|---:|\n");
    std::printf(
        "| sense->decide->act: view written -> dog command here | %zu | %.0f us | %.0f us | "
        "%.0f us | %.0f us |\n",
        sst.count, sst.median, sst.p90, sst.p99, sst.max);
    std::printf(
        "| of which: view written -> view here (one hop) | %zu | %.0f us | %.0f us | %.0f us "
        "| %.0f us |\n",
        view_hop.count, view_hop.median, view_hop.p90, view_hop.p99, view_hop.max);
    std::printf(
        "| of which: command written -> command here (one hop) | %zu | %.0f us | %.0f us | "
        "%.0f us | %.0f us |\n",
        command_hop.count, command_hop.median, command_hop.p90, command_hop.p99, command_hop.max);
    std::string json = fmt::format(
        "{{\"rate_hz\": {}, \"sst\": {{\"samples\": {}, \"median_us\": {:.1f}, \"p90_us\": "
        "{:.1f}, \"p99_us\": {:.1f}, \"max_us\": {:.1f}}}, \"ddsperf\": [",
        kRate, sst.count, sst.median, sst.p90, sst.p99, sst.max);
    for (const auto& b : baselines) {
      const Stats dm = stats_of(b.medians);
      const Stats dx = stats_of(b.maxima);
      std::printf(
          "| ddsperf ping round trip, 400 B, %s (per-second medians; p99/max of the "
          "per-second maxima) | %zu s | %.0f us | - | %.0f us | %.0f us |\n",
          b.mode.c_str(), b.medians.size(), dm.median, dx.p99, dx.max);
      std::printf("ratio of medians (sst / ddsperf %s): %.2f\n", b.mode.c_str(),
                  sst.median / dm.median);
      json += fmt::format(
          "{}{{\"mode\": \"{}\", \"seconds\": {}, \"median_us\": {:.1f}, \"max_p99_us\": "
          "{:.1f}, \"ratio_median\": {:.3f}}}",
          &b == &baselines.front() ? "" : ", ", b.mode, b.medians.size(), dm.median, dx.p99,
          sst.median / dm.median);
    }
    json += "]}\n";
    if (!o.out.empty()) std::ofstream(o.out) << json;
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sst_realtime_latency_bench: %s\n", e.what());
    return 1;
  }
}
