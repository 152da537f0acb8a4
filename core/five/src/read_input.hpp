#pragma once
// Reading a rule-base file (FLL or rule table): a directory or an unreadable path is an I/O error
// (kIo), never an "empty rule base".
#include <filesystem>
#include <string>
#include <system_error>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"

namespace ethoarena::five::detail {

[[nodiscard]] inline std::string read_input(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw Error(ErrorCategory::kIo, SourceLocation{file.string()},
                "is a directory, expected a rule-base file");
  }
  return read_file(file);
}

}  // namespace ethoarena::five::detail
