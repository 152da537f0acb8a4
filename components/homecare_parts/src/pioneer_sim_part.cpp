#include "ethoarena/homecare_parts/pioneer_sim_part.hpp"

#include <fmt/format.h>

#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare/monitoring_run.hpp"
#include "ethoarena/ispace_io/wall_clock.hpp"
#include "ethoarena/wire/packet.hpp"

namespace ethoarena::homecare_parts {

void PioneerSimPart::declare(runtime::Parameters& p) {
  p.declare("listen", "127.0.0.1:7620", "UDP ADDR:PORT the bridge sends commands to");
  p.declare("allow", "", "IPv4 ADDR[/PREFIX] ranges the bridge may send from; empty = any");
  p.declare("scene", "", "scene file (default: scenes/homecare/apartment.home): plan and dock");
  p.declare("lockstep", false, "answer every command at once; step only by the commands' steps");
  p.declare("silence", 0.5, "real time: stop the base after this many seconds without a command");
  p.declare("status_period", 0.05, "real time: seconds between statuses");
}

double PioneerSimPart::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void PioneerSimPart::on_configure(runtime::ComponentContext& ctx) {
  const auto& p = ctx.params();
  const std::string scene = p.get_string("scene");
  scene_ = std::make_unique<homecare::Scene>(homecare::load_scene(
      scene.empty() ? homecare::default_scene_file() : std::filesystem::path(scene)));
  const double silence = p.get_double("silence");
  if (!(silence > 0 && silence <= 60))
    throw Error(ErrorCategory::kUsage, "silence must be in (0, 60] s");
  status_period_ = p.get_double("status_period");
  if (!(status_period_ > 0 && status_period_ <= 10))
    throw Error(ErrorCategory::kUsage, "status_period must be in (0, 10] s");
  lockstep_ = p.get_bool("lockstep");
  const homecare::Apartment& apt = scene_->apartment;
  const homecare::Place& dock = apt.place(apt.dock_place);
  sim_.emplace(apt, homecare::PioneerSimConfig{.start = {dock.at.x(), dock.at.y(), 0},
                                               .lockstep = lockstep_,
                                               .silence_s = silence});
  allow_ = ispace_io::AllowList::parse(p.get_string("allow"));
  socket_.emplace(ispace_io::parse_endpoint(p.get_string("listen")));
  ctx.log(fmt::format("Pioneer3-DX at the dock ({:.2f}, {:.2f}), {} mode, listening on {}",
                      dock.at.x(), dock.at.y(), lockstep_ ? "lock-step" : "real-time",
                      socket_->local_endpoint().str()));
}

void PioneerSimPart::on_execute(runtime::ComponentContext& ctx, const runtime::Tick& /*tick*/) {
  ispace_io::Endpoint from;
  while (socket_->receive(datagram_, &from)) {
    if (!allow_.allows(from.address)) {
      ++stats_.refused_source;
      if (auto line = log_.event("refused a command from " + from.str())) ctx.log(*line);
      continue;
    }
    wire::Decoded<wire::PioneerCommand> d = wire::decode_pioneer_command(datagram_);
    if (!d.ok()) {
      ++stats_.malformed;
      if (auto line = log_.event(std::string("dropped a command: ") + to_string(d.status)))
        ctx.log(*line);
      continue;
    }
    ++stats_.commands;
    peer_ = from;
    if (const auto status = sim_->apply(*d.value, now_s()))
      (void)socket_->send_to(wire::encode(*status), from);
  }
  if (lockstep_) {
    report_bumps(ctx);
    return;
  }
  const double now = now_s();
  sim_->advance(now);
  report_bumps(ctx);
  if (sim_->stopped_by_silence() && !was_silent_) {
    ++stats_.silences;
    if (sim_->commands() > 0) ctx.log("no command for too long: the base is stopped");
  }
  was_silent_ = sim_->stopped_by_silence();
  if (peer_ && now >= next_status_) {
    next_status_ = now + status_period_;
    (void)socket_->send_to(wire::encode(sim_->status(ispace_io::wall_us())), *peer_);
  }
}

void PioneerSimPart::report_bumps(runtime::ComponentContext& ctx) {
  if (sim_->bumps() == bumps_reported_) return;
  bumps_reported_ = sim_->bumps();
  const homecare::Pose2& p = sim_->base().pose();
  if (auto line = log_.event(fmt::format("the base bumped into something at ({:.2f}, {:.2f}); {} "
                                         "bumps so far",
                                         p.x, p.y, bumps_reported_)))
    ctx.log(*line);
}

}  // namespace ethoarena::homecare_parts
