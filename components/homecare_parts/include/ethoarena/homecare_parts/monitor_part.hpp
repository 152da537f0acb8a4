#pragma once
/// @file
/// ethoarena-homecare-monitor: the distributed run's lock-step clock master and its evaluation.
/// Before every tick it publishes a TickView holding what each part published in the previous step
/// (the in-process run's Bus), waits for every registered part's ack, collects their Step samples
/// of that tick (waiting for one the ack overtook) and records them with core/homecare's
/// RunRecorder — the in-process loop's own records — so the report it writes (`out`) is the
/// in-process one. Tick 1 is the initial phase (resident and robot report where they start), tick k
/// + 1 computes step k, the last tick is the final phase (the resident reports the incidents); then
/// it stops.
///
/// Real time (`speed` > 0, `ethoarena homecare run --distributed --realtime`): the same lock-step
/// exchange, paced by the runtime's real-time clock (ComponentContext::now, the wall time since
/// activation) scaled by `speed`: step k is issued when k · dt / speed wall seconds have passed
/// since the initial phase, never before. Live input (an operator's incident command) is then
/// taken at the step it arrives in. When the parts cannot keep up the run falls behind the clock
/// (it never skips a step); the largest lag is logged at the end.

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/homecare/monitoring_run.hpp"
#include "ethoarena/homecare_dds/topics.hpp"
#include "ethoarena/runtime/clock.hpp"
#include "ethoarena/runtime/component.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/writer.hpp"

namespace ethoarena::homecare_parts {

class MonitorPart final : public runtime::Component {
 public:
  MonitorPart();
  ~MonitorPart() override;
  MonitorPart(const MonitorPart&) = delete;
  MonitorPart& operator=(const MonitorPart&) = delete;

  void declare(runtime::Parameters& params) override;
  void on_configure(runtime::ComponentContext& ctx) override;
  void on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) override;

  /// The evaluated run once it is over.
  [[nodiscard]] const std::optional<homecare::RunResult>& result() const noexcept {
    return result_;
  }

 private:
  struct Topics;
  struct Previous;
  void begin(runtime::ComponentContext& ctx);
  void step(long long k);
  void finish(runtime::ComponentContext& ctx);
  /// Publishes the view of the next tick and waits for the acks.
  std::uint64_t publish(std::uint8_t phase, long long step, bool last);

  homecare::RunOptions options_;
  std::unique_ptr<homecare::RunSetup> setup_;
  homecare::RunSchedule schedule_;
  std::unique_ptr<homecare::RunRecorder> recorder_;
  std::unique_ptr<Topics> topics_;
  std::unique_ptr<Previous> prev_;
  std::optional<runtime::LockstepMaster> master_;
  std::vector<std::string> participants_;
  std::string out_;
  bool force_ = false;
  bool started_ = false;
  long long k_ = 0;
  std::chrono::seconds start_timeout_{30};
  std::chrono::seconds step_timeout_{10};
  std::chrono::steady_clock::time_point started_at_{};
  double speed_ = 0;                       ///< > 0: real time, this many times the wall clock
  std::chrono::nanoseconds paced_from_{};  ///< ctx.now() when step 1 was due
  double max_lag_s_ = 0;                   ///< simulated seconds the run was behind its clock
  std::optional<homecare::RunResult> result_;
};

}  // namespace ethoarena::homecare_parts
