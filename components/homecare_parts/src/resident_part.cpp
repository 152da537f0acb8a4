#include "ethoarena/homecare_parts/resident_part.hpp"

#include <fmt/format.h>

#include "ethoarena/homecare_dds/convert.hpp"
#include "ethoarena/runtime/runtime_types.hpp"

namespace ethoarena::homecare_parts {

void ResidentPart::configure_part(runtime::ComponentContext& ctx) {
  setup_ = std::make_unique<homecare::RunSetup>(homecare::prepare_run(options()));
  resident_ = std::make_unique<homecare::Resident>(setup_->scene.apartment, setup_->scene.routine,
                                                   setup_->incidents, options().seed);
  topic_.emplace(ctx.participant(), homecare_dds::topics::resident_step);
  writer_.emplace(*topic_);
  ctx.log(fmt::format("scene {}, {} incidents scripted, seed {}", options().scene_file.string(),
                      setup_->incidents.size(), options().seed));
}

void ResidentPart::publish(std::uint64_t tick, bool final) {
  const homecare::ResidentState& s = resident_->state();
  homecare_dds::ResidentStep out{};
  out.tick = tick;
  out.tag_x = s.tag.x();
  out.tag_y = s.tag.y();
  out.tag_z = s.tag.z();
  out.posture = static_cast<std::uint8_t>(s.posture);
  out.walking = s.walking;
  runtime::copy_bounded(out.doing, s.doing);
  std::vector<homecare_dds::IncidentRecord> records;
  if (final) {
    for (const auto& r : resident_->incidents())
      records.push_back(homecare_dds::to_idl(r));
  }
  out.incidents._buffer = records.data();
  out.incidents._length = out.incidents._maximum = static_cast<std::uint32_t>(records.size());
  writer_->write(out);
}

void ResidentPart::on_view(runtime::ComponentContext& /*ctx*/, const homecare_dds::TickView& view) {
  if (view.phase == homecare_dds::kPhaseStep) {
    const double t = time_of(view.step);
    if (view.help) resident_->help(t);
    resident_->step(t, options().dt);
  }
  publish(view.tick, view.phase == homecare_dds::kPhaseFinal);
}

}  // namespace ethoarena::homecare_parts
