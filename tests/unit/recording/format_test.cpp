// The recording file format without DDS: a file cut at any byte never crashes the reader and
// gives back exactly the samples of its complete chunks; damage is reported at its offset; gaps
// in the reception times are clamped for replay; an existing file is never overwritten.
#include "ethoarena/recording/format.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"

namespace ethoarena::recording {
namespace {

namespace fs = std::filesystem;
constexpr std::int64_t kStart = 1'700'000'000'000'000'000;  // ns since the epoch
constexpr std::int64_t kSecond = 1'000'000'000;

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("ethoarena_recording_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

RecordedSample sample(std::uint32_t topic, std::int64_t t, int i) {
  RecordedSample s;
  s.topic = topic;
  s.source_ns = t;
  s.received_ns = t;
  s.cdr = std::string("\0\1\0\0", 4) + std::string(static_cast<std::size_t>(8 + i), 'a' + i % 26);
  return s;
}

RecordingHeader header() {
  return {{{"ethoarena/heartbeat", "ethoarena::runtime::Heartbeat", {}},
           {"ethoarena/clock/tick", "ethoarena::runtime::ClockTick", {}}},
          kStart,
          7};
}

// 7 samples on 2 topics, 0.1 s apart, in chunks of at most 2.
fs::path small_recording(const fs::path& dir, std::vector<RecordedSample>& written) {
  const fs::path file = dir / "small.rec";
  WriterOptions o;
  o.flush_samples = 2;
  RecordingWriter w(file, header(), o);
  for (int i = 0; i < 7; ++i) {
    written.push_back(sample(static_cast<std::uint32_t>(i % 2), kStart + i * kSecond / 10, i));
    w.add(written.back());
  }
  w.finish(kStart + kSecond);
  return file;
}

std::uint32_t u32_at(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return v;
}

// The end offsets of the blocks, from the frame headers (20 bytes, stored size at 8..11).
std::vector<std::size_t> block_ends(const std::string& bytes) {
  std::vector<std::size_t> ends;
  for (std::size_t at = 0; at + 20 <= bytes.size();) {
    at += 20 + u32_at(bytes, at + 8);
    ends.push_back(at);
  }
  return ends;
}

void expect_same(const RecordedSample& a, const RecordedSample& b) {
  EXPECT_EQ(a.topic, b.topic);
  EXPECT_EQ(a.source_ns, b.source_ns);
  EXPECT_EQ(a.received_ns, b.received_ns);
  EXPECT_EQ(a.cdr, b.cdr);
  EXPECT_EQ(a.valid_data, b.valid_data);
}

TEST(RecordingFormat, CompleteFileReadsBackEverySample) {
  std::vector<RecordedSample> written;
  const Recording rec = read_recording_file(small_recording(fresh("complete"), written));
  EXPECT_TRUE(rec.report.complete);
  EXPECT_EQ(rec.domain_id, 7);
  ASSERT_EQ(rec.topics.size(), 2U);
  EXPECT_EQ(rec.topics[1].name, "ethoarena/clock/tick");
  ASSERT_EQ(rec.samples.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i)
    expect_same(rec.samples[i], written[i]);
  EXPECT_EQ(describe(rec), "read 7 samples of 2 topics up to t=0.6 s");
}

// Header, 4 chunks (2+2+2+1 samples), footer: a file cut after k bytes holds the samples of the
// chunks that end at or before k.
TEST(RecordingFormat, TruncatedAtEveryByteRecoversThePrefixOfCompleteChunks) {
  std::vector<RecordedSample> written;
  const std::string bytes = read_file(small_recording(fresh("truncated"), written));
  const auto ends = block_ends(bytes);
  ASSERT_EQ(ends.size(), 6U);
  ASSERT_EQ(ends.back(), bytes.size());
  const std::vector<std::size_t> samples_after{0, 2, 4, 6, 7, 7};
  for (std::size_t cut = 0; cut <= bytes.size(); ++cut) {
    const std::string_view part(bytes.data(), cut);
    if (cut < ends[0]) {
      EXPECT_THROW((void)parse_recording(part, "cut.rec", ReadMode::kRecover), Error) << cut;
      continue;
    }
    std::size_t expected = 0;
    for (std::size_t b = 0; b < ends.size(); ++b) {
      if (ends[b] <= cut) expected = samples_after[b];
    }
    const Recording rec = parse_recording(part, "cut.rec", ReadMode::kRecover);
    ASSERT_EQ(rec.samples.size(), expected) << "cut at " << cut;
    for (std::size_t i = 0; i < expected; ++i)
      expect_same(rec.samples[i], written[i]);
    EXPECT_EQ(rec.report.complete, cut == bytes.size()) << cut;
    if (cut < bytes.size()) {
      EXPECT_THROW((void)parse_recording(part, "cut.rec", ReadMode::kStrict), Error) << cut;
      EXPECT_NE(rec.report.problem.find("offset "), std::string::npos) << rec.report.problem;
    }
  }
}

TEST(RecordingFormat, RecoveryIsDescribedWithCountsTimeAndLostBytes) {
  std::vector<RecordedSample> written;
  const std::string bytes = read_file(small_recording(fresh("describe"), written));
  const auto ends = block_ends(bytes);
  // Cut 30 bytes into the third chunk (past its 20-byte frame): two chunks (4 samples, both topics,
  // up to t=0.3 s) remain.
  const std::size_t cut = ends[2] + 30;
  const Recording rec =
      parse_recording(std::string_view(bytes.data(), cut), "x.rec", ReadMode::kRecover);
  EXPECT_EQ(describe(rec),
            fmt::format("recovered 4 samples of 2 topics up to t=0.3 s; the last 30 bytes were "
                        "incomplete (offset {}: block of {} bytes runs past the end of the file)",
                        ends[2], u32_at(bytes, ends[2] + 8)));
  try {
    (void)parse_recording(std::string_view(bytes.data(), cut), "x.rec", ReadMode::kStrict);
    ADD_FAILURE() << "strict reading accepted an incomplete file";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kParse);
    EXPECT_NE(std::string(e.what()).find(fmt::format("x.rec: offset {}: ", ends[2])),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("(4 samples before it are recoverable)"),
              std::string::npos)
        << e.what();
  }
}

TEST(RecordingFormat, DamageInsideAChunkStopsRecoveryThereWithItsOffset) {
  std::vector<RecordedSample> written;
  std::string bytes = read_file(small_recording(fresh("damaged"), written));
  const auto ends = block_ends(bytes);
  bytes[ends[1] + 25] ^= 0x40;  // inside the body of the second chunk
  const Recording rec = parse_recording(bytes, "d.rec", ReadMode::kRecover);
  EXPECT_EQ(rec.samples.size(), 2U);
  EXPECT_FALSE(rec.report.complete);
  EXPECT_EQ(rec.report.problem,
            fmt::format("offset {}: block checksum mismatch (damaged)", ends[1]));
  EXPECT_EQ(rec.report.lost_bytes(), bytes.size() - ends[1]);
}

TEST(RecordingFormat, GarbageAndOtherFilesAreNoRecording) {
  for (const std::string bad : {std::string("this is not a recording"), std::string(),
                                std::string(100, '\0'), std::string("EARB")}) {
    try {
      (void)parse_recording(bad, "g.rec", ReadMode::kRecover);
      ADD_FAILURE() << "accepted " << bad.size() << " bytes";
    } catch (const Error& e) {
      EXPECT_EQ(e.category(), ErrorCategory::kParse);
      EXPECT_NE(std::string(e.what()).find("g.rec: offset 0: "), std::string::npos) << e.what();
    }
  }
}

TEST(RecordingFormat, AnUnfinishedWriterLeavesWhatItFlushed) {
  const fs::path file = fresh("unfinished") / "u.rec";
  {
    WriterOptions o;
    o.flush_samples = 3;
    RecordingWriter w(file, header(), o);
    for (int i = 0; i < 4; ++i)
      w.add(sample(0, kStart + i, i));
    EXPECT_EQ(w.flushed_samples(), 3U);
    // No finish(): as if the recorder died; the destructor flushes the fourth, no footer.
  }
  const Recording rec = read_recording_file(file, ReadMode::kRecover);
  EXPECT_EQ(rec.samples.size(), 4U);
  EXPECT_FALSE(rec.report.complete);
  EXPECT_NE(rec.report.problem.find("no footer"), std::string::npos) << rec.report.problem;
}

TEST(RecordingFormat, ChunksAreFlushedByAgeOfData) {
  const fs::path file = fresh("age") / "a.rec";
  RecordingWriter w(file, header());  // default: 256 samples or 1 s of data
  w.add(sample(0, kStart, 0));
  EXPECT_EQ(w.next_flush_ns(), kStart + kSecond);
  EXPECT_FALSE(w.flush_due(kStart + kSecond - 1));
  EXPECT_EQ(w.flushed_samples(), 0U);
  EXPECT_TRUE(w.flush_due(kStart + kSecond));
  EXPECT_EQ(w.flushed_samples(), 1U);
  EXPECT_EQ(parse_recording(read_file(file), "a.rec", ReadMode::kRecover).samples.size(), 1U);
  // A sample a second younger than the pending one flushes both at once.
  w.add(sample(0, kStart + 2 * kSecond, 1));
  w.add(sample(0, kStart + 3 * kSecond, 2));
  EXPECT_EQ(w.flushed_samples(), 3U);
}

TEST(RecordingFormat, AnExistingFileIsNeverOverwrittenUnlessReplaceIsAsked) {
  const fs::path file = fresh("exists") / "mine.txt";
  std::ofstream(file) << "my notes";
  try {
    const RecordingWriter w(file, header());
    ADD_FAILURE() << "overwrote an existing file";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kUsage);
  }
  EXPECT_EQ(read_file(file), "my notes");
  WriterOptions o;
  o.replace = true;
  RecordingWriter(file, header(), o).finish(kStart);
  EXPECT_TRUE(read_recording_file(file).report.complete);
}

// A reception time 10^15 ns (11.6 days) after the one before: a real-time replay would wait that
// long. The gap is listed and clamped; time that goes backwards counts as no gap.
TEST(RecordingFormat, GapsLongerThanTheMaximumAreListedAndClamped) {
  Recording rec;
  rec.topics.push_back({"t", "T", {}});
  for (const std::int64_t t : {kStart, kStart + kSecond, kStart + kSecond + 1'000'000'000'000'000,
                               kStart + 2 * kSecond, INT64_MAX, INT64_MIN})
    rec.samples.push_back(sample(0, t, 0));
  const auto gaps = long_gaps(rec, std::chrono::seconds(10));
  ASSERT_EQ(gaps.size(), 2U);
  EXPECT_EQ(gaps[0].sample, 2U);
  EXPECT_EQ(gaps[0].gap_ns, 1'000'000'000'000'000);
  EXPECT_EQ(gaps[1].sample, 4U);
  const auto at = replay_offsets(rec, std::chrono::seconds(10));
  const std::vector<std::int64_t> expected{
      0, kSecond, 11 * kSecond, 11 * kSecond, 21 * kSecond, 21 * kSecond};
  EXPECT_EQ(at, expected);
}

}  // namespace
}  // namespace ethoarena::recording
