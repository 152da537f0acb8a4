#pragma once
/// @file
/// ethoarena-vision-sim: a positioning system for tests and demos. It "films" device poses from DDS
/// (the robot simulator's ground truth and, optionally, the arena's poses of simulated people) and
/// sends them as vision packets over UDP at its rate, with Gaussian noise, lost packets and
/// occlusions (a device that is not seen for a while), exactly in the wire format of
/// idl/wire/vision.proto.

#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "ethoarena/ispace_io/udp.hpp"
#include "ethoarena/runtime/component.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "ethoarena/wire/messages.hpp"

namespace ethoarena::vision_sim {

class VisionSim final : public runtime::Component {
 public:
  void declare(runtime::Parameters& params) override;
  void on_configure(runtime::ComponentContext& ctx) override;
  void on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) override;

 private:
  struct Seen {
    wire::Pose2 pose;
    bool truth = false;
    double occluded_until = 0.0;
  };
  void take(const runtime::Reader<sst_dds::DevicePose>& reader, bool truth);

  std::optional<ispace_io::UdpSocket> socket_;
  ispace_io::Endpoint to_;
  std::map<std::string, std::uint32_t> tag_of_;
  std::vector<runtime::Topic<sst_dds::DevicePose>> topics_;
  std::vector<runtime::Reader<sst_dds::DevicePose>> readers_;
  std::map<std::string, Seen> seen_;
  std::mt19937_64 random_;
  double noise_m_ = 0.0;
  double noise_rad_ = 0.0;
  double drop_rate_ = 0.0;
  double occlusion_rate_ = 0.0;
  double occlusion_s_ = 0.0;
  std::uint64_t seq_ = 0;
  double last_time_ = 0.0;
};

}  // namespace ethoarena::vision_sim
