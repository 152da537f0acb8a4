#include "ethoarena/common/error.hpp"

#include <fmt/format.h>

namespace ethoarena {

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  if (column <= 0) return fmt::format("{}:{}", file, line);
  return fmt::format("{}:{}:{}", file, line, column);
}

const char* to_string(ErrorCategory category) noexcept {
  switch (category) {
    case ErrorCategory::kParse: return "parse error";
    case ErrorCategory::kValidation: return "validation error";
    case ErrorCategory::kNumeric: return "numeric error";
    case ErrorCategory::kIo: return "i/o error";
    case ErrorCategory::kMiddleware: return "middleware error";
    case ErrorCategory::kUsage: return "usage error";
    case ErrorCategory::kRuntime: return "error";
  }
  return "error";
}

Error::Error(ErrorCategory category, const std::string& message)
    : std::runtime_error(fmt::format("{}: {}", to_string(category), message)),
      category_(category),
      detail_(message) {}

Error::Error(ErrorCategory category, SourceLocation where, const std::string& message)
    : std::runtime_error(fmt::format("{}: {}: {}", where.str(), to_string(category), message)),
      category_(category),
      where_(std::move(where)),
      detail_(message) {}

int exit_code_for(ErrorCategory category) noexcept {
  switch (category) {
    case ErrorCategory::kParse:
    case ErrorCategory::kValidation:
    case ErrorCategory::kNumeric: return exit_code::kDataErr;
    case ErrorCategory::kIo: return exit_code::kIoErr;
    case ErrorCategory::kUsage: return exit_code::kUsage;
    case ErrorCategory::kMiddleware:
    case ErrorCategory::kRuntime: return exit_code::kSoftware;
  }
  return exit_code::kSoftware;
}

}  // namespace ethoarena
