#pragma once
/// @file
/// The two humans played from a scenario: each action becomes steering commands and toy actions on
/// the World, step by step (walking through the door, sitting, throwing the toy for the dog, …).
/// The distributed run's cyberdevice process uses the same class for a scripted role.

#include <cstdint>
#include <vector>

#include "ethoarena/sst/random.hpp"
#include "ethoarena/sst/scenario.hpp"
#include "ethoarena/sst/world.hpp"

namespace ethoarena::sst {

/// One scripted human.
class HumanActor {
 public:
  HumanActor(Role role, const Room& room, std::uint64_t seed);
  /// Starts a new action (the previous one is abandoned).
  void start(const Action& action, World& world);
  /// Steers for one step of length dt given what the person sees.
  void update(const Snapshot& view, double dt, World& world);
  [[nodiscard]] Role role() const noexcept { return role_; }
  [[nodiscard]] ActionKind current() const noexcept { return action_.kind; }

 private:
  [[nodiscard]] Vec2 target_position(const Target& t, const Snapshot& view) const;
  /// Steers along `path_` (then stands); true when arrived.
  bool follow_path(const Snapshot& view, HumanCommand& cmd, double stop_at = 0.1);
  void play_with_toy(const Snapshot& view, double dt, World& world, HumanCommand& cmd);

  Role role_;
  Room room_;
  Random rng_;
  Action action_;
  bool active_ = false;
  std::vector<Vec2> path_;
  double wait_ = 0.0;      ///< seconds waited in the current play phase
  double hold_ = 0.0;      ///< seconds holding the toy before throwing
  bool fetching_ = false;  ///< walking to a free toy
  bool thrown_ = false;    ///< throw_toy: done
};

/// Plays a whole scenario: fires actions at their times and updates both actors.
class ScenarioPlayer {
 public:
  ScenarioPlayer(const Scenario& scenario, const Room& room, std::uint64_t seed);
  /// Fires every action due at `view.time` and steers both humans for one step.
  void update(const Snapshot& view, double dt, World& world);
  [[nodiscard]] bool finished(double time) const noexcept { return time >= scenario_->duration(); }

 private:
  const Scenario* scenario_;
  std::vector<HumanActor> actors_;
  std::size_t next_ = 0;
};

}  // namespace ethoarena::sst
