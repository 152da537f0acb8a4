#include "ethoarena/homecare/pioneer_sim.hpp"

#include <algorithm>

namespace ethoarena::homecare {
namespace {
constexpr double kMaxStep = 0.01;  ///< real-time integration step [s]
}  // namespace

PioneerSim::PioneerSim(const Apartment& apartment, PioneerSimConfig config)
    : config_(config),
      body_(apartment, bumper_radius(config.limits), true),
      base_(config.start, config.limits) {}

void PioneerSim::step(DriveCommand command, double dt) {
  base_.step(command, dt, [this](const Vec2& p) { return !body_.free(p); });
}

std::optional<wire::PioneerStatus> PioneerSim::apply(const wire::PioneerCommand& command,
                                                     double now) {
  ++commands_;
  last_seq_ = command.seq;
  device_ = command.device;
  const DriveCommand drive = command.stop ? DriveCommand{} : DriveCommand{command.v, command.w};
  if (config_.lockstep) {
    if (command.step_s > 0) step(drive, command.step_s);
    now_ = now;
    last_command_ = now;
    silent_ = false;
    return status(command.time_us);
  }
  advance(now);
  wanted_ = drive;
  last_command_ = now;
  silent_ = false;
  return std::nullopt;
}

void PioneerSim::advance(double now) {
  if (config_.lockstep) return;
  while (now_ < now) {
    const double dt = std::min(kMaxStep, now - now_);
    if (!silent_ && now_ + dt - last_command_ > config_.silence_s) {
      silent_ = true;
      wanted_ = {};
    }
    step(wanted_, dt);
    now_ += dt;
  }
}

wire::PioneerStatus PioneerSim::status(std::uint64_t time_us) {
  const Pose2& p = base_.pose();
  return {.seq = ++status_seq_,
          .time_us = time_us,
          .x = p.x,
          .y = p.y,
          .theta = p.theta,
          .v = base_.velocity().v,
          .w = base_.velocity().w,
          .bumped = base_.bumped(),
          .stopped_by_silence = silent_,
          .last_command_seq = last_seq_,
          .device = device_};
}

}  // namespace ethoarena::homecare
