#include "ethoarena/homecare/floor_plan.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <queue>

#include "ethoarena/homecare/walls.hpp"

namespace ethoarena::homecare {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
}  // namespace

FloorPlan::FloorPlan(const Apartment& apt, double radius, bool furniture_blocks, double cell)
    : cell_(cell),
      cols_(static_cast<int>(std::ceil(apt.width / cell))),
      rows_(static_cast<int>(std::ceil(apt.depth / cell))) {
  const auto n = static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_);
  std::vector<int> room(n, -1);
  for (int idx = 0; idx < static_cast<int>(n); ++idx)
    room[static_cast<std::size_t>(idx)] = apt.room_at(centre(idx));
  // Obstacles: outside, walls (walls.hpp: the same walls as the Bullet world's), furniture.
  const std::vector<Rect> walls = wall_rects(apt);
  std::vector<std::uint8_t> obstacle(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 c = centre(static_cast<int>(i));
    bool blocked = room[i] < 0;
    for (const auto& w : walls)
      if (!blocked && w.contains(c)) blocked = true;
    if (furniture_blocks) {
      for (const auto& f : apt.furniture)
        if (f.footprint.contains(c)) blocked = true;
    }
    obstacle[i] = blocked ? 1 : 0;
  }
  // Clearance: brute-force distance to obstacles within the radius (the radius is a few cells).
  const int reach = static_cast<int>(std::ceil(radius / cell_));
  free_.assign(n, 0);
  for (int y = 0; y < rows_; ++y) {
    for (int x = 0; x < cols_; ++x) {
      if (obstacle[static_cast<std::size_t>(y * cols_ + x)]) continue;
      bool ok = true;
      for (int dy = -reach; dy <= reach && ok; ++dy) {
        for (int dx = -reach; dx <= reach && ok; ++dx) {
          if ((dx * dx + dy * dy) * cell_ * cell_ > radius * radius) continue;
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= cols_ || ny >= rows_ ||
              obstacle[static_cast<std::size_t>(ny * cols_ + nx)])
            ok = false;
        }
      }
      free_[static_cast<std::size_t>(y * cols_ + x)] = ok ? 1 : 0;
    }
  }
}

int FloorPlan::index(const Vec2& p) const {
  const int x = std::clamp(static_cast<int>(std::floor(p.x() / cell_)), 0, cols_ - 1);
  const int y = std::clamp(static_cast<int>(std::floor(p.y() / cell_)), 0, rows_ - 1);
  return y * cols_ + x;
}

Vec2 FloorPlan::centre(int idx) const {
  return {(idx % cols_ + 0.5) * cell_, (idx / cols_ + 0.5) * cell_};
}

bool FloorPlan::free(const Vec2& p) const {
  if (!(p.x() >= 0 && p.y() >= 0 && p.x() < cols_ * cell_ && p.y() < rows_ * cell_)) return false;
  return free_[static_cast<std::size_t>(index(p))] != 0;
}

Vec2 FloorPlan::nearest_free(const Vec2& p) const {
  if (free(p)) return p;
  const int start = index(p);
  const int sx = start % cols_, sy = start / cols_;
  for (int r = 1; r < std::max(cols_, rows_); ++r) {
    double best = std::numeric_limits<double>::infinity();
    int best_idx = -1;
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
        const int nx = sx + dx, ny = sy + dy;
        if (nx < 0 || ny < 0 || nx >= cols_ || ny >= rows_) continue;
        const int i = ny * cols_ + nx;
        if (!free_[static_cast<std::size_t>(i)]) continue;
        const double d = (centre(i) - p).squaredNorm();
        if (d < best) best = d, best_idx = i;
      }
    }
    if (best_idx >= 0) return centre(best_idx);
  }
  return p;
}

bool FloorPlan::line_free(const Vec2& a, const Vec2& b) const {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / cell_)));
  for (int i = 0; i <= steps; ++i)
    if (!free(a + (b - a) * (static_cast<double>(i) / steps))) return false;
  return true;
}

FloorPlan::Field FloorPlan::field_to(const Vec2& goal) const {
  return field_until(goal, -1);
}

FloorPlan::Field FloorPlan::field_until(const Vec2& goal, int stop) const {
  Field f;
  f.plan_ = this;
  f.goal_ = goal;
  f.dist_.assign(free_.size(), kInf);
  const int g = index(nearest_free(goal));
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  f.dist_[static_cast<std::size_t>(g)] = 0;
  queue.push({0.f, g});
  const float diag = static_cast<float>(cell_ * std::sqrt(2.0)),
              straight = static_cast<float>(cell_);
  const Vec2 target = stop < 0 ? Vec2::Zero() : centre(stop);
  while (!queue.empty()) {
    const auto [key, i] = queue.top();
    queue.pop();
    const float h = stop < 0 ? 0.f : static_cast<float>((centre(i) - target).norm());
    if (key > f.dist_[static_cast<std::size_t>(i)] + h + 1e-4f) continue;  // stale entry
    if (i == stop) break;  // the cells on the way from stop to the goal are final now
    const int x = i % cols_, y = i / cols_;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= cols_ || ny >= rows_) continue;
      const int j = ny * cols_ + nx;
      if (!free_[static_cast<std::size_t>(j)]) continue;
      if (k >= 4 && (!free_[static_cast<std::size_t>(y * cols_ + nx)] ||
                     !free_[static_cast<std::size_t>(ny * cols_ + x)]))
        continue;  // no corner cutting
      const float nd = f.dist_[static_cast<std::size_t>(i)] + (k < 4 ? straight : diag);
      if (nd < f.dist_[static_cast<std::size_t>(j)]) {
        f.dist_[static_cast<std::size_t>(j)] = nd;
        // With a stop cell: A* (the straight-line distance to it never overestimates).
        const float h = stop < 0 ? 0.f : static_cast<float>((centre(j) - target).norm());
        queue.push({nd + h, j});
      }
    }
  }
  return f;
}

