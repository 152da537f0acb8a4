#include "ethoarena/runtime/dds_error.hpp"

#include <fmt/format.h>

namespace ethoarena::runtime {

void throw_dds_error(dds_return_t code, std::string_view operation) {
  throw Error(ErrorCategory::kMiddleware,
              fmt::format("{} failed: {} ({})", operation, dds_strretcode(code), code));
}

}  // namespace ethoarena::runtime
