#include "ethoarena/vision_adapter/vision_adapter.hpp"

#include <chrono>

#include "ethoarena/common/error.hpp"
#include "ethoarena/ispace_io/wall_clock.hpp"
#include "ethoarena/runtime/runtime_types.hpp"

namespace ethoarena::vision_adapter {
using ispace_io::wall_us;

namespace {

/// DevicePose.kind: 0 dog, 1 human, 2 toy.
std::uint8_t kind_of(const std::string& device) {
  if (device == "dog") return 0;
  if (device == "toy") return 2;
  return 1;
}

}  // namespace

void VisionAdapter::declare(runtime::Parameters& params) {
  params.declare("listen", "127.0.0.1:7600",
                 "UDP ADDR:PORT the positioning system sends to (--listen)");
  params.declare("map", "", "YAML file: tag id -> device id (--map)");
  params.declare("calibration", "",
                 "YAML file: positioning-system frame -> room frame (rotation, scale, translation, "
                 "or measured point pairs); empty = the identity (--calibration)");
  params.declare("max_age_ms", 0.0,
                 "packets older than this (capture time vs our clock) are stale; 0 = off");
  params.declare("pose_topic", sst_dds::topics::pose.name,
                 "topic the device poses are published on (DevicePose; DevicePoseV2, with capture "
                 "and simulation time, on its v2 name: ethoarena/sst/v2/pose)");
  params.declare("stats_period", 0.5, "seconds between VisionStats samples");
  params.declare("allow", "",
                 "IPv4 ADDR[/PREFIX] ranges, comma-separated, the positioning system may send from "
                 "(--allow, repeatable); empty = any sender");
  params.declare("max_seq_jump", 100,
                 "a packet more than this many sequence numbers after the last accepted one is "
                 "refused");
  params.declare("resync_packets", 3,
                 "consecutive agreeing packets of one sender that re-synchronise the sequence");
}

void VisionAdapter::on_configure(runtime::ComponentContext& ctx) {
  const auto& p = ctx.params();
  if (p.get_string("map").empty()) throw Error(ErrorCategory::kUsage, "--map FILE is required");
  wire::TagMap map = wire::TagMap::from_argument(p.get_string("map"));
  const double max_age_ms = p.get_double("max_age_ms");
  if (!(max_age_ms >= 0.0 && max_age_ms <= 3.6e6))
    throw Error(ErrorCategory::kUsage, "--max-age-ms must be in [0, 3600000]");
  if (p.get_int("max_seq_jump") < 1)
    throw Error(ErrorCategory::kUsage, "max_seq_jump must be >= 1");
  if (p.get_int("resync_packets") < 1)
    throw Error(ErrorCategory::kUsage, "resync_packets must be >= 1");
  const std::string calibration_file = p.get_string("calibration");
  const wire::Calibration calibration =
      calibration_file.empty() ? wire::Calibration{} : wire::Calibration::load(calibration_file);
  intake_.emplace(
      std::move(map),
      wire::IntakeConfig{.max_age_us = static_cast<std::uint64_t>(max_age_ms * 1000.0),
                         .max_seq_jump = static_cast<std::uint64_t>(p.get_int("max_seq_jump")),
                         .resync_packets = static_cast<std::uint64_t>(p.get_int("resync_packets"))},
      calibration);
  allow_ = ispace_io::AllowList::parse(p.get_string("allow"));
  socket_.emplace(ispace_io::parse_endpoint(p.get_string("listen")));
  pose_topic_.emplace(ctx.participant(), ctx.resolve(p.get_string("pose_topic")),
                      sst_dds::topics::pose.qos);
  pose_writer_.emplace(*pose_topic_);
  // v2 (capture time and simulation time, each named) next to v1 during the deprecation window.
  pose_v2_topic_.emplace(ctx.participant(), sst_dds::v2_topic(pose_topic_->name()),
                         sst_dds::topics::pose_v2.qos);
  pose_v2_writer_.emplace(*pose_v2_topic_);
  stats_topic_.emplace(ctx.participant(), ctx.resolve(ispace_dds::topics::vision_stats.name),
                       ispace_dds::topics::vision_stats.qos);
  stats_writer_.emplace(*stats_topic_);
  stats_period_ =
      std::chrono::milliseconds(static_cast<std::int64_t>(p.get_double("stats_period") * 1000.0));
  ctx.log("listening on " + socket_->local_endpoint().str() + ", " +
          std::to_string(intake_->map().tags().size()) +
          " tags mapped, senders allowed: " + allow_.str() + ", calibration " +
          (intake_->calibration().is_identity() ? std::string("identity")
                                                : intake_->calibration().str()));
}

void VisionAdapter::on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) {
  queue_.clear();
  from_.clear();
  const ispace_io::DrainResult drained = socket_->drain(queue_, wire::kMaxPacketSize, &from_);
  kernel_drops_ += drained.kernel_drops;
  // The kernel does not say who sent a datagram it truncated: counted as oversized whoever it was.
  for (std::size_t i = 0; i < drained.oversized; ++i)
    intake_->count_oversized();
  filter_sources(ctx);
  const std::uint64_t now_us = wall_us();
  const wire::VisionIntake::Result result = intake_->process(queue_, sources_, now_us);
  if (result.frame) {
    last_seq_ = result.frame->seq;
    last_age_s_ =
        (static_cast<double>(now_us) - static_cast<double>(result.frame->capture_time_us)) * 1e-6;
    for (const wire::DevicePose& pose : result.poses) {
      const double t = static_cast<double>(pose.capture_time_us) * 1e-6;
      sst_dds::DevicePose out{};
      runtime::copy_bounded(out.id, pose.device);
      out.kind = kind_of(pose.device);
      out.x = pose.pose.x;
      out.y = pose.pose.y;
      out.heading = pose.pose.heading;
      const auto track = tracks_.find(pose.device);
      if (track != tracks_.end() && t > track->second.time_s) {
        const double dt = t - track->second.time_s;
        out.vx = (pose.pose.x - track->second.pose.x) / dt;
        out.vy = (pose.pose.y - track->second.pose.y) / dt;
      }
      tracks_[pose.device] = {pose.pose, t};
      out.in_room = true;
      out.step = result.frame->seq;
      out.time = t;
      pose_writer_->write(out);
      pose_v2_writer_->write(
          sst_dds::to_v2(out, std::chrono::duration<double>(tick.sim_time).count(),
                         static_cast<std::int64_t>(pose.capture_time_us) * 1000));
    }
  }
  if (std::chrono::steady_clock::now() >= next_stats_) publish_stats(ctx);
}

