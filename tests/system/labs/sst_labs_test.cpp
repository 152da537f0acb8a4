// The distributed SST over three labs (arena + observer; dog brain; owner, stranger and toy)
// joined by the WAN router at 40 ms round trip (20 ms ± 5 ms each way) and 2 % loss each way,
// secured with DDS Security (certificates from components/framework/security), each lab on the
// unicast Cyclone configuration its labs section gives it (tests/data/labs/brief.scenario, 21 s):
// - lock-step: report.json byte for byte the in-process one (domain 200);
// - real time: the run completes, its figures within the tolerances of docs/labs.md of the
//   in-process run, and a recorder in a fourth, read-only lab ("remote") receives every
//   world update from its first to the last, none missing despite the loss (domain 201);
// - partition: the device lab cut off for 6 s and healed: the run continues to its report, which
//   marks the devices' outage (degraded, exit 1) and their return (domain 204).
#include "sst_labs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "ethoarena/launch/labs.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;
constexpr const char* kWan = "delay=20ms,jitter=5ms,loss=2%";

TEST(SstLabs, SecuredLockstepOverTheWanGivesTheInProcessReport) {
  const fs::path dir = fresh_dir("labs_lockstep");
  LabBed bed("ea-lab-ls", {"arena", "brain", "devices"}, kWan, dir, 7081, 5);
  if (!bed.ok()) GTEST_SKIP() << bed.error();
  make_lab_pki(dir / "pki");
  const auto o = labs_options(bed, 200, dir / "run", dir / "pki");
  const auto result = cli::run_distributed_sst(o);
  std::printf("lock-step over the WAN: %.1f s wall for 210 ticks; router %s\n", result.wall_s,
              bed.ctl("stats").value_or("?").c_str());
  ASSERT_EQ(result.exit_code, 0) << (result.failures.empty() ? "" : result.failures.front());
  EXPECT_EQ(read_file(o.out / "report.json"), in_process_report(o, dir / "inprocess"));
  // The loss really happened (and was repaired by DDS's reliability).
  const auto s = nlohmann::json::parse(bed.ctl("stats").value_or("{}"));
  EXPECT_GT(s["total"]["lost"].get<int>(), 0);
}

TEST(SstLabs, SecuredRealtimeOverTheWanStaysWithinTolerance) {
  const fs::path dir = fresh_dir("labs_realtime");
  LabBed bed("ea-lab-rt", {"arena", "brain", "devices", "remote"}, kWan, dir, 7082, 6);
  if (!bed.ok()) GTEST_SKIP() << bed.error();
  make_lab_pki(dir / "pki");
  security::add_lab(
      dir / "pki",
      security::LabRequest{.name = "remote", .may_write = {}, .may_read = {"ethoarena/*"}});
  auto o = labs_options(bed, 201, dir / "run", dir / "pki");
  o.realtime = true;
  // The remote lab: every lab's address as a peer, its own read-only certificate.
  launch::Deployment all;
  all.max_participants = 10;
  for (const auto& l : bed.labs())
    all.labs.push_back({.name = l.name, .address = l.address, .interface = "wan0"});
  const fs::path remote_config = dir / "remote.xml";
  std::ofstream(remote_config) << launch::cyclone_lab_config(
      all, *all.lab("remote"), security::cyclone_security_xml(dir / "pki", "remote"));
  Process recorder(
      {"/usr/sbin/ip", "netns", "exec", bed.lab("remote").netns, Bin("ethoarena-lab-agent"),
       "--domain", "201", "--read-world", "--seconds", "240"},
      {{"CYCLONEDDS_URI", "file://" + remote_config.string()}}, dir, "recorder");
  const auto result = cli::run_distributed_sst(o);
  std::printf("real time over the WAN: %.1f s wall\n", result.wall_s);
  recorder.signal(SIGTERM);
  ASSERT_TRUE(recorder.wait(std::chrono::seconds(20)));
  ASSERT_EQ(result.exit_code, 0) << (result.failures.empty() ? "" : result.failures.front());
  // Every world update from the recorder's first on reached the remote lab: the step sequence
  // has no gap despite the loss, and it runs to the end. (Where it starts depends on when secure
  // discovery matched it with the arena: at match it gets the world's last 8 updates, which are
  // transient-local; a real-time arena does not wait for recorders.)
  const auto rec = nlohmann::json::parse(recorder.out());
  std::printf("remote recorder: %s\n", rec.dump().c_str());
  ASSERT_TRUE(rec.contains("world")) << recorder.output();
  EXPECT_EQ(rec["world"]["missing"].get<int>(), 0);
  EXPECT_GE(rec["world"]["distinct"].get<int>(), 150);
  EXPECT_GE(rec["world"]["last"].get<int>(), 209);
  // The labs file's command_wait (0.9 of a step) covers the 40 ms round trip: the dog acts on the
  // answer to the step's own view except where the loss delayed the view or the answer (2 % each
  // way); with half a step it missed about half of them.
  const std::string arena_log = read_file(o.out / "logs" / "arena.log");
  const auto late = arena_log.find(" real-time steps acted on an older command");
  ASSERT_NE(late, std::string::npos) << arena_log;
  const auto line = arena_log.rfind('\n', late);
  int late_steps = -1;
  int steps = -1;
  ASSERT_EQ(std::sscanf(arena_log.c_str() + (line == std::string::npos ? 0 : line + 1),
                        "[arena] %d of %d", &late_steps, &steps),
            2)
      << arena_log;
  std::printf("steps on an older command: %d of %d\n", late_steps, steps);
  EXPECT_EQ(steps, 210);
  EXPECT_LE(late_steps, steps / 5);
  const auto wan = nlohmann::json::parse(read_file(o.out / "report.json"));
  const auto ref = nlohmann::json::parse(in_process_report(o, dir / "inprocess"));
  EXPECT_FALSE(wan.contains("degraded"));
  ASSERT_EQ(wan["episodes"].size(), ref["episodes"].size());
  // docs/labs.md, "Tolerances": a real-time run is not deterministic (where a step's command comes
  // late the dog acts on the one before), so the dog's path may drift; what must hold: the same
  // seven episodes with the same people present, each episode's classes summing to its length, and
  // every activity class summed over the run within 25 % of the run's length (5.25 s of 21 s) of
  // the in-process run.
  std::map<std::string, double> wan_total;
  std::map<std::string, double> ref_total;
  for (std::size_t e = 0; e < ref["episodes"].size(); ++e) {
    const auto& a = wan["episodes"][e];
    const auto& b = ref["episodes"][e];
    EXPECT_EQ(a["present"], b["present"]) << "episode " << e + 1;
    double sum = 0.0;
    for (const auto& [name, seconds] : b["seconds"].items()) {
      const double got = a["seconds"][name].get<double>();
      sum += got;
      wan_total[name] += got;
      ref_total[name] += seconds.get<double>();
    }
    EXPECT_NEAR(sum, b["duration_s"].get<double>(), 0.15) << "episode " << e + 1;
  }
  for (const auto& [name, seconds] : ref_total) {
    std::printf("%-9s in-process %.1f s, over the WAN %.1f s\n", name.c_str(), seconds,
                wan_total[name]);
    EXPECT_NEAR(wan_total[name], seconds, 0.25 * 21.0) << name;
  }
}

