#include "ethoarena/ispace_io/fd.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "ethoarena/common/error.hpp"

namespace ethoarena::ispace_io {

void FileDescriptor::reset(int fd) noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
}

void throw_errno(const std::string& what) {
  throw Error(ErrorCategory::kMiddleware, what + ": " + std::strerror(errno));
}

Readiness wait_readable(int fd, Clock::time_point deadline) {
  while (true) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    pollfd p{.fd = fd, .events = POLLIN, .revents = 0};
    // Round up so a sub-millisecond wait does not spin.
    const int timeout =
        static_cast<int>(std::max<std::chrono::milliseconds::rep>(0, left.count() + 1));
    const int n = ::poll(&p, 1, left.count() < 0 ? 0 : timeout);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw_errno("poll");
    }
    if (n == 0) return {};
    return {.readable = (p.revents & POLLIN) != 0,
            .hangup = (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0};
  }
}

}  // namespace ethoarena::ispace_io
