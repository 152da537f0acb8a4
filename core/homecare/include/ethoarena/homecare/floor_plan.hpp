#pragma once
/// @file
/// The apartment as an occupancy grid (5 cm cells) for whoever plans a path in it: a cell is a wall
/// when its centre is in one of the apartment's walls (walls.hpp: the same walls the Bullet world
/// is built of) or outside every room; furniture is an obstacle unless the mover may step onto it
/// (a resident sits on the sofa, a robot never).
/// A mover of radius r may stand in a cell whose distance to the nearest obstacle exceeds r.
/// Navigation is by distance fields: `field_to(goal)` runs Dijkstra from the goal over the free
/// cells once; from there any position's next step downhill leads to the goal along the shortest
/// free path (8-neighbour), so a controller needs no path bookkeeping.

#include <cstdint>
#include <vector>

#include "ethoarena/homecare/apartment.hpp"

namespace ethoarena::homecare {

class FloorPlan {
 public:
  /// `radius`: the mover's clearance [m]; `furniture_blocks`: furniture cells are obstacles.
  FloorPlan(const Apartment& apartment, double radius, bool furniture_blocks, double cell = 0.05);

  /// Distances along free cells to one goal [m]; +inf where the goal cannot be reached.
  class Field {
   public:
    /// The direction (unit, or zero at the goal / unreachable) to move from p towards the goal;
    /// the same for every point of one cell (remembered per cell), except near the goal.
    [[nodiscard]] Vec2 direction(const Vec2& p) const;
    /// Remaining path length from p [m] (+inf unreachable).
    [[nodiscard]] double distance(const Vec2& p) const;
    [[nodiscard]] const Vec2& goal() const noexcept { return goal_; }

   private:
    friend class FloorPlan;
    [[nodiscard]] Vec2 compute_direction(const Vec2& p) const;
    const FloorPlan* plan_ = nullptr;
    Vec2 goal_ = Vec2::Zero();
    std::vector<float> dist_;
    /// Direction per cell, computed at the cell's centre on first use (NaN: not yet).
    mutable std::vector<Eigen::Vector2f> memo_;
  };

  /// The distance field to `goal` (snapped to the nearest free cell).
  [[nodiscard]] Field field_to(const Vec2& goal) const;
  /// A path from `from` to `to` as waypoints (cell centres, simplified to the corners); empty when
  /// unreachable. The first point is `from`, the last `to`.
  [[nodiscard]] std::vector<Vec2> path(const Vec2& from, const Vec2& to) const;

  [[nodiscard]] bool free(const Vec2& p) const;
  /// The free cell centre nearest p (p itself when free); p when nothing is free nearby.
  [[nodiscard]] Vec2 nearest_free(const Vec2& p) const;
  /// True when a straight segment stays in free cells.
  [[nodiscard]] bool line_free(const Vec2& a, const Vec2& b) const;

  [[nodiscard]] int cols() const noexcept { return cols_; }
  [[nodiscard]] int rows() const noexcept { return rows_; }
  [[nodiscard]] double cell() const noexcept { return cell_; }

 private:
  /// Dijkstra from the goal over the whole plan (stop = -1), or A* towards cell `stop`, stopping
  /// once it is final (the cells on its way down to the goal are then set; others may be partial).
  [[nodiscard]] Field field_until(const Vec2& goal, int stop) const;
  [[nodiscard]] int index(const Vec2& p) const;
  [[nodiscard]] Vec2 centre(int idx) const;
  double cell_;
  int cols_;
  int rows_;
  std::vector<std::uint8_t> free_;
};

}  // namespace ethoarena::homecare
