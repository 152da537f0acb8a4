#pragma once
/// @file
/// Geometry of the Strange Situation Test room, in plan coordinates (metres, x to the right, y up
/// in the plan view, origin at the room's lower-left inner corner). One door in the top wall, two
/// chairs (the owner's and the stranger's), a toy. Everything the World, the humans, the dog model
/// and the observer agree on lives here.
///
/// A run takes its room from the scene (`scenes/sst/room.scene`, Room::load; docs/sst.md, "The
/// room"); the member defaults below are the dissertation's room, which that file restates.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace ethoarena::sst {

using Vec2 = Eigen::Vector2d;

/// The two humans of the test.
enum class Role { kOwner = 0, kStranger = 1 };
inline constexpr int kHumanCount = 2;
[[nodiscard]] constexpr const char* to_string(Role r) noexcept {
  return r == Role::kOwner ? "owner" : "stranger";
}

struct Room {
  /// Reads a room file (`key value` lines: width, depth, door_x, door_width, owner_chair,
  /// stranger_chair, toy_start, dog_start are required; wall, chair_size and the body radii are
  /// optional). Throws ethoarena::Error naming file:line for a bad line and file for a room that
  /// does not hold together (door outside the wall, furniture outside the room, …).
  [[nodiscard]] static Room parse(std::string_view text, const std::string& file);
  [[nodiscard]] static Room load(const std::filesystem::path& file);
  /// Checks that the geometry holds together (see parse); throws ethoarena::Error (kValidation).
  void validate(const std::string& file = {}) const;

  static constexpr std::uintmax_t kMaxFileBytes = 64 * 1024;
  /// Smallest room the people's and the dog's scripts fit into (they keep 1.8 m from the side
  /// walls and 1.4–1.6 m from the front and back while walking about), and a sane largest one.
  static constexpr double kMinWidth = 4.0;
  static constexpr double kMinDepth = 3.5;
  static constexpr double kMaxSize = 30.0;

  double width = 6.0;   ///< inner size along x [m]
  double depth = 5.0;   ///< inner size along y [m]
  double wall = 0.2;    ///< wall thickness [m]
  double door_x = 3.0;  ///< centre of the door opening in the top wall (y = depth)
  double door_width = 1.0;
  Vec2 owner_chair{1.0, 0.9};
  Vec2 stranger_chair{5.0, 0.9};
  double chair_size = 0.5;
  Vec2 toy_start{3.0, 2.2};
  Vec2 dog_start{2.4, 2.6};
  double dog_radius = 0.25;
  double human_radius = 0.25;
  double toy_radius = 0.08;

  /// Just inside the door: where the dog waits and where people come in.
  [[nodiscard]] Vec2 door_inside() const { return {door_x, depth - 0.45}; }
  /// Just outside the door, in the corridor.
  [[nodiscard]] Vec2 door_outside() const { return {door_x, depth + 0.7}; }
  /// Where each human waits while outside (apart, so that they do not collide).
  [[nodiscard]] Vec2 outside_rest(Role r) const {
    return {r == Role::kOwner ? door_x - 1.2 : door_x + 1.2, depth + 1.4};
  }
  [[nodiscard]] Vec2 chair(Role r) const {
    return r == Role::kOwner ? owner_chair : stranger_chair;
  }
  [[nodiscard]] Vec2 centre() const { return {width / 2, depth / 2}; }
  [[nodiscard]] bool inside(const Vec2& p) const {
    return p.x() > 0 && p.x() < width && p.y() > 0 && p.y() < depth;
  }
};

}  // namespace ethoarena::sst
