#include "ethoarena/homecare_parts/ultrasonic_sim_part.hpp"

#include <fmt/format.h>

#include "ethoarena/homecare/ultrasonic_intake.hpp"
#include "ethoarena/homecare_dds/convert.hpp"
#include "ethoarena/wire/packet.hpp"

namespace ethoarena::homecare_parts {

void UltrasonicSimPart::declare_part(runtime::Parameters& p) {
  p.declare("to", "127.0.0.1:7610", "UDP ADDR:PORT of ethoarena-ultrasonic-adapter");
  p.declare("bind", "127.0.0.1:0", "UDP ADDR:PORT to send from (port 0: any)");
}

void UltrasonicSimPart::configure_part(runtime::ComponentContext& ctx) {
  scene_ = std::make_unique<homecare::Scene>(homecare::load_scene(options().scene_file));
  sonar_ = std::make_unique<homecare::UltrasonicSimulator>(scene_->apartment, options().ultrasonic,
                                                           options().seed);
  schedule_ = homecare::run_schedule(options());
  to_ = ispace_io::parse_endpoint(ctx.params().get_string("to"));
  socket_.emplace(ispace_io::parse_endpoint(ctx.params().get_string("bind")));
  ctx.log(fmt::format("{} beacons, {} Hz, sending from {} to {}", scene_->apartment.beacons.size(),
                      options().ultrasonic.rate_hz, socket_->local_endpoint().str(), to_.str()));
}

void UltrasonicSimPart::on_view(runtime::ComponentContext& ctx,
                                const homecare_dds::TickView& view) {
  if (view.phase != homecare_dds::kPhaseStep) return;
  if (!schedule_.frame_due(static_cast<long long>(view.step))) return;
  const homecare::RangeFrame frame = sonar_->measure(
      {view.tag_x, view.tag_y, view.tag_z}, time_of(view.step), homecare_dds::pose_of(view.robot));
  if (socket_->send_to(wire::encode(homecare::to_wire(frame)), to_)) {
    ++sent_;
  } else if (++refused_ == 1) {
    ctx.log(fmt::format("the kernel refused a datagram to {} (counting; said once)", to_.str()));
  }
}

}  // namespace ethoarena::homecare_parts
