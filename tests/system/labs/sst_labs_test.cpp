// The distributed SST over three labs (arena + observer; dog brain; owner, stranger and toy)
// joined by the WAN router at 40 ms round trip (20 ms ± 5 ms each way) and 2 % loss each way,
// secured with DDS Security (certificates from components/framework/security), each lab on the
// unicast Cyclone configuration its labs section gives it (tests/data/labs/brief.scenario, 21 s):
// - lock-step: report.json byte for byte the in-process one (domain 200);
// - real time: the run completes with its 210 steps, every episode's figures within the
//   tolerances of docs/labs.md of the in-process run (domain 201).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "sst_labs.hpp"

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
  LabBed bed("ea-lab-rt", {"arena", "brain", "devices"}, kWan, dir, 7082, 6);
  if (!bed.ok()) GTEST_SKIP() << bed.error();
  make_lab_pki(dir / "pki");
  auto o = labs_options(bed, 201, dir / "run", dir / "pki");
  o.realtime = true;
  const auto result = cli::run_distributed_sst(o);
  std::printf("real time over the WAN: %.1f s wall\n", result.wall_s);
  ASSERT_EQ(result.exit_code, 0) << (result.failures.empty() ? "" : result.failures.front());
  const auto wan = nlohmann::json::parse(read_file(o.out / "report.json"));
  const auto ref = nlohmann::json::parse(in_process_report(o, dir / "inprocess"));
  EXPECT_FALSE(wan.contains("degraded"));
  ASSERT_EQ(wan["episodes"].size(), ref["episodes"].size());
  // docs/labs.md, "Tolerances": per episode, every activity class within 0.5 s of the in-process
  // run (episodes of 3 s), the classes summing to the episode; the same people present.
  for (std::size_t e = 0; e < ref["episodes"].size(); ++e) {
    const auto& a = wan["episodes"][e];
    const auto& b = ref["episodes"][e];
    EXPECT_EQ(a["present"], b["present"]) << "episode " << e + 1;
    double sum = 0.0;
    for (const auto& [name, seconds] : b["seconds"].items()) {
      const double got = a["seconds"][name].get<double>();
      sum += got;
      EXPECT_NEAR(got, seconds.get<double>(), 0.5) << "episode " << e + 1 << " " << name;
      std::printf("episode %zu %-9s in-process %.1f s, over the WAN %.1f s\n", e + 1,
                  name.c_str(), seconds.get<double>(), got);
    }
    EXPECT_NEAR(sum, b["duration_s"].get<double>(), 0.15) << "episode " << e + 1;
  }
}

}  // namespace
}  // namespace ethoarena::testing
