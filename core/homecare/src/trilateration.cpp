#include "ethoarena/homecare/trilateration.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "ethoarena/homecare/walls.hpp"

namespace ethoarena::homecare {
namespace {
constexpr std::size_t kMaxReadings = 12;  ///< a frame with more is cut (bounded work)
}

Trilaterator::Trilaterator(std::vector<Vec3> beacons, TrilaterationSettings settings)
    : beacons_(std::move(beacons)),
      settings_(std::move(settings)),
      previous_range_(beacons_.size(), -1.0) {}

Trilaterator Trilaterator::for_apartment(const Apartment& apartment,
                                         TrilaterationSettings settings) {
  std::vector<Vec3> beacons;
  for (const auto& b : apartment.beacons)
    beacons.push_back(b.at);
  settings.area = apartment.extent();
  settings.walls = wall_rects(apartment);
  return Trilaterator(std::move(beacons), settings);
}

bool Trilaterator::inside(const Vec3& x) const {
  return settings_.area.distance(x.head<2>()) <= settings_.area_margin;
}

bool Trilaterator::plausible(const std::vector<Obs>& obs, const Vec3& x) const {
  if (!inside(x)) return false;
  for (const auto& o : obs)
    for (const auto& w : settings_.walls)
      if (w.meets_segment(o.beacon.head<2>(), x.head<2>())) return false;
  return true;
}

bool Trilaterator::still(const std::vector<Obs>& obs, double t) const {
  if (!(t > previous_time_ && t - previous_time_ <= settings_.track_timeout)) return false;
  for (const auto& o : obs) {
    const double before = previous_range_[o.index];
    if (before < 0 || std::abs(o.range - before) > settings_.still_m) return false;
  }
  return true;
}

bool Trilaterator::linear(const std::vector<Obs>& obs, Vec3& x) {
  if (obs.size() < 3) return false;
  double zmin = obs[0].beacon.z(), zmax = zmin;
  for (const auto& o : obs) {
    zmin = std::min(zmin, o.beacon.z());
    zmax = std::max(zmax, o.beacon.z());
  }
  const Vec3& b0 = obs[0].beacon;
  const double r0 = obs[0].range;
  const bool planar = zmax - zmin < 0.1;
  const int dims = planar ? 2 : 3;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(obs.size() - 1), dims);
  Eigen::VectorXd y(static_cast<Eigen::Index>(obs.size() - 1));
  for (std::size_t i = 1; i < obs.size(); ++i) {
    const Vec3& b = obs[i].beacon;
    const auto row = static_cast<Eigen::Index>(i - 1);
    for (int d = 0; d < dims; ++d)
      A(row, d) = 2 * (b(d) - b0(d));
    y(row) = r0 * r0 - obs[i].range * obs[i].range + b.squaredNorm() - b0.squaredNorm();
  }
  const Eigen::VectorXd s = A.colPivHouseholderQr().solve(y);
  if (!s.allFinite()) return false;
  x.x() = s(0);
  x.y() = s(1);
  if (planar) {
    // z from the spheres: the root below the beacons.
    double h = 0;
    for (const auto& o : obs) {
      const double dxy2 = (o.beacon.head<2>() - x.head<2>()).squaredNorm();
      h += o.beacon.z() - std::sqrt(std::max(0.0, o.range * o.range - dxy2));
    }
    x.z() = h / static_cast<double>(obs.size());
  } else {
    x.z() = s(2);
  }
  return x.allFinite();
}

bool Trilaterator::refine(const std::vector<Obs>& obs, Vec3& x, double& rms, const Vec3* prior,
                          double weight) {
  for (int it = 0; it < (prior ? 12 : 8); ++it) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Vec3 Jtr = Vec3::Zero();
    if (prior) {
      JtJ.diagonal().setConstant(weight);
      Jtr = weight * (x - *prior);
    }
    for (const auto& o : obs) {
      const Vec3 d = x - o.beacon;
      const double n = d.norm();
      if (n < 1e-6) return false;
      const Vec3 j = d / n;
      const double r = n - o.range;
      JtJ += j * j.transpose();
      Jtr += j * r;
    }
    Vec3 step;
    if (prior) {
      step = -JtJ.ldlt().solve(Jtr);  // two ranges and the prior: positive definite
    } else {
      const double det = JtJ.determinant();
      if (!(std::abs(det) > 1e-12)) return false;
      step = -(JtJ.inverse() * Jtr);
    }
    if (!step.allFinite()) return false;
    x += step;
    if (step.squaredNorm() < 1e-8) break;  // 0.1 mm
  }
  double ss = 0;
  for (const auto& o : obs) {
    const double r = (x - o.beacon).norm() - o.range;
    ss += r * r;
  }
  rms = std::sqrt(ss / static_cast<double>(obs.size()));
  return x.allFinite() && std::isfinite(rms);
}

