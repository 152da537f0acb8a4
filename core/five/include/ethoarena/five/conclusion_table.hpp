#pragma once
/// @file
/// Conclusion look-up table (dissertation 4.2.1): y precomputed for every combination of aligned
/// universe points of a low-dimensional rule base (plus a "don't care" slot per dimension), so a
/// conclusion costs the alignment and one load. The table has prod(n_i + 1) entries; the
/// constructor refuses (kValidation) more than `max_entries`. Results equal Reasoner::conclude
/// bit for bit, because a conclusion depends only on the aligned indices.

#include <cstddef>
#include <span>
#include <vector>

#include "ethoarena/five/reasoner.hpp"

namespace ethoarena::five {

class ConclusionTable {
 public:
  explicit ConclusionTable(const Reasoner& reasoner, std::size_t max_entries = 1u << 22);
  /// Same checks and NaN semantics as Reasoner::conclude.
  [[nodiscard]] double conclude(std::span<const double> x) const;
  [[nodiscard]] std::size_t entries() const noexcept { return table_.size(); }

 private:
  std::vector<Universe> universes_;
  std::vector<std::size_t> strides_;
  std::vector<double> table_;
};

}  // namespace ethoarena::five
