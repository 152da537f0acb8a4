#include "ethoarena/runtime/introspection.hpp"

#include <dds/ddsi/ddsi_serdata.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "ethoarena/common/error.hpp"
#include "ethoarena/runtime/dds_error.hpp"
#include "ethoarena/runtime/reader.hpp"

namespace ethoarena::runtime {
namespace {
using SteadyClock = std::chrono::steady_clock;

bool same_participant(const dds_guid_t& a, const dds_guid_t& b) {
  return std::memcmp(a.v, b.v, 12) == 0;  // the first 12 bytes of a GUID are its participant prefix
}

void take_endpoints(dds_entity_t reader, bool writer, const dds_guid_t& self,
                    std::map<std::string, EndpointInfo>& out) {
  for (;;) {
    void* buffers[32] = {};
    dds_sample_info_t infos[32];
    const dds_return_t n = dds_check(dds_take(reader, buffers, infos, 32, 32), "dds_take(builtin)");
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) {
      const auto* ep = static_cast<const dds_builtintopic_endpoint_t*>(buffers[i]);
      std::string key(reinterpret_cast<const char*>(ep->key.v), 16);
      if (!infos[i].valid_data) {
        continue;
      }
      if (same_participant(ep->participant_key, self)) continue;
      EndpointInfo info;
      info.topic = ep->topic_name;
      info.type = ep->type_name;
      info.writer = writer;
      info.qos = read_qos(ep->qos);
      info.participant = ep->participant_key;
      if (infos[i].instance_state == DDS_IST_ALIVE) {
        out[key] = std::move(info);
      } else {
        out.erase(key);
      }
    }
    dds_return_loan(reader, buffers, n);
  }
}
}  // namespace

std::vector<EndpointInfo> discover_endpoints(
    const Participant& participant, std::chrono::nanoseconds window,
    const std::function<bool(const std::vector<EndpointInfo>&)>& stop_early) {
  dds_guid_t self{};
  dds_check(dds_get_guid(participant.handle(), &self), "dds_get_guid");
  const Entity pubs(dds_check(
      dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
      "dds_create_reader(DCPSPublication)"));
  const Entity subs(dds_check(
      dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
      "dds_create_reader(DCPSSubscription)"));
  const Entity waitset(dds_check(dds_create_waitset(participant.handle()), "dds_create_waitset"));
  const Entity c1(
      dds_check(dds_create_readcondition(pubs.get(), DDS_ANY_STATE), "dds_create_readcondition"));
  const Entity c2(
      dds_check(dds_create_readcondition(subs.get(), DDS_ANY_STATE), "dds_create_readcondition"));
  dds_check(dds_waitset_attach(waitset.get(), c1.get(), 1), "dds_waitset_attach");
  dds_check(dds_waitset_attach(waitset.get(), c2.get(), 2), "dds_waitset_attach");
  std::map<std::string, EndpointInfo> found;
  const auto deadline = SteadyClock::now() + window;
  auto list = [&] {
    std::vector<EndpointInfo> v;
    for (const auto& [k, e] : found)
      v.push_back(e);
    return v;
  };
  for (;;) {
    take_endpoints(pubs.get(), true, self, found);
    take_endpoints(subs.get(), false, self, found);
    if (stop_early && stop_early(list())) break;
    const auto left = deadline - SteadyClock::now();
    if (left <= std::chrono::nanoseconds::zero()) break;
    dds_check(dds_waitset_wait(waitset.get(), nullptr, 0, left.count()), "dds_waitset_wait");
  }
  auto v = list();
  // Built-in topics ("DCPS…") are not interesting to users.
  v.erase(std::remove_if(v.begin(), v.end(),
                         [](const EndpointInfo& e) { return e.topic.rfind("DCPS", 0) == 0; }),
          v.end());
  return v;
}

std::vector<TopicSummary> summarize(const std::vector<EndpointInfo>& endpoints) {
  std::map<std::pair<std::string, std::string>, TopicSummary> by;
  for (const auto& e : endpoints) {
    auto& s = by[{e.topic, e.type}];
    s.topic = e.topic;
    s.type = e.type;
    if (e.writer) {
      ++s.writers;
      if (!s.writer_qos) s.writer_qos = e.qos;
    } else {
      ++s.readers;
    }
  }
  std::vector<TopicSummary> out;
  for (auto& [k, s] : by)
    out.push_back(std::move(s));
  return out;
}

