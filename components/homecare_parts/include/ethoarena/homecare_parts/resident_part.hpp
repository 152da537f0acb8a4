#pragma once
/// @file
/// ethoarena-homecare-resident: the resident as a process (core/homecare's Resident: the day
/// routine with its seeded variation and the incident script). Each step: helped if the caregiver
/// arrived in the last step, one step of the routine, the true tag position out (ResidentStep);
/// the final tick also carries the ground-truth incident records the evaluation needs.

#include <memory>
#include <optional>

#include "ethoarena/homecare/resident.hpp"
#include "ethoarena/homecare_parts/step_part.hpp"
#include "ethoarena/runtime/writer.hpp"

namespace ethoarena::homecare_parts {

class ResidentPart final : public StepPart {
 public:
  [[nodiscard]] const homecare::Resident& resident() const { return *resident_; }

 protected:
  void configure_part(runtime::ComponentContext& ctx) override;
  void on_view(runtime::ComponentContext& ctx, const homecare_dds::TickView& view) override;

 private:
  void publish(std::uint64_t tick, bool final);
  std::unique_ptr<homecare::RunSetup> setup_;
  std::unique_ptr<homecare::Resident> resident_;
  std::optional<runtime::Topic<homecare_dds::ResidentStep>> topic_;
  std::optional<runtime::Writer<homecare_dds::ResidentStep>> writer_;
};

}  // namespace ethoarena::homecare_parts
