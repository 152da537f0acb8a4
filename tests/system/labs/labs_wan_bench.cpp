// labs_wan_bench: the labs' numbers of docs/perf.md ("Labs across a WAN"), on the WAN test bed
// (needs root; run it in a private network namespace holding the netns lock):
//   flock /tmp/ethoarena-netns.lock unshare -n sh -c 'ip link set lo up &&
//   build/bin/labs_wan_bench [hop] [realtime] [lockstep] [loss]'   (no argument: all four)
// 1. hop: one-way latency per hop across two labs (ethoarena-ping → ethoarena-pong, 20 Hz, 200
//    samples) at 40 ms RTT, unsecured then secured;
// 2. realtime: real-time sense → decide → act of the distributed SST over three labs at 40 ms RTT,
//    unsecured then secured, from the arena's own log (brief.scenario, 210 steps), and its two
//    one-way hops (view: arena → dog brain, from the brain's log; command: brain → arena);
// 3. lockstep: lock-step wall time per tick over three labs at 0, 10, 40 and 100 ms RTT, unsecured
//    and secured, with the round trips per tick beyond the 0 ms tick ((tick − tick₀) / RTT).
// 4. loss: lock-step, secured, 40 ms RTT + 5 ms jitter + 2 % loss, with Cyclone's default loss
//    repair timing and with the labs' (launch::kWanRepairXml).
// Rows 1-3 have no loss or jitter: the numbers are the delay's. Domains 205-209, 211.
#include <fmt/format.h>
#include <gtest/gtest.h>  // ::testing::TempDir for the shared test helpers

#include <cstdio>
#include <regex>
#include <set>

#include "sst_labs.hpp"

