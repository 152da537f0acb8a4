#pragma once
/// @file
/// A dog is its profile (Anxiety / Acceptance / Attachment) plus the individual variation every
/// real dog has: how fast it reacts, how long an interest lasts, how close it comes to people, how
/// much the door draws it, how fast it moves, how it carries its tail, and (narrowly) its base
/// rates of the secondary parameters that the factors set. Individual::nominal() is the
/// population's median dog (every multiplier 1); Individual::draw(seed) draws one dog from the
/// distributions docs/sst.md documents
/// ("Individual dogs"), the same on every platform for a seed.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace ethoarena::sst {

struct Individual {
  bool drawn = false;              ///< false: the nominal dog
  std::uint64_t seed = 0;          ///< what it was drawn from (when drawn)
  double reaction = 1.0;           ///< multiplies the update speed of every behaviour state
  double interest_span = 1.0;      ///< divides the speed of the satiety states (longer bouts)
  double personal_distance = 0.6;  ///< where the dog stops in front of a person [m]
  double door_interest = 0.3;      ///< share of exploration targets that are the door
  double door_dwell_s = 6.0;       ///< how long a door visit while exploring lasts [s]
  double speed = 1.0;              ///< multiplies the dog's top speed (1.8 m/s)
  double wander_s = 8.0;           ///< how long the dog keeps one exploration target [s]
  /// Multiplies the k-th secondary parameter of the model file (clamped to [0, 1]): dogs of one
  /// profile differ a little in their base rates (stress reactivity, sociability, …). This is the
  /// one individual variation the profile's factors also move (docs/sst.md, "Identifiability");
  /// draw() keeps it narrow (kBaseRateSigma). Empty: all 1.
  std::vector<double> base_rate;
  /// Added to the tail's height (0..1, low = tucked): how a dog carries its tail whatever its
  /// mood (breed, build); the mood lowers or raises it from there.
  double tail_carriage = 0.0;

  [[nodiscard]] static Individual nominal() { return {}; }
  /// One dog of the population (docs/sst.md gives each distribution).
  [[nodiscard]] static Individual draw(std::uint64_t seed);
  /// Number of base-rate multipliers draw() gives (the 12 secondary parameters of
  /// dissertation 5.4).
  static constexpr std::size_t kBaseRates = 12;
  /// σ of the base rates' logarithm (docs/sst.md: why it is not 0).
  static constexpr double kBaseRateSigma = 0.2;
  /// The multiplier of secondary parameter k (1 where none was drawn).
  [[nodiscard]] double base_rate_of(std::size_t k) const {
    return k < base_rate.size() ? base_rate[k] : 1.0;
  }
  /// name → value, in a fixed order (report.json "individual", the population CSV).
  [[nodiscard]] std::vector<std::pair<std::string, double>> values() const;
};

}  // namespace ethoarena::sst
