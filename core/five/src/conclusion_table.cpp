#include "ethoarena/five/conclusion_table.hpp"

#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "fmt/format.h"

namespace ethoarena::five {

ConclusionTable::ConclusionTable(const Reasoner& reasoner, std::size_t max_entries) {
  const auto& rb = reasoner.rule_base();
  const std::size_t m = rb.dims();
  std::size_t total = 1;
  strides_.resize(m);
  for (std::size_t i = m; i-- > 0;) {
    universes_.insert(universes_.begin(), rb.antecedent_ve(i).universe());
    strides_[i] = total;
    const std::size_t slots = rb.antecedent_ve(i).universe().size() + 1;  // + don't care
    if (total > max_entries / slots) {
      throw Error(ErrorCategory::kValidation,
                  fmt::format("conclusion table would exceed {} entries", max_entries));
    }
    total *= slots;
  }
  table_.resize(total);
  std::vector<double> x(m);
  std::vector<std::size_t> idx(m, 0);
  for (std::size_t e = 0; e < total; ++e) {
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t j = idx[i];
      x[i] =
          j == universes_[i].size() ? std::numeric_limits<double>::quiet_NaN() : universes_[i][j];
    }
    table_[e] = reasoner.conclude(x);
    for (std::size_t i = m; i-- > 0;) {  // last dimension fastest, matching strides_
      if (++idx[i] <= universes_[i].size()) break;
      idx[i] = 0;
    }
  }
}

double ConclusionTable::conclude(std::span<const double> x) const {
  if (x.size() != universes_.size()) {
    throw Error(ErrorCategory::kValidation, fmt::format("observation has {} values, the table {}",
                                                        x.size(), universes_.size()));
  }
  std::size_t e = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto& u = universes_[i];
    const std::size_t j = std::isnan(x[i]) ? u.size() : u.align(x[i]);
    e += j * strides_[i];
  }
  return table_[e];
}

}  // namespace ethoarena::five