GenericReader::GenericReader(const Participant& participant, const std::string& topic,
                             const TypeRegistry& registry, std::chrono::nanoseconds timeout)
    : topic_name_(topic) {
  // Find a writer of the topic: its type name, QoS and type information.
  const Entity pubs(dds_check(
      dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
      "dds_create_reader(DCPSPublication)"));
  bool found = false;
  const auto deadline = SteadyClock::now() + timeout;
  while (!found) {
    void* buffers[32] = {};
    dds_sample_info_t infos[32];
    const dds_return_t n =
        dds_check(dds_take(pubs.get(), buffers, infos, 32, 32), "dds_take(DCPSPublication)");
    struct Loan {
      dds_entity_t reader;
      void** buffers;
      dds_return_t n;
      ~Loan() {
        if (n > 0) dds_return_loan(reader, buffers, n);
      }
    } loan{pubs.get(), buffers, n};
    for (dds_return_t i = 0; i < n && !found; ++i) {
      auto* ep = static_cast<dds_builtintopic_endpoint_t*>(buffers[i]);
      if (!infos[i].valid_data || topic != ep->topic_name) continue;
      found = true;
      type_name_ = ep->type_name;
      qos_ = read_qos(ep->qos);
      known_ = registry.find(type_name_);
      if (known_ == nullptr) resolve_type(participant, ep, deadline);
    }
    if (found) break;
    const auto left = deadline - SteadyClock::now();
    if (left <= std::chrono::nanoseconds::zero()) {
      throw Error(ErrorCategory::kMiddleware,
                  fmt::format("no writer of topic '{}' found within {:.1f} s", topic,
                              std::chrono::duration<double>(timeout).count()));
    }
    (void)wait_for_data_on(
        pubs.get(), std::min<std::chrono::nanoseconds>(left, std::chrono::milliseconds(100)));
  }
  qos_.depth = 64;  // keep a backlog for echo; history is not part of matching
  const Qos q(qos_);
  const dds_topic_descriptor_t* descriptor =
      known_ != nullptr ? known_->descriptor : discovered_.get();
  topic_ = Entity(
      dds_check(dds_create_topic(participant.handle(), descriptor, topic.c_str(), nullptr, nullptr),
                "dds_create_topic(" + topic + ")"));
  reader_ =
      Entity(dds_check(dds_create_reader(participant.handle(), topic_.get(), q.get(), nullptr),
                       "dds_create_reader(" + topic + ")"));
}

void GenericReader::resolve_type(const Participant& participant,
                                 dds_builtintopic_endpoint_t* endpoint,
                                 std::chrono::steady_clock::time_point deadline) {
  const dds_typeinfo_t* type_info = nullptr;
  if (dds_builtintopic_get_endpoint_type_info(endpoint, &type_info) != DDS_RETCODE_OK ||
      type_info == nullptr) {
    throw Error(
        ErrorCategory::kMiddleware,
        fmt::format(
            "topic '{}' has type '{}', which is not known here, and its writer sent no type "
            "information",
            topic_name_, type_name_));
  }
  const auto left =
      std::max<std::chrono::nanoseconds>(deadline - SteadyClock::now(), std::chrono::seconds(1));
  dds_topic_descriptor_t* descriptor = nullptr;
  const dds_return_t rc = dds_create_topic_descriptor(DDS_FIND_SCOPE_GLOBAL, participant.handle(),
                                                      type_info, left.count(), &descriptor);
  if (rc != DDS_RETCODE_OK || descriptor == nullptr) {
    throw Error(ErrorCategory::kMiddleware,
                fmt::format("topic '{}' (type '{}'): cannot resolve the type from "
                            "discovery: {}{}",
                            topic_name_, type_name_, dds_strretcode(rc),
                            rc == DDS_RETCODE_UNSUPPORTED
                                ? " (Cyclone 0.10.2 rebuilds only @final types from "
                                  "discovery; add the type to the registry)"
                                : ""));
  }
  discovered_.reset(descriptor);
}

void GenericReader::DescriptorDeleter::operator()(dds_topic_descriptor_t* d) const noexcept {
  (void)dds_delete_topic_descriptor(d);
}

GenericReader::~GenericReader() {
  reader_.reset();
  topic_.reset();
}

bool GenericReader::wait_for_data(std::chrono::nanoseconds timeout) const {
  return wait_for_data_on(reader_.get(), timeout);
}

std::vector<GenericSample> GenericReader::take(std::size_t max) {
  std::vector<GenericSample> out;
  if (known_ != nullptr) {
    std::vector<void*> buffers(max, nullptr);
    std::vector<dds_sample_info_t> infos(max);
    const dds_return_t n = dds_check(
        dds_take(reader_.get(), buffers.data(), infos.data(), max, static_cast<uint32_t>(max)),
        "dds_take(" + topic_name_ + ")");
    for (dds_return_t i = 0; i < n; ++i) {
      GenericSample s;
      s.valid = infos[i].valid_data;
      s.info = infos[i];
      if (s.valid) s.json = known_->to_json(buffers[i]);
      out.push_back(std::move(s));
    }
    if (n > 0) dds_return_loan(reader_.get(), buffers.data(), n);
  }
  if (known_ != nullptr) return out;
  std::vector<ddsi_serdata*> data(max, nullptr);
  std::vector<dds_sample_info_t> infos(max);
  const dds_return_t n =
      dds_check(dds_takecdr(reader_.get(), data.data(), static_cast<uint32_t>(max), infos.data(),
                            DDS_ANY_STATE),
                "dds_takecdr(" + topic_name_ + ")");
  for (dds_return_t i = 0; i < n; ++i) {
    GenericSample s;
    s.valid = infos[i].valid_data;
    s.info = infos[i];
    if (s.valid) {
      const uint32_t size = ddsi_serdata_size(data[i]);
      s.cdr.resize(size);
      ddsi_serdata_to_ser(data[i], 0, size, s.cdr.data());
    }
    ddsi_serdata_unref(data[i]);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace ethoarena::runtime