std::optional<Fix> Trilaterator::acquire(const std::vector<Obs>& obs, double t) {
  if (obs.size() < 3) return std::nullopt;
  const double inlier = 2 * settings_.max_rms;
  if (obs.size() == 3) {
    Vec3 x;
    double rms = 0;
    if (!linear(obs, x) || !refine(obs, x, rms) || !plausible(obs, x)) return std::nullopt;
    const Fix f{t, x, 3, rms};
    if (pending_ && t - pending_->time <= 0.5 &&
        (pending_->position - x).norm() <= settings_.confirm_m) {
      pending_.reset();
      return f;
    }
    pending_ = f;
    return std::nullopt;
  }
  // Every triple; the one with the most inliers (then the lowest RMS over them) wins. A triple
  // that makes some other range too *short* is contradicted (an echo is only ever longer). Three
  // inliers are enough when that triple is the only one not contradicted: the others' ranges are
  // then all explained as echoes (a blocked beacon hears a wall's reflection).
  std::size_t best_inliers = 0;
  double best_rms = 1e9;
  Vec3 best = Vec3::Zero();
  int explained = 0;  // triples with three inliers and only longer ranges beside
  Vec3 explained_at = Vec3::Zero();
  double explained_rms = 0;
  std::vector<Obs> triple(3), agree;
  for (std::size_t a = 0; a < obs.size(); ++a)
    for (std::size_t b = a + 1; b < obs.size(); ++b)
      for (std::size_t c = b + 1; c < obs.size(); ++c) {
        triple = {obs[a], obs[b], obs[c]};
        Vec3 x;
        double rms = 0;
        if (!linear(triple, x) || !refine(triple, x, rms) || !plausible(triple, x)) continue;
        agree.clear();
        bool contradicted = false;
        for (const auto& o : obs) {
          const double r = o.range - (x - o.beacon).norm();
          if (std::abs(r) <= inlier) {
            agree.push_back(o);
          } else if (r < 0) {
            contradicted = true;
          }
        }
        if (agree.size() == 3 && !contradicted) {
          ++explained;
          explained_at = x;
          explained_rms = rms;
        }
        if (agree.size() < 4) continue;
        if (!refine(agree, x, rms) || !plausible(agree, x)) continue;
        if (agree.size() > best_inliers || (agree.size() == best_inliers && rms < best_rms)) {
          best_inliers = agree.size();
          best_rms = rms;
          best = x;
        }
      }
  if (best_inliers < 4 && explained == 1 && explained_rms <= settings_.max_rms) {
    counters_.rejected += obs.size() - 3;
    return Fix{t, explained_at, 3, explained_rms};
  }
  if (best_inliers < 4 || best_rms > settings_.max_rms) return std::nullopt;
  counters_.rejected += obs.size() - best_inliers;
  return Fix{t, best, static_cast<int>(best_inliers), best_rms};
}

std::optional<Fix> Trilaterator::update(const RangeFrame& frame) {
  ++counters_.frames;
  std::vector<Obs>& obs = obs_;
  obs.clear();
  for (const auto& r : frame.readings) {
    ++counters_.readings;
    if (r.beacon >= beacons_.size() || obs.size() >= kMaxReadings) {
      ++counters_.rejected;
      continue;
    }
    const double range = r.range(settings_.speed_of_sound);
    if (!(range > 0.05 && range < 30)) {
      ++counters_.rejected;
      continue;
    }
    obs.push_back({beacons_[r.beacon], range, r.beacon});
  }
  std::optional<Fix> fix;
  const double t = frame.time;
  bool contradicted = false;
  if (last_ && t - last_->time <= settings_.track_timeout && t >= last_->time) {
    const double gate = settings_.gate_m + settings_.gate_speed * (t - last_->time);
    std::vector<Obs>& kept = kept_;
    kept.clear();
    for (const auto& o : obs) {
      const double r = o.range - (last_->position - o.beacon).norm();
      if (std::abs(r) <= gate) {
        kept.push_back(o);
      } else if (r < 0) {
        contradicted = true;  // shorter than the track allows: the track is a ghost
      }
    }
    counters_.rejected += obs.size() - kept.size();
    // Three or more ranges fix the tag; two only while it is still, with the track as prior.
    const bool two = kept.size() == 2;
    if (!contradicted && (kept.size() >= 3 || (two && still(kept, t)))) {
      Vec3 x = last_->position;
      double rms = 0;
      bool ok = two ? refine(kept, x, rms, &last_->position, settings_.prior_weight)
                    : refine(kept, x, rms);
      std::size_t removed = 0;
      while (ok && rms > settings_.max_rms && kept.size() > 3) {
        std::size_t worst = 0;
        double worst_r = -1;
        for (std::size_t i = 0; i < kept.size(); ++i) {
          const double r = std::abs((x - kept[i].beacon).norm() - kept[i].range);
          if (r > worst_r) worst_r = r, worst = i;
        }
        kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(worst));
        ++removed;
        x = last_->position;
        ok = refine(kept, x, rms);
      }
      if (ok && rms <= settings_.max_rms && plausible(kept, x) &&
          (x - last_->position).norm() <=
              settings_.gate_m + settings_.max_speed * (t - last_->time)) {
        fix = Fix{t, x, static_cast<int>(kept.size()), rms};
        counters_.rejected += removed;
        if (two) ++counters_.two_range;
      }
    }
  }
  if (!fix && (!last_ || t - last_->time > settings_.track_timeout || contradicted))
    fix = acquire(obs, t);
  std::fill(previous_range_.begin(), previous_range_.end(), -1.0);
  for (const auto& o : obs)
    previous_range_[o.index] = o.range;
  previous_time_ = t;
  if (fix) {
    last_ = fix;
    pending_.reset();
    ++counters_.fixes;
  } else {
    ++counters_.no_fix;
  }
  return fix;
}

}  // namespace ethoarena::homecare
