#pragma once
/// @file
/// The base of the home-care lock-step parts (resident, caregiver, brain, ultrasonic simulator and
/// adapter, Pioneer bridge): each takes its ticks from the monitor's TickView (one datagram per
/// tick, as the SST's clients take theirs from the world update), waits for the view of *its* tick
/// (never "the next sample"), and hands it to on_view; the tick is acked when on_view returns.
/// Step k of the run is computed at time k · dt exactly as the in-process loop does. A part that
/// also has a wall-clock mode (the ultrasonic adapter) says so with runs_in_realtime().

#include <memory>
#include <optional>

#include "ethoarena/homecare/monitoring_run.hpp"
#include "ethoarena/homecare_dds/topics.hpp"
#include "ethoarena/runtime/component.hpp"
#include "ethoarena/runtime/reader.hpp"

namespace ethoarena::homecare_parts {

class StepPart : public runtime::Component {
 public:
  void declare(runtime::Parameters& params) final;
  void on_configure(runtime::ComponentContext& ctx) final;
  void on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) final;

  [[nodiscard]] const homecare::RunOptions& options() const noexcept { return options_; }
  /// The time of a step, as the in-process loop computes it.
  [[nodiscard]] double time_of(std::uint64_t step) const {
    return static_cast<double>(step) * options_.dt;
  }

 protected:
  /// The part's own parameters.
  virtual void declare_part(runtime::Parameters& /*params*/) {}
  /// Creates the part (options() is set).
  virtual void configure_part(runtime::ComponentContext& ctx) = 0;
  /// One view (initial, step or final phase).
  virtual void on_view(runtime::ComponentContext& ctx, const homecare_dds::TickView& view) = 0;
  /// A part that also runs on the wall clock (`--clock realtime`) overrides both: each execution
  /// at its rate then calls on_cycle instead of waiting for views.
  [[nodiscard]] virtual bool runs_in_realtime() const { return false; }
  virtual void on_cycle(runtime::ComponentContext& /*ctx*/, const runtime::Tick& /*tick*/) {}

 private:
  homecare::RunOptions options_;
  std::optional<runtime::Topic<homecare_dds::TickView>> tick_topic_;
  std::optional<runtime::Reader<homecare_dds::TickView>> tick_reader_;
};

}  // namespace ethoarena::homecare_parts
