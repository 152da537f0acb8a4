#pragma once
/// @file
/// The test room as a Bullet physics world: walls with one door, two chairs, a toy, the dog (body
/// with a heading and a head) and two humans. Everything moves in the floor plane. Fixed physics
/// time step: `step(dt)` runs round(dt / physics_step) Bullet steps, so the same command sequence
/// gives bit-identical states on the same build. The dog cannot pass the door (a barrier only the
/// dog collides with); humans can. Humans do not collide with chairs (they sit on them).
///
/// Used unchanged by the in-process run and by the distributed arena process: commands in
/// (`apply_dog`, `apply_human`, toy actions), `step`, and an outside-view `snapshot()` out.
///
/// Intelligent Space: a body can be *tracked* — it follows poses observed outside (a real robot, a
/// real person) instead of its commands, and everything else keeps its physics around it.

#include <array>
#include <cstdint>
#include <memory>

#include "ethoarena/sst/room.hpp"

namespace ethoarena::sst {

/// What a human is visibly doing (an outside observer sees these gestures).
enum class HumanActivity { kNone = 0, kPassive, kInvitePlay, kPetting };
[[nodiscard]] const char* to_string(HumanActivity a) noexcept;

/// Who holds the toy.
enum class ToyHolder { kNone = 0, kDog, kOwner, kStranger };
[[nodiscard]] const char* to_string(ToyHolder h) noexcept;

enum class ToyAction { kNone = 0, kPick, kDrop };

/// The movable bodies of the room (for tracking one of them from outside).
enum class Body { kDog = 0, kOwner, kStranger, kToy };
inline constexpr int kBodyCount = 4;
[[nodiscard]] const char* to_string(Body b) noexcept;

/// The dog model's output for one step.
struct DogCommand {
  Vec2 velocity = Vec2::Zero();  ///< desired planar velocity [m/s] (clamped to max speed)
  double gaze = 0.0;             ///< desired absolute head direction [rad]
  double tail_rate = 0.0;        ///< tail wagging frequency [Hz]
  double tail_length = 0.5;      ///< tail length/height 0..1 (low = tucked)
  ToyAction toy = ToyAction::kNone;
};

/// One human's command for one step.
struct HumanCommand {
  Vec2 velocity = Vec2::Zero();  ///< desired planar velocity [m/s]
  double heading = 0.0;          ///< direction the person faces [rad]
  bool sit = false;              ///< sit on the chair at `chair` (snaps onto it)
  HumanActivity activity = HumanActivity::kNone;
};

struct WorldSettings {
  Room room;
  double physics_step = 0.05;   ///< fixed Bullet step [s]
  double dog_max_speed = 1.8;   ///< [m/s]
  double dog_accel = 4.0;       ///< [m/s²]
  double dog_turn_rate = 7.0;   ///< body turn rate [rad/s]
  double head_turn_rate = 9.0;  ///< [rad/s]
  double head_range = 1.75;     ///< |head yaw relative to body| limit [rad]
  double human_max_speed = 1.3;
  double pick_reach = 0.45;  ///< toy within this of the dog's head can be picked up [m]
  double human_reach = 1.0;
  double toy_damping = 0.7;  ///< linear damping of a rolling toy
};

struct BodyView {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  double heading = 0.0;
};
struct DogView : BodyView {
  double gaze = 0.0;  ///< absolute head direction
  double tail_rate = 0.0;
  double tail_length = 0.5;
};
struct HumanView : BodyView {
  Role role = Role::kOwner;
  bool in_room = false;
  bool sitting = false;
  HumanActivity activity = HumanActivity::kNone;
};
struct ToyView {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  ToyHolder holder = ToyHolder::kNone;
  ToyHolder last_thrower = ToyHolder::kNone;
};

/// Everything an outsider can see at one instant.
struct Snapshot {
  double time = 0.0;
  std::uint64_t step = 0;
  DogView dog;
  std::array<HumanView, kHumanCount> humans;
  ToyView toy;
  [[nodiscard]] const HumanView& human(Role r) const { return humans[static_cast<int>(r)]; }
};

class World {
 public:
  /// `seed` jitters the dog's and the toy's start positions by a few centimetres.
  explicit World(WorldSettings settings = {}, std::uint64_t seed = 0);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  void apply_dog(const DogCommand& command);
  void apply_human(Role role, const HumanCommand& command);
  /// Teleports a human (used when a scenario starts someone outside or inside).
  void place_human(Role role, const Vec2& position, double heading);
  /// A human picks the toy up if it is free and within reach; returns success.
  bool human_pick_toy(Role role);
  /// A human holding the toy throws it along `direction` (radians) at `speed` [m/s].
  bool human_throw_toy(Role role, double direction, double speed);
  /// A human holding the toy puts it down at their feet.
  bool human_drop_toy(Role role);

  /// Advances by dt (a multiple of physics_step; rounded to the nearest count, at least one).
  void step(double dt);

  /// Puts `body` under outside control (or gives it back to its commands). A tracked body is a
  /// Bullet kinematic body: nothing pushes it and walls do not stop it — the observation is the
  /// truth. It pushes the simulated dog and toy; simulated people pass through it, because the
  /// scripted people cannot walk around what they cannot push (a real person would). Its commands'
  /// motion is ignored (the dog's gaze, tail and toy actions, a human's gestures and toy actions
  /// still apply); teleports (a scenario's `appear`, snapping onto a chair) leave it where it is. A
  /// held toy stays in its holder's mouth or hand whether tracked or not. Until `move_tracked` is
  /// called the body holds its pose.
  void set_tracked(Body body, bool tracked);
  [[nodiscard]] bool tracked(Body body) const noexcept;
  /// Where a tracked body is at the end of the next `step` (it moves there in a straight line over
  /// the step's physics steps, so others collide with it on the way), and the velocity snapshots
  /// report for it. Ignored for a body that is not tracked.
  void move_tracked(Body body, const Vec2& position, double heading, const Vec2& velocity);

  [[nodiscard]] Snapshot snapshot() const;
  [[nodiscard]] double time() const noexcept;
  [[nodiscard]] const WorldSettings& settings() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ethoarena::sst
