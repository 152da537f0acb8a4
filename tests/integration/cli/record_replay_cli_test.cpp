// `ethoarena record` and `ethoarena replay` as a user runs them (DDS domain 181, loopback): the
// file is written when the recording ends — also on SIGTERM —, replays, and bad input is refused
// with the place and what was expected.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "ethoarena/testing/process.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class RecordReplayCli : public ::testing::Test {
 protected:
  std::unique_ptr<Process> Start(std::vector<std::string> args, const std::string& label) {
    return std::make_unique<Process>(
        std::move(args),
        std::map<std::string, std::string>{{"ETHOARENA_DOMAIN", "181"},
                                           {"CYCLONEDDS_URI", LoopbackUri()}},
        dir_.path(), label);
  }
  std::unique_ptr<Process> Cli(std::vector<std::string> args, const std::string& label) {
    args.insert(args.begin(), Bin("ethoarena"));
    return Start(std::move(args), label);
  }
  // Waits for `text` on the process's stderr (it is a file; the process appends to it).
  static bool WaitForErr(const Process& p, const std::string& text, std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (p.err().find(text) == std::string::npos) {
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(10ms);  // polling a log file: there is no event to wait on
    }
    return true;
  }
  fs::path Path(const std::string& name) const { return dir_.path() / name; }
  TempDir dir_;
};

TEST_F(RecordReplayCli, SigtermEndsTheRecordingCleanlyAndTheFileIsWritten) {
  auto record =
      Cli({"record", "-t", "ethoarena/clock/tick", "--out", Path("tick.rec").string()}, "record");
  ASSERT_TRUE(WaitForErr(*record, "until SIGINT/SIGTERM", 30s)) << record->output();
  record->signal(SIGTERM);
  const auto st = record->wait(20s);
  ASSERT_TRUE(st);
  EXPECT_TRUE(st->exited) << "killed by signal " << st->code;
  EXPECT_EQ(st->code, 0) << record->output();
  EXPECT_NE(record->out().find("recorded 0 samples"), std::string::npos) << record->output();
  EXPECT_TRUE(fs::exists(Path("tick.rec")));
  auto replay = Cli({"replay", Path("tick.rec").string(), "--rate", "0"}, "replay");
  const auto rs = replay->wait(30s);
  ASSERT_TRUE(rs);
  EXPECT_EQ(rs->code, 0) << replay->output();
  EXPECT_NE(replay->out().find("replayed 0 samples"), std::string::npos) << replay->output();
}

TEST_F(RecordReplayCli, RecordsAComponentsHeartbeatAndReplaysIt) {
  auto pong = Start({Bin("ethoarena-pong"), "--name", "pong"}, "pong");
  auto record = Cli(
      {"record", "-t", "ethoarena/heartbeat", "--out", Path("hb.rec").string(), "--duration", "4"},
      "record");
  const auto st = record->wait(60s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 0) << record->output();
  // pong sends a heartbeat every 0.5 s: a few seconds hold several.
  const std::string out = record->out();
  const auto n = out.find("recorded ");
  ASSERT_NE(n, std::string::npos) << out;
  EXPECT_GE(std::stoul(out.substr(n + 9)), 2UL) << out;
  auto replay = Cli({"replay", Path("hb.rec").string(), "--rate", "0"}, "replay");
  const auto rs = replay->wait(30s);
  ASSERT_TRUE(rs);
  EXPECT_EQ(rs->code, 0) << replay->output();
  EXPECT_NE(replay->out().find("replayed " + out.substr(n + 9, out.find(' ', n + 9) - n - 9) +
                               " samples"),
            std::string::npos)
      << replay->output();
  // No clock in this recording: a lock-step replay is refused before anything is sent.
  auto lockstep = Cli({"replay", Path("hb.rec").string(), "--lockstep"}, "lockstep");
  const auto ls = lockstep->wait(30s);
  ASSERT_TRUE(ls);
  EXPECT_EQ(ls->code, 2) << lockstep->output();
  EXPECT_NE(lockstep->err().find("lock-step replay needs ethoarena/clock/tick and "
                                 "ethoarena/clock/ack in the recording"),
            std::string::npos)
      << lockstep->output();
}

TEST_F(RecordReplayCli, DamagedRecordingIsRefusedWithItsOffset) {
  std::ofstream(Path("bad.rec")) << "this is not a recording";
  auto replay = Cli({"replay", Path("bad.rec").string()}, "replay");
  const auto st = replay->wait(30s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 65) << replay->output();
  EXPECT_NE(replay->err().find(Path("bad.rec").string() + ": offset 0: "), std::string::npos)
      << replay->output();
  EXPECT_EQ(replay->out().find("replayed"), std::string::npos);
}

TEST_F(RecordReplayCli, UnknownTopicIsRefusedNamingTheRecordableOnes) {
  auto record = Cli(
      {"record", "-t", "ethoarena/nonesuch", "--out", Path("x.rec").string(), "--duration", "1"},
      "record");
  const auto st = record->wait(30s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 65) << record->output();
  EXPECT_NE(record->err().find("unknown topic 'ethoarena/nonesuch' (recordable: "),
            std::string::npos)
      << record->output();
  EXPECT_NE(record->err().find("ethoarena/clock/tick"), std::string::npos);
  EXPECT_FALSE(fs::exists(Path("x.rec")));
}

}  // namespace
}  // namespace ethoarena::testing