namespace {
using namespace ethoarena;
using namespace ethoarena::testing;
namespace fs = std::filesystem;

std::string log_line(const fs::path& out, const std::string& component,
                     const std::string& pattern) {
  const std::string log = read_file(out / "logs" / (component + ".log"));
  std::smatch m;
  if (std::regex_search(log, m, std::regex(pattern))) return m.str(0);
  return "(no line '" + pattern + "' in " + component + ".log)";
}

/// One distributed SST over the three labs; the arena's log (lock-step: its "done:" line).
/// `repair` false: the labs' configurations without launch::kWanRepairXml (Cyclone's defaults).
fs::path run_sst(const std::string& title, const std::string& wan, bool secured, bool realtime,
                 int domain, const fs::path& dir, bool repair = true) {
  LabBed bed("ea-lab-bench", {"arena", "brain", "devices"}, wan, dir / "bed", 7090, 1);
  if (!bed.ok()) {
    std::printf("%s: %s\n", title.c_str(), bed.error().c_str());
    return {};
  }
  if (secured) make_lab_pki(dir / "pki");
  auto o = labs_options(bed, domain, dir / "run", secured ? dir / "pki" : fs::path());
  o.realtime = realtime;
  if (!repair) {
    for (const auto& [component, config] : o.dds_config) {
      std::string xml = read_file(config);
      replace_all(xml, std::string(launch::kWanRepairXml), "");
      std::ofstream(config) << xml;
    }
  }
  const auto r = cli::run_distributed_sst(o);
  if (realtime) {
    std::printf("| %s | exit %d, %.1f s wall | %s; %s; %s |\n", title.c_str(), r.exit_code,
                r.wall_s, log_line(o.out, "arena", "sense-decide-act latency[^\n]*").c_str(),
                log_line(o.out, "dog_brain", "view hop[^\n]*").c_str(),
                log_line(o.out, "arena", "command hop[^\n]*").c_str());
  }
  std::fflush(stdout);
  return o.out;
}

/// Lock-step: wall time per tick (ms) from the arena's "done: … (N us per lock-step step)" line.
double lockstep_tick_ms(const std::string& title, const std::string& wan, bool secured, int domain,
                        const fs::path& dir, bool repair = true) {
  const fs::path out = run_sst(title, wan, secured, false, domain, dir, repair);
  if (out.empty()) return -1;
  const std::string done = log_line(out, "arena", "done: [^\n]*");
  std::smatch m;
  if (!std::regex_search(done, m, std::regex("\\(([0-9.]+) us per lock-step step\\)"))) {
    std::printf("| %s | %s |\n", title.c_str(), done.c_str());
    return -1;
  }
  return std::stod(m[1].str()) / 1e3;
}

void hop(const std::string& title, bool secured, int domain, const fs::path& dir) {
  LabBed bed("ea-lab-bench", {"arena", "brain"}, "delay=20ms", dir / "bed", 7091, 1);
  if (!bed.ok()) return;
  if (secured) {
    security::init_authority(dir / "pki");
    for (const char* lab : {"arena", "brain"})
      security::add_lab(
          dir / "pki", security::LabRequest{
                           .name = lab, .may_write = {"ethoarena/*"}, .may_read = {"ethoarena/*"}});
  }
  launch::Deployment d;
  d.max_participants = 10;
  for (const auto& l : bed.labs())
    d.labs.push_back({.name = l.name, .address = l.address, .interface = "wan0"});
  std::map<std::string, fs::path> config;
  for (const auto& l : d.labs) {
    config[l.name] = dir / (l.name + ".xml");
    std::ofstream(config[l.name]) << launch::cyclone_lab_config(
        d, l, secured ? security::cyclone_security_xml(dir / "pki", l.name) : std::string());
  }
  const auto env = [&](const std::string& lab) {
    return std::map<std::string, std::string>{{"CYCLONEDDS_URI", "file://" + config[lab].string()},
                                              {"ETHOARENA_DOMAIN", std::to_string(domain)}};
  };
  Process pong({"/usr/sbin/ip", "netns", "exec", bed.lab("arena").netns, Bin("ethoarena-pong")},
               env("arena"), dir, "pong");
  Process ping({"/usr/sbin/ip", "netns", "exec", bed.lab("brain").netns, Bin("ethoarena-ping"),
                "--param", "count=200", "--param", "json=true", "--run-for", "120"},
               env("brain"), dir, "ping");
  (void)ping.wait(std::chrono::seconds(150));
  (void)pong.stop();
  std::printf("| %s | %s |\n", title.c_str(), ping.out().c_str());
  std::fflush(stdout);
}

void lockstep_rows(const TempDir& tmp) {
  // Unsecured and secured alternate per RTT, so load drifts hit both alike.
  std::printf(
      "\n| lock-step, three labs | unsecured: ms per tick | beyond 0 ms, in RTTs | "
      "secured: ms per tick | beyond 0 ms, in RTTs |\n|---|---|---|---|---|\n");
  double base[2] = {0, 0};
  for (const int rtt : {0, 10, 40, 100}) {
    double tick[2];
    for (const int secured : {0, 1}) {
      tick[secured] =
          lockstep_tick_ms("lock-step", "delay=" + std::to_string(rtt / 2) + "ms", secured != 0,
                           secured != 0 ? 209 : 211,
                           tmp.path() / ("l" + std::to_string(rtt) + (secured != 0 ? "s" : "u")));
      if (rtt == 0) base[secured] = tick[secured];
    }
    const auto rtts = [&](int secured) {
      return rtt == 0 ? std::string("-")
                      : fmt::format("{:.2f}", (tick[secured] - base[secured]) / rtt);
    };
    std::printf("| %d ms RTT | %.1f | %s | %.1f | %s |\n", rtt, tick[0], rtts(0).c_str(), tick[1],
                rtts(1).c_str());
    std::fflush(stdout);
  }
}

void loss_rows(const TempDir& tmp) {
  // The conditions of SstLabs.SecuredLockstepOverTheWanGivesTheInProcessReport, with Cyclone's
  // default repair timing and with the labs' (launch::kWanRepairXml).
  std::printf(
      "\n| lock-step, secured, 40 ms RTT, 5 ms jitter, 2 %% loss | ms per tick | in RTTs "
      "|\n|---|---|---|\n");
  for (const bool repair : {false, true}) {
    const double t =
        lockstep_tick_ms("lock-step", "delay=20ms,jitter=5ms,loss=2%", true, 209,
                         tmp.path() / (repair ? "loss-repair" : "loss-default"), repair);
    std::printf("| %s | %.1f | %.2f |\n",
                repair ? "labs' repair timing (heartbeat 20 ms, NackDelay 10 ms)"
                       : "Cyclone's defaults (heartbeat 100 ms, NackDelay 100 ms)",
                t, t / 40);
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::set<std::string> parts(argv + 1, argv + argc);
  const auto want = [&](const char* part) { return parts.empty() || parts.count(part) != 0; };
  const TempDir tmp;
  const int domain = 205;
  if (want("hop") || want("realtime")) std::printf("| what | result | figure |\n|---|---|---|\n");
  if (want("hop")) {
    hop("one hop, ping -> pong, 20 ms each way, unsecured", false, domain, tmp.path() / "h1");
    hop("one hop, ping -> pong, 20 ms each way, secured", true, domain + 1, tmp.path() / "h2");
  }
  if (want("realtime")) {
    run_sst("real time, 40 ms RTT, unsecured", "delay=20ms", false, true, domain + 2,
            tmp.path() / "r1");
    run_sst("real time, 40 ms RTT, secured", "delay=20ms", true, true, domain + 3,
            tmp.path() / "r2");
  }
  if (want("lockstep")) lockstep_rows(tmp);
  if (want("loss")) loss_rows(tmp);
  return 0;
}
