// Record a distributed lock-step run (the observer's inputs and the clock) on domain 83, replay the
// recording in lock-step on domain 84 into a fresh observer process: it writes the same report,
// byte for byte, because the replay re-issues the recorded ticks and releases each sample where
// the recorded run published it.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "ethoarena/system/recorder.hpp"
#include "ethoarena/testing/process.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr int kRunDomain = 83;
constexpr int kReplayDomain = 84;

TEST(Replay, LockstepReplayGivesAFreshObserverTheRecordedReport) {
  const fs::path dir = fresh_dir("replay_lockstep");
  auto options = standard_options(kRunDomain, dir / "recorded");
  options.seed = 5;
  options.frames = false;
  options.frame_rate = 0;
  const fs::path file = dir / "run.rec";
  std::uint64_t recorded = 0;
  {
    // The recorder joins before the components start, so it sees every sample of the run.
    const auto p = test_participant(kRunDomain);
    system::Recorder recorder(
        p, {sst_dds::topics::kWorld, sst_dds::topics::kDogState, sst_dds::topics::kDogInfo,
            runtime::topics::kClockTick, runtime::topics::kClockAck});
    std::thread worker([&] { recorded = recorder.record(file, Clock::now() + 300s); });
    system::SstLaunch launch(options);
    launch.start();
    const auto result = launch.wait(300s);
    recorder.request_stop();
    worker.join();
    ASSERT_EQ(result.exit_code, 0) << (result.failures.empty() ? "" : result.failures.front());
  }
  const system::Recording rec = system::read_recording(file);
  ASSERT_EQ(rec.samples.size(), recorded);
  std::uint64_t ticks = 0;
  for (const auto& s : rec.samples) {
    if (rec.topics[s.topic].name == runtime::topics::kClockTick && s.valid_data) ++ticks;
  }
  EXPECT_GT(ticks, 8000U);  // 840 s at 0.1 s, plus the initial and final ticks

  // A fresh observer, as sst.yaml starts it, on a domain where nothing but the replay runs.
  const TempDir logs;
  const fs::path replayed = dir / "replayed";
  Process observer(
      {Bin("ethoarena-observer"), "--name", "observer", "--clock", "lockstep", "--param", "seed=5",
       "--param", "scenario=" + options.scenario, "--param", "out=" + replayed.string()},
      {{"ETHOARENA_DOMAIN", std::to_string(kReplayDomain)}, {"CYCLONEDDS_URI", LoopbackUri()}},
      logs.path(), "observer");
  const auto p = test_participant(kReplayDomain);
  system::Replayer replayer(p, rec);
  const auto stats = replayer.run({.lockstep = true, .wait_for = {"observer"}});
  EXPECT_EQ(stats.ticks, ticks);
  const auto st = observer.wait(60s);
  ASSERT_TRUE(st) << observer.err();
  EXPECT_EQ(st->code, 0) << observer.err();
  for (const char* f :
       {"report.json", "report.txt", "timeline.csv", "plan_view.svg", "states.svg"}) {
    EXPECT_EQ(read_file(replayed / f), read_file(dir / "recorded" / f)) << f;
  }
  EXPECT_EQ(observer.err().find("warning"), std::string::npos) << observer.err();
}

}  // namespace
}  // namespace ethoarena::testing
