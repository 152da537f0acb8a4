#include "ethoarena/recording/format.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <limits>
#include <set>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "recording.pb.h"

namespace ethoarena::recording {
namespace {

namespace pb = ethoarena::recorder;
constexpr const char* kMagic = "ethoarena-recording";
constexpr std::uint32_t kVersion = 2;
constexpr std::array<char, 4> kBlockMagic{'E', 'A', 'R', 'B'};
constexpr std::size_t kFrameSize = 20;
constexpr std::uint32_t kMaxBlockBytes = 64U << 20;  // stored and decompressed
constexpr std::size_t kMaxTopics = 4096;
constexpr std::uint8_t kStored = 0;
constexpr std::uint8_t kZlib = 1;

void put_u32(char* out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i)
    out[i] = static_cast<char>((v >> (8 * i)) & 0xFFU);
}
std::uint32_t get_u32(const char* in) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(in[i]);
  return v;
}

std::uint32_t crc_of(std::uint32_t crc, const char* data, std::size_t size) {
  // zlib's crc32 takes a uInt length: feed it in pieces.
  while (size > 0) {
    const auto n = static_cast<uInt>(std::min<std::size_t>(size, 1U << 30));
    crc = static_cast<std::uint32_t>(::crc32(crc, reinterpret_cast<const Bytef*>(data), n));
    data += n;
    size -= n;
  }
  return crc;
}

std::string format_bytes(std::uint64_t n) {
  if (n < 1024) return fmt::format("{} byte{}", n, n == 1 ? "" : "s");
  if (n < (1U << 20)) return fmt::format("{:.1f} KiB", static_cast<double>(n) / 1024.0);
  return fmt::format("{:.1f} MiB", static_cast<double>(n) / (1024.0 * 1024.0));
}

pb::QosInfo to_proto(const RecordedQos& q) {
  pb::QosInfo p;
  p.set_reliable(q.reliable);
  p.set_depth(q.depth);
  p.set_transient_local(q.transient_local);
  p.set_liveliness_lease_ms(q.liveliness_lease_ms);
  p.set_lifespan_ms(q.lifespan_ms);
  p.set_deadline_ms(q.deadline_ms);
  return p;
}

RecordedQos from_proto(const pb::QosInfo& p) {
  return {p.reliable(),    p.depth(),      p.transient_local(), p.liveliness_lease_ms(),
          p.lifespan_ms(), p.deadline_ms()};
}

// One block as read from the file: either its body or why it cannot be read.
struct FrameResult {
  std::string problem;
  std::size_t end = 0;  ///< offset after the block
  pb::Block block;
};

FrameResult read_block(std::string_view bytes, std::size_t offset) {
  FrameResult r;
  const std::size_t left = bytes.size() - offset;
  if (left < kFrameSize) {
    r.problem = fmt::format("incomplete block header ({} of {} bytes)", left, kFrameSize);
    return r;
  }
  const char* frame = bytes.data() + offset;
  if (!std::equal(kBlockMagic.begin(), kBlockMagic.end(), frame)) {
    r.problem = "no block starts here (damaged or not a recording)";
    return r;
  }
  const auto codec = static_cast<std::uint8_t>(frame[4]);
  const std::uint32_t stored = get_u32(frame + 8);
  const std::uint32_t raw = get_u32(frame + 12);
  const std::uint32_t crc = get_u32(frame + 16);
  if (stored > left - kFrameSize) {
    r.problem = fmt::format("block of {} bytes runs past the end of the file", stored);
    return r;
  }
  const char* body = frame + kFrameSize;
  std::uint32_t actual = crc_of(0, frame, 16);
  actual = crc_of(actual, body, stored);
  if (actual != crc) {
    r.problem = "block checksum mismatch (damaged)";
    return r;
  }
  if (frame[5] != 0 || frame[6] != 0 || frame[7] != 0 || stored > kMaxBlockBytes ||
      raw > kMaxBlockBytes || (codec != kStored && codec != kZlib) ||
      (codec == kStored && raw != stored)) {
    r.problem = fmt::format("unsupported block (codec {}, {} bytes)", codec, raw);
    return r;
  }
  std::string inflated;
  std::string_view payload(body, stored);
  if (codec == kZlib) {
    inflated.resize(raw);
    uLongf size = raw;
    if (::uncompress(reinterpret_cast<Bytef*>(inflated.data()), &size,
                     reinterpret_cast<const Bytef*>(body), stored) != Z_OK ||
        size != raw) {
      r.problem = "block does not decompress";
      return r;
    }
    payload = inflated;
  }
  if (!r.block.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) {
    r.problem = "corrupt block";
    return r;
  }
  r.end = offset + kFrameSize + stored;
  return r;
}

