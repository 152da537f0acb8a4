#include "ethoarena/homecare_parts/step_part.hpp"

#include <fmt/format.h>

#include <chrono>

#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare_parts/run_parameters.hpp"

namespace ethoarena::homecare_parts {
namespace {
using Clock = std::chrono::steady_clock;
constexpr auto kViewTimeout = std::chrono::seconds(10);
}  // namespace

void StepPart::declare(runtime::Parameters& params) {
  declare_run_parameters(params);
  declare_part(params);
}

void StepPart::on_configure(runtime::ComponentContext& ctx) {
  const bool lockstep = ctx.clock_mode() == runtime::ClockMode::kLockstep;
  if (!lockstep && !runs_in_realtime())
    throw Error(ErrorCategory::kUsage,
                fmt::format("{} runs in lock-step only (--clock lockstep)", ctx.name()));
  options_ = run_options(ctx.params());
  configure_part(ctx);
  if (!lockstep) return;
  tick_topic_.emplace(ctx.participant(), homecare_dds::topics::tick);
  tick_reader_.emplace(*tick_topic_);
  ctx.lockstep_ticks_from(tick_reader_->handle(), [this]() -> std::optional<runtime::Tick> {
    std::optional<runtime::Tick> newest;
    for (const auto& s : tick_reader_->read(16)) {
      if (!s.valid() || (newest && s->tick <= newest->seq)) continue;
      newest = runtime::Tick{
          .seq = s->tick,
          .sim_time = std::chrono::nanoseconds(
              static_cast<std::int64_t>(std::llround(time_of(s->step) * 1e9))),
          .dt = std::chrono::nanoseconds(static_cast<std::int64_t>(std::llround(s->dt * 1e9))),
          .last = s->phase == homecare_dds::kPhaseFinal};
    }
    return newest;
  });
}

void StepPart::on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) {
  if (!tick_reader_) {
    on_cycle(ctx, tick);
    return;
  }
  const auto deadline = Clock::now() + kViewTimeout;
  for (;;) {
    for (const auto& s : tick_reader_->take(16)) {
      // Only this tick's view: a restarted part also gets the latched older ones.
      if (!s.valid() || s->tick != tick.seq) continue;
      on_view(ctx, s.data());
      return;
    }
    if (Clock::now() >= deadline)
      throw Error(ErrorCategory::kMiddleware,
                  fmt::format("tick {}: no view from the monitor", tick.seq));
    (void)tick_reader_->wait_for_data(deadline - Clock::now());
  }
}

}  // namespace ethoarena::homecare_parts
