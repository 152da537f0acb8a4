#include "ethoarena/homecare_parts/ultrasonic_adapter_part.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare_dds/convert.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/wire/packet.hpp"

namespace ethoarena::homecare_parts {
namespace {
using Clock = std::chrono::steady_clock;
constexpr auto kFrameTimeout = std::chrono::seconds(5);
constexpr std::size_t kMaxPending = 64;  ///< good frames of later steps kept (lock-step)
}  // namespace

void UltrasonicAdapterPart::declare_part(runtime::Parameters& p) {
  p.declare("listen", "127.0.0.1:7610", "UDP ADDR:PORT the beacons' frames arrive on");
  p.declare("allow", "",
            "IPv4 ADDR[/PREFIX] ranges, comma-separated, the positioning system may send from; "
            "empty = any sender");
  p.declare("tag", 1, "the neck tag's id");
  p.declare("max_datagrams", 256, "datagrams read per cycle at most (the rest waits)");
  p.declare("stats_period", 1.0, "seconds between UltrasonicStats samples (0: every cycle)");
}

void UltrasonicAdapterPart::configure_part(runtime::ComponentContext& ctx) {
  const auto& p = ctx.params();
  const homecare::Scene scene = homecare::load_scene(options().scene_file);
  trilaterator_.emplace(
      homecare::Trilaterator::for_apartment(scene.apartment, options().trilateration));
  if (p.get_int("tag") < 0 || p.get_int("tag") > 0xFFFFFFFFLL)
    throw Error(ErrorCategory::kUsage, "tag must be a 32-bit id");
  tag_ = static_cast<std::uint32_t>(p.get_int("tag"));
  intake_.emplace(tag_);
  if (p.get_int("max_datagrams") < 1 || p.get_int("max_datagrams") > 100000)
    throw Error(ErrorCategory::kUsage, "max_datagrams must be in 1..100000");
  max_datagrams_ = static_cast<std::size_t>(p.get_int("max_datagrams"));
  const double period = p.get_double("stats_period");
  if (!(period >= 0 && period <= 3600))
    throw Error(ErrorCategory::kUsage, "stats_period must be in [0, 3600] s");
  stats_period_ = std::chrono::milliseconds(static_cast<std::int64_t>(period * 1000));
  allow_ = ispace_io::AllowList::parse(p.get_string("allow"));
  socket_.emplace(ispace_io::parse_endpoint(p.get_string("listen")));
  step_topic_.emplace(ctx.participant(), homecare_dds::topics::fix_step);
  step_writer_.emplace(*step_topic_);
  fix_topic_.emplace(ctx.participant(), homecare_dds::topics::fix);
  fix_writer_.emplace(*fix_topic_);
  stats_topic_.emplace(ctx.participant(), homecare_dds::topics::ultrasonic_stats);
  stats_writer_.emplace(*stats_topic_);
  ctx.log(fmt::format("listening on {}, tag {}, {} beacons, senders allowed: {}",
                      socket_->local_endpoint().str(), tag_, scene.apartment.beacons.size(),
                      allow_.str()));
}

void UltrasonicAdapterPart::drain(const runtime::ComponentContext& ctx,
                                  std::vector<wire::UltrasonicFrame>& good) {
  // One at a time up to the cycle's budget: a flood cannot hold the adapter in one cycle (the
  // rest waits in the socket, or the kernel drops it). Every datagram up to 64 KiB comes back
  // whole, so one too long for the wire format is counted as oversized by the intake.
  for (std::size_t n = 0; n < max_datagrams_; ++n) {
    if (!socket_->receive(datagram_, &sender_)) break;
    if (!allow_.allows(sender_.address)) {
      intake_->count_refused_source();
      if (auto line = refused_log_.event("refused a datagram from " + sender_.str() +
                                         " (not in --allow " + allow_.str() + ")"))
        ctx.log(*line);
      continue;
    }
    if (auto frame = intake_->accept(datagram_)) good.push_back(std::move(*frame));
  }
  if (stats_writer_ && Clock::now() >= next_stats_) publish_stats(ctx);
}

void UltrasonicAdapterPart::on_view(runtime::ComponentContext& ctx,
                                    const homecare_dds::TickView& view) {
  if (view.phase == homecare_dds::kPhaseInitial) return;
  // Every datagram sent before this tick is counted in it (the final tick too: the last step's
  // frame, which no step trilaterates).
  drain(ctx, pending_);
  if (view.phase == homecare_dds::kPhaseFinal) return;
  std::optional<homecare::Fix> fix;
  if (view.frame_step != 0) {
    const double time = time_of(view.frame_step);
    // The simulator stamped the frame with this step's time, rounded to µs (to_wire).
    const auto expected = static_cast<std::uint64_t>(std::llround(std::max(0.0, time) * 1e6));
    const auto deadline = Clock::now() + kFrameTimeout;
    std::optional<wire::UltrasonicFrame> frame;
    for (;;) {
      std::erase_if(pending_, [&](const wire::UltrasonicFrame& f) { return f.time_us < expected; });
      const auto it =
          std::find_if(pending_.begin(), pending_.end(),
                       [&](const wire::UltrasonicFrame& f) { return f.time_us == expected; });
      if (it != pending_.end()) {
        frame = std::move(*it);
        pending_.erase(it);
        break;
      }
      if (Clock::now() >= deadline || !socket_->wait(deadline)) break;
      drain(ctx, pending_);
    }
    if (frame) {
      fix = trilaterator_->update(homecare::to_range_frame(*frame, time));
    } else {
      ctx.log(fmt::format("step {}: the ultrasonic frame of step {} did not arrive", view.step,
                          view.frame_step));
    }
  }
  if (pending_.size() > kMaxPending)
    pending_.erase(pending_.begin(),
                   pending_.begin() + static_cast<std::ptrdiff_t>(pending_.size() - kMaxPending));
  homecare_dds::FixStep out{};
  out.tick = view.tick;
  out.has_fix = fix.has_value();
  if (fix) out.fix = homecare_dds::to_idl(*fix, tag_);
  const auto& last = trilaterator_->last();
  out.has_last = last.has_value();
  if (last) out.last = homecare_dds::to_idl(*last, tag_);
  const auto& c = trilaterator_->counters();
  out.frames = c.frames;
  out.fixes = c.fixes;
  out.readings = c.readings;
  out.rejected = c.rejected;
  step_writer_->write(out);
  if (fix) publish_fix(*fix);
}

void UltrasonicAdapterPart::on_cycle(runtime::ComponentContext& ctx,
                                     const runtime::Tick& /*tick*/) {
  std::vector<wire::UltrasonicFrame> good;
  drain(ctx, good);
  if (good.empty()) return;
  // Older frames of the same cycle are worthless once a newer one is there.
  const wire::UltrasonicFrame& newest = good.back();
  if (const auto fix = trilaterator_->update(
          homecare::to_range_frame(newest, static_cast<double>(newest.time_us) * 1e-6)))
    publish_fix(*fix);
}

void UltrasonicAdapterPart::publish_fix(const homecare::Fix& fix) {
  fix_writer_->write(homecare_dds::to_idl(fix, tag_));
}

void UltrasonicAdapterPart::publish_stats(const runtime::ComponentContext& ctx) {
  next_stats_ = Clock::now() + stats_period_;
  const homecare::UltrasonicIntakeStats& s = intake_->stats();
  homecare_dds::UltrasonicStats out{};
  runtime::copy_bounded(out.component, ctx.qualified_name());
  out.received = s.received;
  out.accepted = s.accepted;
  out.malformed = s.malformed;
  out.truncated = s.truncated;
  out.oversized = s.oversized;
  out.wrong_magic = s.wrong_magic;
  out.wrong_version = s.wrong_version;
  out.wrong_kind = s.wrong_kind;
  out.refused_source = s.refused_source;
  out.out_of_order = s.out_of_order;
  out.unknown_tag = s.unknown_tag;
  out.fixes = trilaterator_->counters().fixes;
  out.rejected_readings = trilaterator_->counters().rejected;
  stats_writer_->write(out);
}

void UltrasonicAdapterPart::on_shutdown(runtime::ComponentContext& ctx) {
  if (!stats_writer_) return;
  publish_stats(ctx);
  (void)stats_writer_->wait_for_acks(std::chrono::milliseconds(500));
  const auto& s = intake_->stats();
  ctx.log(
      fmt::format("{} datagrams: {} frames accepted, {} malformed, {} refused senders, {} out "
                  "of order, {} of another tag; {} fixes",
                  s.received, s.accepted, s.malformed, s.refused_source, s.out_of_order,
                  s.unknown_tag, trilaterator_->counters().fixes));
}

}  // namespace ethoarena::homecare_parts
