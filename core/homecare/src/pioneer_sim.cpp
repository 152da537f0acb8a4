#include "ethoarena/homecare/pioneer_sim.hpp"

namespace ethoarena::homecare {
PioneerSim::PioneerSim(const Apartment& apartment, PioneerSimConfig config)
    : config_(config), world_(apartment, config.start, config.limits) {}

void PioneerSim::step(DriveCommand command, double dt) {
  world_.drive(command, dt);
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
  const double h = world_.settings().physics_step;
  while (static_cast<double>(steps_ + 1) * h <= now) {
    if (!silent_ && static_cast<double>(steps_ + 1) * h - last_command_ > config_.silence_s) {
      silent_ = true;
      wanted_ = {};
    }
    step(wanted_, h);
    ++steps_;
    now_ = static_cast<double>(steps_) * h;
  }
}

wire::PioneerStatus PioneerSim::status(std::uint64_t time_us) {
  const Pose2& p = world_.base().pose();
  return {.seq = ++status_seq_,
          .time_us = time_us,
          .x = p.x,
          .y = p.y,
          .theta = p.theta,
          .v = world_.base().velocity().v,
          .w = world_.base().velocity().w,
          .bumped = world_.base().bumped(),
          .stopped_by_silence = silent_,
          .last_command_seq = last_seq_,
          .device = device_};
}

}  // namespace ethoarena::homecare
