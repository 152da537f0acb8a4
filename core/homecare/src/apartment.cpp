#include "ethoarena/homecare/apartment.hpp"

#include <fmt/format.h>

#include <limits>

namespace ethoarena::homecare {

std::string clock_text(double t) {
  const auto day = static_cast<long long>(std::floor(t / kDay));
  const auto s = static_cast<long long>(std::floor(time_of_day(t)));
  return fmt::format("d{} {:02}:{:02}:{:02}", day + 1, s / 3600, (s / 60) % 60, s % 60);
}

bool Room::contains(const Vec2& p) const {
  for (const auto& r : parts)
    if (r.contains(p)) return true;
  return false;
}

int Apartment::room_at(const Vec2& p) const {
  for (std::size_t i = 0; i < rooms.size(); ++i)
    if (rooms[i].contains(p)) return static_cast<int>(i);
  return -1;
}

std::string Apartment::room_name(const Vec2& p) const {
  const int r = room_at(p);
  return r < 0 ? std::string("outside") : rooms[static_cast<std::size_t>(r)].name;
}

const Furniture* Apartment::rest_furniture_at(const Vec2& p) const {
  for (const auto& f : furniture)
    if (f.rest && f.footprint.contains(p)) return &f;
  return nullptr;
}

const ForbiddenZone* Apartment::forbidden_at(const Vec2& p, double t) const {
  for (const auto& z : zones)
    if (z.area.contains(p) && z.active(t)) return &z;
  return nullptr;
}

const Place* Apartment::find_place(std::string_view name) const {
  for (const auto& p : places)
    if (p.name == name) return &p;
  return nullptr;
}

const Place& Apartment::place(std::string_view name) const {
  if (const Place* p = find_place(name)) return *p;
  throw Error(ErrorCategory::kValidation, fmt::format("the apartment has no place '{}'", name));
}

double Apartment::distance_to_nearest_place(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& pl : places)
    if (!pl.robot_only) best = std::min(best, (pl.at - p).norm());
  return best;
}

std::vector<const Place*> Apartment::resident_places() const {
  std::vector<const Place*> out;
  for (const auto& p : places)
    if (!p.robot_only) out.push_back(&p);
  return out;
}

}  // namespace ethoarena::homecare
