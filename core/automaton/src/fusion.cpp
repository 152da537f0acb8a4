#include "ethoarena/automaton/fusion.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace ethoarena::automaton {

std::vector<double> Fusion::resolved_weights(std::span<const MovementProposal> proposals) const {
  std::map<int, double> group_max;
  for (const auto& p : proposals) {
    if (p.group < 0 || p.weight < settings_.min_weight) continue;
    auto& m = group_max[p.group];
    m = std::max(m, p.weight);
  }
  std::vector<double> w;
  w.reserve(proposals.size());
  for (const auto& p : proposals) {
    if (!(p.weight >= settings_.min_weight)) {
      w.push_back(0.0);
    } else if (p.group < 0 || settings_.sharpness <= 0.0) {
      w.push_back(p.weight);
    } else {
      w.push_back(p.weight * std::pow(p.weight / group_max[p.group], settings_.sharpness));
    }
  }
  return w;
}

Eigen::Vector2d Fusion::fuse_movement(std::span<const MovementProposal> proposals) const {
  const auto w = resolved_weights(proposals);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double total = 0.0;
  for (std::size_t i = 0; i < proposals.size(); ++i) {
    sum += w[i] * proposals[i].direction;
    total += w[i];
  }
  Eigen::Vector2d v = sum / std::max(1.0, total);
  const double n = v.norm();
  if (n > settings_.max_speed) v *= settings_.max_speed / n;
  return v;
}

std::vector<double> Fusion::fuse_parallel(std::span<const ParallelProposal> proposals,
                                          std::span<const double> fallback) const {
  std::vector<double> num(fallback.size(), 0.0);
  std::vector<double> den(fallback.size(), 0.0);
  for (const auto& p : proposals) {
    if (p.actuator >= fallback.size() || !(p.weight >= settings_.min_weight)) continue;
    num[p.actuator] += p.weight * p.value;
    den[p.actuator] += p.weight;
  }
  std::vector<double> out(fallback.begin(), fallback.end());
  for (std::size_t a = 0; a < out.size(); ++a) {
    if (den[a] > 0.0) out[a] = num[a] / den[a];
  }
  return out;
}

}  // namespace ethoarena::automaton
