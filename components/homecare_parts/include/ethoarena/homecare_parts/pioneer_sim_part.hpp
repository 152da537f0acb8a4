#pragma once
/// @file
/// ethoarena-pioneer-sim: the simulated home-care robot (core/homecare's PioneerSim: a Pioneer3-DX
/// base in the apartment's floor plan, from the scene's dock, and the alert device) on UDP
/// (idl/wire/pioneer.proto). It runs on the wall clock (its own rate) in both modes:
///  - `lockstep: true` (the distributed lock-step run): every command is answered at once, one
///    with a step stepping the base by exactly that step;
///  - otherwise real time: the newest command holds, statuses go to the last sender every
///    `status_period`, and when commands go silent for `silence` seconds the base stops (logged).
/// Commands from outside `allow`, or that do not decode, are dropped and counted.

#include <memory>
#include <optional>

#include "ethoarena/homecare/pioneer_sim.hpp"
#include "ethoarena/homecare/scene_file.hpp"
#include "ethoarena/ispace_io/allow_list.hpp"
#include "ethoarena/ispace_io/log_throttle.hpp"
#include "ethoarena/ispace_io/udp.hpp"
#include "ethoarena/runtime/component.hpp"

namespace ethoarena::homecare_parts {

struct PioneerSimStats {
  std::uint64_t commands = 0;
  std::uint64_t malformed = 0;
  std::uint64_t refused_source = 0;
  std::uint64_t silences = 0;  ///< times the failsafe stopped the base
};

class PioneerSimPart final : public runtime::Component {
 public:
  void declare(runtime::Parameters& params) override;
  void on_configure(runtime::ComponentContext& ctx) override;
  void on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) override;

  [[nodiscard]] const homecare::PioneerSim& sim() const { return *sim_; }
  [[nodiscard]] const PioneerSimStats& stats() const noexcept { return stats_; }
  [[nodiscard]] ispace_io::Endpoint listening() const { return socket_->local_endpoint(); }

 private:
  [[nodiscard]] double now_s() const;
  /// Logs (throttled) when the base bumped into a wall or furniture since the last call.
  void report_bumps(runtime::ComponentContext& ctx);
  std::unique_ptr<homecare::Scene> scene_;
  std::optional<homecare::PioneerSim> sim_;
  std::optional<ispace_io::UdpSocket> socket_;
  ispace_io::AllowList allow_;
  ispace_io::LogThrottle log_;
  std::optional<ispace_io::Endpoint> peer_;
  PioneerSimStats stats_;
  bool lockstep_ = false;
  bool was_silent_ = false;
  std::uint64_t bumps_reported_ = 0;
  double status_period_ = 0.05;
  double next_status_ = 0;
  std::vector<std::byte> datagram_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace ethoarena::homecare_parts
