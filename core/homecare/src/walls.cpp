#include "ethoarena/homecare/walls.hpp"

#include <algorithm>

namespace ethoarena::homecare {
namespace {

/// One edge of a room part: along x (horizontal, at y = at) or along y (vertical, at x = at), from
/// lo to hi; `out` is the outward normal's sign.
struct Edge {
  bool horizontal;
  double at, lo, hi;
  int out;
};

Vec2 point_on(const Edge& e, double s, double offset) {
  return e.horizontal ? Vec2(s, e.at + offset) : Vec2(e.at + offset, s);
}

}  // namespace

std::vector<Rect> wall_rects(const Apartment& apt, double thickness) {
  constexpr double kProbe = 1e-6;  // a point just beyond the border
  const double half = thickness / 2;
  std::vector<Rect> walls;
  for (std::size_t room = 0; room < apt.rooms.size(); ++room) {
    for (const Rect& r : apt.rooms[room].parts) {
      const Edge edges[4] = {{true, r.y0, r.x0, r.x1, -1},
                             {true, r.y1, r.x0, r.x1, +1},
                             {false, r.x0, r.y0, r.y1, -1},
                             {false, r.x1, r.y0, r.y1, +1}};
      for (const Edge& e : edges) {
        // Split the edge wherever a room or a doorway starts or ends along it.
        std::vector<double> cuts{e.lo, e.hi};
        auto cut = [&](double v) {
          if (v > e.lo && v < e.hi) cuts.push_back(v);
        };
        for (const auto& other : apt.rooms) {
          for (const Rect& q : other.parts) {
            cut(e.horizontal ? q.x0 : q.y0);
            cut(e.horizontal ? q.x1 : q.y1);
          }
        }
        for (const auto& d : apt.doorways) {
          cut(e.horizontal ? d.area.x0 : d.area.y0);
          cut(e.horizontal ? d.area.x1 : d.area.y1);
        }
        std::sort(cuts.begin(), cuts.end());
        cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
        double open_from = 0;
        bool open = false;  // a wall stretch is being collected
        auto close = [&](double to) {
          if (!open) return;
          open = false;
          walls.push_back(e.horizontal ? Rect{open_from, e.at - half, to, e.at + half}
                                       : Rect{e.at - half, open_from, e.at + half, to});
        };
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
          const double mid = (cuts[i] + cuts[i + 1]) / 2;
          const int beyond = apt.room_at(point_on(e, mid, e.out * kProbe));
          const Vec2 on = point_on(e, mid, 0);
          bool wall = beyond < 0 || beyond > static_cast<int>(room);  // each shared border once
          if (beyond == static_cast<int>(room)) wall = false;         // inside one room
          for (const auto& d : apt.doorways)
            if (!d.front_door && d.area.contains(on)) wall = false;
          if (wall && !open) {
            open = true;
            open_from = cuts[i];
          } else if (!wall) {
            close(cuts[i]);
          }
        }
        close(cuts.back());
      }
    }
  }
  return walls;
}

}  // namespace ethoarena::homecare
