#include "ethoarena/recording/recorder.hpp"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <fmt/format.h>
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <condition_variable>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <set>
#include <thread>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/runtime/dds_error.hpp"
#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "recording.pb.h"

namespace ethoarena::recording {
namespace {

namespace pb = ethoarena::recorder;
using SteadyClock = std::chrono::steady_clock;
constexpr const char* kMagic = "ethoarena-recording";
constexpr dds_attach_t kStopToken = -1;

struct KnownTopic {
  std::string name;
  const dds_topic_descriptor_t* descriptor;
  runtime::QosSpec qos;
};

std::vector<KnownTopic> known_topics() {
  std::vector<KnownTopic> out;
  for (const auto& t : sst_dds::all_topics())
    out.push_back({t.name, t.descriptor, t.qos});
  out.push_back({runtime::topics::kHeartbeat, &runtime::TopicType<runtime::Heartbeat>::descriptor(),
                 runtime::preset(runtime::TopicKind::kHeartbeat)});
  out.push_back({runtime::topics::kClockTick, &runtime::TopicType<runtime::ClockTick>::descriptor(),
                 runtime::preset(runtime::TopicKind::kParameter)});
  out.push_back({runtime::topics::kClockAck, &runtime::TopicType<runtime::ClockAck>::descriptor(),
                 runtime::preset(runtime::TopicKind::kParameter)});
  return out;
}

const KnownTopic& find_known(const std::vector<KnownTopic>& known, const std::string& name) {
  for (const auto& k : known) {
    if (k.name == name) return k;
  }
  std::vector<std::string> names;
  for (const auto& k : known)
    names.push_back(k.name);
  throw Error(ErrorCategory::kValidation,
              fmt::format("unknown topic '{}' (recordable: {})", name, fmt::join(names, ", ")));
}

pb::QosInfo to_proto(const runtime::QosSpec& q) {
  pb::QosInfo p;
  p.set_reliable(q.reliable);
  p.set_depth(q.depth);
  p.set_transient_local(q.transient_local);
  if (q.liveliness_lease) p.set_liveliness_lease_ms(q.liveliness_lease->count());
  if (q.lifespan) p.set_lifespan_ms(q.lifespan->count());
  if (q.deadline) p.set_deadline_ms(q.deadline->count());
  return p;
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::uint32_t crc_of(const std::string& bytes) {
  return static_cast<std::uint32_t>(
      ::crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

void append_record(std::string& out, const pb::Record& record) {
  google::protobuf::io::StringOutputStream stream(&out);
  google::protobuf::io::CodedOutputStream coded(&stream);
  coded.WriteVarint32(static_cast<std::uint32_t>(record.ByteSizeLong()));
  record.SerializeToCodedStream(&coded);
}

std::string serialized(const ddsi_serdata* sd) {
  std::string cdr(ddsi_serdata_size(sd), '\0');
  ddsi_serdata_to_ser(sd, 0, cdr.size(), cdr.data());
  return cdr;
}

// Cyclone's deserializer trusts its input; this is the check it runs on network data itself
// (normalize), so a payload that passes can be decoded safely. Returns the XCDR version, or the
// reason the payload is no sample of `type`.
struct PayloadCheck {
  std::uint32_t xcdr = 0;
  std::string error;
};

PayloadCheck check_payload(const dds_topic_descriptor_t& type, const std::string& cdr) {
  if (cdr.size() < 4) return {0, "no encapsulation header"};
  // Encapsulation header: 2 bytes representation id (big-endian), 2 bytes options.
  const unsigned id = static_cast<unsigned>(static_cast<unsigned char>(cdr[0])) << 8 |
                      static_cast<unsigned char>(cdr[1]);
  std::uint32_t xcdr = 0;
  if (id == 0x0001 || id == 0x0003) xcdr = 1;
  if (id == 0x0007 || id == 0x0009 || id == 0x000b) xcdr = 2;
  if (xcdr == 0) {
    return {0, fmt::format("representation {:#06x} not supported (little-endian XCDR1/XCDR2 only)",
                           id)};
  }
  std::string body = cdr.substr(4);  // normalize may rewrite what it checks
  std::uint32_t end = 0;
  if (dds_stream_normalize_data(body.data(), &end, static_cast<std::uint32_t>(body.size()), false,
                                xcdr, type.m_ops) == nullptr) {
    return {0, fmt::format("payload is not a valid {} ({} bytes)", type.m_typename, cdr.size())};
  }
  return {xcdr, {}};
}

// An entity handle deleted with its owner.
struct Handle {
  dds_entity_t h = 0;
  explicit Handle(dds_entity_t e) : h(e) {}
  ~Handle() {
    if (h > 0) (void)dds_delete(h);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : h(o.h) { o.h = 0; }
  Handle& operator=(Handle&&) = delete;
  void reset(dds_entity_t e) {
    if (h > 0) (void)dds_delete(h);
    h = e;
  }
};

using QosPtr = std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)>;

// A recorded payload decoded into a sample of its type; only payloads that passed check_payload
// get here (the decoder trusts its input).
class DecodedSample {
 public:
  DecodedSample(const dds_topic_descriptor_t& type, const std::string& cdr, std::uint32_t xcdr)
      : type_(&type), buffer_(type.m_size, 0) {
    dds_istream_t in;
    dds_istream_init(&in, static_cast<std::uint32_t>(cdr.size() - 4), cdr.data() + 4, xcdr);
    (void)dds_stream_read(&in, reinterpret_cast<char*>(buffer_.data()), type.m_ops);
    dds_istream_fini(&in);
  }
  ~DecodedSample() { dds_sample_free(buffer_.data(), type_, DDS_FREE_CONTENTS); }
  DecodedSample(const DecodedSample&) = delete;
  DecodedSample& operator=(const DecodedSample&) = delete;
  [[nodiscard]] const void* get() const noexcept { return buffer_.data(); }
  template <class T>
  [[nodiscard]] const T& as() const noexcept {
    return *reinterpret_cast<const T*>(buffer_.data());
  }

 private:
  const dds_topic_descriptor_t* type_;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::vector<std::string> recordable_topics() {
  std::vector<std::string> out;
  for (const auto& k : known_topics())
    out.push_back(k.name);
  return out;
}

struct Recorder::Impl {
  struct Sub {
    std::string name;
    const dds_topic_descriptor_t* descriptor;
    Handle topic;
    Handle reader;
    Handle condition;
    // The reader's type, from its first valid sample: dispose/unregister samples arrive as bare
    // keys without one. It lives as long as the reader.
    const ddsi_sertype* type = nullptr;
    // Per instance, the source timestamp of its newest sample (see drain()).
    std::map<dds_instance_handle_t, std::int64_t> last_source;
  };
  std::vector<Sub> subs;
  Handle waitset{0};
  Handle stop_guard{0};
  std::atomic<bool> stop{false};
  pb::Header header;
  std::string out;
  mutable std::mutex mutex;
  mutable std::condition_variable taken;
  std::uint64_t count = 0;

  void append(std::uint32_t id, const dds_sample_info_t& info, std::int64_t source_ns,
              std::int64_t received_ns, const std::string& cdr, bool valid, bool key_only) {
    pb::Record r;
    auto* s = r.mutable_sample();
    s->set_topic_id(id);
    s->set_source_ns(source_ns);
    s->set_received_ns(received_ns);
    s->set_crc32(crc_of(cdr));
    s->set_cdr(cdr);
    s->set_valid_data(valid);
    s->set_instance_state(static_cast<std::uint32_t>(info.instance_state));
    s->set_key_only(key_only);
    append_record(out, r);
    const std::lock_guard lock(mutex);
    ++count;
    taken.notify_all();
  }

  // The whole-sample CDR of the key in a dispose/unregister: only the key fields are set.
  std::string key_sample_cdr(const Sub& sub, const ddsi_serdata* key) const {
    std::vector<unsigned char> sample(sub.descriptor->m_size, 0);
    if (!ddsi_serdata_untyped_to_sample(sub.type, key, sample.data(), nullptr, nullptr)) return {};
    ddsi_serdata* full = ddsi_serdata_from_sample(sub.type, SDK_DATA, sample.data());
    std::string cdr = full != nullptr ? serialized(full) : std::string();
    if (full != nullptr) ddsi_serdata_unref(full);
    dds_sample_free(sample.data(), sub.descriptor, DDS_FREE_CONTENTS);
    return cdr;
  }

  void drain(std::uint32_t id) {
    Sub& sub = subs[id];
    struct Taken {
      dds_sample_info_t info;
      std::string cdr;
      bool key_only = false;
    };
    std::vector<Taken> batch;
    constexpr std::uint32_t kMax = 64;
    for (;;) {
      std::array<ddsi_serdata*, kMax> sds{};
      std::array<dds_sample_info_t, kMax> infos{};
      const dds_return_t n =
          dds_takecdr(sub.reader.h, sds.data(), kMax, infos.data(), DDS_ANY_STATE);
      if (n <= 0) break;
      for (dds_return_t i = 0; i < n; ++i) {
        ddsi_serdata* sd = sds[static_cast<std::size_t>(i)];
        Taken t{infos[static_cast<std::size_t>(i)], {}, false};
        if (t.info.valid_data) {
          if (sub.type == nullptr) sub.type = sd->type;
          t.cdr = serialized(sd);
        } else {
          if (sub.type != nullptr) t.cdr = key_sample_cdr(sub, sd);
          if (t.cdr.empty()) {
            t.cdr = serialized(sd);
            t.key_only = true;
          }
        }
        ddsi_serdata_unref(sd);
        batch.push_back(std::move(t));
      }
    }
    // A dispose or unregister that came before the instance's last sample was taken shows only
    // as that sample's instance state; it becomes its own record right after that sample, whose
    // CDR carries the key.
    std::map<dds_instance_handle_t, std::size_t> last;
    for (std::size_t k = 0; k < batch.size(); ++k)
      last[batch[k].info.instance_handle] = k;
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const Taken& t = batch[k];
      const std::int64_t received = now_ns();
      auto& newest = sub.last_source[t.info.instance_handle];
      if (t.info.valid_data) {
        newest = std::max(newest, t.info.source_timestamp);
        append(id, t.info, t.info.source_timestamp, received, t.cdr, true, t.key_only);
      } else {
        // DDS stamps a state change it got no timestamp for (writer deleted, lease expired) with
        // the instance's newest sample's: then the reception time says when it happened, and
        // the lock-step replay orders by it.
        const std::int64_t at =
            t.info.source_timestamp > newest ? t.info.source_timestamp : received;
        append(id, t.info, at, received, t.cdr, false, t.key_only);
      }
      if (t.info.valid_data && t.info.instance_state != DDS_IST_ALIVE &&
          last[t.info.instance_handle] == k)
        append(id, t.info, received, received, t.cdr, false, false);
    }
  }
};

Recorder::Recorder(const runtime::Participant& participant, const std::vector<std::string>& topics)
    : impl_(std::make_unique<Impl>()) {
  if (topics.empty()) throw Error(ErrorCategory::kUsage, "record: name at least one topic");
  const auto known = known_topics();
  impl_->waitset.reset(
      runtime::dds_check(dds_create_waitset(participant.handle()), "dds_create_waitset"));
  impl_->stop_guard.reset(runtime::dds_check(dds_create_guardcondition(participant.handle()),
                                             "dds_create_guardcondition"));
  runtime::dds_check(dds_waitset_attach(impl_->waitset.h, impl_->stop_guard.h, kStopToken),
                     "dds_waitset_attach");
  impl_->header.set_magic(kMagic);
  impl_->header.set_version(1);
  impl_->header.set_domain_id(static_cast<std::int32_t>(participant.domain_id()));
  for (const auto& name : topics) {
    const KnownTopic& k = find_known(known, name);
    const runtime::Qos qos(k.qos);
    Handle topic(runtime::dds_check(
        dds_create_topic(participant.handle(), k.descriptor, k.name.c_str(), qos.get(), nullptr),
        "dds_create_topic(" + name + ")"));
    // Keep everything that arrives: the recorder's own history must not drop samples.
    runtime::QosSpec reader_qos = k.qos;
    reader_qos.depth = 0;
    const runtime::Qos rq(reader_qos);
    Handle reader(
        runtime::dds_check(dds_create_reader(participant.handle(), topic.h, rq.get(), nullptr),
                           "dds_create_reader(" + name + ")"));
    Handle condition(runtime::dds_check(dds_create_readcondition(reader.h, DDS_ANY_STATE),
                                        "dds_create_readcondition"));
    runtime::dds_check(dds_waitset_attach(impl_->waitset.h, condition.h,
                                          static_cast<dds_attach_t>(impl_->subs.size())),
                       "dds_waitset_attach");
    auto* info = impl_->header.add_topics();
    info->set_id(static_cast<std::uint32_t>(impl_->subs.size()));
    info->set_name(k.name);
    info->set_type_name(k.descriptor->m_typename);
    *info->mutable_qos() = to_proto(k.qos);
    impl_->subs.push_back(
        {name, k.descriptor, std::move(topic), std::move(reader), std::move(condition)});
  }
}

Recorder::~Recorder() = default;

void Recorder::request_stop() {
  impl_->stop = true;
  (void)dds_set_guardcondition(impl_->stop_guard.h, true);
}

std::uint64_t Recorder::samples() const noexcept {
  const std::lock_guard lock(impl_->mutex);
  return impl_->count;
}

bool Recorder::wait_for_samples(std::uint64_t count, std::chrono::nanoseconds timeout) const {
  std::unique_lock lock(impl_->mutex);
  return impl_->taken.wait_for(lock, timeout, [&] { return impl_->count >= count; });
}

bool Recorder::wait_for_writers(const std::map<std::string, int>& writers,
                                std::chrono::nanoseconds timeout) const {
  std::vector<std::pair<dds_entity_t, int>> wanted;
  for (const auto& [name, count] : writers) {
    const auto it = std::find_if(impl_->subs.begin(), impl_->subs.end(),
                                 [&](const Impl::Sub& s) { return s.name == name; });
    if (it == impl_->subs.end())
      throw Error(ErrorCategory::kUsage, fmt::format("record: not recording '{}'", name));
    wanted.emplace_back(it->reader.h, count);
  }
  const auto matched_enough = [&] {
    return std::all_of(wanted.begin(), wanted.end(), [](const auto& w) {
      dds_subscription_matched_status_t st{};
      return dds_get_subscription_matched_status(w.first, &st) == DDS_RETCODE_OK &&
             static_cast<int>(st.current_count) >= w.second;
    });
  };
  // A waitset of its own on the readers' matched status: record() may be waiting on the other.
  const Handle waitset(dds_create_waitset(dds_get_participant(impl_->waitset.h)));
  for (const auto& [reader, count] : wanted) {
    (void)dds_set_status_mask(reader, DDS_SUBSCRIPTION_MATCHED_STATUS);
    (void)dds_waitset_attach(waitset.h, reader, reader);
  }
  const auto deadline = SteadyClock::now() + timeout;
  for (;;) {
    if (matched_enough()) return true;
    const auto now = SteadyClock::now();
    if (now >= deadline) return false;
    (void)dds_waitset_wait(
        waitset.h, nullptr, 0,
        std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - now).count());
  }
}

std::uint64_t Recorder::record(const std::filesystem::path& file,
                               SteadyClock::time_point deadline) {
  Impl& m = *impl_;
  m.out.clear();
  m.header.set_start_ns(now_ns());
  pb::Record head;
  *head.mutable_header() = m.header;
  append_record(m.out, head);
  {
    const std::lock_guard lock(m.mutex);
    m.count = 0;
  }
  std::vector<dds_attach_t> triggered(m.subs.size() + 1);
  while (!m.stop.load()) {
    const auto now = SteadyClock::now();
    if (now >= deadline) break;
    const dds_duration_t left =
        deadline == SteadyClock::time_point::max()
            ? DDS_INFINITY
            : std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - now).count();
    const dds_return_t k = dds_waitset_wait(m.waitset.h, triggered.data(), triggered.size(), left);
    for (dds_return_t i = 0; i < k; ++i) {
      const dds_attach_t token = triggered[static_cast<std::size_t>(i)];
      if (token != kStopToken) m.drain(static_cast<std::uint32_t>(token));
    }
  }
  for (std::uint32_t id = 0; id < m.subs.size(); ++id)
    m.drain(id);
  pb::Record foot;
  foot.mutable_footer()->set_samples(samples());
  foot.mutable_footer()->set_end_ns(now_ns());
  append_record(m.out, foot);
  write_file_atomically(file, m.out);
  return samples();
}

Recording read_recording(const std::filesystem::path& file) {
  const std::string bytes = read_file(file);
  const auto fail = [&](std::size_t offset, const std::string& what) {
    return Error(ErrorCategory::kParse,
                 fmt::format("{}: offset {}: {}", file.string(), offset, what));
  };
  google::protobuf::io::CodedInputStream in(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                            static_cast<int>(bytes.size()));
  in.SetTotalBytesLimit(static_cast<int>(std::min<std::size_t>(bytes.size() + 1, 1U << 30)));
  Recording rec;
  bool have_header = false;
  bool have_footer = false;
  std::uint64_t footer_count = 0;
  const auto known = known_topics();
  std::vector<const dds_topic_descriptor_t*> types;
  while (static_cast<std::size_t>(in.CurrentPosition()) < bytes.size()) {
    const std::size_t offset = static_cast<std::size_t>(in.CurrentPosition());
    if (have_footer) throw fail(offset, "data after the footer");
    std::uint32_t size = 0;
    if (!in.ReadVarint32(&size)) throw fail(offset, "truncated record length");
    if (size > bytes.size() - static_cast<std::size_t>(in.CurrentPosition())) {
      throw fail(offset, fmt::format("record of {} bytes runs past the end of the file", size));
    }
    const auto limit = in.PushLimit(static_cast<int>(size));
    pb::Record r;
    if (!r.ParseFromCodedStream(&in) || !in.ConsumedEntireMessage())
      throw fail(offset, "corrupt record");
    in.PopLimit(limit);
    if (!have_header) {
      if (!r.has_header() || r.header().magic() != kMagic)
        throw fail(offset, "not an ethoarena recording (no header)");
      if (r.header().version() != 1)
        throw fail(offset, fmt::format("unsupported version {}", r.header().version()));
      have_header = true;
      rec.start_ns = r.header().start_ns();
      for (const auto& t : r.header().topics()) {
        if (t.id() != rec.topics.size()) throw fail(offset, "topic ids out of order");
        const KnownTopic& k = find_known(known, t.name());
        if (k.descriptor->m_typename != t.type_name()) {
          throw fail(offset, fmt::format("topic '{}' has type {} here, {} in the recording",
                                         t.name(), k.descriptor->m_typename, t.type_name()));
        }
        rec.topics.push_back({t.name(), t.type_name()});
        types.push_back(k.descriptor);
      }
      continue;
    }
    if (r.has_footer()) {
      have_footer = true;
      footer_count = r.footer().samples();
      continue;
    }
    if (!r.has_sample()) throw fail(offset, "unexpected record");
    const auto& s = r.sample();
    if (s.topic_id() >= rec.topics.size())
      throw fail(offset, fmt::format("unknown topic id {}", s.topic_id()));
    if (crc_of(s.cdr()) != s.crc32())
      throw fail(offset, "sample payload damaged (checksum mismatch)");
    if (!s.key_only()) {
      // A checksum only proves the bytes are the ones written; they must also be a sample of
      // the topic's type before anything decodes them.
      const PayloadCheck check = check_payload(*types[s.topic_id()], s.cdr());
      if (!check.error.empty()) {
        throw fail(offset,
                   fmt::format("sample of '{}': {}", rec.topics[s.topic_id()].name, check.error));
      }
    }
    rec.samples.push_back({s.topic_id(), s.source_ns(), s.received_ns(), s.cdr(), s.valid_data(),
                           s.instance_state(), s.key_only()});
  }
  if (!have_header) throw fail(0, "empty file");
  if (!have_footer) throw fail(bytes.size(), "no footer: the recording is incomplete");
  if (footer_count != rec.samples.size()) {
    throw fail(bytes.size(), fmt::format("footer says {} samples, the file holds {}", footer_count,
                                         rec.samples.size()));
  }
  return rec;
}

struct Replayer::Impl {
  struct Pub {
    std::string name;
    Handle topic;
    Handle writer;
    const dds_topic_descriptor_t* descriptor = nullptr;
  };
  const runtime::Participant* participant = nullptr;
  std::vector<Pub> pubs;
  const Recording* recording = nullptr;
  std::vector<std::uint32_t> xcdr;  ///< per sample, from the payload check

  [[nodiscard]] std::optional<std::uint32_t> topic_index(const std::string& name) const {
    for (std::uint32_t i = 0; i < pubs.size(); ++i) {
      if (pubs[i].name == name) return i;
    }
    return std::nullopt;
  }

  [[nodiscard]] DecodedSample decode(std::size_t i) const {
    const RecordedSample& s = recording->samples[i];
    return DecodedSample(*pubs[s.topic].descriptor, s.cdr, xcdr[i]);
  }

  // Writes sample `i` (or replays its dispose/unregister) with its recorded source timestamp.
  void replay(std::size_t i, ReplayStats& stats) {
    const RecordedSample& s = recording->samples[i];
    if (s.key_only) {
      ++stats.skipped;
      return;
    }
    const Pub& p = pubs[s.topic];
    const DecodedSample decoded = decode(i);
    const void* sample = decoded.get();
    dds_return_t rc = 0;
    if (s.valid_data) {
      rc = dds_write_ts(p.writer.h, sample, s.source_ns);
      ++stats.written;
    } else if (s.instance_state == static_cast<std::uint32_t>(InstanceState::kDisposed)) {
      rc = dds_dispose_ts(p.writer.h, sample, s.source_ns);
      ++stats.disposed;
    } else {
      rc = dds_unregister_instance_ts(p.writer.h, sample, s.source_ns);
      // The recording may start after the instance was written: nothing to unregister here.
      if (rc == DDS_RETCODE_PRECONDITION_NOT_MET || rc == DDS_RETCODE_BAD_PARAMETER) {
        rc = 0;
        ++stats.skipped;
      } else {
        ++stats.unregistered;
      }
    }
    runtime::dds_check(rc, "replay of " + p.name);
  }
};

Replayer::Replayer(const runtime::Participant& participant, const Recording& recording)
    : impl_(std::make_unique<Impl>()) {
  impl_->participant = &participant;
  impl_->recording = &recording;
  const auto known = known_topics();
  std::vector<const dds_topic_descriptor_t*> types;
  for (const auto& t : recording.topics)
    types.push_back(find_known(known, t.name).descriptor);
  // Every payload first: a recording that does not decode is not replayed half-way.
  impl_->xcdr.resize(recording.samples.size());
  for (std::size_t i = 0; i < recording.samples.size(); ++i) {
    const RecordedSample& s = recording.samples[i];
    if (s.topic >= types.size())
      throw Error(ErrorCategory::kParse, fmt::format("sample {}: unknown topic id {}", i, s.topic));
    if (s.key_only) continue;
    const PayloadCheck check = check_payload(*types[s.topic], s.cdr);
    if (!check.error.empty()) {
      throw Error(ErrorCategory::kParse, fmt::format("sample {} of '{}': {}", i,
                                                     recording.topics[s.topic].name, check.error));
    }
    impl_->xcdr[i] = check.xcdr;
  }
  for (const auto& t : recording.topics) {
    const KnownTopic& k = find_known(known, t.name);
    const runtime::Qos qos(k.qos);
    Handle topic(runtime::dds_check(
        dds_create_topic(participant.handle(), k.descriptor, k.name.c_str(), qos.get(), nullptr),
        "dds_create_topic(" + t.name + ")"));
    // A recorded unregister is only an unregister: the dispose, if any, is its own record.
    const QosPtr wq(dds_create_qos(), &dds_delete_qos);
    runtime::dds_check(dds_copy_qos(wq.get(), qos.get()), "dds_copy_qos");
    dds_qset_writer_data_lifecycle(wq.get(), false);
    Handle writer(
        runtime::dds_check(dds_create_writer(participant.handle(), topic.h, wq.get(), nullptr),
                           "dds_create_writer(" + t.name + ")"));
    impl_->pubs.push_back({t.name, std::move(topic), std::move(writer), k.descriptor});
  }
}

Replayer::~Replayer() = default;

namespace {

// The replay's side of the lock-step protocol (what runtime::LockstepMaster does, split so the
// recorded samples of a tick can be released between publishing it and waiting for its acks).
class AckWaiter {
 public:
  explicit AckWaiter(const runtime::Participant& participant)
      : topic_(participant, runtime::topics::kClockAck,
               runtime::preset(runtime::TopicKind::kParameter),
               runtime::TopicType<runtime::ClockAck>::descriptor()),
        reader_(topic_) {}

  void wait_registered(const std::vector<std::string>& names, std::chrono::milliseconds timeout) {
    const auto deadline = SteadyClock::now() + timeout;
    for (;;) {
      drain();
      std::set<std::string> missing;
      for (const auto& n : names) {
        if (acked_.count(n) == 0) missing.insert(n);
      }
      if (missing.empty()) return;
      if (SteadyClock::now() >= deadline) {
        throw Error(ErrorCategory::kMiddleware,
                    fmt::format("replay: lock-step clients did not register in time: {}",
                                fmt::join(missing, ", ")));
      }
      (void)reader_.wait_for_data(deadline - SteadyClock::now());
    }
  }

  [[nodiscard]] std::set<std::string> registered() {
    drain();
    std::set<std::string> out;
    for (const auto& [name, seq] : acked_)
      out.insert(name);
    return out;
  }

  void wait_acked(std::uint64_t seq, const std::set<std::string>& expected,
                  std::chrono::milliseconds timeout) {
    const auto deadline = SteadyClock::now() + timeout;
    for (;;) {
      drain();
      std::set<std::string> missing;
      for (const auto& n : expected) {
        const auto it = acked_.find(n);
        if (it != acked_.end() && it->second < seq) missing.insert(n);
      }
      if (missing.empty()) return;
      if (SteadyClock::now() >= deadline) {
        throw Error(ErrorCategory::kMiddleware,
                    fmt::format("replay: tick {} not acknowledged in time by: {}", seq,
                                fmt::join(missing, ", ")));
      }
      (void)reader_.wait_for_data(deadline - SteadyClock::now());
    }
  }

 private:
  void drain() {
    for (;;) {
      const auto samples = reader_.take(64);
      if (samples.empty()) return;
      for (const auto& s : samples) {
        const std::string name = s->participant;
        if (!s.valid()) {
          acked_.erase(name);  // the client left
          continue;
        }
        auto& last = acked_[name];
        last = std::max(last, s->seq);
      }
    }
  }

  runtime::Topic<runtime::ClockAck> topic_;
  runtime::Reader<runtime::ClockAck> reader_;
  std::map<std::string, std::uint64_t> acked_;
};

bool matched(dds_entity_t writer) {
  dds_publication_matched_status_t st{};
  return dds_get_publication_matched_status(writer, &st) == DDS_RETCODE_OK && st.current_count > 0;
}

// Waits (bounded) until every writer is matched, so the first samples are not only latched.
void wait_matched(const std::vector<dds_entity_t>& writers, dds_entity_t participant,
                  std::chrono::milliseconds timeout) {
  Handle waitset(dds_create_waitset(participant));
  for (const dds_entity_t w : writers) {
    (void)dds_set_status_mask(w, DDS_PUBLICATION_MATCHED_STATUS);
    (void)dds_waitset_attach(waitset.h, w, w);
  }
  const auto deadline = SteadyClock::now() + timeout;
  for (;;) {
    const bool all = std::all_of(writers.begin(), writers.end(), matched);
    const auto now = SteadyClock::now();
    if (all || now >= deadline) return;
    (void)dds_waitset_wait(
        waitset.h, nullptr, 0,
        std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - now).count());
  }
}

}  // namespace

ReplayStats Replayer::run(const ReplayOptions& options) {
  Impl& m = *impl_;
  const Recording& recording = *m.recording;
  ReplayStats stats;
  if (!options.lockstep) {
    const auto start = SteadyClock::now();
    const std::int64_t first =
        recording.samples.empty() ? 0 : recording.samples.front().received_ns;
    for (std::size_t i = 0; i < recording.samples.size(); ++i) {
      const RecordedSample& s = recording.samples[i];
      if (options.rate > 0) {
        // Pacing, not synchronisation: the recording's own clock says when this sample is due.
        std::this_thread::sleep_until(
            start + std::chrono::nanoseconds(static_cast<std::int64_t>(
                        static_cast<double>(s.received_ns - first) / options.rate)));
      }
      m.replay(i, stats);
    }
  } else {
    const auto tick_topic = m.topic_index(runtime::topics::kClockTick);
    const auto ack_topic = m.topic_index(runtime::topics::kClockAck);
    if (!tick_topic || !ack_topic) {
      throw Error(ErrorCategory::kUsage,
                  fmt::format("lock-step replay needs {} and {} in the recording",
                              runtime::topics::kClockTick, runtime::topics::kClockAck));
    }
    // The order the recorded run published in (one host, one clock): a tick's world update
    // before the tick, a client's answers before its ack, the master's next update after the
    // last ack. The last recorded ack of each tick is the point the replay may pass only when
    // its own clients acknowledged that tick.
    std::vector<std::size_t> order(recording.samples.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return recording.samples[a].source_ns < recording.samples[b].source_ns;
    });
    std::map<std::uint64_t, std::int64_t> last_ack;
    for (std::size_t i = 0; i < recording.samples.size(); ++i) {
      const RecordedSample& s = recording.samples[i];
      if (s.topic != *ack_topic || !s.valid_data || s.key_only) continue;
      const std::uint64_t seq = m.decode(i).as<runtime::ClockAck>().seq;
      if (seq == 0) continue;
      auto& t = last_ack[seq];
      t = std::max(t, s.source_ns);
    }

    AckWaiter acks(*m.participant);
    acks.wait_registered(options.wait_for, options.start_timeout);
    std::vector<dds_entity_t> writers;
    for (std::uint32_t t = 0; t < m.pubs.size(); ++t) {
      if (t != *ack_topic) writers.push_back(m.pubs[t].writer.h);
    }
    wait_matched(
        writers, m.participant->handle(),
        std::min<std::chrono::milliseconds>(options.start_timeout, std::chrono::seconds(5)));
    for (std::uint32_t t = 0; t < m.pubs.size(); ++t) {
      if (t != *ack_topic && !matched(m.pubs[t].writer.h))
        stats.unmatched.push_back(m.pubs[t].name);
    }

    std::optional<std::uint64_t> pending;  // the tick whose acks are still to come
    std::set<std::string> expected;
    const auto settle = [&] {
      if (!pending) return;
      acks.wait_acked(*pending, expected, options.step_timeout);
      ++stats.ticks;
      pending.reset();
    };
    for (const std::size_t i : order) {
      const RecordedSample& s = recording.samples[i];
      if (s.topic == *ack_topic) continue;  // the replay's own clients answer
      if (pending) {
        const auto barrier = last_ack.find(*pending);
        if (s.topic == *tick_topic || (barrier != last_ack.end() && s.source_ns > barrier->second))
          settle();
      }
      if (s.topic == *tick_topic) {
        if (!s.valid_data || s.key_only) continue;
        const std::uint64_t seq = m.decode(i).as<runtime::ClockTick>().seq;
        expected = acks.registered();
        m.replay(i, stats);
        pending = seq;
        continue;
      }
      m.replay(i, stats);
    }
    settle();
  }
  for (const auto& p : m.pubs)
    (void)dds_wait_for_acks(p.writer.h, DDS_SECS(2));
  return stats;
}

}  // namespace ethoarena::recording
