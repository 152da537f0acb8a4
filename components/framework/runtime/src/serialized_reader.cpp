#include "ethoarena/runtime/serialized_reader.hpp"

#include <dds/ddsi/ddsi_serdata.h>

#include <array>

#include "ethoarena/runtime/dds_error.hpp"

namespace ethoarena::runtime {
namespace {

std::string serialized(const ddsi_serdata* sd) {
  std::string cdr(ddsi_serdata_size(sd), '\0');
  ddsi_serdata_to_ser(sd, 0, cdr.size(), cdr.data());
  return cdr;
}

// The whole-sample CDR of the key in `key` (only the key fields set); empty if it cannot be made.
std::string key_sample_cdr(const ddsi_sertype* type, const dds_topic_descriptor_t& descriptor,
                           const ddsi_serdata* key) {
  std::vector<unsigned char> sample(descriptor.m_size, 0);
  if (!ddsi_serdata_untyped_to_sample(type, key, sample.data(), nullptr, nullptr)) return {};
  struct Free {
    const dds_topic_descriptor_t& d;
    std::vector<unsigned char>& s;
    ~Free() { dds_sample_free(s.data(), &d, DDS_FREE_CONTENTS); }
  } const free_sample{descriptor, sample};
  ddsi_serdata* full = ddsi_serdata_from_sample(type, SDK_DATA, sample.data());
  if (full == nullptr) return {};
  std::string cdr = serialized(full);
  ddsi_serdata_unref(full);
  return cdr;
}

}  // namespace

SerializedReader::SerializedReader(const UntypedTopic& topic, const std::optional<QosSpec>& qos)
    : descriptor_(&topic.descriptor()), topic_name_(topic.name()) {
  const Qos q(qos.value_or(topic.qos()));
  reader_ =
      Entity(dds_check(dds_create_reader(topic.participant(), topic.handle(), q.get(), nullptr),
                       "dds_create_reader(" + topic_name_ + ")"));
}

std::vector<SerializedSample> SerializedReader::take(std::size_t max) {
  std::vector<SerializedSample> out;
  constexpr std::size_t kBatch = 64;
  while (out.size() < max) {
    std::array<ddsi_serdata*, kBatch> sds{};
    std::array<dds_sample_info_t, kBatch> infos{};
    const auto want = static_cast<std::uint32_t>(std::min(kBatch, max - out.size()));
    const dds_return_t n =
        dds_check(dds_takecdr(reader_.get(), sds.data(), want, infos.data(), DDS_ANY_STATE),
                  "dds_takecdr(" + topic_name_ + ")");
    // Every taken serdata is ours to release, whatever happens below.
    struct Unref {
      std::array<ddsi_serdata*, kBatch>& sds;
      dds_return_t n;
      ~Unref() {
        for (dds_return_t i = 0; i < n; ++i)
          ddsi_serdata_unref(sds[static_cast<std::size_t>(i)]);
      }
    } const unref{sds, n};
    for (dds_return_t i = 0; i < n; ++i) {
      const ddsi_serdata* sd = sds[static_cast<std::size_t>(i)];
      SerializedSample s;
      s.info = infos[static_cast<std::size_t>(i)];
      if (s.info.valid_data) {
        if (type_ == nullptr) type_ = sd->type;
        s.cdr = serialized(sd);
      } else {
        if (type_ != nullptr) s.cdr = key_sample_cdr(type_, *descriptor_, sd);
        if (s.cdr.empty()) {
          s.cdr = serialized(sd);
          s.key_only = true;
        }
      }
      out.push_back(std::move(s));
    }
    if (static_cast<std::uint32_t>(n) < want) break;
  }
  return out;
}

int SerializedReader::matched() const {
  dds_subscription_matched_status_t status{};
  dds_check(dds_get_subscription_matched_status(reader_.get(), &status),
            "dds_get_subscription_matched_status(" + topic_name_ + ")");
  return static_cast<int>(status.current_count);
}

bool SerializedReader::wait_for_matched(int count, std::chrono::nanoseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const dds_entity_t participant =
      dds_check(dds_get_participant(reader_.get()), "dds_get_participant");
  const Entity waitset(dds_check(dds_create_waitset(participant), "dds_create_waitset"));
  dds_check(dds_set_status_mask(reader_.get(), DDS_SUBSCRIPTION_MATCHED_STATUS),
            "dds_set_status_mask");
  dds_check(dds_waitset_attach(waitset.get(), reader_.get(), reader_.get()), "dds_waitset_attach");
  for (;;) {
    if (matched() >= count) return true;
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) return false;
    dds_check(dds_waitset_wait(waitset.get(), nullptr, 0,
                               std::chrono::duration_cast<std::chrono::nanoseconds>(left).count()),
              "dds_waitset_wait");
  }
}

}  // namespace ethoarena::runtime
