#pragma once
/// @file
/// Serial lines (the robot's Bluetooth RS-232 port) and pseudo-terminals (the robot simulator's
/// end).

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "ethoarena/ispace_io/fd.hpp"

namespace ethoarena::ispace_io {

/// Result of a non-blocking read.
enum class ReadStatus { kData, kNothing, kClosed };

/// A serial device in raw mode (8N1, no flow control, no echo), non-blocking.
class SerialPort {
 public:
  /// Opens `path` (e.g. /dev/rfcomm0, /dev/ttyUSB0 or a pty slave) at `baud`. Pending input is
  /// flushed: it belongs to before we were there. Throws ethoarena::Error (middleware) when it
  /// cannot.
  SerialPort(const std::filesystem::path& path, int baud);

  [[nodiscard]] int fd() const noexcept { return fd_.get(); }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

  /// Appends what is available to `out`.
  [[nodiscard]] ReadStatus read_some(std::vector<std::byte>& out);
  /// Writes all of `data`, waiting at most until `deadline` for room; false on hang-up or timeout.
  [[nodiscard]] bool write_all(std::span<const std::byte> data, Clock::time_point deadline);

 private:
  std::filesystem::path path_;
  FileDescriptor fd_;
};

/// termios speed constant for a baud rate; throws ethoarena::Error (usage) for unsupported rates.
[[nodiscard]] unsigned baud_constant(int baud);

/// A pseudo-terminal pair made with openpty(). The simulator keeps the master; a client opens
/// slave_path() as if it were the robot's serial port. Optionally a symlink names the slave (like
/// socat's link=), so that a client can reopen the same path after the pty was recreated.
class PseudoTerminal {
 public:
  explicit PseudoTerminal(std::filesystem::path link = {});
  ~PseudoTerminal();
  PseudoTerminal(PseudoTerminal&&) noexcept = default;
  PseudoTerminal& operator=(PseudoTerminal&&) noexcept = default;
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  [[nodiscard]] int master_fd() const noexcept { return master_.get(); }
  [[nodiscard]] const std::string& slave_path() const noexcept { return slave_path_; }

  [[nodiscard]] ReadStatus read_some(std::vector<std::byte>& out);
  /// Writes what fits now; bytes that do not fit are dropped (a real serial line loses them too).
  void write_some(std::span<const std::byte> data) noexcept;

 private:
  FileDescriptor master_;
  /// Held open so that the master never sees EIO while no client is attached.
  FileDescriptor slave_;
  std::string slave_path_;
  std::filesystem::path link_;
};

}  // namespace ethoarena::ispace_io
