#pragma once
/// @file
/// ethoarena-ultrasonic-adapter: ultrasonic range frames over UDP in (idl/wire/ultrasonic.proto),
/// 3-D positions of the neck tag *with height* out (TagFix on ethoarena/homecare/fix; in lock-step
/// also FixStep for the monitor). core/homecare's UltrasonicIntake decodes and counts, its
/// Trilaterator solves with outlier rejection.
///
/// Like the vision adapter it survives what the network brings: every datagram of a cycle is
/// read (at most `max_datagrams`, the rest waits), a datagram that does not decode, comes from a
/// sender outside `allow`, names another tag or repeats an old sequence number is dropped and
/// counted (UltrasonicStats on ethoarena/homecare/ultrasonic/stats at `stats_period`, and at the
/// end), refused senders are logged at most once per 5 s.
///
/// Lock-step: the view names the step whose frame the simulator sent in the last tick; the adapter
/// waits (up to 5 s) for that frame and trilaterates it at that step's exact time. Real time: each
/// cycle trilaterates the newest good frame at its own time stamp.

#include <memory>
#include <optional>
#include <vector>

#include "ethoarena/homecare/trilateration.hpp"
#include "ethoarena/homecare/ultrasonic_intake.hpp"
#include "ethoarena/homecare_parts/step_part.hpp"
#include "ethoarena/ispace_io/allow_list.hpp"
#include "ethoarena/ispace_io/log_throttle.hpp"
#include "ethoarena/ispace_io/udp.hpp"
#include "ethoarena/runtime/writer.hpp"

namespace ethoarena::homecare_parts {

class UltrasonicAdapterPart final : public StepPart {
 public:
  [[nodiscard]] const homecare::UltrasonicIntakeStats& stats() const { return intake_->stats(); }
  [[nodiscard]] const homecare::Trilaterator& trilaterator() const { return *trilaterator_; }
  [[nodiscard]] ispace_io::Endpoint listening() const { return socket_->local_endpoint(); }
  void on_shutdown(runtime::ComponentContext& ctx) override;

 protected:
  void declare_part(runtime::Parameters& params) override;
  void configure_part(runtime::ComponentContext& ctx) override;
  void on_view(runtime::ComponentContext& ctx, const homecare_dds::TickView& view) override;
  [[nodiscard]] bool runs_in_realtime() const override { return true; }
  void on_cycle(runtime::ComponentContext& ctx, const runtime::Tick& tick) override;

 private:
  /// Drains the socket through the intake; appends the good frames.
  void drain(const runtime::ComponentContext& ctx, std::vector<wire::UltrasonicFrame>& good);
  void publish_fix(const homecare::Fix& fix);
  void publish_stats(const runtime::ComponentContext& ctx);

  std::uint32_t tag_ = 1;
  std::size_t max_datagrams_ = 256;
  std::optional<ispace_io::UdpSocket> socket_;
  ispace_io::AllowList allow_;
  ispace_io::LogThrottle refused_log_;
  std::optional<homecare::UltrasonicIntake> intake_;
  std::optional<homecare::Trilaterator> trilaterator_;
  std::vector<wire::UltrasonicFrame> pending_;  ///< lock-step: good frames of later steps
  std::vector<std::byte> datagram_;
  ispace_io::Endpoint sender_;
  std::chrono::steady_clock::time_point next_stats_{};
  std::chrono::milliseconds stats_period_{1000};
  std::optional<runtime::Topic<homecare_dds::FixStep>> step_topic_;
  std::optional<runtime::Writer<homecare_dds::FixStep>> step_writer_;
  std::optional<runtime::Topic<homecare_dds::TagFix>> fix_topic_;
  std::optional<runtime::Writer<homecare_dds::TagFix>> fix_writer_;
  std::optional<runtime::Topic<homecare_dds::UltrasonicStats>> stats_topic_;
  std::optional<runtime::Writer<homecare_dds::UltrasonicStats>> stats_writer_;
};

}  // namespace ethoarena::homecare_parts
