#pragma once
/// @file
/// Turning Cyclone DDS return codes into ethoarena::Error.

#include <dds/dds.h>

#include <string_view>

#include "ethoarena/common/error.hpp"

namespace ethoarena::runtime {

/// Throws Error(kMiddleware) "<operation> failed: <dds_strretcode>" for a negative code.
[[noreturn]] void throw_dds_error(dds_return_t code, std::string_view operation);

/// Returns `code` unchanged when it is not negative (entities and counts are non-negative).
inline dds_return_t dds_check(dds_return_t code, std::string_view operation) {
  if (code < 0) throw_dds_error(code, operation);
  return code;
}

}  // namespace ethoarena::runtime
