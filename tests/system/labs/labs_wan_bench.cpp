// labs_wan_bench: the labs' numbers of docs/perf.md ("Labs across a WAN"), on the WAN test bed
// (needs root; run it in a private network namespace holding the netns lock):
//   flock /tmp/ethoarena-netns.lock unshare -n sh -c 'ip link set lo up &&
//   build/bin/labs_wan_bench'
// 1. one-way latency per hop across two labs (ethoarena-ping → ethoarena-pong, 20 Hz, 200 samples)
//    at 40 ms RTT, unsecured then secured;
// 2. real-time sense → decide → act of the distributed SST over three labs at 40 ms RTT, unsecured
//    then secured, from the arena's own log (brief.scenario, 210 steps);
// 3. lock-step wall time per tick over three secured labs at 10, 40 and 100 ms RTT.
// No loss or jitter: the numbers are the delay's. Domains 205-209.
#include <gtest/gtest.h>  // ::testing::TempDir for the shared test helpers

#include <cstdio>
#include <regex>

#include "sst_labs.hpp"

namespace {
using namespace ethoarena;
using namespace ethoarena::testing;
namespace fs = std::filesystem;

std::string arena_line(const fs::path& out, const std::string& pattern) {
  const std::string log = read_file(out / "logs" / "arena.log");
  std::smatch m;
  if (std::regex_search(log, m, std::regex(pattern))) return m.str(0);
  return "(no line '" + pattern + "' in arena.log)";
}

void run_sst(const std::string& title, const std::string& wan, bool secured, bool realtime,
             int domain, const fs::path& dir) {
  LabBed bed("ea-lab-bench", {"arena", "brain", "devices"}, wan, dir / "bed", 7090, 1);
  if (!bed.ok()) {
    std::printf("%s: %s\n", title.c_str(), bed.error().c_str());
    return;
  }
  if (secured) make_lab_pki(dir / "pki");
  auto o = labs_options(bed, domain, dir / "run", secured ? dir / "pki" : fs::path());
  o.realtime = realtime;
  const auto r = cli::run_distributed_sst(o);
  std::printf("| %s | exit %d, %.1f s wall | %s |\n", title.c_str(), r.exit_code, r.wall_s,
              realtime ? arena_line(o.out, "sense-decide-act latency[^\n]*").c_str()
                       : arena_line(o.out, "done: [^\n]*").c_str());
  std::fflush(stdout);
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

}  // namespace

int main() {
  const TempDir tmp;
  int domain = 205;
  std::printf("| what | result | figure |\n|---|---|---|\n");
  hop("one hop, ping -> pong, 20 ms each way, unsecured", false, domain++, tmp.path() / "h1");
  hop("one hop, ping -> pong, 20 ms each way, secured", true, domain++, tmp.path() / "h2");
  run_sst("real time, 40 ms RTT, unsecured", "delay=20ms", false, true, domain++,
          tmp.path() / "r1");
  run_sst("real time, 40 ms RTT, secured", "delay=20ms", true, true, domain++, tmp.path() / "r2");
  for (const int rtt : {10, 40, 100}) {
    run_sst("lock-step, " + std::to_string(rtt) + " ms RTT, secured",
            "delay=" + std::to_string(rtt / 2) + "ms", true, false, 209,
            tmp.path() / ("l" + std::to_string(rtt)));
  }
  return 0;
}