std::int64_t clamped_gap(std::int64_t prev, std::int64_t cur, std::int64_t max_gap) {
  if (cur <= prev) return 0;
  const std::uint64_t gap = static_cast<std::uint64_t>(cur) - static_cast<std::uint64_t>(prev);
  return gap > static_cast<std::uint64_t>(max_gap) ? max_gap : static_cast<std::int64_t>(gap);
}

}  // namespace

std::string describe(const Recording& recording) {
  std::set<std::uint32_t> topics;
  std::int64_t last = recording.start_ns;
  for (const auto& s : recording.samples) {
    topics.insert(s.topic);
    last = std::max(last, s.received_ns);
  }
  const double t = (static_cast<double>(last) - static_cast<double>(recording.start_ns)) / 1e9;
  std::string out = fmt::format("{} {} sample{} of {} topic{} up to t={:.1f} s",
                                recording.report.complete ? "read" : "recovered",
                                recording.samples.size(), recording.samples.size() == 1 ? "" : "s",
                                topics.size(), topics.size() == 1 ? "" : "s", t);
  if (!recording.report.complete) {
    const std::uint64_t lost = recording.report.lost_bytes();
    if (lost > 0) {
      out += fmt::format("; the last {} {} incomplete", format_bytes(lost),
                         lost == 1 ? "was" : "were");
    } else {
      out += "; the file is incomplete";
    }
    out += fmt::format(" ({})", recording.report.problem);
  }
  return out;
}

std::vector<TopicCount> topic_counts(const Recording& recording) {
  std::vector<TopicCount> out;
  for (const auto& t : recording.topics)
    out.push_back({t.name, t.type_name});
  for (const auto& s : recording.samples) {
    if (s.topic >= out.size()) continue;
    TopicCount& c = out[s.topic];
    if (c.samples++ == 0) c.first_ns = s.received_ns;
    c.first_ns = std::min(c.first_ns, s.received_ns);
    c.last_ns = std::max(c.last_ns, s.received_ns);
  }
  return out;
}

Recording select_topics(const Recording& recording, const std::vector<std::string>& names) {
  Recording out;
  out.start_ns = recording.start_ns;
  out.domain_id = recording.domain_id;
  out.report = recording.report;
  std::vector<std::optional<std::uint32_t>> renumber(recording.topics.size());
  for (const auto& name : names) {
    const auto it = std::find_if(recording.topics.begin(), recording.topics.end(),
                                 [&](const RecordedTopic& t) { return t.name == name; });
    if (it == recording.topics.end()) {
      std::vector<std::string> have;
      for (const auto& t : recording.topics)
        have.push_back(t.name);
      throw Error(ErrorCategory::kUsage,
                  fmt::format("topic '{}' is not in the recording (it has: {})", name,
                              fmt::join(have, ", ")));
    }
    auto& slot = renumber[static_cast<std::size_t>(it - recording.topics.begin())];
    if (slot) continue;  // named twice
    slot = static_cast<std::uint32_t>(out.topics.size());
    out.topics.push_back(*it);
  }
  for (const auto& s : recording.samples) {
    if (s.topic < renumber.size() && renumber[s.topic]) {
      out.samples.push_back(s);
      out.samples.back().topic = *renumber[s.topic];
    }
  }
  return out;
}

