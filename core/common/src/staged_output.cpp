#include "ethoarena/common/staged_output.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <system_error>

#include "ethoarena/common/error.hpp"

namespace ethoarena {

namespace fs = std::filesystem;

StagedOutputDir::StagedOutputDir(fs::path final_dir) : final_(std::move(final_dir)) {
  if (final_.empty()) throw Error(ErrorCategory::kUsage, "output directory must not be empty");
  fs::path absolute = fs::absolute(final_).lexically_normal();
  if (!absolute.has_filename()) absolute = absolute.parent_path();
  final_ = absolute;
  staging_ = final_.parent_path() /
             ("." + final_.filename().string() + ".partial-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) {
    throw Error(ErrorCategory::kIo, SourceLocation{staging_.string()},
                "cannot create output directory: " + ec.message());
  }
}

StagedOutputDir::~StagedOutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

fs::path StagedOutputDir::path(std::string_view relative) const { return staging_ / relative; }

void StagedOutputDir::commit() {
  std::error_code ec;
  fs::remove_all(final_, ec);
  fs::rename(staging_, final_, ec);
  if (ec) {
    throw Error(ErrorCategory::kIo, SourceLocation{final_.string()},
                "cannot move finished output into place: " + ec.message());
  }
  committed_ = true;
}

void write_file_atomically(const fs::path& file, std::string_view content) {
  const fs::path tmp = file.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) throw Error(ErrorCategory::kIo, SourceLocation{file.string()}, "cannot write file");
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(ErrorCategory::kIo, SourceLocation{file.string()}, "cannot rename into place");
  }
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(ErrorCategory::kIo, SourceLocation{file.string()}, "cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace ethoarena
