#include "ethoarena/runtime/waitset.hpp"

#include <algorithm>

#include "ethoarena/runtime/dds_error.hpp"

namespace ethoarena::runtime {

DataWaiter::DataWaiter(dds_entity_t reader)
    : waitset_(dds_check(
          dds_create_waitset(dds_check(dds_get_participant(reader), "dds_get_participant")),
          "dds_create_waitset")),
      condition_(
          dds_check(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition")) {
  dds_check(dds_waitset_attach(waitset_.get(), condition_.get(), 0), "dds_waitset_attach");
}

void DataWaiter::add(dds_entity_t reader) {
  Entity condition(
      dds_check(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition"));
  dds_check(dds_waitset_attach(waitset_.get(), condition.get(), 0), "dds_waitset_attach");
  more_.push_back(std::move(condition));
}

bool DataWaiter::wait(std::chrono::nanoseconds timeout) const {
  const dds_return_t n = dds_check(
      dds_waitset_wait(waitset_.get(), nullptr, 0, timeout.count() < 0 ? 0 : timeout.count()),
      "dds_waitset_wait");
  return n > 0;
}

WaitSet::WaitSet(const Participant& participant)
    : waitset_(dds_check(dds_create_waitset(participant.handle()), "dds_create_waitset")),
      guard_(
          dds_check(dds_create_guardcondition(participant.handle()), "dds_create_guardcondition")) {
  dds_check(dds_waitset_attach(waitset_.get(), guard_.get(), kGuard), "dds_waitset_attach(guard)");
}

void WaitSet::trigger() const {
  dds_check(dds_set_guardcondition(guard_.get(), true), "dds_set_guardcondition");
}

void WaitSet::attach_reader(dds_entity_t reader, dds_attach_t token, uint32_t mask) {
  Entity condition(dds_check(dds_create_readcondition(reader, mask), "dds_create_readcondition"));
  dds_check(dds_waitset_attach(waitset_.get(), condition.get(), token), "dds_waitset_attach");
  conditions_.push_back(std::move(condition));
}

std::vector<dds_attach_t> WaitSet::wait(std::chrono::nanoseconds timeout) {
  std::vector<dds_attach_t> triggered(conditions_.size() + 1);
  const dds_return_t n =
      dds_check(dds_waitset_wait(waitset_.get(), triggered.data(), triggered.size(),
                                 timeout.count() < 0 ? 0 : timeout.count()),
                "dds_waitset_wait");
  triggered.resize(std::min(static_cast<std::size_t>(n), triggered.size()));
  for (const dds_attach_t t : triggered) {
    if (t == kGuard) {
      bool was = false;
      (void)dds_take_guardcondition(guard_.get(), &was);
    }
  }
  return triggered;
}

}  // namespace ethoarena::runtime
