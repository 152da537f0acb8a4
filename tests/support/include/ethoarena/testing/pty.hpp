#pragma once
// A pseudo-terminal for tests of what a verb shows on a terminal (progress lines): give
// `slave_path()` to Process as its terminal and read what it printed from the master side.
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>

namespace ethoarena::testing {

class Pty {
 public:
  Pty() : master_(::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC)) {
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0)
      throw std::runtime_error("no pseudo-terminal");
    const char* name = ::ptsname(master_);
    if (name == nullptr) throw std::runtime_error("ptsname failed");
    slave_ = name;
  }
  ~Pty() {
    if (master_ >= 0) ::close(master_);
  }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;

  [[nodiscard]] const std::string& slave_path() const { return slave_; }

  /// Reads what the terminal showed until `done(text so far)` holds, the other side is closed
  /// (every process on it ended) or `timeout` passes. Returns whether `done` held.
  bool read_until(const std::function<bool(const std::string&)>& done,
                  std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!done(text_)) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return false;
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
      char buf[4096];
      const ssize_t n = ::read(master_, buf, sizeof buf);
      if (n <= 0) return done(text_);  // EIO: no process holds the terminal any more
      text_.append(buf, static_cast<std::size_t>(n));
    }
    return true;
  }
  /// Everything read so far.
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  int master_;
  std::string slave_;
  std::string text_;
};

}  // namespace ethoarena::testing
