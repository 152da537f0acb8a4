#pragma once
/// @file
/// ethoarena-pioneer-bridge: the brain's drive and alert-device commands to the home-care robot
/// (a Pioneer3-DX base with a Nabaztag-like device) over UDP (idl/wire/pioneer.proto), the robot's
/// status back (RobotStep for the monitor, RobotState on ethoarena/homecare/robot). Lock-step: each
/// step one command that steps the base by dt, answered by the robot's status (waited for up to
/// 5 s); the initial tick asks for the start pose. A status from any other address than the
/// robot's, or one that does not decode, is dropped and counted (logged at most once per 5 s).
/// The robot itself stops when commands go silent (ethoarena-pioneer-sim, PioneerSim).

#include <optional>

#include "ethoarena/homecare_parts/step_part.hpp"
#include "ethoarena/ispace_io/log_throttle.hpp"
#include "ethoarena/ispace_io/udp.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/wire/messages.hpp"

namespace ethoarena::homecare_parts {

struct PioneerBridgeStats {
  std::uint64_t commands = 0;
  std::uint64_t statuses = 0;
  std::uint64_t foreign = 0;    ///< from another address than the robot's
  std::uint64_t malformed = 0;  ///< did not decode
  std::uint64_t stale = 0;      ///< answered an older command
};

class PioneerBridgePart final : public StepPart {
 public:
  [[nodiscard]] const PioneerBridgeStats& stats() const noexcept { return stats_; }

 protected:
  void declare_part(runtime::Parameters& params) override;
  void configure_part(runtime::ComponentContext& ctx) override;
  void on_view(runtime::ComponentContext& ctx, const homecare_dds::TickView& view) override;

 private:
  /// Sends `command` and waits for the status that answers it.
  [[nodiscard]] wire::PioneerStatus exchange(const runtime::ComponentContext& ctx,
                                             const wire::PioneerCommand& command);

  std::optional<ispace_io::UdpSocket> socket_;
  ispace_io::Endpoint robot_;
  ispace_io::LogThrottle log_;
  PioneerBridgeStats stats_;
  std::uint64_t seq_ = 0;
  std::vector<std::byte> datagram_;
  std::optional<runtime::Topic<homecare_dds::RobotStep>> step_topic_;
  std::optional<runtime::Writer<homecare_dds::RobotStep>> step_writer_;
  std::optional<runtime::Topic<homecare_dds::RobotState>> state_topic_;
  std::optional<runtime::Writer<homecare_dds::RobotState>> state_writer_;
};

}  // namespace ethoarena::homecare_parts
