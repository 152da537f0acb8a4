#include "ethoarena/runtime/qos.hpp"

#include <fmt/format.h>

#include <new>

#include "ethoarena/common/error.hpp"

namespace ethoarena::runtime {
namespace {
using std::chrono::milliseconds;

dds_duration_t to_dds(milliseconds d) {
  return DDS_MSECS(d.count());
}
milliseconds from_dds(dds_duration_t d) {
  return milliseconds(d / DDS_NSECS_IN_MSEC);
}
}  // namespace

std::string_view to_string(TopicKind kind) noexcept {
  switch (kind) {
    case TopicKind::kState:
      return "state";
    case TopicKind::kSensorStream:
      return "sensor";
    case TopicKind::kCommand:
      return "command";
    case TopicKind::kFrame:
      return "frame";
    case TopicKind::kParameter:
      return "parameter";
    case TopicKind::kHeartbeat:
      return "heartbeat";
  }
  return "?";
}

TopicKind topic_kind_from_string(std::string_view name) {
  for (const TopicKind k : {TopicKind::kState, TopicKind::kSensorStream, TopicKind::kCommand,
                            TopicKind::kFrame, TopicKind::kParameter, TopicKind::kHeartbeat}) {
    if (to_string(k) == name) return k;
  }
  throw Error(
      ErrorCategory::kValidation,
      fmt::format(
          "unknown topic kind '{}' (known: state, sensor, command, frame, parameter, heartbeat)",
          name));
}

Qos::Qos(const QosSpec& spec) : qos_(dds_create_qos()) {
  if (qos_ == nullptr) throw std::bad_alloc();
  dds_qset_reliability(qos_, spec.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       to_dds(spec.max_blocking_time));
  if (spec.depth <= 0) {
    dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, spec.depth);
  }
  dds_qset_durability(
      qos_, spec.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  if (spec.liveliness_lease)
    dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, to_dds(*spec.liveliness_lease));
  if (spec.lifespan) dds_qset_lifespan(qos_, to_dds(*spec.lifespan));
  if (spec.deadline) dds_qset_deadline(qos_, to_dds(*spec.deadline));
}

Qos::~Qos() {
  if (qos_ != nullptr) dds_delete_qos(qos_);
}

QosSpec read_qos(const dds_qos_t* qos) {
  QosSpec spec;
  dds_reliability_kind_t rel{};
  dds_duration_t blocking = 0;
  if (dds_qget_reliability(qos, &rel, &blocking)) {
    spec.reliable = rel == DDS_RELIABILITY_RELIABLE;
    spec.max_blocking_time = from_dds(blocking);
  }
  dds_history_kind_t hist{};
  int32_t depth = 1;
  if (dds_qget_history(qos, &hist, &depth)) spec.depth = hist == DDS_HISTORY_KEEP_ALL ? 0 : depth;
  dds_durability_kind_t dur{};
  if (dds_qget_durability(qos, &dur)) spec.transient_local = dur != DDS_DURABILITY_VOLATILE;
  dds_liveliness_kind_t lk{};
  dds_duration_t lease = 0;
  if (dds_qget_liveliness(qos, &lk, &lease) && lease != DDS_INFINITY)
    spec.liveliness_lease = from_dds(lease);
  dds_duration_t d = 0;
  if (dds_qget_lifespan(qos, &d) && d != DDS_INFINITY) spec.lifespan = from_dds(d);
  if (dds_qget_deadline(qos, &d) && d != DDS_INFINITY) spec.deadline = from_dds(d);
  return spec;
}

std::string describe(const QosSpec& spec) {
  std::string s = spec.reliable ? "reliable" : "best-effort";
  s += spec.depth <= 0 ? " keep-all" : fmt::format(" keep-last {}", spec.depth);
  s += spec.transient_local ? " transient-local" : " volatile";
  if (spec.liveliness_lease) s += fmt::format(" liveliness {}ms", spec.liveliness_lease->count());
  if (spec.lifespan) s += fmt::format(" lifespan {}ms", spec.lifespan->count());
  if (spec.deadline) s += fmt::format(" deadline {}ms", spec.deadline->count());
  return s;
}

}  // namespace ethoarena::runtime
