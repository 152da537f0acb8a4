#pragma once
/// @file
/// The one error type of ethoarena. Its message names the category (what kind of thing went wrong)
/// and, where there is one, the place (file, line, column) — in the form compilers use, so editors
/// can jump to it: `scenes/sst/standard.scenario:12:5: scenario error: unknown action 'jump' ...`.

#include <optional>
#include <stdexcept>
#include <string>

namespace ethoarena {

/// Where in a text input something was found. Lines and columns count from 1; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  /// "file:line:col", "file:line" or "file", depending on what is known.
  [[nodiscard]] std::string str() const;
};

/// Broad kinds of failure. The category is part of the message and lets callers map to exit codes.
enum class ErrorCategory {
  kParse,       ///< malformed text input (rule base, scenario, profile, YAML, CSV)
  kValidation,  ///< well-formed input whose values are not acceptable (ranges, dimensions, names)
  kNumeric,     ///< NaN/Inf or out-of-universe values where a number was required
  kIo,          ///< files and directories
  kMiddleware,  ///< DDS and network
  kUsage,       ///< wrong command-line use
  kRuntime,     ///< everything else
};

/// Lower-case name of a category as used in messages ("parse error", "validation error", …).
[[nodiscard]] const char* to_string(ErrorCategory category) noexcept;

/// The exception type thrown by every ethoarena library.
class Error : public std::runtime_error {
 public:
  Error(ErrorCategory category, const std::string& message);
  Error(ErrorCategory category, SourceLocation where, const std::string& message);

  [[nodiscard]] ErrorCategory category() const noexcept { return category_; }
  [[nodiscard]] const std::optional<SourceLocation>& where() const noexcept { return where_; }
  /// The message without category and location prefix.
  [[nodiscard]] const std::string& detail() const noexcept { return detail_; }

 private:
  ErrorCategory category_;
  std::optional<SourceLocation> where_;
  std::string detail_;
};

/// Process exit codes shared by all ethoarena executables (sysexits-like).
namespace exit_code {
inline constexpr int kOk = 0;
inline constexpr int kFailure = 1;   ///< the job ran and its result is negative (e.g. a failed test)
inline constexpr int kUsage = 2;     ///< bad command line (CLI11 convention)
inline constexpr int kDataErr = 65;  ///< bad input data (parse/validation/numeric)
inline constexpr int kIoErr = 74;    ///< I/O failure
inline constexpr int kSoftware = 70; ///< internal error or middleware failure
}  // namespace exit_code

/// Exit code for an error of the given category.
[[nodiscard]] int exit_code_for(ErrorCategory category) noexcept;

}  // namespace ethoarena
