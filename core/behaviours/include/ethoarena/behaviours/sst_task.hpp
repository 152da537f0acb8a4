#pragma once
/// @file
/// The common frame of the SST learning environments (docs/friq.md, "Learned behaviour
/// components"): a friq::Environment made of the Strange Situation Test world. Each episode
/// builds a fresh sst::World, writes a seeded random scenario text for the two humans (parsed by
/// sst::Scenario, played by sst::ScenarioPlayer, exactly as a scenario file is) and steps the
/// world with the SST's 0.1 s control period. The state is what the dog model observes (its
/// observation names), the action is a behaviour component's output level, and the task says how
/// that level moves the dog (through automaton::Fusion, as the dog model fuses components) and
/// what the ethologist's goal rewards.
///
/// Deterministic: reset(seed) re-seeds the script generator; the world and the humans are seeded
/// from it, so a seed reproduces an episode bit for bit. reset() without a seed continues the
/// stream. The last step's info holds "success" (1/0) and "collision" (1/0), the task's verdict
/// on the episode so far.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/automaton/fusion.hpp"
#include "ethoarena/friq/environment.hpp"
#include "ethoarena/sst/humans.hpp"
#include "ethoarena/sst/random.hpp"
#include "ethoarena/sst/scenario.hpp"
#include "ethoarena/sst/world.hpp"

namespace ethoarena::behaviours {

/// One episode's set-up, drawn by the task from the seeded stream.
struct EpisodeScript {
  std::string scenario;  ///< scenario text (docs/sst.md, "Scenario files")
  sst::Vec2 dog_start = sst::Vec2::Zero();
  sst::Vec2 toy_start = sst::Vec2::Zero();
};

/// What the task says about one step.
struct Judgement {
  double reward = 0.0;
  bool terminated = false;
};

class SstTask : public friq::Environment {
 public:
  SstTask();
  ~SstTask() override;

  [[nodiscard]] friq::Discrete action_space() const override;
  friq::ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  friq::StepResult step(std::int64_t action) override;

  /// The component levels the actions stand for (action i = levels()[i]).
  [[nodiscard]] virtual std::vector<double> levels() const = 0;
  /// The world of the current episode (for tests and pictures).
  [[nodiscard]] const sst::World& world() const;
  /// Seconds since the episode started.
  [[nodiscard]] double time() const;

  static constexpr double kControlPeriod = 0.1;  ///< the SST's automaton step [s]

 protected:
  /// Draws the next episode's script from `rng`.
  [[nodiscard]] virtual EpisodeScript draw(sst::Random& rng) = 0;
  /// The observation of `view` (what the dog model observes), before the step's command.
  [[nodiscard]] virtual friq::Observation observe(const sst::Snapshot& view) = 0;
  /// The dog's command for component level `level` in `view`.
  [[nodiscard]] virtual sst::DogCommand command(double level, const sst::Snapshot& view) = 0;
  /// Reward and termination after a step from `before` to `after` (the task keeps its own
  /// episode memory and sets `success`/`collision`).
  [[nodiscard]] virtual Judgement judge(const sst::Snapshot& before, const sst::Snapshot& after,
                                        double level) = 0;
  /// Called at reset, after the world exists, to clear the task's episode memory.
  virtual void start_episode(const sst::Snapshot& view) = 0;

  /// The room every episode uses.
  [[nodiscard]] const sst::Room& room() const noexcept { return room_; }
  bool success_ = false;
  bool collision_ = false;

 private:
  sst::Room room_;
  sst::Random rng_{0};
  std::unique_ptr<sst::Scenario> scenario_;
  std::unique_ptr<sst::World> world_;
  std::unique_ptr<sst::ScenarioPlayer> player_;
  double start_time_ = 0.0;
};

/// A scenario text built from timed statements in any order (a scenario's times never decrease).
class ScriptText {
 public:
  explicit ScriptText(std::string header) : header_(std::move(header)) {}
  /// `<time> <who> <action…>`.
  void add(double time, std::string statement);
  /// The header, then the statements sorted by time (stable).
  [[nodiscard]] std::string str() const;

 private:
  std::string header_;
  std::vector<std::pair<double, std::string>> lines_;
};

/// Helpers the tasks share.
/// A uniformly random point inside the room, at least `margin` from the walls.
[[nodiscard]] sst::Vec2 random_place(sst::Random& rng, const sst::Room& room, double margin);
/// `x,y` as a scenario target.
[[nodiscard]] std::string place_text(const sst::Vec2& p);
/// Distance from `p` to the square chair at `centre` (0 inside it).
[[nodiscard]] double chair_distance(const sst::Vec2& p, const sst::Vec2& centre,
                                    const sst::Room& room);
/// True when `p` is at least `gap` from both chairs.
[[nodiscard]] bool clear_of_chairs(const sst::Vec2& p, const sst::Room& room, double gap);
/// The dog model's arrive behaviour: direction to `to` scaled to a speed fraction, full speed
/// farther than `stop + slow`, slowing within `slow` metres, zero within `stop`.
[[nodiscard]] sst::Vec2 arrive(const sst::Vec2& from, const sst::Vec2& to, double stop,
                               double slow);
/// The dog model's numbers the tasks share: the distance reported for a person who is not in the
/// room, the stop distance from a person, full speed.
inline constexpr double kFarDistance = 8.0;
inline constexpr double kContactDistance = 0.6;
inline constexpr double kDogMaxSpeed = 1.8;

/// One movement proposal with the place the head turns to while it leads.
struct Proposal {
  automaton::MovementProposal movement;
  sst::Vec2 look_at = sst::Vec2::Zero();
};
/// The dog model's fusion of `proposals` into a command: velocity = full speed × the fused
/// movement; the head turns to the look-at of the strongest proposal (resolved weight > 0.05),
/// otherwise `gaze` stays. `gaze` is updated.
[[nodiscard]] sst::DogCommand fuse(const sst::Snapshot& view,
                                   const std::vector<Proposal>& proposals, double& gaze);

/// True when `target` lies within ±`degrees` of the dog's head direction in `view`.
[[nodiscard]] bool facing(const sst::Snapshot& view, const sst::Vec2& target, double degrees);

}  // namespace ethoarena::behaviours
