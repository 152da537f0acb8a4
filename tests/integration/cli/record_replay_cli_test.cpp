// `ethoarena record` and `ethoarena replay` as a user runs them (DDS domains 181, 185–187,
// loopback): the file is completed when the recording ends — also on SIGTERM —, a SIGKILLed
// recorder leaves a file that replays up to its last flush, an existing --out is kept, a
// far-future reception time does not stall a replay, and bad input is refused with the place and
// what was expected.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/recording/format.hpp"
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
        std::map<std::string, std::string>{{"ETHOARENA_DOMAIN", domain_},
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
  std::string domain_ = "181";  ///< tests that run a publisher use one of their own (185–187)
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

// The count after `prefix` in `text` at its last occurrence (0 if none).
unsigned long CountAfterLast(const std::string& text, const std::string& prefix) {
  const auto at = text.rfind(prefix);
  return at == std::string::npos ? 0 : std::stoul(text.substr(at + prefix.size()));
}

TEST_F(RecordReplayCli, KilledRecorderLeavesAFileThatReplaysUpToItsLastFlush) {
  domain_ = "185";
  auto pong = Start({Bin("ethoarena-pong"), "--name", "pong"}, "pong");
  const std::string file = Path("killed.rec").string();
  auto record = Cli({"record", "-v", "-t", "ethoarena/heartbeat", "--out", file}, "record");
  // pong beats every 0.5 s and a chunk is flushed per second of data: wait for the recorder to
  // say it flushed at least two beats, then kill it without a chance to finish the file.
  const std::string flushed = "record: flushed ";
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (CountAfterLast(record->err(), flushed) < 2) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << record->output();
    std::this_thread::sleep_for(10ms);  // polling a log file: there is no event to wait on
  }
  record->signal(SIGKILL);
  const auto st = record->wait(20s);
  ASSERT_TRUE(st);
  EXPECT_FALSE(st->exited);
  const unsigned long on_disk = CountAfterLast(record->err(), flushed);
  auto replay = Cli({"replay", file, "--rate", "0"}, "replay");
  const auto rs = replay->wait(30s);
  ASSERT_TRUE(rs);
  EXPECT_EQ(rs->code, 0) << replay->output();
  // Everything flushed before the kill comes back (a flush after the last message may add more).
  const unsigned long recovered = CountAfterLast(replay->err(), ": recovered ");
  EXPECT_GE(recovered, on_disk) << replay->output();
  EXPECT_NE(replay->err().find("samples of 1 topic up to t="), std::string::npos)
      << replay->output();
  EXPECT_NE(replay->err().find("no footer: the recording is incomplete"), std::string::npos)
      << replay->output();
  EXPECT_EQ(CountAfterLast(replay->out(), "replayed "), recovered) << replay->output();
}

TEST_F(RecordReplayCli, ExistingOutputIsNotOverwrittenWithoutForce) {
  domain_ = "186";
  std::ofstream(Path("notes.rec")) << "my notes";
  auto record = Cli({"record", "-t", "ethoarena/heartbeat", "--out", Path("notes.rec").string(),
                     "--duration", "0.1"},
                    "record");
  const auto st = record->wait(30s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 2) << record->output();
  EXPECT_NE(record->err().find("exists"), std::string::npos) << record->output();
  EXPECT_EQ(read_file(Path("notes.rec")), "my notes");
  auto forced = Cli({"record", "-t", "ethoarena/heartbeat", "--out", Path("notes.rec").string(),
                     "--duration", "0.1", "--force"},
                    "forced");
  const auto fs = forced->wait(30s);
  ASSERT_TRUE(fs);
  EXPECT_EQ(fs->code, 0) << forced->output();
  EXPECT_TRUE(recording::read_recording_file(Path("notes.rec")).report.complete);
}

// A recording whose last reception time lies 10^15 ns (11.6 days) after the one before: a
// real-time replay shortens the gap to --max-gap and says so instead of waiting silently.
TEST_F(RecordReplayCli, FarFutureReceptionTimeIsClampedToMaxGapWithAMessage) {
  domain_ = "187";
  auto pong = Start({Bin("ethoarena-pong"), "--name", "pong"}, "pong");
  auto record = Cli(
      {"record", "-t", "ethoarena/heartbeat", "--out", Path("hb.rec").string(), "--duration", "2"},
      "record");
  const auto st = record->wait(60s);
  ASSERT_TRUE(st);
  ASSERT_EQ(st->code, 0) << record->output();
  recording::Recording rec = recording::read_recording_file(Path("hb.rec"));
  ASSERT_GE(rec.samples.size(), 2U);
  rec.samples.back().received_ns += 1'000'000'000'000'000;
  {
    recording::RecordingWriter w(Path("future.rec"), {rec.topics, rec.start_ns, rec.domain_id});
    for (const auto& s : rec.samples)
      w.add(s);
    w.finish(rec.samples.back().received_ns);
  }
  auto replay = Cli({"replay", Path("future.rec").string(), "--max-gap", "2"}, "replay");
  const auto rs = replay->wait(30s);  // without the clamp it would wait 11.6 days
  ASSERT_TRUE(rs) << "replay did not end: " << replay->output();
  EXPECT_EQ(rs->code, 0) << replay->output();
  EXPECT_NE(replay->err().find(fmt::format(
                "1 gap(s) between samples longer than --max-gap 2 s are replayed as 2 s (the "
                "first before sample {}, 1e+06 s after",
                rec.samples.size() - 1)),
            std::string::npos)
      << replay->output();
  EXPECT_NE(replay->out().find(fmt::format("replayed {} samples", rec.samples.size())),
            std::string::npos)
      << replay->output();
  auto bad = Cli({"replay", Path("future.rec").string(), "--max-gap", "0"}, "bad");
  const auto bs = bad->wait(30s);
  ASSERT_TRUE(bs);
  EXPECT_EQ(bs->code, 2) << bad->output();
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
