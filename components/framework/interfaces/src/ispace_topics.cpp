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
      runtime::AnyTopicSpec{topics::kObservedPoseV2, &sst_dds::topics::pose_v2.descriptor(),
                            sst_dds::topics::pose_v2.qos},
  };
  return table;
}

void add_ispace_types(runtime::TypeRegistry& registry) {
  registry.add(runtime::JsonFields<VisionStats>{}
                   .value("component", &VisionStats::component)
                   .value("received", &VisionStats::received)
                   .value("published", &VisionStats::published)
                   .value("dropped", &VisionStats::dropped)
                   .value("stale", &VisionStats::stale)
                   .value("out_of_order", &VisionStats::out_of_order)
                   .value("seq_jumps", &VisionStats::seq_jumps)
                   .value("resyncs", &VisionStats::resyncs)
                   .value("refused_source", &VisionStats::refused_source)
                   .value("malformed", &VisionStats::malformed)
                   .value("truncated", &VisionStats::truncated)
                   .value("oversized", &VisionStats::oversized)
                   .value("wrong_magic", &VisionStats::wrong_magic)
                   .value("wrong_version", &VisionStats::wrong_version)
                   .value("kernel_drops", &VisionStats::kernel_drops)
                   .value("unknown_tags", &VisionStats::unknown_tags)
                   .value("low_confidence", &VisionStats::low_confidence)
                   .value("last_seq", &VisionStats::last_seq)
                   .value("last_capture_age_s", &VisionStats::last_capture_age_s));
  registry.add(runtime::JsonFields<RobotState>{}
                   .value("id", &RobotState::id)
                   .value("link_up", &RobotState::link_up)
                   .value("online", &RobotState::online)
                   .value("battery", &RobotState::battery)
                   .value("x", &RobotState::x)
                   .value("y", &RobotState::y)
                   .value("heading", &RobotState::heading)
                   .value("pose_source", &RobotState::pose_source)
                   .value("odom_x", &RobotState::odom_x)
                   .value("odom_y", &RobotState::odom_y)
                   .value("odom_heading", &RobotState::odom_heading)
                   .value("vx", &RobotState::vx)
                   .value("vy", &RobotState::vy)
                   .value("omega", &RobotState::omega)
                   .value("gripper", &RobotState::gripper)
                   .value("grip_phase", &RobotState::grip_phase)
                   .value("timed_out", &RobotState::timed_out)
                   .value("bad_commands", &RobotState::bad_commands)
                   .value("bad_poses", &RobotState::bad_poses)
                   .value("foreign_status", &RobotState::foreign_status)
                   .value("toy_x", &RobotState::toy_x)
                   .value("toy_y", &RobotState::toy_y)
                   .value("error_code", &RobotState::error_code)
                   .value("error_text", &RobotState::error_text)
                   .value("commands_sent", &RobotState::commands_sent)
                   .value("status_received", &RobotState::status_received)
                   .value("crc_errors", &RobotState::crc_errors)
                   .value("skipped_bytes", &RobotState::skipped_bytes)
                   .value("malformed", &RobotState::malformed)
                   .value("connects", &RobotState::connects)
                   .value("disconnects", &RobotState::disconnects));
  registry.add(runtime::JsonFields<TrackedBody>{}
                   .value("id", &TrackedBody::id)
                   .value("component", &TrackedBody::component)
                   .names("state", &TrackedBody::state, {"waiting", "fresh", "stale"})
                   .value("age_s", &TrackedBody::age_s)
                   .value("x", &TrackedBody::x)
                   .value("y", &TrackedBody::y)
                   .value("heading", &TrackedBody::heading)
                   .value("vx", &TrackedBody::vx)
                   .value("vy", &TrackedBody::vy)
                   .value("received", &TrackedBody::received)
                   .value("rejected", &TrackedBody::rejected)
                   .value("out_of_order", &TrackedBody::out_of_order)
                   .value("stale_events", &TrackedBody::stale_events)
                   .value("time", &TrackedBody::time));
}

}  // namespace ethoarena::ispace_dds
