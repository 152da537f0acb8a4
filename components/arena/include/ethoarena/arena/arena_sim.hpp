#pragma once
/// @file
/// The arena's simulation without any DDS: core/sst's World, one HumanActor per human, and the
/// queue of actions the cyberdevices announced. A step is split where the distributed run has to
/// wait for the dog brain:
///
///     begin_step()  fires the actions due at the World's time (in scenario order) and lets both
///                   humans act — exactly what ScenarioPlayer::update does — and returns the view
///                   the dog decides on;
///     end_step(cmd) applies the dog's command, steps the World and returns the state after the
///     step.
///
/// With the same seed, actions and commands this reproduces sst::InProcessRun step for step.

#include <array>
#include <cstdint>
#include <map>

#include "ethoarena/sst/humans.hpp"
#include "ethoarena/sst/scenario.hpp"
#include "ethoarena/sst/world.hpp"

namespace ethoarena::arena {

class ArenaSim {
 public:
  /// `duration`: the scenario's length; the run is finished once the World reaches it.
  ArenaSim(std::uint64_t seed, double dt, double duration, const sst::Room& room = {});

  /// Queues an announced action. `index` is its position in the scenario (operator actions use
  /// indices above every scripted one); re-announcing an index replaces nothing and is ignored.
  void announce(const sst::Action& action, std::uint32_t index);
  /// Queued actions not yet fired.
  [[nodiscard]] std::size_t pending() const noexcept { return pending_.size(); }
  /// Whether the action with this index was announced (queued or already fired).
  [[nodiscard]] bool announced(std::uint32_t index) const noexcept {
    return pending_.count(index) != 0 || (fired_any_ && index < fired_up_to_);
  }

  [[nodiscard]] bool finished() const noexcept;
  /// Humans act; returns the view the dog decides on.
  [[nodiscard]] sst::Snapshot begin_step();
  /// Applies the dog's command and advances the World by dt; returns the state after the step.
  [[nodiscard]] sst::Snapshot end_step(const sst::DogCommand& command);

  [[nodiscard]] const sst::World& world() const noexcept { return world_; }
  [[nodiscard]] sst::World& world() noexcept { return world_; }
  [[nodiscard]] double dt() const noexcept { return dt_; }
  [[nodiscard]] std::uint64_t steps() const noexcept { return steps_; }
  /// What each human is doing now (for the device state topic).
  [[nodiscard]] sst::ActionKind current(sst::Role role) const noexcept;

 private:
  double dt_;
  double duration_;
  sst::World world_;
  std::array<sst::HumanActor, sst::kHumanCount> actors_;
  std::map<std::uint32_t, sst::Action> pending_;
  std::uint32_t fired_up_to_ = 0;  ///< indices below this were fired (late duplicates are dropped)
  bool fired_any_ = false;
  std::uint64_t steps_ = 0;
};

}  // namespace ethoarena::arena
