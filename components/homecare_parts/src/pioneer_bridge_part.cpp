#include "ethoarena/homecare_parts/pioneer_bridge_part.hpp"

#include <fmt/format.h>

#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare_dds/convert.hpp"
#include "ethoarena/ispace_io/wall_clock.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/wire/packet.hpp"

namespace ethoarena::homecare_parts {
namespace {
using Clock = std::chrono::steady_clock;
constexpr auto kStatusTimeout = std::chrono::seconds(5);
}  // namespace

void PioneerBridgePart::declare_part(runtime::Parameters& p) {
  p.declare("robot", "127.0.0.1:7620", "UDP ADDR:PORT of the robot (ethoarena-pioneer-sim)");
  p.declare("bind", "127.0.0.1:0", "UDP ADDR:PORT to send from (port 0: any)");
}

void PioneerBridgePart::configure_part(runtime::ComponentContext& ctx) {
  robot_ = ispace_io::parse_endpoint(ctx.params().get_string("robot"));
  socket_.emplace(ispace_io::parse_endpoint(ctx.params().get_string("bind")));
  step_topic_.emplace(ctx.participant(), homecare_dds::topics::robot_step);
  step_writer_.emplace(*step_topic_);
  state_topic_.emplace(ctx.participant(), homecare_dds::topics::robot);
  state_writer_.emplace(*state_topic_);
  ctx.log(
      fmt::format("robot at {}, sending from {}", robot_.str(), socket_->local_endpoint().str()));
}

wire::PioneerStatus PioneerBridgePart::exchange(const runtime::ComponentContext& ctx,
                                                const wire::PioneerCommand& command) {
  if (!socket_->send_to(wire::encode(command), robot_))
    throw Error(ErrorCategory::kIo, fmt::format("cannot send to the robot at {}", robot_.str()));
  ++stats_.commands;
  const auto deadline = Clock::now() + kStatusTimeout;
  ispace_io::Endpoint from;
  for (;;) {
    while (socket_->receive(datagram_, &from)) {
      if (!(from == robot_)) {
        ++stats_.foreign;
        if (auto line = log_.event("dropped a datagram from " + from.str() + " (not the robot)"))
          ctx.log(*line);
        continue;
      }
      wire::Decoded<wire::PioneerStatus> d = wire::decode_pioneer_status(datagram_);
      if (!d.ok()) {
        ++stats_.malformed;
        if (auto line = log_.event(std::string("dropped a robot status: ") + to_string(d.status)))
          ctx.log(*line);
        continue;
      }
      if (d.value->last_command_seq != command.seq) {
        ++stats_.stale;
        continue;
      }
      ++stats_.statuses;
      return std::move(*d.value);
    }
    if (Clock::now() >= deadline || !socket_->wait(deadline))
      throw Error(ErrorCategory::kMiddleware,
                  fmt::format("the robot at {} did not answer command {} within 5 s", robot_.str(),
                              command.seq));
  }
}

void PioneerBridgePart::on_view(runtime::ComponentContext& ctx,
                                const homecare_dds::TickView& view) {
  if (view.phase == homecare_dds::kPhaseFinal) return;
  wire::PioneerCommand command;
  command.seq = ++seq_;
  command.time_us = ispace_io::wall_us();
  if (view.phase == homecare_dds::kPhaseStep) {
    // The brain's command of the last step, for one step.
    command.v = view.drive.v;
    command.w = view.drive.w;
    command.step_s = options().dt;
    command.device = homecare_dds::to_wire(view.device);
  }
  const wire::PioneerStatus status = exchange(ctx, command);
  homecare_dds::RobotStep out{};
  out.tick = view.tick;
  out.robot.time = view.phase == homecare_dds::kPhaseStep ? time_of(view.step) : 0.0;
  out.robot.x = status.x;
  out.robot.y = status.y;
  out.robot.theta = status.theta;
  out.robot.v = status.v;
  out.robot.w = status.w;
  out.robot.left_ear_deg = status.device.left_ear_deg;
  out.robot.right_ear_deg = status.device.right_ear_deg;
  out.robot.led = static_cast<std::uint8_t>(status.device.led);
  out.robot.led_on = status.device.led_on;
  runtime::copy_bounded(out.robot.speech, status.device.speech);
  out.stopped_by_silence = status.stopped_by_silence;
  step_writer_->write(out);
  state_writer_->write(out.robot);
}

}  // namespace ethoarena::homecare_parts
