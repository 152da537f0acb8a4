#pragma once
/// @file
/// The impairment model of the user-space WAN router (tests/support/wan_router): what happens to
/// one packet on one direction of a link — lost, delayed, reordered, duplicated — decided by a
/// seeded pseudo-random generator, so a unit test can check the model deterministically and the
/// router can be reproduced with the same seed. Pure C++: no sockets, no clock (the caller gives
/// the arrival time).
///
/// Semantics (docs/labs.md, "The WAN test bed"):
/// - every packet is delayed by `delay` plus a jitter drawn uniformly from [-jitter, +jitter]
///   (never below zero), one way; a round trip through the router therefore takes 2 × delay;
/// - without reordering, a packet never leaves before the one that arrived before it on the same
///   direction (its release time is at least the previous one's), like a real queue with jitter;
/// - with probability `reorder` a packet skips that rule (it keeps its own jittered time and may
///   overtake or be overtaken): `reordered` counts those that really left before an earlier one;
/// - with probability `loss` a packet is dropped; with probability `duplicate` a second copy
///   leaves `duplicate_gap` after the first;
/// - a cut direction drops everything until it is healed.
#include <chrono>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace ethoarena::wan {

using Nanos = std::chrono::nanoseconds;

struct Impairment {
  Nanos delay{0};          ///< one-way delay
  Nanos jitter{0};         ///< half-width of the uniform jitter
  double loss = 0.0;       ///< probability 0..1 that a packet is dropped
  double reorder = 0.0;    ///< probability 0..1 that it may overtake
  double duplicate = 0.0;  ///< probability 0..1 that it is sent twice
  Nanos duplicate_gap{std::chrono::microseconds(100)};  ///< the copy's lag behind the original
};

/// Parses "delay=20ms,jitter=5ms,loss=2%,reorder=1%,duplicate=0.5%" (any subset, any order;
/// units ns, us, ms, s; probabilities as a fraction 0..1 or a percentage). Returns the error text
/// on bad input (never throws), `base` with the named fields replaced otherwise.
struct ParsedImpairment {
  std::optional<Impairment> value;
  std::string error;
};
[[nodiscard]] ParsedImpairment parse_impairment(const std::string& text, Impairment base = {});
[[nodiscard]] std::string to_string(const Impairment& impairment);

struct DirectionCounters {
  std::uint64_t received = 0;    ///< packets offered to this direction
  std::uint64_t sent = 0;        ///< copies released (duplicates included)
  std::uint64_t lost = 0;        ///< dropped by the loss model
  std::uint64_t cut = 0;         ///< dropped because the direction was cut
  std::uint64_t duplicated = 0;  ///< extra copies scheduled
  std::uint64_t reordered = 0;   ///< released before a packet that arrived earlier
};

/// One direction of one link. `offer(arrival)` says when the packet's copies leave (none: dropped).
class ImpairedDirection {
 public:
  ImpairedDirection(Impairment impairment, std::uint64_t seed);

  /// Release times of the copies of a packet that arrives at `arrival` (0, 1 or 2 entries,
  /// ascending).
  [[nodiscard]] std::vector<Nanos> offer(Nanos arrival);

  void set_impairment(const Impairment& impairment) { impairment_ = impairment; }
  [[nodiscard]] const Impairment& impairment() const noexcept { return impairment_; }
  void cut() noexcept { cut_ = true; }
  void heal() noexcept { cut_ = false; }
  [[nodiscard]] bool is_cut() const noexcept { return cut_; }
  [[nodiscard]] const DirectionCounters& counters() const noexcept { return counters_; }

 private:
  [[nodiscard]] bool chance(double p);

  Impairment impairment_;
  std::mt19937_64 rng_;
  bool cut_ = false;
  Nanos last_release_{0};  // latest release time of an in-order packet
  Nanos max_release_{0};   // latest release time of any packet
  DirectionCounters counters_;
};

}  // namespace ethoarena::wan
