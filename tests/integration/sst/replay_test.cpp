// Record a distributed lock-step run (the observer's inputs and the clock) on domain 83, replay the
// recording in lock-step on domain 84 into a fresh observer process: it writes the same report,
// byte for byte, because the replay re-issues the recorded ticks and releases each sample where
// the recorded run published it.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/recording/recordable.hpp"
#include "ethoarena/recording/recorder.hpp"
#include "ethoarena/recording/replayer.hpp"
#include "ethoarena/runtime/clock.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "ethoarena/testing/process.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr int kRunDomain = 83;
constexpr int kReplayDomain = 84;

// deploy/launch/sst.yaml with the recorder as one more lock-step participant of the arena: the
// run does not start before the recorder is in it, so the recording holds it from the first tick.
fs::path launch_file_with_recorder(const fs::path& dir) {
  const fs::path original = fs::path(ETHOARENA_SOURCE_DIR) / "deploy" / "launch" / "sst.yaml";
  YAML::Node root = YAML::LoadFile(original.string());
  root["dds_config"] = (original.parent_path() / root["dds_config"].as<std::string>()).string();
  for (auto c : root["components"]) {
    if (c["name"].as<std::string>() == "arena")
      c["params"]["participants"] = "dog_brain,owner,stranger,observer,recorder";
  }
  YAML::Emitter out;
  out << root;
  const fs::path file = dir / "sst_recorded.yaml";
  write_file_atomically(file, out.c_str());
  return file;
}

TEST(Replay, LockstepReplayGivesAFreshObserverTheRecordedReport) {
  const fs::path dir = fresh_dir("replay_lockstep");
  fs::create_directories(dir);
  auto options = standard_options(kRunDomain, dir / "recorded");
  options.scene.seed = 5;
  options.frames = false;
  options.frame_rate = 0;
  options.launch_file = launch_file_with_recorder(dir);
  const fs::path file = dir / "run.rec";
  std::uint64_t recorded = 0;
  {
    const auto p = test_participant(kRunDomain);
    recording::Recorder recorder(
        p, {sst_dds::topics::world.name, sst_dds::topics::dog_state.name, sst_dds::topics::dog_info.name,
            runtime::topics::clock_tick.name, runtime::topics::clock_ack.name});
    std::thread worker([&] { recorded = recorder.record(file, Clock::now() + 300s); });
    cli::SstLaunch launch(options);
    launch.start();
    // Joins the lock-step once it hears every writer it records (the arena's world and ticks,
    // the brain's state and info, the ack writers of brain, owner, stranger and observer), and
    // answers each tick at once.
    std::thread client([&] {
      if (!recorder.wait_for_writers({{sst_dds::topics::world.name, 1},
                                      {sst_dds::topics::dog_state.name, 1},
                                      {sst_dds::topics::dog_info.name, 1},
                                      {runtime::topics::clock_tick.name, 1},
                                      {runtime::topics::clock_ack.name, 4}},
                                     60s)) {
        ADD_FAILURE() << "the recorder did not hear every writer";
        return;
      }
      // Answers tick N once it holds what the run wrote before it (world updates, dog states,
      // the acks, a few in flight): the writers keep only the last few samples, so a recorder
      // that answered at once could fall further behind than their history when a loopback
      // datagram is lost and waits for its retransmission. Acks per tick: the observer's and
      // this recorder's own (the brain's command and the devices' intents are their acks,
      // docs/runtime.md, "Answers are acks"); waiting for more would stall the run until the
      // others' deferred acks come, 20 ms per tick.
      runtime::LockstepClient lockstep(p, "recorder");
      while (const auto tick = lockstep.wait_tick(30s)) {
        const std::uint64_t behind = tick->seq > 3 ? tick->seq - 3 : 0;
        if (!recorder.wait_for_topic_samples(sst_dds::topics::world.name, behind, 30s) ||
            !recorder.wait_for_topic_samples(sst_dds::topics::dog_state.name,
                                             behind > 1 ? behind - 1 : 0, 30s) ||
            !recorder.wait_for_topic_samples(runtime::topics::clock_ack.name, 2 * behind, 30s)) {
          ADD_FAILURE() << "the recorder fell behind at tick " << tick->seq;
          return;
        }
        lockstep.ack(*tick);
        if (tick->last) break;
      }
    });
    const auto result = launch.wait(300s);
    client.join();
    recorder.request_stop();
    worker.join();
    ASSERT_EQ(result.exit_code, 0) << (result.failures.empty() ? "" : result.failures.front());
  }
  const recording::Recording rec = recording::read_recording(file);
  ASSERT_EQ(rec.samples.size(), recorded);
  std::map<std::string, std::uint64_t> valid;
  for (const auto& s : rec.samples) {
    if (s.valid_data) ++valid[rec.topics[s.topic].name];
  }
  // Everything the observer codes: an update per tick (840 s at 0.1 s, plus the initial and final
  // ticks), the dog's state per step, its info.
  const std::uint64_t ticks = valid[runtime::topics::clock_tick.name];
  EXPECT_GE(ticks, 8402U);
  EXPECT_GE(valid[sst_dds::topics::world.name], 8402U);
  EXPECT_GE(valid[sst_dds::topics::dog_state.name], 8400U);
  EXPECT_GE(valid[sst_dds::topics::dog_info.name], 1U);

  // A fresh observer, as sst.yaml starts it, on a domain where nothing but the replay runs.
  const TempDir logs;
  const fs::path replayed = dir / "replayed";
  Process observer(
      {Bin("ethoarena-observer"), "--name", "observer", "--clock", "lockstep", "--param", "seed=5",
       "--param", "scenario=" + options.scene.scenario, "--param", "out=" + replayed.string()},
      {{"ETHOARENA_DOMAIN", std::to_string(kReplayDomain)}, {"CYCLONEDDS_URI", LoopbackUri()}},
      logs.path(), "observer");
  const auto p = test_participant(kReplayDomain);
  recording::Replayer replayer(p, rec);
  const auto stats = replayer.run({.lockstep = true, .wait_for = {"observer"}});
  EXPECT_EQ(stats.ticks, ticks);
  EXPECT_TRUE(stats.unmatched.empty()) << fmt::format("{}", fmt::join(stats.unmatched, ", "));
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
