#include "ethoarena/system/recorder.hpp"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <fmt/format.h>
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <zlib.h>

#include <thread>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/runtime/dds_error.hpp"
#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "recording.pb.h"

namespace ethoarena::system {
namespace {

namespace pb = ethoarena::recorder;
constexpr const char* kMagic = "ethoarena-recording";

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

void append_record(std::string& out, const pb::Record& record) {
  google::protobuf::io::StringOutputStream stream(&out);
  google::protobuf::io::CodedOutputStream coded(&stream);
  coded.WriteVarint32(static_cast<std::uint32_t>(record.ByteSizeLong()));
  record.SerializeToCodedStream(&coded);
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
    Handle topic;
    Handle reader;
    Handle condition;
  };
  std::vector<Sub> subs;
  Handle waitset{0};
  pb::Header header;
};

Recorder::Recorder(const runtime::Participant& participant, const std::vector<std::string>& topics)
    : impl_(std::make_unique<Impl>()) {
  if (topics.empty()) throw Error(ErrorCategory::kUsage, "record: name at least one topic");
  const auto known = known_topics();
  impl_->waitset.reset(
      runtime::dds_check(dds_create_waitset(participant.handle()), "dds_create_waitset"));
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
    impl_->subs.push_back({name, std::move(topic), std::move(reader), std::move(condition)});
  }
}

Recorder::~Recorder() = default;

std::uint64_t Recorder::record(const std::filesystem::path& file,
                               std::chrono::steady_clock::time_point deadline,
                               const std::atomic<bool>& stop) {
  std::string out;
  impl_->header.set_start_ns(now_ns());
  pb::Record head;
  *head.mutable_header() = impl_->header;
  append_record(out, head);
  std::uint64_t n = 0;
  const auto drain = [&](std::uint32_t id) {
    for (;;) {
      struct ddsi_serdata* sd = nullptr;
      dds_sample_info_t info{};
      const dds_return_t got = dds_takecdr(impl_->subs[id].reader.h, &sd, 1, &info, DDS_ANY_STATE);
      if (got <= 0) return;
      const std::uint32_t size = ddsi_serdata_size(sd);
      std::string cdr(size, '\0');
      ddsi_serdata_to_ser(sd, 0, size, cdr.data());
      ddsi_serdata_unref(sd);
      pb::Record r;
      auto* s = r.mutable_sample();
      s->set_topic_id(id);
      s->set_source_ns(info.source_timestamp);
      s->set_received_ns(now_ns());
      s->set_crc32(static_cast<std::uint32_t>(
          ::crc32(0L, reinterpret_cast<const Bytef*>(cdr.data()), static_cast<uInt>(cdr.size()))));
      s->set_cdr(std::move(cdr));
      s->set_valid_data(info.valid_data);
      s->set_instance_state(static_cast<std::uint32_t>(info.instance_state));
      append_record(out, r);
      ++n;
      count_.store(n);
    }
  };
  while (!stop.load() && std::chrono::steady_clock::now() < deadline) {
    // Wake at least every 100 ms to notice `stop`.
    const auto left = std::min<std::chrono::nanoseconds>(
        deadline - std::chrono::steady_clock::now(), std::chrono::milliseconds(100));
    std::vector<dds_attach_t> triggered(impl_->subs.size());
    const dds_return_t k =
        dds_waitset_wait(impl_->waitset.h, triggered.data(), triggered.size(), left.count());
    for (dds_return_t i = 0; i < k; ++i)
      drain(static_cast<std::uint32_t>(triggered[static_cast<std::size_t>(i)]));
  }
  for (std::uint32_t id = 0; id < impl_->subs.size(); ++id)
    drain(id);
  pb::Record foot;
  foot.mutable_footer()->set_samples(n);
  foot.mutable_footer()->set_end_ns(now_ns());
  append_record(out, foot);
  write_file_atomically(file, out);
  return n;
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
  std::vector<runtime::QosSpec> qos;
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
    const auto crc = static_cast<std::uint32_t>(::crc32(
        0L, reinterpret_cast<const Bytef*>(s.cdr().data()), static_cast<uInt>(s.cdr().size())));
    if (crc != s.crc32()) throw fail(offset, "sample payload damaged (checksum mismatch)");
    rec.samples.push_back({s.topic_id(), s.source_ns(), s.received_ns(), s.cdr(), s.valid_data()});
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
    Handle topic;
    Handle writer;
    const dds_topic_descriptor_t* descriptor = nullptr;
  };
  std::vector<Pub> pubs;
  const Recording* recording = nullptr;
};

