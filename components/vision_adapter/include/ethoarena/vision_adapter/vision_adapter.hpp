#pragma once
/// @file
/// ethoarena-vision-adapter: UDP datagrams of the positioning system in, device poses out on the
/// same DDS topic the simulated devices use. Each cycle it drains the socket, publishes only the
/// newest valid packet (core/wire VisionIntake) and counts the rest; the counters go out on
/// ethoarena/ispace/vision/stats at the heartbeat period.
///
/// Who may send: with `allow` (--allow ADDR[/PREFIX], repeatable) only datagrams from those IPv4
/// ranges reach the intake; the others are counted (refused_source) and logged at most once per
/// 5 s. The intake's sequence rule keys its re-synchronisation on the sender's address and port.

#include <map>
#include <optional>
#include <string>

#include "ethoarena/ispace_dds/topics.hpp"
#include "ethoarena/ispace_io/allow_list.hpp"
#include "ethoarena/ispace_io/log_throttle.hpp"
#include "ethoarena/ispace_io/udp.hpp"
#include "ethoarena/runtime/component.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "ethoarena/wire/vision_intake.hpp"

namespace ethoarena::vision_adapter {

class VisionAdapter final : public runtime::Component {
 public:
  void declare(runtime::Parameters& params) override;
  void on_configure(runtime::ComponentContext& ctx) override;
  void on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) override;
  void on_shutdown(runtime::ComponentContext& ctx) override;

 private:
  void publish_stats(const runtime::ComponentContext& ctx);
  /// Removes the datagrams of senders `allow_` refuses from queue_/from_ (counted), fills sources_.
  void filter_sources(const runtime::ComponentContext& ctx);

  std::optional<ispace_io::UdpSocket> socket_;
  std::optional<wire::VisionIntake> intake_;
  std::optional<runtime::Topic<sst_dds::DevicePose>> pose_topic_;
  std::optional<runtime::Writer<sst_dds::DevicePose>> pose_writer_;
  /// The same poses as DevicePoseV2 on sst_dds::v2_topic(pose_topic).
  std::optional<runtime::Topic<sst_dds::DevicePoseV2>> pose_v2_topic_;
  std::optional<runtime::Writer<sst_dds::DevicePoseV2>> pose_v2_writer_;
  std::optional<runtime::Topic<ispace_dds::VisionStats>> stats_topic_;
  std::optional<runtime::Writer<ispace_dds::VisionStats>> stats_writer_;
  ispace_io::AllowList allow_;
  ispace_io::LogThrottle refused_log_;
  std::vector<std::vector<std::byte>> queue_;
  std::vector<ispace_io::Endpoint> from_;
  std::vector<std::uint64_t> sources_;
  std::uint64_t kernel_drops_ = 0;
  std::uint64_t last_seq_ = 0;
  double last_age_s_ = 0.0;
  std::chrono::steady_clock::time_point next_stats_{};
  std::chrono::milliseconds stats_period_{500};
  struct Track {
    wire::Pose2 pose;
    double time_s = 0.0;
  };
  std::map<std::string, Track> tracks_;  ///< previous pose per device, for the velocity estimate
};

}  // namespace ethoarena::vision_adapter
