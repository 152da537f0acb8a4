#include "ethoarena/ispace_io/udp.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

#include "ethoarena/common/error.hpp"

namespace ethoarena::ispace_io {
namespace {

sockaddr_in to_sockaddr(const Endpoint& e) noexcept {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(e.port);
  a.sin_addr.s_addr = htonl(e.address);
  return a;
}

Endpoint from_sockaddr(const sockaddr_in& a) noexcept {
  return {.address = ntohl(a.sin_addr.s_addr), .port = ntohs(a.sin_port)};
}

}  // namespace

std::string Endpoint::str() const {
  const in_addr a{.s_addr = htonl(address)};
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &a, text, sizeof text);
  return std::string(text) + ":" + std::to_string(port);
}

Endpoint parse_endpoint(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    throw Error(ErrorCategory::kUsage, "expected ADDR:PORT, got '" + text + "'");
  }
  const std::string host = text.substr(0, colon);
  unsigned port = 0;
  const char* first = text.data() + colon + 1;
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, port);
  if (ec != std::errc{} || ptr != last || port > 65535) {
    throw Error(ErrorCategory::kUsage, "bad port in '" + text + "'");
  }
  in_addr a{};
  if (::inet_pton(AF_INET, host.c_str(), &a) != 1) {
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* found = nullptr;
    if (::getaddrinfo(host.c_str(), nullptr, &hints, &found) != 0 || found == nullptr) {
      throw Error(ErrorCategory::kUsage, "cannot resolve host '" + host + "'");
    }
    a = reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr;
    ::freeaddrinfo(found);
  }
  return {.address = ntohl(a.s_addr), .port = static_cast<std::uint16_t>(port)};
}

std::uint32_t parse_address(const std::string& text) {
  in_addr a{};
  if (::inet_pton(AF_INET, text.c_str(), &a) != 1) {
    throw Error(ErrorCategory::kUsage, "expected an IPv4 address (a.b.c.d), got '" + text + "'");
  }
  return ntohl(a.s_addr);
}

std::uint32_t local_address_towards(const Endpoint& peer) {
  // connect() on a UDP socket sends nothing: it only asks the routing table for the source address.
  const FileDescriptor probe(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  if (!probe) throw_errno("socket");
  const sockaddr_in to = to_sockaddr(peer);
  if (::connect(probe.get(), reinterpret_cast<const sockaddr*>(&to), sizeof to) != 0) {
    throw_errno("no route to " + peer.str());
  }
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (::getsockname(probe.get(), reinterpret_cast<sockaddr*>(&a), &len) != 0)
    throw_errno("getsockname");
  return ntohl(a.sin_addr.s_addr);
}

UdpSocket::UdpSocket(const Endpoint& local, int receive_buffer)
    : fd_(::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0)) {
  if (!fd_) throw_errno("socket");
  // Best effort: a small buffer only means the kernel drops more of a burst, which drain() reports.
  ::setsockopt(fd_.get(), SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
  const int on = 1;
  ::setsockopt(fd_.get(), SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on);
  const sockaddr_in a = to_sockaddr(local);
  if (::bind(fd_.get(), reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    throw_errno("bind " + local.str());
  }
}

Endpoint UdpSocket::local_endpoint() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (::getsockname(fd_.get(), reinterpret_cast<sockaddr*>(&a), &len) != 0)
    throw_errno("getsockname");
  return from_sockaddr(a);
}

bool UdpSocket::send_to(std::span<const std::byte> datagram, const Endpoint& to) noexcept {
  const sockaddr_in a = to_sockaddr(to);
  const ssize_t n = ::sendto(fd_.get(), datagram.data(), datagram.size(), MSG_NOSIGNAL,
                             reinterpret_cast<const sockaddr*>(&a), sizeof a);
  return n == static_cast<ssize_t>(datagram.size());
}

bool UdpSocket::receive(std::vector<std::byte>& datagram, Endpoint* from, std::size_t max_size) {
  datagram.resize(max_size);
  sockaddr_in a{};
  socklen_t len = sizeof a;
  while (true) {
    const ssize_t n = ::recvfrom(fd_.get(), datagram.data(), datagram.size(), MSG_TRUNC,
                                 reinterpret_cast<sockaddr*>(&a), &len);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ECONNREFUSED) {
        datagram.clear();
        return false;
      }
      throw_errno("recvfrom");
    }
    if (static_cast<std::size_t>(n) > max_size) continue;  // too big for any peer of ours
    datagram.resize(static_cast<std::size_t>(n));
    if (from != nullptr) *from = from_sockaddr(a);
    return true;
  }
}

DrainResult UdpSocket::drain(std::vector<std::vector<std::byte>>& out, std::size_t max_size,
                             std::vector<Endpoint>* from) {
  DrainResult result;
  // One byte more than allowed tells "exactly max_size" from "longer".
  scratch_.resize(max_size + 1);
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(std::uint32_t))];
  while (true) {
    iovec iov{.iov_base = scratch_.data(), .iov_len = scratch_.size()};
    sockaddr_in sender{};
    msghdr msg{};
    msg.msg_name = &sender;
    msg.msg_namelen = sizeof sender;
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    const ssize_t n = ::recvmsg(fd_.get(), &msg, 0);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ECONNREFUSED) break;
      throw_errno("recvmsg");
    }
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
        std::uint32_t counter = 0;
        std::memcpy(&counter, CMSG_DATA(c), sizeof counter);
        result.kernel_drops += counter - last_drop_counter_;
        last_drop_counter_ = counter;
      }
    }
    if ((msg.msg_flags & MSG_TRUNC) != 0 || static_cast<std::size_t>(n) > max_size) {
      ++result.oversized;
      continue;
    }
    out.emplace_back(scratch_.begin(), scratch_.begin() + n);
    if (from != nullptr) from->push_back(from_sockaddr(sender));
    ++result.datagrams;
  }
  return result;
}

}  // namespace ethoarena::ispace_io