Recording parse_recording(std::string_view bytes, const std::string& name, ReadMode mode) {
  const auto fail = [&](std::size_t offset, const std::string& what) {
    return Error(ErrorCategory::kParse, fmt::format("{}: offset {}: {}", name, offset, what));
  };
  Recording rec;
  rec.report.file_bytes = bytes.size();
  if (bytes.empty()) throw fail(0, "empty file");
  FrameResult first = read_block(bytes, 0);
  if (!first.problem.empty() || !first.block.has_header()) {
    if (bytes.substr(0, 64).find(kMagic) != std::string_view::npos)
      throw fail(0, "a version 1 recording (this build reads version 2)");
    throw fail(0, "not an ethoarena recording (no header)" +
                      (first.problem.empty() ? std::string() : ": " + first.problem));
  }
  const pb::Header& header = first.block.header();
  if (header.magic() != kMagic) throw fail(0, "not an ethoarena recording (no header)");
  if (header.version() != kVersion)
    throw fail(0, fmt::format("unsupported version {}", header.version()));
  if (static_cast<std::size_t>(header.topics_size()) > kMaxTopics)
    throw fail(0, fmt::format("{} topics (at most {})", header.topics_size(), kMaxTopics));
  rec.start_ns = header.start_ns();
  rec.domain_id = header.domain_id();
  std::set<std::string> names;
  for (const auto& t : header.topics()) {
    if (t.id() != rec.topics.size()) throw fail(0, "topic ids out of order");
    if (!names.insert(t.name()).second)
      throw fail(0, fmt::format("topic '{}' listed twice", t.name()));
    rec.topics.push_back({t.name(), t.type_name(), from_proto(t.qos())});
  }

  struct Seen {
    std::uint64_t offset;
    std::uint64_t first_sample;
    std::uint32_t samples;
    std::int64_t first_received;
    std::int64_t last_received;
  };
  std::vector<Seen> index;  // rebuilt from the blocks
  std::size_t offset = first.end;
  rec.report.good_bytes = offset;
  bool have_footer = false;
  std::string problem;
  std::size_t problem_at = 0;
  const auto stop = [&](std::size_t at, std::string what) {
    problem_at = at;
    problem = std::move(what);
  };
  while (offset < bytes.size()) {
    if (have_footer) {
      stop(offset, "data after the footer");
      break;
    }
    FrameResult r = read_block(bytes, offset);
    if (!r.problem.empty()) {
      stop(offset, r.problem);
      break;
    }
    if (r.block.has_footer()) {
      const pb::Footer& f = r.block.footer();
      if (f.samples() != rec.samples.size()) {
        stop(offset, fmt::format("footer says {} samples, the file holds {}", f.samples(),
                                 rec.samples.size()));
        break;
      }
      bool same = static_cast<std::size_t>(f.index_size()) == index.size();
      for (std::size_t i = 0; same && i < index.size(); ++i) {
        const auto& e = f.index(static_cast<int>(i));
        same = e.offset() == index[i].offset && e.first_sample() == index[i].first_sample &&
               e.samples() == index[i].samples &&
               e.first_received_ns() == index[i].first_received &&
               e.last_received_ns() == index[i].last_received;
      }
      if (!same) {
        stop(offset, "the footer's index does not match the blocks (rebuilt from them)");
        break;
      }
      have_footer = true;
      offset = r.end;
      rec.report.good_bytes = offset;
      continue;
    }
    if (!r.block.has_chunk()) {
      stop(offset, r.block.has_header() ? "a second header" : "unexpected block");
      break;
    }
    const pb::Chunk& chunk = r.block.chunk();
    if (chunk.first_sample() != rec.samples.size()) {
      stop(offset, fmt::format("chunk starts at sample {}, expected {}", chunk.first_sample(),
                               rec.samples.size()));
      break;
    }
    if (chunk.samples_size() == 0) {
      stop(offset, "empty chunk");
      break;
    }
    std::string bad;
    for (const auto& s : chunk.samples()) {
      if (s.topic_id() >= rec.topics.size()) {
        bad = fmt::format("sample {}: unknown topic id {}", rec.samples.size(), s.topic_id());
        break;
      }
    }
    if (!bad.empty()) {
      stop(offset, bad);
      break;
    }
    Seen seen{offset, chunk.first_sample(), static_cast<std::uint32_t>(chunk.samples_size()),
              chunk.samples(0).received_ns(),
              chunk.samples(chunk.samples_size() - 1).received_ns()};
    index.push_back(seen);
    for (const auto& s : chunk.samples()) {
      rec.samples.push_back({s.topic_id(), s.source_ns(), s.received_ns(), s.cdr(), s.valid_data(),
                             s.instance_state(), s.key_only(), offset});
    }
    offset = r.end;
    rec.report.good_bytes = offset;
  }
  if (problem.empty() && !have_footer) {
    problem_at = bytes.size();
    problem = "no footer: the recording is incomplete";
  }
  if (!problem.empty()) {
    rec.report.complete = false;
    rec.report.problem = fmt::format("offset {}: {}", problem_at, problem);
    if (mode == ReadMode::kStrict) {
      throw fail(problem_at, fmt::format("{} ({} samples before it are recoverable)", problem,
                                         rec.samples.size()));
    }
  }
  return rec;
}

