#include "ethoarena/ispace_dds/topics.hpp"

#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::ispace_dds {

const std::vector<runtime::AnyTopicSpec>& all_topics() {
  static const std::vector<runtime::AnyTopicSpec> table{
      runtime::erased(topics::vision_stats),
      runtime::erased(topics::robot_status),
      runtime::erased(topics::sim_robot),
      runtime::erased(topics::tracking),
      runtime::AnyTopicSpec{topics::kTruth, &sst_dds::topics::pose.descriptor(),
                            sst_dds::topics::pose.qos},
      runtime::AnyTopicSpec{topics::kObservedPose, &sst_dds::topics::pose.descriptor(),
                            sst_dds::topics::pose.qos},
  };
  return table;
}

void add_ispace_types(runtime::TypeRegistry& registry) {
  registry.add<VisionStats>([](const VisionStats& s) {
    return nlohmann::json{{"component", s.component},
                          {"received", s.received},
                          {"published", s.published},
                          {"dropped", s.dropped},
                          {"stale", s.stale},
                          {"out_of_order", s.out_of_order},
                          {"seq_jumps", s.seq_jumps},
                          {"resyncs", s.resyncs},
                          {"refused_source", s.refused_source},
                          {"malformed", s.malformed},
                          {"truncated", s.truncated},
                          {"oversized", s.oversized},
                          {"wrong_magic", s.wrong_magic},
                          {"wrong_version", s.wrong_version},
                          {"kernel_drops", s.kernel_drops},
                          {"unknown_tags", s.unknown_tags},
                          {"low_confidence", s.low_confidence},
                          {"last_seq", s.last_seq},
                          {"last_capture_age_s", s.last_capture_age_s}};
  });
  registry.add<RobotState>([](const RobotState& r) {
    return nlohmann::json{{"id", r.id},
                          {"link_up", r.link_up},
                          {"online", r.online},
                          {"battery", r.battery},
                          {"x", r.x},
                          {"y", r.y},
                          {"heading", r.heading},
                          {"pose_source", r.pose_source},
                          {"odom_x", r.odom_x},
                          {"odom_y", r.odom_y},
                          {"odom_heading", r.odom_heading},
                          {"vx", r.vx},
                          {"vy", r.vy},
                          {"omega", r.omega},
                          {"gripper", r.gripper},
                          {"grip_phase", r.grip_phase},
                          {"timed_out", r.timed_out},
                          {"bad_commands", r.bad_commands},
                          {"bad_poses", r.bad_poses},
                          {"foreign_status", r.foreign_status},
                          {"toy_x", r.toy_x},
                          {"toy_y", r.toy_y},
                          {"error_code", r.error_code},
                          {"error_text", r.error_text},
                          {"commands_sent", r.commands_sent},
                          {"status_received", r.status_received},
                          {"crc_errors", r.crc_errors},
                          {"skipped_bytes", r.skipped_bytes},
                          {"malformed", r.malformed},
                          {"connects", r.connects},
                          {"disconnects", r.disconnects}};
  });
  registry.add<TrackedBody>([](const TrackedBody& t) {
    static constexpr const char* kStates[] = {"waiting", "fresh", "stale"};
    return nlohmann::json{{"id", t.id},
                          {"component", t.component},
                          {"state", t.state < 3 ? kStates[t.state] : "?"},
                          {"age_s", t.age_s},
                          {"x", t.x},
                          {"y", t.y},
                          {"heading", t.heading},
                          {"vx", t.vx},
                          {"vy", t.vy},
                          {"received", t.received},
                          {"rejected", t.rejected},
                          {"out_of_order", t.out_of_order},
                          {"stale_events", t.stale_events},
                          {"time", t.time}};
  });
}

}  // namespace ethoarena::ispace_dds
