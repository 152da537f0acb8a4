#pragma once
/// @file
/// The apartment's walls, derived once from its rooms and doorways, for everyone who needs them:
/// the occupancy grid that plans paths (floor_plan.hpp) and the Bullet world the robot and the
/// ultrasound move in (home_world.hpp). A wall runs along every stretch of a room's border where
/// the other side is another room or outside, except where a doorway opens it; the front door stays
/// closed (it is a wall). Each wall is a rectangle `thickness` wide centred on the border, so it
/// reaches thickness / 2 into each side (5 cm each side by default: one grid cell).

#include <vector>

#include "ethoarena/homecare/apartment.hpp"

namespace ethoarena::homecare {

inline constexpr double kWallThickness = 0.10;  ///< [m]

/// The walls as plan rectangles (each shared border once), in a fixed order: rooms in file order,
/// each room part's edges bottom, top, left, right, each edge's stretches in increasing x or y.
[[nodiscard]] std::vector<Rect> wall_rects(const Apartment& apartment,
                                           double thickness = kWallThickness);

}  // namespace ethoarena::homecare
