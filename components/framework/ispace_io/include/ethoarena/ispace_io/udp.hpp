#pragma once
/// @file
/// A non-blocking IPv4 UDP socket. drain() reads every queued datagram at once: the vision adapter
/// needs all of them to count what it drops, and publishes only the newest.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ethoarena/ispace_io/fd.hpp"

namespace ethoarena::ispace_io {

struct Endpoint {
  std::uint32_t address = 0;  ///< host byte order
  std::uint16_t port = 0;
  [[nodiscard]] std::string str() const;
  /// Address and port as one number (a stable key for "the same source").
  [[nodiscard]] std::uint64_t key() const noexcept {
    return (static_cast<std::uint64_t>(address) << 16U) | port;
  }
  friend bool operator==(const Endpoint&, const Endpoint&) = default;
};

/// Parses "ADDR:PORT" (dotted quad or a host name resolved once). Throws ethoarena::Error (usage).
[[nodiscard]] Endpoint parse_endpoint(const std::string& text);
/// Parses a dotted-quad IPv4 address (no host names). Throws ethoarena::Error (usage).
[[nodiscard]] std::uint32_t parse_address(const std::string& text);
/// The local address the kernel would send from to reach `peer` (the routed interface's address).
/// Throws ethoarena::Error (middleware) when there is no route.
[[nodiscard]] std::uint32_t local_address_towards(const Endpoint& peer);

struct DrainResult {
  std::size_t datagrams = 0;  ///< appended to the output
  std::size_t oversized = 0;  ///< longer than the buffer: discarded, not appended
  std::uint32_t kernel_drops =
      0;  ///< datagrams the kernel dropped since the last drain (full buffer)
};

class UdpSocket {
 public:
  /// Binds to `local` (port 0 = any free port). `receive_buffer` is requested with SO_RCVBUF.
  explicit UdpSocket(const Endpoint& local, int receive_buffer = 4 << 20);

  [[nodiscard]] Endpoint local_endpoint() const;
  [[nodiscard]] int fd() const noexcept { return fd_.get(); }

  /// Sends one datagram; false if the kernel refused it for now (buffer full, peer unreachable).
  bool send_to(std::span<const std::byte> datagram, const Endpoint& to) noexcept;

  /// Receives one datagram if one is queued; `from` gets the sender.
  [[nodiscard]] bool receive(std::vector<std::byte>& datagram, Endpoint* from = nullptr,
                             std::size_t max_size = 65536);

  /// Appends every queued datagram (oldest first) to `out` and, when `from` is given, its sender to
  /// `from` (same order). Never blocks.
  DrainResult drain(std::vector<std::vector<std::byte>>& out, std::size_t max_size,
                    std::vector<Endpoint>* from = nullptr);

  /// Waits until a datagram is queued or the deadline passes.
  [[nodiscard]] bool wait(Clock::time_point deadline) const {
    return wait_readable(fd_.get(), deadline).readable;
  }

 private:
  FileDescriptor fd_;
  std::uint32_t last_drop_counter_ = 0;
  std::vector<std::byte> scratch_;
};

}  // namespace ethoarena::ispace_io