Replayer::Replayer(const runtime::Participant& participant, const Recording& recording)
    : impl_(std::make_unique<Impl>()) {
  impl_->recording = &recording;
  const auto known = known_topics();
  for (const auto& t : recording.topics) {
    const KnownTopic& k = find_known(known, t.name);
    const runtime::Qos qos(k.qos);
    Handle topic(runtime::dds_check(
        dds_create_topic(participant.handle(), k.descriptor, k.name.c_str(), qos.get(), nullptr),
        "dds_create_topic(" + t.name + ")"));
    Handle writer(
        runtime::dds_check(dds_create_writer(participant.handle(), topic.h, qos.get(), nullptr),
                           "dds_create_writer(" + t.name + ")"));
    impl_->pubs.push_back({std::move(topic), std::move(writer), k.descriptor});
  }
}

Replayer::~Replayer() = default;

std::uint64_t Replayer::run(double rate) {
  const Recording& recording = *impl_->recording;
  const auto& pubs = impl_->pubs;
  const auto start = std::chrono::steady_clock::now();
  const std::int64_t first = recording.samples.empty() ? 0 : recording.samples.front().received_ns;
  std::uint64_t written = 0;
  std::vector<unsigned char> buffer;
  for (const auto& s : recording.samples) {
    if (rate > 0) {
      // Pacing, not synchronisation: the recording's own clock says when this sample is due.
      const auto due = start + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                   static_cast<double>(s.received_ns - first) / rate));
      std::this_thread::sleep_until(due);
    }
    if (!s.valid_data) continue;
    const Impl::Pub& p = pubs[s.topic];
    const std::string& name = recording.topics[s.topic].name;
    // Encapsulation header: 2 bytes representation id, 2 bytes options. Little-endian XCDR1/XCDR2.
    if (s.cdr.size() < 4)
      throw Error(ErrorCategory::kParse,
                  fmt::format("sample of {}: no encapsulation header", name));
    const unsigned id = static_cast<unsigned char>(s.cdr[1]) |
                        (static_cast<unsigned>(static_cast<unsigned char>(s.cdr[0])) << 8);
    std::uint32_t xcdr = 0;
    if (id == 0x0001 || id == 0x0003) xcdr = 1;
    if (id == 0x0007 || id == 0x0009 || id == 0x000b) xcdr = 2;
    if (xcdr == 0)
      throw Error(ErrorCategory::kParse,
                  fmt::format("sample of {}: representation {:#06x} not supported", name, id));
    buffer.assign(p.descriptor->m_size, 0);
    dds_istream_t in;
    dds_istream_init(&in, static_cast<std::uint32_t>(s.cdr.size() - 4), s.cdr.data() + 4, xcdr);
    (void)dds_stream_read(&in, reinterpret_cast<char*>(buffer.data()), p.descriptor->m_ops);
    dds_istream_fini(&in);
    const dds_return_t rc = dds_write_ts(p.writer.h, buffer.data(), s.source_ns);
    dds_sample_free(buffer.data(), p.descriptor, DDS_FREE_CONTENTS);
    runtime::dds_check(rc, "dds_write_ts(" + name + ")");
    ++written;
  }
  for (const auto& p : pubs)
    (void)dds_wait_for_acks(p.writer.h, DDS_SECS(2));
  return written;
}

}  // namespace ethoarena::system