Recording read_recording_file(const std::filesystem::path& file, ReadMode mode) {
  return parse_recording(read_file(file), file.string(), mode);
}

std::vector<LongGap> long_gaps(const Recording& recording, std::chrono::nanoseconds max_gap) {
  std::vector<LongGap> out;
  const auto& s = recording.samples;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const std::int64_t gap = clamped_gap(s[i - 1].received_ns, s[i].received_ns,
                                         std::numeric_limits<std::int64_t>::max());
    if (gap > max_gap.count()) out.push_back({i, gap});
  }
  return out;
}

std::vector<std::int64_t> replay_offsets(const Recording& recording,
                                         std::chrono::nanoseconds max_gap) {
  const auto& s = recording.samples;
  std::vector<std::int64_t> out(s.size(), 0);
  const std::int64_t max = std::max<std::int64_t>(0, max_gap.count());
  for (std::size_t i = 1; i < s.size(); ++i) {
    const std::int64_t gap = clamped_gap(s[i - 1].received_ns, s[i].received_ns, max);
    out[i] = out[i - 1] > std::numeric_limits<std::int64_t>::max() - gap
                 ? std::numeric_limits<std::int64_t>::max()
                 : out[i - 1] + gap;
  }
  return out;
}

RecordingWriter::RecordingWriter(std::filesystem::path file, const RecordingHeader& header,
                                 WriterOptions options)
    : file_(std::move(file)), options_(options) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (options_.replace ? O_TRUNC : O_EXCL);
  fd_ = ::open(file_.c_str(), flags, 0644);
  if (fd_ < 0) {
    const int err = errno;
    if (err == EEXIST) {
      throw Error(ErrorCategory::kUsage,
                  fmt::format("{}: exists; a recording never overwrites a file (--force does)",
                              file_.string()));
    }
    throw Error(ErrorCategory::kIo,
                fmt::format("{}: cannot create: {}", file_.string(), std::strerror(err)));
  }
  pb::Block block;
  auto* h = block.mutable_header();
  h->set_magic(kMagic);
  h->set_version(kVersion);
  h->set_start_ns(header.start_ns);
  h->set_domain_id(header.domain_id);
  for (std::size_t i = 0; i < header.topics.size(); ++i) {
    auto* t = h->add_topics();
    t->set_id(static_cast<std::uint32_t>(i));
    t->set_name(header.topics[i].name);
    t->set_type_name(header.topics[i].type_name);
    *t->mutable_qos() = to_proto(header.topics[i].qos);
  }
  write_block(block.SerializeAsString());
}

RecordingWriter::~RecordingWriter() {
  if (fd_ < 0) return;
  if (!finished_) {
    try {
      flush();
    } catch (const Error&) {  // NOLINT(bugprone-empty-catch): a destructor cannot report it
    }
  }
  (void)::close(fd_);
}

