#include "ethoarena/ispace_io/serial.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <system_error>

#include "ethoarena/common/error.hpp"

namespace ethoarena::ispace_io {
namespace {

void make_raw(int fd, unsigned speed) {
  termios t{};
  if (::tcgetattr(fd, &t) != 0) throw_errno("tcgetattr");
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS | CSTOPB | PARENB);
  t.c_cc[VMIN] = 1;  // with O_NONBLOCK: EAGAIN when empty
  t.c_cc[VTIME] = 0;
  if (speed != 0) {
    ::cfsetispeed(&t, speed);
    ::cfsetospeed(&t, speed);
  }
  if (::tcsetattr(fd, TCSANOW, &t) != 0) throw_errno("tcsetattr");
}

ReadStatus read_into(int fd, std::vector<std::byte>& out) {
  std::array<std::byte, 4096> buffer{};
  bool got = false;
  while (true) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n > 0) {
      out.insert(out.end(), buffer.begin(), buffer.begin() + n);
      got = true;
      continue;
    }
    // A tty in raw mode with VMIN = 0 reads 0 bytes when nothing is there: not an end of file. A
    // hang-up shows as POLLHUP or EIO instead.
    if (n == 0) return got ? ReadStatus::kData : ReadStatus::kNothing;
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK)
      return got ? ReadStatus::kData : ReadStatus::kNothing;
    // EIO: the other end of a pty closed, or the USB/Bluetooth device went away.
    return got ? ReadStatus::kData : ReadStatus::kClosed;
  }
}

}  // namespace

unsigned baud_constant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    default:
      throw Error(ErrorCategory::kUsage,
                  "unsupported baud rate " + std::to_string(baud) +
                      " (9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600)");
  }
}

SerialPort::SerialPort(const std::filesystem::path& path, int baud)
    : path_(path), fd_(::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC)) {
  const unsigned speed = baud_constant(baud);
  if (!fd_) throw_errno("open " + path.string());
  make_raw(fd_.get(), speed);
  ::tcflush(fd_.get(), TCIOFLUSH);
}

ReadStatus SerialPort::read_some(std::vector<std::byte>& out) {
  pollfd p{.fd = fd_.get(), .events = POLLIN, .revents = 0};
  const bool hangup = ::poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0;
  const ReadStatus status = read_into(fd_.get(), out);
  // Bytes that arrived before the hang-up are still delivered; the next call reports it.
  return status == ReadStatus::kNothing && hangup ? ReadStatus::kClosed : status;
}

bool SerialPort::write_all(std::span<const std::byte> data, Clock::time_point deadline) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd_.get(), data.data(), data.size());
    if (n > 0) {
      data = data.subspan(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (left.count() <= 0) return false;
      pollfd p{.fd = fd_.get(), .events = POLLOUT, .revents = 0};
      if (::poll(&p, 1, static_cast<int>(left.count())) <= 0 ||
          (p.revents & (POLLHUP | POLLERR)) != 0) {
        return false;
      }
      continue;
    }
    return false;
  }
  return true;
}

PseudoTerminal::PseudoTerminal(std::filesystem::path link) : link_(std::move(link)) {
  int master = -1;
  int slave = -1;
  if (::openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) throw_errno("openpty");
  master_.reset(master);
  slave_.reset(slave);
  ::fcntl(master, F_SETFD, FD_CLOEXEC);
  ::fcntl(slave, F_SETFD, FD_CLOEXEC);
  ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  make_raw(slave, 0);
  std::array<char, 128> name{};
  if (::ttyname_r(slave, name.data(), name.size()) != 0) throw_errno("ttyname_r");
  slave_path_ = name.data();
  if (!link_.empty()) {
    // Replace the link atomically: a client retrying open() never sees it missing.
    const std::filesystem::path temp = link_.string() + ".new";
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    std::filesystem::create_symlink(slave_path_, temp);
    std::filesystem::rename(temp, link_);
  }
}

PseudoTerminal::~PseudoTerminal() {
  if (link_.empty() || !master_) return;
  // Only our own link: a newer pty may already have taken the name over.
  std::error_code ec;
  if (std::filesystem::read_symlink(link_, ec) == slave_path_) std::filesystem::remove(link_, ec);
}

ReadStatus PseudoTerminal::read_some(std::vector<std::byte>& out) {
  return read_into(master_.get(), out);
}

void PseudoTerminal::write_some(std::span<const std::byte> data) noexcept {
  while (!data.empty()) {
    const ssize_t n = ::write(master_.get(), data.data(), data.size());
    if (n > 0) {
      data = data.subspan(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return;
  }
}

}  // namespace ethoarena::ispace_io
