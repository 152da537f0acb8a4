#pragma once
/// @file
/// ethoarena-homecare-caregiver: the caregiver as a process (core/homecare's Caregiver). Each step
/// it reacts to the last step's alert, robot position and resident position: acknowledges (also on
/// the public ack topic, where a phone-style client would), is reached by the robot, arrives at
/// the resident (CaregiverStep).

#include <memory>
#include <optional>

#include "ethoarena/homecare/caregiver.hpp"
#include "ethoarena/homecare_parts/step_part.hpp"
#include "ethoarena/runtime/writer.hpp"

namespace ethoarena::homecare_parts {

class CaregiverPart final : public StepPart {
 protected:
  void configure_part(runtime::ComponentContext& ctx) override;
  void on_view(runtime::ComponentContext& ctx, const homecare_dds::TickView& view) override;

 private:
  std::unique_ptr<homecare::Scene> scene_;
  std::unique_ptr<homecare::Caregiver> caregiver_;
  std::optional<runtime::Topic<homecare_dds::CaregiverStep>> topic_;
  std::optional<runtime::Writer<homecare_dds::CaregiverStep>> writer_;
  std::optional<runtime::Topic<homecare_dds::AlertAck>> ack_topic_;
  std::optional<runtime::Writer<homecare_dds::AlertAck>> ack_writer_;
};

}  // namespace ethoarena::homecare_parts
