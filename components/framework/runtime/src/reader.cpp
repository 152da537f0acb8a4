#include "ethoarena/runtime/reader.hpp"

#include "ethoarena/runtime/entity.hpp"

namespace ethoarena::runtime::detail {
namespace {
void data_available(dds_entity_t /*reader*/, void* arg) {
  static_cast<const ReaderListeners*>(arg)->on_data_available();
}
void liveliness_changed(dds_entity_t /*reader*/, const dds_liveliness_changed_status_t status,
                        void* arg) {
  static_cast<const ReaderListeners*>(arg)->on_liveliness_changed(status);
}
void deadline_missed(dds_entity_t /*reader*/, const dds_requested_deadline_missed_status_t status,
                     void* arg) {
  static_cast<const ReaderListeners*>(arg)->on_deadline_missed(status);
}
void subscription_matched(dds_entity_t /*reader*/, const dds_subscription_matched_status_t status,
                          void* arg) {
  static_cast<const ReaderListeners*>(arg)->on_subscription_matched(status);
}
}  // namespace

ListenerBinding::ListenerBinding(ReaderListeners listeners)
    : listeners_(std::move(listeners)), listener_(dds_create_listener(&listeners_)) {
  if (listeners_.on_data_available) dds_lset_data_available(listener_, data_available);
  if (listeners_.on_liveliness_changed) dds_lset_liveliness_changed(listener_, liveliness_changed);
  if (listeners_.on_deadline_missed) dds_lset_requested_deadline_missed(listener_, deadline_missed);
  if (listeners_.on_subscription_matched)
    dds_lset_subscription_matched(listener_, subscription_matched);
}

ListenerBinding::~ListenerBinding() {
  dds_delete_listener(listener_);
}

}  // namespace ethoarena::runtime::detail

namespace ethoarena::runtime {

bool wait_for_data_on(dds_entity_t reader, std::chrono::nanoseconds timeout) {
  const dds_entity_t participant = dds_check(dds_get_participant(reader), "dds_get_participant");
  const Entity waitset(dds_check(dds_create_waitset(participant), "dds_create_waitset"));
  const Entity condition(
      dds_check(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition"));
  dds_check(dds_waitset_attach(waitset.get(), condition.get(), 0), "dds_waitset_attach");
  const dds_return_t n =
      dds_check(dds_waitset_wait(waitset.get(), nullptr, 0, timeout.count()), "dds_waitset_wait");
  return n > 0;
}

}  // namespace ethoarena::runtime
