#include "ethoarena/ispace_dds/topics.hpp"

namespace ethoarena::ispace_dds {

runtime::QosSpec vision_stats_qos() {
  return runtime::preset(runtime::TopicKind::kHeartbeat);
}
runtime::QosSpec robot_status_qos() {
  return runtime::preset(runtime::TopicKind::kState);
}

}  // namespace ethoarena::ispace_dds
