#pragma once
/// @file
/// Gymnasium's spaces as value types, with Gymnasium's attribute names: `Discrete{n, start}` (the
/// integers start, ..., start + n - 1) and `Box{low, high, shape}` (float64 bounds, one per
/// element, +-Inf for unbounded). An environment's `action_space()` is a Discrete and its
/// `observation_space()` a Box (environment.hpp).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ethoarena::friq {

/// The integers {start, start + 1, ..., start + n - 1} (gymnasium.spaces.Discrete).
struct Discrete {
  std::int64_t n = 0;
  std::int64_t start = 0;

  [[nodiscard]] bool contains(std::int64_t x) const noexcept { return x >= start && x < start + n; }
  friend bool operator==(const Discrete&, const Discrete&) = default;
};

/// A box in R^shape with per-element bounds low <= x <= high (gymnasium.spaces.Box, float64).
struct Box {
  std::vector<double> low;
  std::vector<double> high;
  std::vector<std::size_t> shape;

  /// A 1-D box of low.size() elements (low and high must have the same size).
  [[nodiscard]] static Box of(std::vector<double> low, std::vector<double> high);
  /// The number of elements, the product of shape.
  [[nodiscard]] std::size_t size() const noexcept;
  /// True when x has size() elements, each inside its bounds (NaN is never inside).
  [[nodiscard]] bool contains(const std::vector<double>& x) const noexcept;
  friend bool operator==(const Box&, const Box&) = default;
};

}  // namespace ethoarena::friq
