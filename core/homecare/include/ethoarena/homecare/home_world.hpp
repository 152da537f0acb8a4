#pragma once
/// @file
/// The apartment as a Bullet physics world (core/physics): the walls (walls.hpp: the same walls the
/// path-planning grid uses; the front door closed) up to the ceiling, every furniture item as a
/// static box of its footprint and height (the scene file), the robot (a Pioneer3-DX base: a
/// cylinder of its bumper radius, as high as the base with the alert device on top) and the
/// resident (a cylinder whose height follows the neck tag: standing, sitting or lying).
///
/// Coordinates are the plan's: x, y in the floor plane, z up from the floor.
///
/// The robot moves by its own kinematics (DiffDrive: along its heading only, under the base's
/// limits) in fixed physics steps; each step's motion is a Bullet convex sweep of its body against
/// the walls, the furniture and (once placed) the resident: when the sweep hits, the base stops at
/// the contact (kBumpGap short of it), its forward speed drops to zero and the step counts as a
/// bump. It turns on the spot freely (a round body). Nothing pushes it sideways, so the
/// non-holonomic constraint holds exactly.
///
/// The ultrasound: `line_of_sight(a, b)` casts a Bullet ray between two points against the walls,
/// the furniture and the robot's body (not the resident: the tag is on her).
///
/// Deterministic: the same construction and the same calls give bit-identical states (no random
/// numbers, no wall clock, a fixed step).

#include <cstdint>
#include <memory>

#include "ethoarena/homecare/apartment.hpp"
#include "ethoarena/homecare/pioneer.hpp"
#include "ethoarena/homecare/routine.hpp"

namespace ethoarena::homecare {

struct HomeWorldSettings {
  /// The fixed physics step [s]: the Pioneer's own control cycle (its controller reports and
  /// takes commands every 100 ms); a caller's dt runs round(dt / step) of them.
  double physics_step = 0.1;
  double wall_thickness = 0.10;  ///< [m] (walls.hpp)
  double robot_height = 0.5;     ///< base (0.24 m) with the alert device on top [m]
  double resident_radius = 0.2;  ///< [m]
  double head_above_tag = 0.2;   ///< the body's top above the neck tag [m]
};

/// How far short of a contact a blocked robot stops [m].
inline constexpr double kBumpGap = 0.001;

class HomeWorld {
 public:
  HomeWorld(const Apartment& apartment, Pose2 robot_start, PioneerLimits limits = {},
            HomeWorldSettings settings = {});
  ~HomeWorld();
  HomeWorld(const HomeWorld&) = delete;
  HomeWorld& operator=(const HomeWorld&) = delete;
  HomeWorld(HomeWorld&&) noexcept;
  HomeWorld& operator=(HomeWorld&&) noexcept;

  /// Drives the base with `command` for dt (round(dt / physics_step) steps, at least one).
  void drive(DriveCommand command, double dt);
  /// The base: pose, velocity, whether the last step bumped.
  [[nodiscard]] const DiffDrive& base() const noexcept;
  /// Puts the base somewhere (a scenario's start), at rest.
  void place_robot(const Pose2& pose);
  /// Bumps so far: steps that began free and ended blocked.
  [[nodiscard]] std::uint64_t bumps() const noexcept;

  /// Puts the resident's body under the neck tag (its top head_above_tag above it); the robot
  /// collides with it from then on.
  void place_resident(const Vec3& tag);
  /// The top of the resident's body above the floor [m] (0 while not placed).
  [[nodiscard]] double resident_top() const noexcept;

  /// True when the straight path from a to b meets no wall, furniture or robot (hits within
  /// 1 cm of b do not count: b is on the surface it is measured at).
  [[nodiscard]] bool line_of_sight(const Vec3& a, const Vec3& b) const;
  /// Shows the robot's body at `pose` to line_of_sight without driving it (a world that only
  /// answers rays: the ultrasonic simulator's).
  void show_robot(const Pose2& pose);

  /// The static boxes (walls, then furniture) as built: plan rectangle and height.
  struct StaticBox {
    Rect footprint;
    double height = 0;
    bool wall = false;
  };
  [[nodiscard]] const std::vector<StaticBox>& statics() const noexcept;
  [[nodiscard]] const HomeWorldSettings& settings() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ethoarena::homecare
