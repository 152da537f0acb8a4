#include "ethoarena/vision_sim/vision_sim.hpp"

#include <algorithm>
#include <chrono>

#include "ethoarena/common/error.hpp"
#include "ethoarena/ispace_dds/topics.hpp"
#include "ethoarena/wire/packet.hpp"
#include "ethoarena/wire/robot_control.hpp"
#include "ethoarena/wire/vision_intake.hpp"

namespace ethoarena::vision_sim {

void VisionSim::declare(runtime::Parameters& params) {
  params.declare("send_to", "127.0.0.1:7600", "UDP ADDR:PORT of the vision adapter (--send-to)");
  params.declare("map", "", "the adapter's tag map (YAML): which tag each device wears (--map)");
  params.declare("truth_topic", ispace_dds::topics::kTruth, "ground-truth poses (robot simulator)");
  params.declare("extra_topic", "",
                 "another pose topic to film (e.g. ethoarena/sst/pose for simulated people)");
  params.declare("noise_m", 0.01, "standard deviation of position noise, m");
  params.declare("noise_rad", 0.02, "standard deviation of heading noise, rad");
  params.declare("drop_rate", 0.0, "probability that a packet is lost");
  params.declare("occlusion_rate", 0.0, "occlusions per device per second");
  params.declare("occlusion_s", 0.5, "how long an occlusion lasts, s");
  params.declare("seed", 1, "random seed");
}

void VisionSim::on_configure(runtime::ComponentContext& ctx) {
  const auto& p = ctx.params();
  if (p.get_string("map").empty()) throw Error(ErrorCategory::kUsage, "--map FILE is required");
  const wire::TagMap map = wire::TagMap::from_argument(p.get_string("map"));
  for (const auto& [tag, device] : map.tags())
    tag_of_[device] = tag;
  to_ = ispace_io::parse_endpoint(p.get_string("send_to"));
  socket_.emplace(
      ispace_io::Endpoint{.address = to_.address == 0x7F000001U ? 0x7F000001U : 0U, .port = 0});
  noise_m_ = p.get_double("noise_m");
  noise_rad_ = p.get_double("noise_rad");
  drop_rate_ = p.get_double("drop_rate");
  occlusion_rate_ = p.get_double("occlusion_rate");
  occlusion_s_ = p.get_double("occlusion_s");
  random_.seed(static_cast<std::uint64_t>(p.get_int("seed")));
  std::vector<std::string> names{p.get_string("truth_topic")};
  if (!p.get_string("extra_topic").empty()) names.push_back(p.get_string("extra_topic"));
  topics_.reserve(names.size());
  readers_.reserve(names.size());
  for (const std::string& name : names) {
    topics_.emplace_back(ctx.participant(), ctx.resolve(name), sst_dds::topics::pose.qos);
    readers_.emplace_back(topics_.back());
  }
}

void VisionSim::take(const runtime::Reader<sst_dds::DevicePose>& reader, bool truth) {
  for (const auto& sample : reader.take()) {
    if (!sample.valid()) continue;
    Seen& seen = seen_[std::string(sst_dds::view(sample->id))];
    if (seen.truth && !truth) continue;  // ground truth wins over anyone else's idea of the pose
    seen.pose = {.x = sample->x, .y = sample->y, .heading = sample->heading};
    seen.truth = seen.truth || truth;
  }
}

void VisionSim::on_execute(runtime::ComponentContext& /*ctx*/, const runtime::Tick& tick) {
  for (std::size_t i = 0; i < readers_.size(); ++i)
    take(readers_[i], i == 0);
  const double now = std::chrono::duration<double>(tick.sim_time).count();
  const double dt = std::max(0.0, now - last_time_);
  last_time_ = now;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  wire::VisionFrame frame;
  frame.seq = ++seq_;  // numbered even when lost, as a real sender would
  frame.capture_time_us =
      static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                     std::chrono::system_clock::now().time_since_epoch())
                                     .count());
  for (auto& [device, seen] : seen_) {
    const auto tag = tag_of_.find(device);
    if (tag == tag_of_.end()) continue;
    if (now >= seen.occluded_until && uniform(random_) < occlusion_rate_ * dt)
      seen.occluded_until = now + occlusion_s_;
    if (now < seen.occluded_until) continue;
    frame.objects.push_back(
        {.id = tag->second,
         .pose = {.x = seen.pose.x + noise_m_ * noise(random_),
                  .y = seen.pose.y + noise_m_ * noise(random_),
                  .heading = wire::wrap_angle(seen.pose.heading + noise_rad_ * noise(random_))},
         .confidence = 0.95F});
    if (frame.objects.size() == wire::kMaxObjects) break;
  }
  if (uniform(random_) < drop_rate_) return;
  (void)socket_->send_to(wire::encode(frame), to_);
}

}  // namespace ethoarena::vision_sim
