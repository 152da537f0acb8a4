#pragma once
/// @file
/// ethoarena-homecare-resident: the resident as a process (core/homecare's Resident: the day
/// routine with its seeded variation and the incident script). Each step: helped if the caregiver
/// arrived in the last step, one step of the routine, the true tag position out (ResidentStep);
/// the final tick also carries the ground-truth incident records the evaluation needs.
///
/// Live incidents: an operator's IncidentCommand (ethoarena/homecare/incident_command; `ethoarena
/// homecare incident KIND`, the console) joins the script at the step it is taken in, before that
/// step is computed. One the resident cannot take is logged (at most once per 5 s), counted and
/// dropped; the run goes on.

#include <memory>
#include <optional>

#include "ethoarena/homecare/resident.hpp"
#include "ethoarena/homecare_parts/step_part.hpp"
#include "ethoarena/ispace_io/log_throttle.hpp"
#include "ethoarena/runtime/writer.hpp"

namespace ethoarena::homecare_parts {

/// What became of the operator's incident commands.
struct IncidentCommandStats {
  std::uint64_t taken = 0;
  std::uint64_t rejected = 0;
};

class ResidentPart final : public StepPart {
 public:
  [[nodiscard]] const homecare::Resident& resident() const { return *resident_; }
  [[nodiscard]] const IncidentCommandStats& command_stats() const noexcept { return commands_; }
  void on_shutdown(runtime::ComponentContext& ctx) override;

 protected:
  void configure_part(runtime::ComponentContext& ctx) override;
  void on_view(runtime::ComponentContext& ctx, const homecare_dds::TickView& view) override;

 private:
  void publish(std::uint64_t tick, bool final);
  /// Takes the operator's incident commands that arrived (the next step is at `t`).
  void take_commands(const runtime::ComponentContext& ctx, double t);
  std::unique_ptr<homecare::RunSetup> setup_;
  std::unique_ptr<homecare::Resident> resident_;
  std::optional<runtime::Topic<homecare_dds::ResidentStep>> topic_;
  std::optional<runtime::Writer<homecare_dds::ResidentStep>> writer_;
  std::optional<runtime::Topic<homecare_dds::IncidentCommand>> command_topic_;
  std::optional<runtime::Reader<homecare_dds::IncidentCommand>> command_reader_;
  IncidentCommandStats commands_;
  ispace_io::LogThrottle log_;
};

}  // namespace ethoarena::homecare_parts
