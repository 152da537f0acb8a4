#pragma once
// Maps the public Kernel choice to the ISA the kernels run with.
#include "ethoarena/five/reasoner.hpp"
#include "kernels.hpp"

namespace ethoarena::five::detail {

[[nodiscard]] inline Isa isa_for(Kernel k) noexcept {
  switch (k) {
    case Kernel::kBaseline:
      return usable_isa(Isa::kBaseline);
    case Kernel::kAvx2:
      return usable_isa(Isa::kAvx2);
    case Kernel::kAvx512:
      return usable_isa(Isa::kAvx512);
    case Kernel::kAuto:
      break;
  }
  return detected_isa();
}

}  // namespace ethoarena::five::detail
