#include "ethoarena/sst/individual.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "ethoarena/sst/random.hpp"

namespace ethoarena::sst {
namespace {

/// Standard normal by Box–Muller on our portable uniform source.
double normal(Random& rng) {
  const double u = std::max(rng.uniform(), 1e-300);
  const double v = rng.uniform();
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
}
/// Log-normal with median 1 and the given sigma of its logarithm, clamped to [lo, hi].
double lognormal(Random& rng, double sigma, double lo, double hi) {
  return std::clamp(std::exp(sigma * normal(rng)), lo, hi);
}

}  // namespace

Individual Individual::draw(std::uint64_t seed) {
  Random rng(derive_seed(seed, 11));
  Individual d;
  d.drawn = true;
  d.seed = seed;
  d.reaction = lognormal(rng, 0.25, 0.5, 2.0);
  d.interest_span = lognormal(rng, 0.4, 0.4, 2.5);
  d.personal_distance = std::clamp(0.6 + 0.08 * normal(rng), 0.45, 0.8);
  d.door_interest = std::clamp(0.3 * lognormal(rng, 0.6, 0.2, 5.0), 0.0, 0.6);
  d.door_dwell_s = 6.0 * lognormal(rng, 0.5, 0.3, 3.0);
  d.speed = lognormal(rng, 0.2, 0.6, 1.5);
  d.wander_s = 8.0 * lognormal(rng, 0.3, 0.5, 2.0);
  for (std::size_t k = 0; k < kBaseRates; ++k)
    d.base_rate.push_back(lognormal(rng, kBaseRateSigma, 0.5, 2.0));
  d.tail_carriage = std::clamp(0.08 * normal(rng), -0.2, 0.2);
  return d;
}

std::vector<std::pair<std::string, double>> Individual::values() const {
  std::vector<std::pair<std::string, double>> v = {{"reaction", reaction},
                                                   {"interest_span", interest_span},
                                                   {"personal_distance_m", personal_distance},
                                                   {"door_interest", door_interest},
                                                   {"door_dwell_s", door_dwell_s},
                                                   {"speed", speed},
                                                   {"wander_s", wander_s},
                                                   {"tail_carriage", tail_carriage}};
  for (std::size_t k = 0; k < kBaseRates; ++k)
    v.emplace_back("base_rate_" + std::to_string(k + 1), base_rate_of(k));
  return v;
}

}  // namespace ethoarena::sst
