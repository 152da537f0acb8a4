#pragma once
/// @file
/// ethoarena-ultrasonic-sim: the ceiling beacons (core/homecare's UltrasonicSimulator: ToF noise,
/// dropouts, multipath echoes, beacons that hear only their room, failed beacons). At every
/// ultrasonic cycle (the run's rate, 10 Hz) it measures the resident's tag where the last step left
/// it and sends the range frame as one UDP datagram (idl/wire/ultrasonic.proto) to the adapter.
/// It publishes nothing on DDS; in lock-step its datagram is sent before it acks the tick, so the
/// adapter finds it queued in the next one.

#include <memory>
#include <optional>

#include "ethoarena/homecare/ultrasonic.hpp"
#include "ethoarena/homecare_parts/step_part.hpp"
#include "ethoarena/ispace_io/udp.hpp"

namespace ethoarena::homecare_parts {

class UltrasonicSimPart final : public StepPart {
 public:
  [[nodiscard]] std::uint64_t sent() const noexcept { return sent_; }

 protected:
  void declare_part(runtime::Parameters& params) override;
  void configure_part(runtime::ComponentContext& ctx) override;
  void on_view(runtime::ComponentContext& ctx, const homecare_dds::TickView& view) override;

 private:
  std::unique_ptr<homecare::Scene> scene_;
  std::unique_ptr<homecare::UltrasonicSimulator> sonar_;
  homecare::RunSchedule schedule_;
  std::optional<ispace_io::UdpSocket> socket_;
  ispace_io::Endpoint to_;
  std::uint64_t sent_ = 0;
  std::uint64_t refused_ = 0;
};

}  // namespace ethoarena::homecare_parts
