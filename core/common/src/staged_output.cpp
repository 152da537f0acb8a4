#include "ethoarena/common/staged_output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>
#include <vector>

#include "ethoarena/common/error.hpp"

namespace ethoarena {

namespace fs = std::filesystem;

namespace {

/// Absolute, without `.`/`..` and trailing slashes, symbolic links resolved where they exist.
fs::path normalised(const fs::path& dir) {
  if (dir.empty()) throw Error(ErrorCategory::kUsage, "output directory must not be empty");
  fs::path p = fs::absolute(dir).lexically_normal();
  if (!p.has_filename() && p != p.root_path()) p = p.parent_path();
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(p, ec);
  return ec ? p : resolved;
}

/// `ancestor` is `dir` or one of its parents.
bool contains(const fs::path& ancestor, const fs::path& dir) {
  auto a = ancestor.begin();
  auto d = dir.begin();
  for (; a != ancestor.end(); ++a, ++d) {
    if (d == dir.end() || *a != *d) return false;
  }
  return true;
}

Error refuse(const fs::path& dir, const std::string& reason) {
  return Error(ErrorCategory::kUsage,
               fmt::format("refusing to write output directory {}: {}", dir.string(), reason));
}

Error io_error(const fs::path& where, const std::string& what, int err) {
  return Error(ErrorCategory::kIo, SourceLocation{where.string()},
               fmt::format("{}: {}", what, std::strerror(err)));
}

bool pid_alive(long pid) {
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

/// The pid of a hidden sibling `.<name>.<kind>-<pid>`, if `entry` is one.
std::optional<long> sibling_pid(const std::string& entry, const std::string& name,
                                std::string_view kind) {
  const std::string prefix = "." + name + "." + std::string(kind) + "-";
  if (entry.size() <= prefix.size() || entry.compare(0, prefix.size(), prefix) != 0)
    return std::nullopt;
  long pid = 0;
  const char* first = entry.data() + prefix.size();
  const char* last = entry.data() + entry.size();
  const auto [p, ec] = std::from_chars(first, last, pid);
  if (ec != std::errc() || p != last || pid <= 0) return std::nullopt;
  return pid;
}

/// Removes `.<name>.partial-<pid>` and `.<name>.trash-<pid>` siblings of `final` whose process is
/// gone (or is this one: a reused pid). When `final` itself is missing, a dead run was
/// interrupted between the two renames of a non-exchanging swap: its trash is the complete old
/// output and is put back first.
void clean_stale_siblings(const fs::path& final) {
  const fs::path parent = final.parent_path();
  const std::string name = final.filename().string();
  std::error_code ec;
  fs::directory_iterator it(parent, ec);
  if (ec) return;  // no parent yet: nothing stale
  std::vector<fs::path> stale;
  std::optional<fs::path> restore;
  for (const auto& entry : it) {
    const std::string entry_name = entry.path().filename().string();
    for (const std::string_view kind : {"partial", "trash"}) {
      const auto pid = sibling_pid(entry_name, name, kind);
      if (!pid || (*pid != ::getpid() && pid_alive(*pid))) continue;
      if (kind == "trash" && !restore &&
          fs::symlink_status(final, ec).type() == fs::file_type::not_found) {
        restore = entry.path();
      } else {
        stale.push_back(entry.path());
      }
    }
  }
  if (restore && ::rename(restore->c_str(), final.c_str()) != 0) stale.push_back(*restore);
  for (const auto& s : stale)
    fs::remove_all(s, ec);
}

std::string marker_text(const OutputPolicy& policy) {
  return fmt::format(
      "ethoarena output of `{}` (version {})\n"
      "ethoarena may replace this directory as a whole; delete this file to protect it.\n",
      policy.verb.empty() ? "ethoarena" : "ethoarena " + policy.verb, ETHOARENA_VERSION);
}

}  // namespace

bool has_output_marker(const fs::path& dir) {
  std::error_code ec;
  return fs::symlink_status(dir / kOutputMarker, ec).type() == fs::file_type::regular;
}

void check_output_dir(const fs::path& dir, const OutputPolicy& policy) {
  const fs::path p = normalised(dir);
  if (p == p.root_path()) throw refuse(p, "it is the file-system root");
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(p, ec);
  if (st.type() == fs::file_type::not_found) return;
  if (ec) throw io_error(p, "cannot inspect output directory", ec.value());
  if (st.type() != fs::file_type::directory) {
    throw refuse(p,
                 "it exists and is not a directory (an output directory is replaced as a "
                 "whole; give a directory name)");
  }
  const bool marked = has_output_marker(p);
  std::error_code cwd_ec;
  const fs::path cwd = fs::weakly_canonical(fs::current_path(cwd_ec), cwd_ec);
  if (!marked && !cwd_ec && contains(p, cwd)) {
    throw refuse(
        p, fmt::format("it is {} and was not written by ethoarena (no {}); "
                       "give a new directory name",
                       p == cwd ? "the current directory" : "a parent of the current directory",
                       kOutputMarker));
  }
  if (marked || policy.force) return;
  const bool empty = fs::is_empty(p, ec);
  if (ec) throw io_error(p, "cannot read output directory", ec.value());
  if (!empty) {
    throw refuse(p, fmt::format("it is a non-empty directory that ethoarena did not write (no {} "
                                "in it); give a new or empty directory, or --force to replace it",
                                kOutputMarker));
  }
}

StagedOutputDir::StagedOutputDir(fs::path final_dir, OutputPolicy policy)
    : policy_(std::move(policy)) {
  check_output_dir(final_dir, policy_);
  final_ = normalised(final_dir);
  staging_ = final_.parent_path() /
             ("." + final_.filename().string() + ".partial-" + std::to_string(::getpid()));
  clean_stale_siblings(final_);
  std::error_code ec;
  fs::create_directories(staging_, ec);
  if (ec) throw io_error(staging_, "cannot create output directory", ec.value());
  write_file_atomically(staging_ / kOutputMarker, marker_text(policy_));
}

StagedOutputDir::~StagedOutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

fs::path StagedOutputDir::path(std::string_view relative) const {
  return staging_ / relative;
}

void StagedOutputDir::commit(const StepHook& after_step) {
  const auto step = [&](std::string_view name) {
    if (after_step) after_step(name);
  };
  if (committed_) throw Error(ErrorCategory::kRuntime, "output directory committed twice");
  check_output_dir(final_, policy_);  // it may have changed while the job ran
  // Written again: a nested writer (e.g. a component writing into this staging directory) may
  // have replaced it with its own.
  write_file_atomically(staging_ / kOutputMarker, marker_text(policy_));
  std::error_code ec;
  if (fs::symlink_status(final_, ec).type() == fs::file_type::not_found) {
    if (::rename(staging_.c_str(), final_.c_str()) == 0) {
      committed_ = true;
      step("in place");
      return;
    }
    if (errno != EEXIST && errno != ENOTEMPTY)
      throw io_error(final_, "cannot move finished output into place", errno);
    check_output_dir(final_, policy_);  // created meanwhile
  }
  const fs::path trash = final_.parent_path() / ("." + final_.filename().string() + ".trash-" +
                                                 std::to_string(::getpid()));
  fs::remove_all(trash, ec);
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) == 0) {
    // The path never lacked a complete output; the old one now lies at the staging name.
    committed_ = true;
    step("exchanged");
    const bool moved = ::rename(staging_.c_str(), trash.c_str()) == 0;
    step("old to trash");
    fs::remove_all(moved ? trash : staging_, ec);
    step("trash removed");
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP)
    throw io_error(final_, "cannot move finished output into place", errno);
  // No exchange on this file system: two renames. Killed between them, the next run for this
  // path puts the trash (the complete old output) back (clean_stale_siblings).
  if (::rename(final_.c_str(), trash.c_str()) != 0)
    throw io_error(final_, "cannot move the previous output aside", errno);
  step("old to trash");
  if (::rename(staging_.c_str(), final_.c_str()) != 0) {
    const int err = errno;
    (void)::rename(trash.c_str(), final_.c_str());
    throw io_error(final_, "cannot move finished output into place", err);
  }
  committed_ = true;
  step("in place");
  fs::remove_all(trash, ec);
  step("trash removed");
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

std::string read_file(const fs::path& file, std::uintmax_t max_bytes) {
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw Error(ErrorCategory::kIo, SourceLocation{file.string()}, "is a directory, not a file");
  const auto too_big = [&] {
    return Error(ErrorCategory::kValidation, SourceLocation{file.string()},
                 fmt::format("file is larger than the limit of {} bytes", max_bytes));
  };
  if (const std::uintmax_t size = fs::file_size(file, ec); !ec && size > max_bytes) throw too_big();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(ErrorCategory::kIo, SourceLocation{file.string()}, "cannot open file");
  // Read in chunks, so that a pipe or device cannot grow the text beyond the limit either.
  std::string text;
  char chunk[65536];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) throw too_big();
  }
  if (in.bad()) throw Error(ErrorCategory::kIo, SourceLocation{file.string()}, "cannot read file");
  return text;
}

}  // namespace ethoarena
