#pragma once
/// @file
/// Output directories that appear complete or not at all, and never replace what a user had.
///
/// A job writes into a hidden sibling `.<name>.partial-<pid>`; `commit()` puts it in place of
/// `<name>`. An existing `<name>` is replaced only when it is empty, was written by ethoarena (it
/// holds the marker file `.ethoarena-output`) or the caller forces it (docs/safety.md, "Output
/// directories"). The swap is rename-based: with renameat2(RENAME_EXCHANGE) the path never lacks
/// a complete output; without it, old → `.<name>.trash-<pid>`, new → `<name>`. Hidden
/// `.<name>.partial-<pid>` / `.<name>.trash-<pid>` siblings left by killed runs (dead pid) are
/// removed by the next run for the same `<name>`. If the job throws, the destructor removes the
/// partial directory, so a half-written result never passes for a finished one.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace ethoarena {

/// Name of the marker file written into every output directory.
inline constexpr std::string_view kOutputMarker = ".ethoarena-output";

/// How an output directory may be created or replaced.
struct OutputPolicy {
  std::string verb;    ///< named in the marker, e.g. "five plot" (empty: "ethoarena")
  bool force = false;  ///< also replace a non-empty directory without the marker (`--force`)
};

/// Throws ethoarena::Error (kUsage), naming the path and the reason, unless `dir` may be written
/// under `policy`: it does not exist, or it is a directory that is empty, holds the marker or is
/// forced. Never allowed, even forced: a path that exists but is not a directory, the file-system
/// root, and the current directory or one of its parents without the marker. Changes nothing.
void check_output_dir(const std::filesystem::path& dir, const OutputPolicy& policy = {});

/// True when `dir` is a directory holding the marker file.
[[nodiscard]] bool has_output_marker(const std::filesystem::path& dir);

class StagedOutputDir {
 public:
  /// Checks `final_dir` (check_output_dir; throws kUsage before touching anything), removes stale
  /// siblings of dead runs, and creates the staging directory with the marker in it.
  explicit StagedOutputDir(std::filesystem::path final_dir, OutputPolicy policy = {});
  ~StagedOutputDir();
  StagedOutputDir(const StagedOutputDir&) = delete;
  StagedOutputDir& operator=(const StagedOutputDir&) = delete;

  /// Path of a file inside the staging directory.
  [[nodiscard]] std::filesystem::path path(std::string_view relative) const;
  [[nodiscard]] const std::filesystem::path& staging_dir() const noexcept { return staging_; }
  [[nodiscard]] const std::filesystem::path& final_dir() const noexcept { return final_; }

  /// Called after each step of a commit with its name ("in place", "exchanged", "old to trash",
  /// "trash removed"); tests use it to interrupt a commit between two steps.
  using StepHook = std::function<void(std::string_view step)>;

  /// Moves the staging directory to its final name, replacing a previous output as a whole
  /// (checked again under the policy first). Throws kUsage/kIo; the old output is then intact.
  void commit(const StepHook& after_step = {});

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  OutputPolicy policy_;
  bool committed_ = false;
};

/// Writes `content` to `file` atomically (temp file in the same directory, then rename).
void write_file_atomically(const std::filesystem::path& file, std::string_view content);

/// Reads a whole file; throws ethoarena::Error (kIo) naming the file when it cannot.
[[nodiscard]] std::string read_file(const std::filesystem::path& file);
/// As read_file, but a file larger than `max_bytes` is refused (kValidation, naming the limit)
/// before it is read.
[[nodiscard]] std::string read_file(const std::filesystem::path& file, std::uintmax_t max_bytes);

}  // namespace ethoarena
