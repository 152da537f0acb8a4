#pragma once
/// @file
/// The three SST learning environments (docs/friq.md, "Learned behaviour components"). Each
/// action is a behaviour component's level in {0, 0.5, 1} ({0, 1} for WaitAtDoor); the observation
/// uses the dog model's observation names (docs/sst.md, "Observations") so that a learned rule base
/// reads the automaton's own inputs.
/// - ApproachOwner ("sst-approach-owner"): observation [DogWantsOwner, OwnerToDogDistance,
///   StrangerToDogDistance]; the level drives the dog model's owner proposal (arrive at 0.6 m,
///   looking at the owner). DogWantsOwner is the motivation (the hand-written DogGoesToOwner's
///   conclusion in scenes/sst/learned.model), 0 or 1 in an episode's script. Goal: when wanted,
///   reach contact (≤ 0.9 m, owner within ±40° of the head) and stay, never running into the
///   stranger (who crosses the dog's path) or a chair; when not wanted, keep still (more than
///   0.3 m of commanded motion fails the episode).
/// - FetchToy ("sst-fetch-toy"): observation [DogHoldsToy, DogToToyDistance, OwnerToDogDistance];
///   the level is DogGoesToToy's, the rest (1 − level) the pull to the play partner (the owner,
///   walking about). Goal: pick the toy up where it lies and drop it at the partner's feet.
/// - WaitAtDoor ("sst-wait-at-door"): observation [OwnerInTheRoom, OwnerJustEntered,
///   DogToDoorDistance]; the level is DogGoesToDoor's, the rest (1 − level) the rest of the dog:
///   exploring (random places), or greeting the owner once they are back. Goal, on the observer's
///   coding (sst::Observer): "door" while the owner is out, contact with the owner once back.

#include <cstdint>
#include <optional>
#include <vector>

#include "ethoarena/behaviours/sst_task.hpp"
#include "ethoarena/sst/observer.hpp"

namespace ethoarena::behaviours {

/// The levels every task offers (Zero, Half, Full).
[[nodiscard]] std::vector<double> component_levels();

class ApproachOwner final : public SstTask {
 public:
  [[nodiscard]] std::vector<double> levels() const override { return component_levels(); }
  [[nodiscard]] friq::Box observation_space() const override;
  static constexpr std::size_t kMaxSteps = 200;  ///< 20 s

 protected:
  EpisodeScript draw(sst::Random& rng) override;
  friq::Observation observe(const sst::Snapshot& view) override;
  sst::DogCommand command(double level, const sst::Snapshot& view) override;
  Judgement judge(const sst::Snapshot& before, const sst::Snapshot& after, double level) override;
  void start_episode(const sst::Snapshot& view) override;

 private:
  double wish_from_ = 0.0;  ///< DogWantsOwner is 1 from this time on
  bool owner_sits_ = false;
  double gaze_ = 0.0;
  double contact_s_ = 0.0;
  bool hit_stranger_ = false;
  sst::Vec2 last_velocity_ = sst::Vec2::Zero();  ///< the dog's last commanded velocity
  double unwanted_m_ = 0.0;                      ///< metres commanded while not wanted
};

class FetchToy final : public SstTask {
 public:
  [[nodiscard]] std::vector<double> levels() const override { return component_levels(); }
  [[nodiscard]] friq::Box observation_space() const override;
  static constexpr std::size_t kMaxSteps = 300;  ///< 30 s

 protected:
  EpisodeScript draw(sst::Random& rng) override;
  friq::Observation observe(const sst::Snapshot& view) override;
  sst::DogCommand command(double level, const sst::Snapshot& view) override;
  Judgement judge(const sst::Snapshot& before, const sst::Snapshot& after, double level) override;
  void start_episode(const sst::Snapshot& view) override;

 private:
  double gaze_ = 0.0;
  bool picked_ = false;
};

class WaitAtDoor final : public SstTask {
 public:
  /// Two levels, Zero and Full (a state-level component: at the door or not).
  [[nodiscard]] std::vector<double> levels() const override { return {0.0, 1.0}; }
  [[nodiscard]] friq::Box observation_space() const override;
  static constexpr std::size_t kMaxSteps = 300;  ///< 30 s (episodes end 12 s after the entry)

 protected:
  EpisodeScript draw(sst::Random& rng) override;
  friq::Observation observe(const sst::Snapshot& view) override;
  sst::DogCommand command(double level, const sst::Snapshot& view) override;
  Judgement judge(const sst::Snapshot& before, const sst::Snapshot& after, double level) override;
  void start_episode(const sst::Snapshot& view) override;

 private:
  double leave_at_ = 0.0;
  double enter_at_ = 0.0;
  double gaze_ = 0.0;
  bool was_in_ = true;
  double entered_at_ = -1e9;
  double absent_s_ = 0.0;       ///< owner out, from 3 s after the exit
  double absent_door_s_ = 0.0;  ///< … of which the observer coded "door"
  bool greeted_ = false;        ///< contact within 10 s of the entry
  std::optional<sst::Observer> observer_;
  std::uint64_t wander_seed_ = 0;
  sst::Random wander_rng_{0};
  sst::Vec2 wander_ = sst::Vec2::Zero();
  double wander_age_ = 0.0;
};

}  // namespace ethoarena::behaviours
