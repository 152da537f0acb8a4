#pragma once
/// @file
/// Output directories that appear complete or not at all. A job writes into a hidden sibling
/// `.<name>.partial-<pid>`; `commit()` renames it into place. If the job throws, the destructor
/// removes the partial directory, so a half-written result never passes for a finished one.

#include <filesystem>
#include <string>
#include <string_view>

namespace ethoarena {

class StagedOutputDir {
 public:
  /// Prepares a staging directory for `final_dir`. An existing `final_dir` is replaced on commit.
  explicit StagedOutputDir(std::filesystem::path final_dir);
  ~StagedOutputDir();
  StagedOutputDir(const StagedOutputDir&) = delete;
  StagedOutputDir& operator=(const StagedOutputDir&) = delete;

  /// Path of a file inside the staging directory.
  [[nodiscard]] std::filesystem::path path(std::string_view relative) const;
  [[nodiscard]] const std::filesystem::path& staging_dir() const noexcept { return staging_; }
  [[nodiscard]] const std::filesystem::path& final_dir() const noexcept { return final_; }

  /// Atomically moves the staging directory to its final name.
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// Writes `content` to `file` atomically (temp file in the same directory, then rename).
void write_file_atomically(const std::filesystem::path& file, std::string_view content);

/// Reads a whole file; throws ethoarena::Error (kIo) naming the file when it cannot.
[[nodiscard]] std::string read_file(const std::filesystem::path& file);

}  // namespace ethoarena
