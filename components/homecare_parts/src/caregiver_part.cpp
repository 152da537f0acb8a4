#include "ethoarena/homecare_parts/caregiver_part.hpp"

#include "ethoarena/homecare_dds/convert.hpp"
#include "ethoarena/runtime/runtime_types.hpp"

namespace ethoarena::homecare_parts {

void CaregiverPart::configure_part(runtime::ComponentContext& ctx) {
  scene_ = std::make_unique<homecare::Scene>(homecare::load_scene(options().scene_file));
  caregiver_ =
      std::make_unique<homecare::Caregiver>(scene_->apartment, options().caregiver, options().seed);
  topic_.emplace(ctx.participant(), homecare_dds::topics::caregiver_step);
  writer_.emplace(*topic_);
  ack_topic_.emplace(ctx.participant(), homecare_dds::topics::alert_ack);
  ack_writer_.emplace(*ack_topic_);
}

void CaregiverPart::on_view(runtime::ComponentContext& ctx, const homecare_dds::TickView& view) {
  if (view.phase != homecare_dds::kPhaseStep) return;
  const double t = time_of(view.step);
  const homecare::CaregiverEvents ev =
      caregiver_->step(t, homecare_dds::from_idl(view.alert), {view.robot.x, view.robot.y},
                       {view.tag_x, view.tag_y});
  homecare_dds::CaregiverStep out{};
  out.tick = view.tick;
  out.has_ack = ev.acknowledged.has_value();
  out.ack = ev.acknowledged.value_or(0);
  out.robot_reached = ev.robot_reached;
  out.helped = ev.helped;
  writer_->write(out);
  if (ev.acknowledged) {
    homecare_dds::AlertAck ack{};
    ack.id = *ev.acknowledged;
    ack.time = t;
    runtime::copy_bounded(ack.by, ctx.name());
    ack_writer_->write(ack);
  }
}

}  // namespace ethoarena::homecare_parts
