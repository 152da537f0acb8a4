#pragma once
/// @file
/// The recording file format of `ethoarena record` (idl/recorder/recording.proto, version 2), pure
/// C++ (protobuf and zlib, no DDS): a header block naming each topic with its DDS type and QoS,
/// chunk blocks of samples flushed while the recording runs, and a footer block with the count
/// and an index of the chunks. Every block carries its length and a CRC-32, so a file cut short
/// (a killed recorder) or damaged is readable up to its last good block: the reader rebuilds the
/// index by scanning and reports what it recovered. Payloads are kept as the serialized CDR the
/// recorder received; checking them against their DDS types is the caller's job
/// (recordable.hpp).

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ethoarena::recording {

/// Instance states as DDS reports them (dds_instance_state_t).
enum class InstanceState : std::uint32_t { kAlive = 16, kDisposed = 32, kNoWriters = 64 };

/// A recorded topic's QoS, as the recorder's table gave it.
struct RecordedQos {
  bool reliable = true;
  int depth = 1;  ///< keep-last depth; 0 = keep-all
  bool transient_local = false;
  std::int64_t liveliness_lease_ms = 0;  ///< 0 = none
  std::int64_t lifespan_ms = 0;
  std::int64_t deadline_ms = 0;
};

struct RecordedTopic {
  std::string name;
  std::string type_name;
  RecordedQos qos;
};

struct RecordedSample {
  std::uint32_t topic = 0;  ///< index into Recording::topics
  std::int64_t source_ns = 0;
  std::int64_t received_ns = 0;
  std::string cdr;         ///< encapsulation header + CDR of the whole sample
  bool valid_data = true;  ///< false: a dispose/unregister of the key in `cdr`
  std::uint32_t instance_state = static_cast<std::uint32_t>(InstanceState::kAlive);
  bool key_only = false;     ///< `cdr` holds only the key (see recording.proto): not replayable
  std::uint64_t offset = 0;  ///< byte offset of the block that holds it (for messages)
};

/// What reading a file found.
struct ReadReport {
  bool complete = true;          ///< the footer was there and agrees with the blocks
  std::uint64_t file_bytes = 0;  ///< size of the file
  std::uint64_t good_bytes = 0;  ///< bytes up to the end of the last good block
  std::string problem;           ///< "offset N: what" for the first bad block; empty if complete
  [[nodiscard]] std::uint64_t lost_bytes() const noexcept { return file_bytes - good_bytes; }
};

struct Recording {
  std::vector<RecordedTopic> topics;
  std::vector<RecordedSample> samples;
  std::int64_t start_ns = 0;
  std::int32_t domain_id = 0;
  ReadReport report;
};

/// One line on what was read, e.g. "recovered 1234 samples of 5 topics up to t=12.3 s; the last
/// 2.0 KiB were incomplete (offset 5678: block of 9000 bytes runs past the end of the file)", or
/// "read 1234 samples of 5 topics up to t=12.3 s" for a complete file.
[[nodiscard]] std::string describe(const Recording& recording);

/// One topic of a recording as `ethoarena bag info` shows it.
struct TopicCount {
  std::string name;
  std::string type_name;
  std::uint64_t samples = 0;  ///< every recorded sample (data, disposes, unregisters)
  std::int64_t first_ns = 0;  ///< reception time of its first sample (0: none)
  std::int64_t last_ns = 0;
};
/// Per topic, in the recording's order: its type and how many samples it has, and when.
[[nodiscard]] std::vector<TopicCount> topic_counts(const Recording& recording);
/// The part of `recording` with only the topics named (re-numbered; samples in their order). Error
/// (kUsage) for a name the recording lacks, listing the ones it has.
[[nodiscard]] Recording select_topics(const Recording& recording,
                                      const std::vector<std::string>& names);

enum class ReadMode {
  kStrict,   ///< anything but a complete, undamaged file is an error
  kRecover,  ///< keep every sample up to the first bad or missing block; `report` says what
};

/// Parses the bytes of a recording named `name` (for messages). Throws ethoarena::Error (parse)
/// "NAME: offset N: what": always for a file that has no readable header, in kStrict mode also for
/// a damaged or incomplete one (the message then says how much kRecover would keep). Time and
/// memory are bounded by the size of `bytes` (a block holds at most 64 MiB).
[[nodiscard]] Recording parse_recording(std::string_view bytes, const std::string& name,
                                        ReadMode mode = ReadMode::kStrict);
/// Reads and parses a file; Error (io) when it cannot be read.
[[nodiscard]] Recording read_recording_file(const std::filesystem::path& file,
                                            ReadMode mode = ReadMode::kStrict);

/// A gap between consecutive samples' reception times longer than a replay waits.
struct LongGap {
  std::size_t sample = 0;   ///< index of the sample after the gap
  std::int64_t gap_ns = 0;  ///< the recorded gap
};
/// The gaps longer than `max_gap` (a real-time replay shortens them to `max_gap`).
[[nodiscard]] std::vector<LongGap> long_gaps(const Recording& recording,
                                             std::chrono::nanoseconds max_gap);
/// Per sample, when a real-time replay at rate 1 releases it, counted from the first sample: the
/// recorded reception times with every gap clamped to [0, max_gap] (times that go backwards
/// count as no gap). Saturates instead of overflowing.
[[nodiscard]] std::vector<std::int64_t> replay_offsets(const Recording& recording,
                                                       std::chrono::nanoseconds max_gap);

/// Options of RecordingWriter.
struct WriterOptions {
  std::size_t flush_samples = 256;  ///< a chunk holds at most this many samples
  std::chrono::nanoseconds flush_interval{1'000'000'000};  ///< … and at most this much data time
  std::size_t flush_bytes = 1U << 20;  ///< … and about this many payload bytes
  bool replace = false;  ///< false: an existing file is refused (Error (usage)), never overwritten
};

/// The header of a recording being written.
struct RecordingHeader {
  std::vector<RecordedTopic> topics;
  std::int64_t start_ns = 0;
  std::int32_t domain_id = 0;
};

/// Writes a recording as it goes: the header on construction, a chunk whenever one is due, the
/// footer on finish(). What was flushed survives a kill of the process. Not thread-safe.
class RecordingWriter {
 public:
  /// Creates `file` and writes the header block. Error (usage) if it exists and `replace` is
  /// false, (io) if it cannot be written.
  RecordingWriter(std::filesystem::path file, const RecordingHeader& header,
                  WriterOptions options = {});
  /// Flushes pending samples (without a footer: the file reads as recovered) unless finished.
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  /// Adds a sample (`offset` is ignored); flushes the chunk when it is full.
  void add(const RecordedSample& sample);
  /// Flushes the pending chunk if its oldest sample was received `flush_interval` before
  /// `now_ns` (wall clock, ns since the epoch). Returns whether it flushed.
  bool flush_due(std::int64_t now_ns);
  /// Writes the pending chunk now (nothing when none is pending).
  void flush();
  /// When the pending chunk falls due (nullopt: none pending).
  [[nodiscard]] std::optional<std::int64_t> next_flush_ns() const noexcept;
  /// Flushes, writes the footer and closes the file.
  void finish(std::int64_t end_ns);

  [[nodiscard]] std::uint64_t samples() const noexcept { return added_; }
  [[nodiscard]] std::uint64_t flushed_samples() const noexcept { return flushed_; }
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }

 private:
  struct ChunkEntry {
    std::uint64_t offset = 0;
    std::uint64_t first_sample = 0;
    std::uint32_t samples = 0;
    std::int64_t first_received_ns = 0;
    std::int64_t last_received_ns = 0;
  };
  void write_block(const std::string& body);

  std::filesystem::path file_;
  WriterOptions options_;
  int fd_ = -1;
  std::uint64_t offset_ = 0;
  std::uint64_t added_ = 0;
  std::uint64_t flushed_ = 0;
  std::vector<RecordedSample> pending_;
  std::size_t pending_bytes_ = 0;
  std::vector<ChunkEntry> index_;  ///< the footer's index
  bool finished_ = false;
};

}  // namespace ethoarena::recording
