#pragma once
/// @file
/// ethoarena-homecare-brain: the robot's brain as a process — core/homecare's Brain, i.e. the FRI
/// fuzzy automaton of core/automaton (the SST dog's) with scenes/homecare/robot.model and its rule
/// bases. Each step: the caregiver's acknowledgement of the last step, then one brain step on the
/// last step's fix and robot pose; out go the alert, the drive and alert-device commands and the
/// automaton's inputs and states (BrainStep), and the alert on the public alert topic whenever it
/// changes.

#include <memory>
#include <optional>

#include "ethoarena/homecare/brain.hpp"
#include "ethoarena/homecare_parts/step_part.hpp"
#include "ethoarena/runtime/writer.hpp"

namespace ethoarena::homecare_parts {

class BrainPart final : public StepPart {
 protected:
  void configure_part(runtime::ComponentContext& ctx) override;
  void on_view(runtime::ComponentContext& ctx, const homecare_dds::TickView& view) override;

 private:
  std::unique_ptr<homecare::Scene> scene_;
  /// Built in place (the automaton's compiled form must not be moved).
  std::optional<homecare::Brain> brain_;
  std::vector<std::string> observation_names_;
  std::optional<runtime::Topic<homecare_dds::BrainStep>> topic_;
  std::optional<runtime::Writer<homecare_dds::BrainStep>> writer_;
  std::optional<runtime::Topic<homecare_dds::Alert>> alert_topic_;
  std::optional<runtime::Writer<homecare_dds::Alert>> alert_writer_;
};

}  // namespace ethoarena::homecare_parts