TEST(SstLabs, PartitionedDeviceLabReturnsAndTheReportMarksTheOutage) {
  const fs::path dir = fresh_dir("labs_partition");
  LabBed bed("ea-lab-pt", {"arena", "brain", "devices"}, kWan, dir, 7084, 8);
  if (!bed.ok()) GTEST_SKIP() << bed.error();
  make_lab_pki(dir / "pki");
  auto o = labs_options(bed, 204, dir / "run", dir / "pki");
  o.realtime = true;
  // A reader of the world in the arena lab (this process, entering its namespace), with a
  // read-only certificate of its own: the test sees when the run is under way.
  security::add_lab(dir / "pki",
                    security::LabRequest{.name = "watcher", .may_read = {"ethoarena/*"}});
  launch::Deployment labs;
  labs.max_participants = 10;
  for (const auto& l : bed.labs())
    labs.labs.push_back({.name = l.name, .address = l.address, .interface = "wan0"});
  std::optional<runtime::Participant> watcher;
  in_netns(bed.lab("arena").netns, [&] {
    watcher.emplace(runtime::DomainOptions{
        .domain_id = 204,
        .config = launch::cyclone_lab_config(
            labs, *labs.lab("arena"), security::cyclone_security_xml(dir / "pki", "watcher"))});
  });
  const runtime::Reader<sst_dds::WorldUpdate> world(*watcher, sst_dds::topics::world);
  cli::SstLaunch launch(o);
  launch.start();
  // Five simulated seconds into the run, cut the device lab off for six seconds: more than the
  // five heartbeat periods after which a component counts as lost.
  bool under_way = false;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(90);
  while (!under_way && std::chrono::steady_clock::now() < until) {
    (void)launch.launcher().supervise(std::chrono::milliseconds(50));
    for (const auto& u : world.take(64))
      if (u.valid() && u->has_decision && u->decision.step >= 50) under_way = true;
    if (!under_way) (void)world.wait_for_data(std::chrono::milliseconds(200));
  }
  ASSERT_TRUE(under_way) << "no world update of step 50 seen";
  ASSERT_EQ(bed.ctl("cut devices").value_or(""), "ok");
  const auto healed_at = std::chrono::steady_clock::now() + std::chrono::seconds(6);
  while (std::chrono::steady_clock::now() < healed_at)
    (void)launch.launcher().supervise(std::chrono::milliseconds(200));
  ASSERT_EQ(bed.ctl("heal devices").value_or(""), "ok");
  const auto result = launch.wait(std::chrono::seconds(120));
  // The run went on to its report; the outage is in it and makes the exit code 1.
  ASSERT_TRUE(result.report) << (result.failures.empty() ? "" : result.failures.front());
  EXPECT_EQ(result.exit_code, 1);
  const auto report = nlohmann::json::parse(read_file(o.out / "report.json"));
  ASSERT_TRUE(report.contains("degraded")) << report.dump().substr(0, 400);
  std::printf("degraded: %s\n", report["degraded"].dump().c_str());
  std::set<std::string> lost;
  for (const auto& d : report["degraded"]["components"]) {
    lost.insert(d["component"].get<std::string>());
    // Lost from its last heartbeat before the cut (at step 50, 5 s; heartbeats come once a
    // second) for about the cut's length, and back afterwards.
    EXPECT_EQ(d["until"], "back") << d.dump();
    EXPECT_GE(d["from"]["sim_s"].get<double>(), 3.5) << d.dump();
    const double away = d["to"]["sim_s"].get<double>() - d["from"]["sim_s"].get<double>();
    EXPECT_GT(away, 4.0) << d.dump();
    EXPECT_LT(away, 9.0) << d.dump();
  }
  for (const char* device : {"owner", "stranger", "toy"})
    EXPECT_EQ(lost.count(device), 1U) << device << " not marked: " << report["degraded"].dump();
  EXPECT_EQ(lost.count("dog_brain"), 0U);
  EXPECT_EQ(lost.count("arena"), 0U);
}

}  // namespace
}  // namespace ethoarena::testing
