#include "ethoarena/runtime/serialized_writer.hpp"

#include <algorithm>
#include <memory>

#include "ethoarena/runtime/dds_error.hpp"

namespace ethoarena::runtime {

SerializedWriter::SerializedWriter(const UntypedTopic& topic, const std::optional<QosSpec>& qos,
                                   SerializedWriterOptions options)
    : descriptor_(&topic.descriptor()), topic_name_(topic.name()) {
  Qos q(qos.value_or(topic.qos()));
  dds_qset_writer_data_lifecycle(q.get(), options.autodispose_unregistered);
  writer_ =
      Entity(dds_check(dds_create_writer(topic.participant(), topic.handle(), q.get(), nullptr),
                       "dds_create_writer(" + topic_name_ + ")"));
}

void SerializedWriter::write(std::string_view cdr, const CdrCheck& check,
                             dds_time_t source_time) const {
  const DecodedSample sample(*descriptor_, cdr, check);
  dds_check(dds_write_ts(writer_.get(), sample.get(), source_time),
            "dds_write_ts(" + topic_name_ + ")");
}

void SerializedWriter::dispose(std::string_view cdr, const CdrCheck& check,
                               dds_time_t source_time) const {
  const DecodedSample sample(*descriptor_, cdr, check);
  dds_check(dds_dispose_ts(writer_.get(), sample.get(), source_time),
            "dds_dispose_ts(" + topic_name_ + ")");
}

SerializedWriter::Unregistered SerializedWriter::unregister(std::string_view cdr,
                                                            const CdrCheck& check,
                                                            dds_time_t source_time) const {
  const DecodedSample sample(*descriptor_, cdr, check);
  const dds_return_t rc = dds_unregister_instance_ts(writer_.get(), sample.get(), source_time);
  if (rc == DDS_RETCODE_PRECONDITION_NOT_MET || rc == DDS_RETCODE_BAD_PARAMETER)
    return Unregistered::kNotRegistered;
  dds_check(rc, "dds_unregister_instance_ts(" + topic_name_ + ")");
  return Unregistered::kDone;
}

int SerializedWriter::matched() const {
  dds_publication_matched_status_t status{};
  dds_check(dds_get_publication_matched_status(writer_.get(), &status),
            "dds_get_publication_matched_status(" + topic_name_ + ")");
  return static_cast<int>(status.current_count);
}

bool SerializedWriter::wait_for_acks(std::chrono::nanoseconds timeout) const {
  const dds_return_t rc = dds_wait_for_acks(writer_.get(), timeout.count());
  if (rc == DDS_RETCODE_TIMEOUT) return false;
  dds_check(rc, "dds_wait_for_acks(" + topic_name_ + ")");
  return true;
}

bool wait_for_readers(const std::vector<const SerializedWriter*>& writers,
                      std::chrono::nanoseconds timeout) {
  std::vector<dds_entity_t> handles;
  for (const SerializedWriter* w : writers)
    handles.push_back(w->handle());
  return wait_for_readers(handles, timeout);
}

bool wait_for_readers(const std::vector<dds_entity_t>& writers, std::chrono::nanoseconds timeout) {
  const auto matched = [](dds_entity_t w) {
    dds_publication_matched_status_t status{};
    dds_check(dds_get_publication_matched_status(w, &status), "dds_get_publication_matched_status");
    return status.current_count > 0;
  };
  const auto all = [&] { return std::all_of(writers.begin(), writers.end(), matched); };
  if (writers.empty() || all()) return true;
  const dds_entity_t participant =
      dds_check(dds_get_participant(writers.front()), "dds_get_participant");
  const Entity waitset(dds_check(dds_create_waitset(participant), "dds_create_waitset"));
  for (const dds_entity_t w : writers) {
    dds_check(dds_set_status_mask(w, DDS_PUBLICATION_MATCHED_STATUS), "dds_set_status_mask");
    dds_check(dds_waitset_attach(waitset.get(), w, w), "dds_waitset_attach");
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (all()) return true;
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) return false;
    dds_check(dds_waitset_wait(waitset.get(), nullptr, 0,
                               std::chrono::duration_cast<std::chrono::nanoseconds>(left).count()),
              "dds_waitset_wait");
  }
}

}  // namespace ethoarena::runtime