void RecordingWriter::write_block(const std::string& body) {
  if (body.size() > kMaxBlockBytes) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("{}: a block of {} bytes exceeds the format's {} bytes", file_.string(),
                            body.size(), kMaxBlockBytes));
  }
  std::string stored;
  std::uint8_t codec = kStored;
  if (body.size() > 128) {
    uLongf size = ::compressBound(static_cast<uLong>(body.size()));
    stored.resize(size);
    if (::compress2(reinterpret_cast<Bytef*>(stored.data()), &size,
                    reinterpret_cast<const Bytef*>(body.data()), static_cast<uLong>(body.size()),
                    1) == Z_OK &&
        size < body.size()) {
      stored.resize(size);
      codec = kZlib;
    }
  }
  if (codec == kStored) stored = body;
  std::string frame(kFrameSize, '\0');
  std::copy(kBlockMagic.begin(), kBlockMagic.end(), frame.begin());
  frame[4] = static_cast<char>(codec);
  put_u32(frame.data() + 8, static_cast<std::uint32_t>(stored.size()));
  put_u32(frame.data() + 12, static_cast<std::uint32_t>(body.size()));
  std::uint32_t crc = crc_of(0, frame.data(), 16);
  crc = crc_of(crc, stored.data(), stored.size());
  put_u32(frame.data() + 16, crc);
  frame += stored;
  const char* p = frame.data();
  std::size_t left = frame.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw Error(ErrorCategory::kIo,
                  fmt::format("{}: write failed: {}", file_.string(), std::strerror(errno)));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  offset_ += frame.size();
}

void RecordingWriter::add(const RecordedSample& sample) {
  pending_.push_back(sample);
  pending_bytes_ += sample.cdr.size() + 32;
  ++added_;
  const bool old =
      sample.received_ns - pending_.front().received_ns >= options_.flush_interval.count();
  if (pending_.size() >= options_.flush_samples || pending_bytes_ >= options_.flush_bytes || old)
    flush();
}

bool RecordingWriter::flush_due(std::int64_t now_ns) {
  const auto due = next_flush_ns();
  if (!due || now_ns < *due) return false;
  flush();
  return true;
}

std::optional<std::int64_t> RecordingWriter::next_flush_ns() const noexcept {
  if (pending_.empty()) return std::nullopt;
  return pending_.front().received_ns + options_.flush_interval.count();
}

void RecordingWriter::flush() {
  if (pending_.empty() || fd_ < 0) return;
  pb::Block block;
  auto* chunk = block.mutable_chunk();
  chunk->set_first_sample(flushed_);
  for (const auto& s : pending_) {
    auto* p = chunk->add_samples();
    p->set_topic_id(s.topic);
    p->set_source_ns(s.source_ns);
    p->set_received_ns(s.received_ns);
    p->set_cdr(s.cdr);
    p->set_valid_data(s.valid_data);
    p->set_instance_state(s.instance_state);
    p->set_key_only(s.key_only);
  }
  const ChunkEntry entry{offset_, flushed_, static_cast<std::uint32_t>(pending_.size()),
                         pending_.front().received_ns, pending_.back().received_ns};
  write_block(block.SerializeAsString());
  index_.push_back(entry);
  flushed_ += pending_.size();
  pending_.clear();
  pending_bytes_ = 0;
}

void RecordingWriter::finish(std::int64_t end_ns) {
  if (finished_) return;
  flush();
  pb::Block block;
  auto* footer = block.mutable_footer();
  footer->set_samples(flushed_);
  footer->set_end_ns(end_ns);
  for (const auto& e : index_) {
    auto* i = footer->add_index();
    i->set_offset(e.offset);
    i->set_first_sample(e.first_sample);
    i->set_samples(e.samples);
    i->set_first_received_ns(e.first_received_ns);
    i->set_last_received_ns(e.last_received_ns);
  }
  write_block(block.SerializeAsString());
  finished_ = true;
  if (::fsync(fd_) != 0 && errno != EINVAL) {
    throw Error(ErrorCategory::kIo,
                fmt::format("{}: fsync failed: {}", file_.string(), std::strerror(errno)));
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    throw Error(ErrorCategory::kIo,
                fmt::format("{}: close failed: {}", file_.string(), std::strerror(errno)));
  }
}

}  // namespace ethoarena::recording
