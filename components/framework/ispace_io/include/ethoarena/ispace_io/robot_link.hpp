#pragma once
/// @file
/// The robot link over UDP or a serial line, both ends: RobotLink is the bridge's side (sends
/// commands, receives status, reconnects), RobotPort is the robot's side (the simulator's; receives
/// commands, sends status). Serial traffic is framed (core/wire serial_framer); UDP carries one
/// packet per datagram.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "ethoarena/ispace_io/serial.hpp"
#include "ethoarena/ispace_io/udp.hpp"
#include "ethoarena/wire/messages.hpp"
#include "ethoarena/wire/serial_framer.hpp"

namespace ethoarena::ispace_io {

struct LinkStats {
  std::uint64_t sent = 0;
  std::uint64_t send_failures = 0;
  std::uint64_t received = 0;       ///< packets decoded
  std::uint64_t malformed = 0;      ///< packets that did not decode (any DecodeStatus but ok)
  std::uint64_t crc_errors = 0;     ///< serial only
  std::uint64_t skipped_bytes = 0;  ///< serial only: garbage between frames
  std::uint64_t connects = 0;       ///< successful (re)connections
  std::uint64_t disconnects = 0;    ///< line or peer lost
  std::uint64_t foreign =
      0;  ///< UDP only: datagrams from another address or port than the peer's, dropped
};

/// The bridge's end of the link.
class RobotLink {
 public:
  virtual ~RobotLink() = default;
  /// Sends a command; false when the link is down or the write failed.
  virtual bool send(const wire::RobotCommand& command) = 0;
  /// Reads what has arrived (appending decoded status reports) and reconnects when due.
  virtual void poll(std::vector<wire::RobotStatus>& statuses) = 0;
  /// Serial: the line is open. UDP: a status arrived within the peer timeout.
  [[nodiscard]] virtual bool connected() const = 0;
  /// Descriptor to wait on, -1 while disconnected.
  [[nodiscard]] virtual int fd() const = 0;
  [[nodiscard]] virtual LinkStats stats() const = 0;
};

/// Opens `path` at `baud`; when the line goes away (EIO/HUP) closes it and retries every `retry`.
[[nodiscard]] std::unique_ptr<RobotLink> make_serial_link(
    std::filesystem::path path, int baud,
    std::chrono::milliseconds retry = std::chrono::milliseconds(200));
/// Sends to `robot` from a socket bound to `local` (address and port; port 0 = any); the robot
/// answers to our source address. Only datagrams from exactly `robot` (address and port) are
/// accepted as status; any other sender's are dropped and counted (LinkStats::foreign). The socket
/// is not connect()ed because the kernel would then drop those without a trace. Offline after
/// `peer_timeout` of silence. Throws ethoarena::Error (middleware) when `local` cannot be bound.
[[nodiscard]] std::unique_ptr<RobotLink> make_udp_link(
    const Endpoint& robot, const Endpoint& local,
    std::chrono::milliseconds peer_timeout = std::chrono::milliseconds(1000));
/// As above, bound to the local address that routes to `robot` (local_address_towards), any port.
[[nodiscard]] std::unique_ptr<RobotLink> make_udp_link(
    const Endpoint& robot,
    std::chrono::milliseconds peer_timeout = std::chrono::milliseconds(1000));

/// The robot's end (used by ethoarena-robot-sim).
class RobotPort {
 public:
  virtual ~RobotPort() = default;
  /// Appends decoded commands that have arrived.
  virtual void poll(std::vector<wire::RobotCommand>& commands) = 0;
  /// Sends a status report (UDP: to whoever sent the last command).
  virtual void send(const wire::RobotStatus& status) = 0;
  [[nodiscard]] virtual int fd() const = 0;
  [[nodiscard]] virtual LinkStats stats() const = 0;
};

/// A robot on a pseudo-terminal whose slave is named by `link` (a symlink). reopen() closes the pty
/// and makes a new one under the same name: what a Bluetooth serial line does when it drops.
class PtyRobotPort : public RobotPort {
 public:
  explicit PtyRobotPort(std::filesystem::path link);
  void poll(std::vector<wire::RobotCommand>& commands) override;
  void send(const wire::RobotStatus& status) override;
  [[nodiscard]] int fd() const override { return pty_ ? pty_->master_fd() : -1; }
  [[nodiscard]] LinkStats stats() const override;
  /// Drops the line; the name disappears until reopen().
  void close();
  void reopen();
  [[nodiscard]] std::string slave_path() const { return pty_ ? pty_->slave_path() : std::string(); }
  /// Writes raw bytes (tests inject garbage with this).
  void write_raw(std::span<const std::byte> bytes);

 private:
  std::filesystem::path link_;
  std::optional<PseudoTerminal> pty_;
  wire::FrameDecoder decoder_;
  std::vector<std::byte> buffer_;
  LinkStats stats_;
};

class UdpRobotPort : public RobotPort {
 public:
  explicit UdpRobotPort(const Endpoint& listen);
  void poll(std::vector<wire::RobotCommand>& commands) override;
  void send(const wire::RobotStatus& status) override;
  [[nodiscard]] int fd() const override { return socket_.fd(); }
  [[nodiscard]] LinkStats stats() const override { return stats_; }
  [[nodiscard]] Endpoint local_endpoint() const { return socket_.local_endpoint(); }

 private:
  UdpSocket socket_;
  std::optional<Endpoint> peer_;
  std::vector<std::vector<std::byte>> queue_;
  LinkStats stats_;
};

}  // namespace ethoarena::ispace_io
