#include "ethoarena/homecare_parts/brain_part.hpp"

#include <fmt/format.h>

#include "ethoarena/homecare_dds/convert.hpp"

namespace ethoarena::homecare_parts {

void BrainPart::configure_part(runtime::ComponentContext& ctx) {
  scene_ = std::make_unique<homecare::Scene>(homecare::load_scene(options().scene_file));
  // A conversion to Brain: emplace then constructs from the prvalue in place (no move).
  struct Load {
    const BrainPart& part;
    operator homecare::Brain() const {  // NOLINT(google-explicit-constructor)
      return homecare::Brain::load(part.options().model_file, part.scene_->apartment,
                                   part.options().brain);
    }
  };
  brain_.emplace(Load{*this});
  observation_names_ = homecare::observation_names();
  topic_.emplace(ctx.participant(), homecare_dds::topics::brain_step);
  writer_.emplace(*topic_);
  alert_topic_.emplace(ctx.participant(), homecare_dds::topics::alert);
  alert_writer_.emplace(*alert_topic_);
  ctx.log(fmt::format("model {}: {} states", options().model_file.string(),
                      brain_->automaton().state_names().size()));
}

void BrainPart::on_view(runtime::ComponentContext& /*ctx*/, const homecare_dds::TickView& view) {
  if (view.phase != homecare_dds::kPhaseStep) return;
  const double t = time_of(view.step);
  if (view.has_ack) brain_->acknowledge(view.ack);
  std::optional<homecare::Fix> fix;
  if (view.has_fix) fix = homecare_dds::from_idl(view.fix);
  const homecare::BrainOutput out =
      brain_->step(t, fix, homecare_dds::pose_of(view.robot), options().dt);
  homecare_dds::BrainStep step{};
  step.tick = view.tick;
  step.alert = homecare_dds::to_idl(out.alert);
  step.alert_changed = out.alert_changed;
  step.drive.seq = view.step;
  step.drive.time = t;
  step.drive.v = out.drive.v;
  step.drive.w = out.drive.w;
  step.device = homecare_dds::to_idl(out.device);
  std::vector<double> observations;
  observations.reserve(observation_names_.size());
  for (const auto& n : observation_names_)
    observations.push_back(brain_->input(n));
  const auto states = brain_->automaton().states();
  std::vector<double> state_values(states.begin(), states.end());
  step.observations._buffer = observations.data();
  step.observations._length = step.observations._maximum =
      static_cast<std::uint32_t>(observations.size());
  step.states._buffer = state_values.data();
  step.states._length = step.states._maximum = static_cast<std::uint32_t>(state_values.size());
  writer_->write(step);
  if (out.alert_changed) alert_writer_->write(step.alert);
}

}  // namespace ethoarena::homecare_parts
