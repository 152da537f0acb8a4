#pragma once
/// @file
/// A plain description of what one frame of the arena shows. The renderer depends on nothing else,
/// so the arena converts its world into this struct and tests can build scenes by hand.
///
/// Coordinates: metres, right-handed, z up. The floor is the rectangle [0, width] × [0, depth] at z
/// = 0. Headings are radians counter-clockwise from +x.

#include <array>
#include <optional>
#include <vector>

namespace ethoarena::render {

/// A linear RGB colour, each channel in [0, 1].
struct Rgb {
  float r = 0.0F;
  float g = 0.0F;
  float b = 0.0F;
};

/// Position on the floor and heading.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
};

/// Which wall of the room: kSouth is y = 0, kNorth y = depth, kWest x = 0, kEast x = width.
enum class Wall { kSouth, kNorth, kWest, kEast };

struct Door {
  Wall wall = Wall::kNorth;
  double offset =
      1.0;  ///< distance of the door's centre from the wall's start (x for N/S, y for W/E)
  double width = 0.9;
  double height = 2.0;
  double open = 0.0;  ///< 0 closed … 1 fully open (swings 90° into the room)
};

struct Dog {
  Pose2 pose;
  double head_yaw = 0.0;    ///< head direction relative to the body, radians
  double tail_angle = 0.0;  ///< tail sideways angle relative to the body axis (wagging), radians
  double anxiety = 0.0;     ///< 0 calm … 1 very anxious: sets the colour (see anxiety_colour)
};

struct Human {
  Pose2 pose;
  Rgb colour;
  bool sitting = false;
};

struct Toy {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;  ///< height of the toy's centre above the floor (the dog may carry it)
};

struct Scene {
  double width = 6.0;  ///< room extent along x
  double depth = 5.0;  ///< room extent along y
  double wall_height = 2.5;
  Door door;
  std::vector<Pose2> chairs;  ///< seat centre and the direction a seated person faces
  std::optional<Toy> toy;
  std::optional<Dog> dog;
  std::vector<Human> humans;  ///< only the humans inside the room
};

/// Geometry constants a test needs to find things in a frame.
inline constexpr double kDogBodyTop = 0.52;  ///< height of the top face of the dog's body, m
inline constexpr double kDogBodyLength = 0.72;
inline constexpr double kDogBodyWidth = 0.30;

/// Owner and stranger as in the original VirCA interface.
inline constexpr Rgb kOwnerColour{0.15F, 0.30F, 0.95F};
inline constexpr Rgb kStrangerColour{0.90F, 0.10F, 0.80F};
inline constexpr Rgb kToyColour{0.15F, 0.80F, 0.25F};

/// The dog's colour: tan when calm, turning red with anxiety (clamped to [0, 1]).
[[nodiscard]] Rgb anxiety_colour(double anxiety) noexcept;

/// The colour a face pointing straight up shows in a frame: exactly the base colour, quantised to 8
/// bits.
[[nodiscard]] std::array<unsigned char, 3> to_bytes(Rgb colour) noexcept;

}  // namespace ethoarena::render
