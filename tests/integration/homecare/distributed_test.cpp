// The distributed home-care run: the processes of deploy/launch/homecare.yaml (monitor, resident,
// caregiver, brain, ultrasonic simulator → UDP → adapter, Pioneer bridge ↔ UDP ↔ robot simulator)
// on real DDS in lock-step. The reference is the in-process run (`ethoarena homecare run`), whose
// report the distributed one must reproduce byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>

#include "ethoarena/cli/homecare_distributed.hpp"
#include "ethoarena/homecare/incident.hpp"
#include "ethoarena/homecare/report.hpp"
#include "ethoarena/testing/process.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const auto dir = fs::path(::testing::TempDir()) / ("ethoarena_homecare_" + name);
  fs::remove_all(dir);
  return dir;
}

/// 150 simulated seconds of the night with one fall at 00:00:20: the alert is raised (~16 s),
/// escalates, the robot delivers it and the caregiver acknowledges within the run.
cli::DistributedHomecareOptions short_run(int domain, const fs::path& out) {
  cli::DistributedHomecareOptions o;
  o.run.scene_file = fs::path(ETHOARENA_SOURCE_DIR) / "scenes" / "homecare" / "apartment.home";
  o.run.model_file = fs::path(ETHOARENA_SOURCE_DIR) / "scenes" / "homecare" / "robot.model";
  o.run.seed = 1;
  o.run.duration_s = 150;
  o.run.scripted = false;
  o.run.incidents = {homecare::parse_incident("fall@1:00:00:20")};
  o.out = out;
  o.domain = domain;
  o.bin_dir = ETHOARENA_BIN_DIR;
  o.launch_file = fs::path(ETHOARENA_SOURCE_DIR) / "deploy" / "launch" / "homecare.yaml";
  o.quiet = true;
  return o;
}

TEST(DistributedHomecare, LockstepRunGivesTheInProcessReport) {
  const fs::path dir = fresh_dir("lockstep");
  const auto options = short_run(150, dir / "distributed");
  homecare::MonitoringRun in_process(options.run);
  homecare::write_report(in_process.run(), dir / "inprocess", {});

  const auto result = cli::run_distributed_homecare(options);
  ASSERT_EQ(result.exit_code, 0) << (result.failures.empty() ? "" : result.failures.front())
                                 << "; logs in " << (dir / "distributed" / "logs");
  EXPECT_TRUE(result.report);
  const std::string report = read_file(dir / "distributed" / "report.json");
  EXPECT_EQ(report, read_file(dir / "inprocess" / "report.json"));
  for (const char* f :
       {"report.txt", "timeline.csv", "day1.svg", "plan.svg", "latency.svg", "positioning.svg"}) {
    EXPECT_EQ(read_file(dir / "distributed" / f), read_file(dir / "inprocess" / f)) << f;
  }
  // Not an empty equality: the fall was detected and delivered, the beacons gave fixes.
  EXPECT_NE(report.find("\"detected\": true"), std::string::npos) << report;
  EXPECT_NE(report.find("\"delivered\": true"), std::string::npos) << report;
  EXPECT_NE(report.find("\"duration_s\": 150"), std::string::npos);
  EXPECT_EQ(report.find("\"fixes\": 0,"), std::string::npos);
  // Every process left its log; the adapter's says how many frames came over UDP: one per step
  // (10 Hz), the last step's too, which no later step trilaterates (the report counts 1499).
  const std::string adapter = read_file(dir / "distributed" / "logs" / "ultrasonic_adapter.log");
  EXPECT_NE(adapter.find("1500 datagrams: 1500 frames accepted, 0 malformed"), std::string::npos)
      << adapter;
  EXPECT_TRUE(fs::exists(dir / "distributed" / "logs" / "monitor.log"));
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

/// `ethoarena homecare incident KIND …` as its own process on the run's domain.
ExitStatus send_incident(const fs::path& dir, const std::string& label,
                         std::vector<std::string> args) {
  args.insert(args.begin(), {Bin("ethoarena"), "homecare", "incident"});
  for (const char* a : {"--domain", "85", "--wait", "30"})
    args.emplace_back(a);
  Process p(std::move(args), {{"CYCLONEDDS_URI", LoopbackUri()}}, dir, label);
  const auto status = p.wait(std::chrono::seconds(60));
  EXPECT_TRUE(status.has_value()) << label;
  return status.value_or(ExitStatus{});
}

// Real time at 50 x: no scripted incident; an operator's fall, sent by another process while the
// run goes, is taken by the resident, alerted and delivered to the caregiver; a wander into a zone
// the apartment does not have is rejected (logged, counted) and the run goes on.
TEST(DistributedHomecare, RealtimeRunTakesALiveIncidentCommand) {
  const fs::path dir = fresh_dir("realtime");
  fs::create_directories(dir);
  auto options = short_run(85, dir / "run");
  options.run.incidents.clear();
  options.run.duration_s = 200;
  options.speed = 50;
  auto run = std::async(std::launch::async, [&] { return cli::run_distributed_homecare(options); });
  // Each waits for the resident's reader and for its acknowledgement of the command.
  const ExitStatus bad = send_incident(dir, "bad", {"wander", "--zone", "nowhere"});
  const ExitStatus fall = send_incident(dir, "fall", {"fall"});
  const auto result = run.get();
  ASSERT_EQ(result.exit_code, 0) << (result.failures.empty() ? "" : result.failures.front())
                                 << "; logs in " << (dir / "run" / "logs");
  EXPECT_TRUE(bad.exited && bad.code == 0) << read_file(dir / "bad.err");
  EXPECT_TRUE(fall.exited && fall.code == 0) << read_file(dir / "fall.err");
  // The run kept the wall clock (200 s at 50 x: 4 s, plus the start) and wrote its report.
  EXPECT_GE(result.wall_s, 4.0);
  const std::string report = read_file(dir / "run" / "report.json");
  EXPECT_EQ(count(report, "\"kind\": \"fall\""), 1U) << report;
  EXPECT_EQ(count(report, "\"kind\": \"wander\""), 0U) << report;
  EXPECT_NE(report.find("\"detected\": true"), std::string::npos) << report;
  EXPECT_NE(report.find("\"delivered\": true"), std::string::npos) << report;
  const std::string resident = read_file(dir / "run" / "logs" / "resident.log");
  EXPECT_NE(resident.find("no forbidden zone 'nowhere'"), std::string::npos) << resident;
  EXPECT_NE(resident.find("incident commands: 1 taken, 1 rejected"), std::string::npos) << resident;
  const std::string monitor = read_file(dir / "run" / "logs" / "monitor.log");
  EXPECT_NE(monitor.find("real time, 50 x"), std::string::npos) << monitor;
}

TEST(DistributedHomecare, BadModelFailsTheRunAtStartWithItsOwnError) {
  const fs::path dir = fresh_dir("bad_model");
  fs::create_directories(dir);
  const fs::path model = dir / "broken.model";
  std::ofstream(model) << "state ResidentNeedsHelp level\nthis is no statement\n";
  auto options = short_run(151, dir / "out");
  options.run.model_file = model;
  const auto result = cli::run_distributed_homecare(options);
  EXPECT_EQ(result.exit_code, 65);
  EXPECT_FALSE(result.report);
  ASSERT_FALSE(result.failures.empty());
  EXPECT_NE(result.failures.back().find("broken.model"), std::string::npos)
      << result.failures.back();
  EXPECT_FALSE(fs::exists(dir / "out" / "report.json"));
}

}  // namespace
}  // namespace ethoarena::testing