double FloorPlan::Field::distance(const Vec2& p) const {
  const int i = plan_->index(p);
  const float d = dist_[static_cast<std::size_t>(i)];
  if (!std::isinf(d)) return d;
  // Off the free cells (brushing a wall or furniture): via the nearest free cell.
  const Vec2 q = plan_->nearest_free(p);
  const float dq = dist_[static_cast<std::size_t>(plan_->index(q))];
  if (std::isinf(dq)) return std::numeric_limits<double>::infinity();
  return dq + (q - p).norm();
}

Vec2 FloorPlan::Field::direction(const Vec2& p) const {
  const FloorPlan& fp = *plan_;
  if ((p - goal_).norm() < 1.0) return compute_direction(p);  // the last metre: exact
  const auto i = static_cast<std::size_t>(fp.index(p));
  if (memo_.empty()) memo_.assign(dist_.size(), Eigen::Vector2f(NAN, NAN));
  if (std::isnan(memo_[i].x()))
    memo_[i] = compute_direction(fp.centre(static_cast<int>(i))).cast<float>();
  if (memo_[i].squaredNorm() == 0.f) return compute_direction(p);  // off the free cells
  return memo_[i].cast<double>();
}

Vec2 FloorPlan::Field::compute_direction(const Vec2& p) const {
  const FloorPlan& fp = *plan_;
  int i = fp.index(p);
  if (std::isinf(dist_[static_cast<std::size_t>(i)])) {
    // Off the free cells (brushing a wall): head for the nearest free cell first.
    const Vec2 q = fp.nearest_free(p);
    const Vec2 d = q - p;
    return d.norm() > 1e-9 ? Vec2(d / d.norm()) : Vec2::Zero();
  }
  // Look ahead: follow the steepest descent up to 12 cells and aim at the farthest of a few points
  // on it still in a straight free line (smooth motion instead of 45° zig-zags).
  constexpr int kLook = 12;
  int chain[kLook + 1];
  int n = 0;
  chain[n++] = i;
  int cur = i;
  for (int step = 0; step < kLook; ++step) {
    const int x = cur % fp.cols_, y = cur / fp.cols_;
    int best = cur;
    float best_d = dist_[static_cast<std::size_t>(cur)];
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= fp.cols_ || ny >= fp.rows_) continue;
      const int j = ny * fp.cols_ + nx;
      if (dist_[static_cast<std::size_t>(j)] < best_d)
        best_d = dist_[static_cast<std::size_t>(j)], best = j;
    }
    if (best == cur) break;
    cur = best;
    chain[n++] = cur;
  }
  Vec2 target = fp.centre(chain[std::min(n - 1, 1)]);
  if (dist_[static_cast<std::size_t>(cur)] == 0.f && fp.line_free(p, goal_)) {
    target = goal_;
  } else {
    for (const int k : {kLook, kLook / 2, kLook / 4}) {
      if (k < n && fp.line_free(p, fp.centre(chain[k]))) {
        target = fp.centre(chain[k]);
        break;
      }
    }
  }
  const Vec2 d = target - p;
  return d.norm() > 1e-6 ? Vec2(d / d.norm()) : Vec2::Zero();
}

std::vector<Vec2> FloorPlan::path(const Vec2& from, const Vec2& to) const {
  const Vec2 start = nearest_free(from);
  const Field f = field_until(to, index(start));
  if (std::isinf(f.dist_[static_cast<std::size_t>(index(start))])) return {};
  std::vector<Vec2> cells{start};
  int cur = index(start);
  for (std::size_t guard = 0; guard < free_.size(); ++guard) {
    const int x = cur % cols_, y = cur / cols_;
    int best = cur;
    float best_d = f.dist_[static_cast<std::size_t>(cur)];
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= cols_ || ny >= rows_) continue;
      const int j = ny * cols_ + nx;
      if (f.dist_[static_cast<std::size_t>(j)] < best_d)
        best_d = f.dist_[static_cast<std::size_t>(j)], best = j;
    }
    if (best == cur) break;
    cur = best;
    cells.push_back(centre(cur));
  }
  // Simplify: keep a point only when the straight line from the last kept one is blocked.
  std::vector<Vec2> out{from};
  std::size_t anchor = 0;
  for (std::size_t i = 1; i < cells.size(); ++i) {
    if (!line_free(cells[anchor], cells[i])) {
      out.push_back(cells[i - 1]);
      anchor = i - 1;
    }
  }
  out.push_back(cells.back());
  out.push_back(to);
  return out;
}

}  // namespace ethoarena::homecare
