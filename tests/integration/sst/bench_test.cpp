// `ethoarena sst bench --distributed` (docs/perf.md): it runs the in-process and the distributed
// lock-step test as child processes, prints their ratio and whether the reports are byte-identical,
// and fails when they are not; in real time it times sense -> decide -> act (the dog brain answers
// each view on its receive thread) next to ddsperf. DDS domains 223-225 (lock-step, real time,
// ddsperf).
#include <gtest/gtest.h>

#include <chrono>
#include <regex>
#include <string>

#include "ethoarena/testing/process.hpp"

namespace ethoarena {
namespace {
using namespace std::chrono_literals;
using testing::Bin;
using testing::Process;
using testing::TempDir;

TEST(SstBench, OnePairPrintsTheRatioIdenticalReportsAndRealTimeLatency) {
  const TempDir dir;
  Process bench(
      {Bin("ethoarena"), "sst", "bench", "--distributed", "--pairs", "1", "--frame-runs", "0",
       "--realtime-seconds", "2", "--domain", "223", "--work-dir", (dir.path() / "work").string()},
      {}, dir.path(), "bench");
  const auto st = bench.wait(300s);
  ASSERT_TRUE(st) << bench.err();
  EXPECT_TRUE(st->exited);
  EXPECT_EQ(st->code, 0) << bench.out() << bench.err();
  const std::string out = bench.out();
  // One row: pair 1, both walls, the ratio, 8400 ticks (the 14-minute test at 0.1 s), CPU per tick,
  // wake-ups and datagrams per tick, and the byte-for-byte comparison of the five report files.
  const std::regex row(
      R"(\| 1 \| [0-9.]+ s \| [0-9.]+ s \| [0-9.]+x \| 8400 \| [0-9]+ \| [0-9]+ us \| [0-9]+ us \| ([0-9.]+) \| ([0-9.]+|n/a) \| identical \|)");
  std::smatch r;
  ASSERT_TRUE(std::regex_search(out, r, row)) << out;
  // Every tick wakes at least the arena and the four clients that answer it.
  EXPECT_GE(std::stod(r[1]), 5.0) << out;
  EXPECT_NE(out.find("median: in-process"), std::string::npos) << out;
  // Real time: the dog brain answered decision views (2 s at 10 Hz: about 20), and ddsperf ran.
  const std::regex sense_act(
      R"(\| sense -> decide -> act \| ([0-9]+) \| [0-9]+ us \| [0-9]+ us \|)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, sense_act)) << out;
  EXPECT_GE(std::stoi(m[1]), 10) << out;
  EXPECT_NE(out.find("ratio sense->act / ddsperf round trip: median"), std::string::npos) << out;
}

TEST(SstBench, WithoutDistributedIsAUsageError) {
  const TempDir dir;
  Process bench({Bin("ethoarena"), "sst", "bench"}, {}, dir.path(), "bench");
  const auto st = bench.wait(30s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 2) << bench.err();
  EXPECT_NE(bench.err().find("--distributed"), std::string::npos) << bench.err();
}

}  // namespace
}  // namespace ethoarena
