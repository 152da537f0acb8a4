#pragma once
/// @file
/// The apartment of the home-care scene: rooms (each one or more rectangles), doorways through the
/// walls between them, the front door, furniture (obstacles for the robot; some are places where a
/// resident normally rests), named places, ultrasonic ceiling beacons and the forbidden zones with
/// the daily times they are forbidden. Read from a scene file (scene_file.hpp).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare/geometry.hpp"

namespace ethoarena::homecare {

struct Room {
  std::string name;
  std::vector<Rect> parts;
  [[nodiscard]] bool contains(const Vec2& p) const;
};

/// An opening in the walls (a rectangle overlapping the boundary of two rooms).
struct Doorway {
  Rect area;
  bool front_door = false;  ///< the apartment's entrance
};

struct Furniture {
  std::string name;
  Rect footprint;
  double height = 0.5;  ///< top surface above the floor [m] (a person lying on it is this high)
  bool rest = false;    ///< a place where long stays and lying are normal (bed, sofa, armchair)
};

/// A named point the resident goes to (a furniture's seat, a basin, the stove) or the robot uses
/// (dock, caregiver station, patrol points).
struct Place {
  std::string name;
  Vec2 at;
  bool robot_only =
      false;  ///< a robot's place (dock, patrol point): not a usual place of the resident
};

struct Beacon {
  std::string id;
  Vec3 at;  ///< on the ceiling unless the file gives z
};

struct ForbiddenZone {
  std::string name;
  Rect area;
  DailyWindow when;  ///< when entering it is an incident
  [[nodiscard]] bool active(double t) const { return when.contains(time_of_day(t)); }
};

struct Apartment {
  double width = 10;  ///< plan extent [m]
  double depth = 8;
  double ceiling = 2.5;
  DailyWindow night{22 * 3600.0, 6 * 3600.0};
  std::vector<Room> rooms;
  std::vector<Doorway> doorways;
  std::vector<Furniture> furniture;
  std::vector<Place> places;
  std::vector<Beacon> beacons;
  std::vector<ForbiddenZone> zones;
  std::string caregiver_place = "caregiver";  ///< where the caregiver is reached
  std::string dock_place = "dock";            ///< where the robot rests and charges
  std::vector<std::string> patrol;            ///< places the robot patrols, in order

  /// Index of the room containing p (the first listed), or -1 outside every room.
  [[nodiscard]] int room_at(const Vec2& p) const;
  [[nodiscard]] std::string room_name(const Vec2& p) const;
  /// The rest furniture p is over, if any.
  [[nodiscard]] const Furniture* rest_furniture_at(const Vec2& p) const;
  /// The forbidden zone that p is in at time t, if any.
  [[nodiscard]] const ForbiddenZone* forbidden_at(const Vec2& p, double t) const;
  /// A named place; throws kValidation naming the missing place.
  [[nodiscard]] const Place& place(std::string_view name) const;
  [[nodiscard]] const Place* find_place(std::string_view name) const;
  /// Distance from p to the nearest place of the resident (infinity without places).
  [[nodiscard]] double distance_to_nearest_place(const Vec2& p) const;
  [[nodiscard]] Rect extent() const { return {0, 0, width, depth}; }
  /// The resident's places (not robot_only), in file order.
  [[nodiscard]] std::vector<const Place*> resident_places() const;
};

}  // namespace ethoarena::homecare
