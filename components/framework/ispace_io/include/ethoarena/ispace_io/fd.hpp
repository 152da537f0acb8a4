#pragma once
/// @file
/// An owned file descriptor and waiting on descriptors with a deadline.

#include <chrono>
#include <span>
#include <string>
#include <utility>

namespace ethoarena::ispace_io {

/// Owns a POSIX file descriptor; closes it on destruction. Move-only.
class FileDescriptor {
 public:
  FileDescriptor() = default;
  explicit FileDescriptor(int fd) noexcept : fd_(fd) {}
  FileDescriptor(FileDescriptor&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  FileDescriptor& operator=(FileDescriptor&& other) noexcept {
    if (this != &other) reset(std::exchange(other.fd_, -1));
    return *this;
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() { reset(); }

  [[nodiscard]] int get() const noexcept { return fd_; }
  [[nodiscard]] bool valid() const noexcept { return fd_ >= 0; }
  explicit operator bool() const noexcept { return valid(); }
  void reset(int fd = -1) noexcept;

 private:
  int fd_ = -1;
};

using Clock = std::chrono::steady_clock;

/// What poll() said about a descriptor.
struct Readiness {
  bool readable = false;
  bool hangup = false;  ///< POLLHUP/POLLERR/POLLNVAL: the other side went away
};

/// Waits until `fd` is readable or hung up, or the deadline passes (then both flags are false).
/// EINTR is retried with the remaining time.
[[nodiscard]] Readiness wait_readable(int fd, Clock::time_point deadline);

/// Throws ethoarena::Error (middleware) with `what` and strerror(errno).
[[noreturn]] void throw_errno(const std::string& what);

}  // namespace ethoarena::ispace_io
