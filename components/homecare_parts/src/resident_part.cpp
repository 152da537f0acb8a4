#include "ethoarena/homecare_parts/resident_part.hpp"

#include <fmt/format.h>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/homecare_dds/convert.hpp"
#include "ethoarena/runtime/runtime_types.hpp"

namespace ethoarena::homecare_parts {

void ResidentPart::configure_part(runtime::ComponentContext& ctx) {
  setup_ = std::make_unique<homecare::RunSetup>(homecare::prepare_run(options()));
  resident_ = std::make_unique<homecare::Resident>(setup_->scene.apartment, setup_->scene.routine,
                                                   setup_->incidents, options().seed);
  topic_.emplace(ctx.participant(), homecare_dds::topics::resident_step);
  writer_.emplace(*topic_);
  command_topic_.emplace(ctx.participant(), homecare_dds::topics::incident_command);
  command_reader_.emplace(*command_topic_);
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

void ResidentPart::take_commands(const runtime::ComponentContext& ctx, double t) {
  for (const auto& s : command_reader_->take(16)) {
    if (!s.valid()) continue;
    try {
      homecare::IncidentSpec spec =
          homecare_dds::incident_from_command(s.data(), setup_->scene.apartment, t);
      ctx.log(fmt::format("incident command {} from '{}': {} at {:.1f} s{}", s->seq,
                          printable(runtime::bounded_view(s->by)), homecare::to_string(spec.kind),
                          t, spec.target.empty() ? "" : " in " + spec.target));
      resident_->add_incident(std::move(spec));
      ++commands_.taken;
    } catch (const Error& e) {
      ++commands_.rejected;
      if (auto line = log_.event(
              fmt::format("rejected {} ({} rejected so far)", e.detail(), commands_.rejected)))
        ctx.log(*line);
    }
  }
}

void ResidentPart::on_shutdown(runtime::ComponentContext& ctx) {
  if (commands_.taken + commands_.rejected > 0)
    ctx.log(fmt::format("incident commands: {} taken, {} rejected", commands_.taken,
                        commands_.rejected));
}

void ResidentPart::on_view(runtime::ComponentContext& ctx, const homecare_dds::TickView& view) {
  if (view.phase == homecare_dds::kPhaseStep) {
    const double t = time_of(view.step);
    take_commands(ctx, t);
    if (view.help) resident_->help(t);
    resident_->step(t, options().dt);
  }
  publish(view.tick, view.phase == homecare_dds::kPhaseFinal);
}

}  // namespace ethoarena::homecare_parts
