#include "ethoarena/friq/spaces.hpp"

#include <utility>

#include "ethoarena/common/error.hpp"

namespace ethoarena::friq {

Box Box::of(std::vector<double> low, std::vector<double> high) {
  if (low.size() != high.size())
    throw Error(ErrorCategory::kValidation, "Box: low and high differ in size");
  const std::size_t n = low.size();
  return Box{std::move(low), std::move(high), {n}};
}

std::size_t Box::size() const noexcept {
  std::size_t n = 1;
  for (const std::size_t d : shape)
    n *= d;
  return n;
}

bool Box::contains(const std::vector<double>& x) const noexcept {
  if (x.size() != size() || low.size() != x.size() || high.size() != x.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] >= low[i] && x[i] <= high[i])) return false;
  }
  return true;
}

}  // namespace ethoarena::friq
