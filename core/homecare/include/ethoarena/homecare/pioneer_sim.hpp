#pragma once
/// @file
/// The simulated home-care robot behind ethoarena-pioneer-sim: a Pioneer3-DX base (DiffDrive: it
/// moves only along its heading, under the base's limits) in the apartment's Bullet world
/// (home_world.hpp: walls and furniture stop its body; each stop is a bump, in the status and
/// counted), carrying the alert device (ears, LED, voice), driven by PioneerCommand packets
/// (idl/wire/pioneer.proto).
///
/// Two ways to be driven (PioneerSimConfig::lockstep):
///  - lock-step: every command is answered at once with a status; one with step_s > 0 first steps
///    the base exactly that long with that command (the distributed run steps it once per tick, as
///    the in-process run does); wall time does not move it;
///  - real time: the newest command holds while advance() integrates wall time in the world's fixed
///    physics steps (whole steps only: the rest waits for the next call); when
///    no command came for `silence_s` the base is told to stop (speed 0, decelerating under its
///    limits) and the status says so, until the next command.

#include <cstdint>
#include <optional>

#include "ethoarena/homecare/apartment.hpp"
#include "ethoarena/homecare/home_world.hpp"
#include "ethoarena/homecare/pioneer.hpp"
#include "ethoarena/wire/messages.hpp"

namespace ethoarena::homecare {

struct PioneerSimConfig {
  Pose2 start;  ///< where the base starts (the scene's dock)
  bool lockstep = false;
  double silence_s = 0.5;  ///< real time: no command for this long → stop
  PioneerLimits limits;
};

class PioneerSim {
 public:
  PioneerSim(const Apartment& apartment, PioneerSimConfig config);

  /// A command arrived at `now` [s, the sim's clock]. Lock-step: returns the status to answer
  /// with; real time: nothing (statuses go out at their own period).
  std::optional<wire::PioneerStatus> apply(const wire::PioneerCommand& command, double now);
  /// Real time: integrates up to `now` with the newest command (or a stop after silence).
  void advance(double now);
  /// The status to send now (numbered).
  [[nodiscard]] wire::PioneerStatus status(std::uint64_t time_us);

  [[nodiscard]] const DiffDrive& base() const noexcept { return world_.base(); }
  /// Bumps so far (steps that ended against a wall or furniture).
  [[nodiscard]] std::uint64_t bumps() const noexcept { return world_.bumps(); }
  [[nodiscard]] const wire::AlertDevice& device() const noexcept { return device_; }
  [[nodiscard]] bool stopped_by_silence() const noexcept { return silent_; }
  [[nodiscard]] std::uint64_t commands() const noexcept { return commands_; }

 private:
  void step(DriveCommand command, double dt);

  PioneerSimConfig config_;
  HomeWorld world_;
  wire::AlertDevice device_;
  DriveCommand wanted_;
  double now_ = 0;           ///< lock-step: the last command's time; real time: steps_ · step
  std::uint64_t steps_ = 0;  ///< real time: physics steps integrated
  double last_command_ = 0;
  bool silent_ = false;
  std::uint64_t commands_ = 0;
  std::uint64_t last_seq_ = 0;
  std::uint64_t status_seq_ = 0;
};

}  // namespace ethoarena::homecare