void VisionAdapter::filter_sources(const runtime::ComponentContext& ctx) {
  sources_.clear();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < queue_.size(); ++i) {
    if (!allow_.allows(from_[i].address)) {
      intake_->count_refused_source();
      if (auto line = refused_log_.event("refused a datagram from " + from_[i].str() +
                                         " (not in --allow " + allow_.str() + ")")) {
        ctx.log(*line);
      }
      continue;
    }
    if (kept != i) queue_[kept] = std::move(queue_[i]);
    sources_.push_back(from_[i].key());
    ++kept;
  }
  queue_.resize(kept);
}

void VisionAdapter::on_shutdown(runtime::ComponentContext& ctx) {
  if (stats_writer_) {
    publish_stats(ctx);
    (void)stats_writer_->wait_for_acks(std::chrono::milliseconds(500));
  }
}

void VisionAdapter::publish_stats(const runtime::ComponentContext& ctx) {
  next_stats_ = std::chrono::steady_clock::now() + stats_period_;
  const wire::IntakeStats& s = intake_->stats();
  ispace_dds::VisionStats out{};
  runtime::copy_bounded(out.component, ctx.qualified_name());
  out.received = s.received;
  out.published = s.published;
  out.dropped = s.dropped;
  out.stale = s.stale;
  out.out_of_order = s.out_of_order;
  out.malformed = s.malformed;
  out.truncated = s.truncated;
  out.oversized = s.oversized;
  out.wrong_magic = s.wrong_magic;
  out.wrong_version = s.wrong_version;
  out.kernel_drops = kernel_drops_;
  out.unknown_tags = s.unknown_tags;
  out.low_confidence = s.low_confidence;
  out.last_seq = last_seq_;
  out.last_capture_age_s = last_age_s_;
  out.seq_jumps = s.seq_jumps;
  out.resyncs = s.resyncs;
  out.refused_source = s.refused_source;
  stats_writer_->write(out);
}

}  // namespace ethoarena::vision_adapter
