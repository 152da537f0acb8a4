#include "ethoarena/wan/router.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <linux/if.h>
#include <linux/if_tun.h>
#include <netinet/in.h>
#include <poll.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <functional>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace ethoarena::wan {
namespace {

[[noreturn]] void sys_fail(const std::string& what) {
  throw std::runtime_error(what + ": " + std::strerror(errno));
}

class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(Fd&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}
  Fd& operator=(Fd&& o) noexcept {
    if (this != &o) {
      if (fd_ >= 0) ::close(fd_);
      fd_ = std::exchange(o.fd_, -1);
    }
    return *this;
  }
  [[nodiscard]] int get() const noexcept { return fd_; }

 private:
  int fd_ = -1;
};

Nanos now() {
  return std::chrono::duration_cast<Nanos>(std::chrono::steady_clock::now().time_since_epoch());
}

// Enters `netns` for the lifetime of the object (this thread only), then returns.
class InNetns {
 public:
  explicit InNetns(const std::string& netns) {
    if (netns.empty()) return;
    own_ = Fd(::open("/proc/self/ns/net", O_RDONLY | O_CLOEXEC));
    if (own_.get() < 0) sys_fail("cannot open /proc/self/ns/net");
    const std::string path = "/var/run/netns/" + netns;
    const Fd target(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
    if (target.get() < 0) sys_fail("cannot open " + path);
    if (::setns(target.get(), CLONE_NEWNET) != 0)
      sys_fail("cannot enter network namespace " + netns);
  }
  ~InNetns() {
    if (own_.get() >= 0) (void)::setns(own_.get(), CLONE_NEWNET);
  }
  InNetns(const InNetns&) = delete;
  InNetns& operator=(const InNetns&) = delete;

 private:
  Fd own_;
};

// A TUN device named `spec.device` in spec.netns, up, with the lab's address.
Fd open_tun(const LinkSpec& spec, int mtu) {
  const InNetns in(spec.netns);
  Fd tun(::open("/dev/net/tun", O_RDWR | O_NONBLOCK | O_CLOEXEC));
  if (tun.get() < 0) sys_fail("cannot open /dev/net/tun");
  ifreq ifr{};
  ifr.ifr_flags = IFF_TUN | IFF_NO_PI;
  std::strncpy(ifr.ifr_name, spec.device.c_str(), IFNAMSIZ - 1);
  if (::ioctl(tun.get(), TUNSETIFF, &ifr) != 0) sys_fail("TUNSETIFF " + spec.device);
  const Fd sock(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  if (sock.get() < 0) sys_fail("socket");
  const auto set_addr = [&](unsigned long request, in_addr_t value, const char* what) {
    ifreq r{};
    std::strncpy(r.ifr_name, spec.device.c_str(), IFNAMSIZ - 1);
    auto* sin = reinterpret_cast<sockaddr_in*>(&r.ifr_addr);
    sin->sin_family = AF_INET;
    sin->sin_addr.s_addr = value;
    if (::ioctl(sock.get(), request, &r) != 0) sys_fail(std::string(what) + " " + spec.device);
  };
  in_addr addr{};
  if (::inet_pton(AF_INET, spec.address.c_str(), &addr) != 1)
    throw std::runtime_error("not an IPv4 address: " + spec.address);
  set_addr(SIOCSIFADDR, addr.s_addr, "SIOCSIFADDR");
  const in_addr_t mask = spec.prefix == 0 ? 0 : htonl(~0U << (32 - spec.prefix));
  set_addr(SIOCSIFNETMASK, mask, "SIOCSIFNETMASK");
  ifreq r{};
  std::strncpy(r.ifr_name, spec.device.c_str(), IFNAMSIZ - 1);
  r.ifr_mtu = mtu;
  if (::ioctl(sock.get(), SIOCSIFMTU, &r) != 0) sys_fail("SIOCSIFMTU " + spec.device);
  if (::ioctl(sock.get(), SIOCGIFFLAGS, &r) != 0) sys_fail("SIOCGIFFLAGS " + spec.device);
  r.ifr_flags = static_cast<short>(r.ifr_flags | IFF_UP | IFF_RUNNING);
  if (::ioctl(sock.get(), SIOCSIFFLAGS, &r) != 0) sys_fail("SIOCSIFFLAGS " + spec.device);
  return tun;
}

struct Pending {
  Nanos release;
  std::uint64_t order;  // FIFO among equal release times
  std::size_t to;
  std::shared_ptr<const std::vector<std::uint8_t>> packet;
  bool operator>(const Pending& o) const {
    return release != o.release ? release > o.release : order > o.order;
  }
};

}  // namespace

std::optional<LinkSpec> parse_link(const std::string& text, std::string& error) {
  const auto c1 = text.find(':');
  const auto c2 = c1 == std::string::npos ? c1 : text.find(':', c1 + 1);
  const auto slash = text.rfind('/');
  if (c2 == std::string::npos || slash == std::string::npos || slash < c2) {
    error = "--link expects NAME:NETNS:A.B.C.D/PREFIX, got '" + text + "'";
    return std::nullopt;
  }
  LinkSpec s;
  s.name = text.substr(0, c1);
  s.netns = text.substr(c1 + 1, c2 - c1 - 1);
  s.address = text.substr(c2 + 1, slash - c2 - 1);
  in_addr a{};
  const std::string prefix = text.substr(slash + 1);
  if (s.name.empty() || s.netns.empty() || s.netns.find('/') != std::string::npos ||
      ::inet_pton(AF_INET, s.address.c_str(), &a) != 1 || prefix.empty() || prefix.size() > 2 ||
      prefix.find_first_not_of("0123456789") != std::string::npos || std::stoi(prefix) > 32) {
    error = "--link expects NAME:NETNS:A.B.C.D/PREFIX, got '" + text + "'";
    return std::nullopt;
  }
  s.prefix = std::stoi(prefix);
  return s;
}

struct Router::State {
  RouterOptions options;
  std::vector<Fd> tuns;
  std::vector<in_addr_t> addresses;  // network order
  // pairs[from * n + to]
  std::vector<ImpairedDirection> pairs;
  Fd control;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> queue;
  std::uint64_t order = 0;
  std::uint64_t no_route = 0;
  std::uint64_t malformed = 0;
  std::uint64_t write_errors = 0;

  [[nodiscard]] std::size_t n() const { return tuns.size(); }
  ImpairedDirection& pair(std::size_t from, std::size_t to) { return pairs[from * n() + to]; }
  [[nodiscard]] const ImpairedDirection& pair(std::size_t from, std::size_t to) const {
    return pairs[from * n() + to];
  }

  std::optional<std::size_t> link(const std::string& name) const {
    for (std::size_t i = 0; i < n(); ++i)
      if (options.links[i].name == name) return i;
    return std::nullopt;
  }

  void forward(std::size_t from, const std::uint8_t* data, std::size_t size) {
    if (size < 20 || (data[0] >> 4) != 4) {  // IPv4 only (Cyclone is configured for it)
      ++malformed;
      return;
    }
    in_addr_t dst = 0;
    std::memcpy(&dst, data + 16, 4);
    const std::uint32_t host = ntohl(dst);
    const bool flood = (host >> 28) == 0xE || host == 0xFFFFFFFFU;
    auto packet = std::make_shared<const std::vector<std::uint8_t>>(data, data + size);
    bool routed = false;
    for (std::size_t to = 0; to < n(); ++to) {
      if (to == from) continue;
      const std::uint32_t mask =
          options.links[to].prefix == 0 ? 0 : ~0U << (32 - options.links[to].prefix);
      const bool broadcast = host == ((ntohl(addresses[to]) & mask) | ~mask);
      if (!flood && !broadcast && dst != addresses[to]) continue;
      routed = true;
      for (const Nanos release : pair(from, to).offer(now()))
        queue.push(Pending{release, order++, to, packet});
    }
    if (!routed) ++no_route;
  }

  void release_due() {
    const Nanos t = now();
    while (!queue.empty() && queue.top().release <= t) {
      const Pending& p = queue.top();
      if (::write(tuns[p.to].get(), p.packet->data(), p.packet->size()) < 0) ++write_errors;
      queue.pop();
    }
  }
};

Router::Router(RouterOptions options) : state_(std::make_unique<State>()) {
  state_->options = std::move(options);
  auto& s = *state_;
  if (s.options.links.size() < 2) throw std::runtime_error("a router needs at least two --link");
  for (const auto& link : s.options.links) {
    for (const auto& other : s.options.links) {
      if (&other != &link && (other.name == link.name || other.address == link.address))
        throw std::runtime_error("lab '" + link.name + "' or its address is given twice");
    }
    s.tuns.push_back(open_tun(link, s.options.mtu));
    in_addr a{};
    (void)::inet_pton(AF_INET, link.address.c_str(), &a);
    s.addresses.push_back(a.s_addr);
  }
  for (std::size_t from = 0; from < s.n(); ++from)
    for (std::size_t to = 0; to < s.n(); ++to)
      s.pairs.emplace_back(s.options.impairment, s.options.seed * 1000003ULL + from * 1009ULL + to);
  if (s.options.control_port > 0) {
    s.control = Fd(::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
    if (s.control.get() < 0) sys_fail("socket");
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(s.options.control_port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(s.control.get(), reinterpret_cast<sockaddr*>(&a), sizeof a) != 0)
      sys_fail("cannot bind the control socket to 127.0.0.1:" +
               std::to_string(s.options.control_port));
  }
}

Router::~Router() = default;

std::string Router::stats() const {
  const auto& s = *state_;
  std::ostringstream out;
  DirectionCounters total;
  out << "{\"pairs\":[";
  for (std::size_t from = 0; from < s.n(); ++from) {
    for (std::size_t to = 0; to < s.n(); ++to) {
      if (from == to) continue;
      const auto& c = s.pair(from, to).counters();
      if (out.tellp() > 10) out << ',';
      out << "{\"from\":\"" << s.options.links[from].name << "\",\"to\":\""
          << s.options.links[to].name << "\",\"received\":" << c.received << ",\"sent\":" << c.sent
          << ",\"lost\":" << c.lost << ",\"cut\":" << c.cut << ",\"duplicated\":" << c.duplicated
          << ",\"reordered\":" << c.reordered
          << ",\"is_cut\":" << (s.pair(from, to).is_cut() ? "true" : "false") << "}";
      total.received += c.received;
      total.sent += c.sent;
      total.lost += c.lost;
      total.cut += c.cut;
      total.duplicated += c.duplicated;
      total.reordered += c.reordered;
    }
  }
  out << "],\"total\":{\"received\":" << total.received << ",\"sent\":" << total.sent
      << ",\"lost\":" << total.lost << ",\"cut\":" << total.cut
      << ",\"duplicated\":" << total.duplicated << ",\"reordered\":" << total.reordered
      << ",\"no_route\":" << s.no_route << ",\"not_ipv4\":" << s.malformed
      << ",\"write_errors\":" << s.write_errors << ",\"queued\":" << s.queue.size() << "}}";
  return out.str();
}

std::string Router::command(const std::string& text) {
  auto& s = *state_;
  std::istringstream in(text);
  std::string verb;
  std::string target;
  std::string rest;
  in >> verb >> target >> rest;
  if (verb == "ping") return "pong";
  if (verb == "stats") return stats();
  const auto targets = [&]() -> std::optional<std::vector<std::size_t>> {
    if (target == "*") {
      std::vector<std::size_t> all(s.n());
      for (std::size_t i = 0; i < s.n(); ++i)
        all[i] = i;
      return all;
    }
    if (const auto i = s.link(target)) return std::vector<std::size_t>{*i};
    return std::nullopt;
  }();
  if (verb == "cut" || verb == "heal" || verb == "set") {
    if (!targets) return "error: unknown lab '" + target + "'";
    std::optional<Impairment> impairment;
    if (verb == "set") {
      auto parsed = parse_impairment(rest, s.options.impairment);
      if (!parsed.value) return "error: " + parsed.error;
      impairment = parsed.value;
    }
    for (const std::size_t lab : *targets) {
      for (std::size_t other = 0; other < s.n(); ++other) {
        if (other == lab) continue;
        for (ImpairedDirection* d : {&s.pair(lab, other), &s.pair(other, lab)}) {
          if (verb == "cut") d->cut();
          if (verb == "heal") d->heal();
          if (impairment) d->set_impairment(*impairment);
        }
      }
    }
    return "ok";
  }
  return "error: unknown command '" + verb + "' (ping, stats, cut LAB, heal LAB, set LAB|* SPEC)";
}

void Router::run(int signal_fd) {
  auto& s = *state_;
  std::vector<pollfd> fds;
  for (const auto& t : s.tuns)
    fds.push_back(pollfd{t.get(), POLLIN, 0});
  const std::size_t control_index = fds.size();
  if (s.control.get() >= 0) fds.push_back(pollfd{s.control.get(), POLLIN, 0});
  fds.push_back(pollfd{signal_fd, POLLIN, 0});
  std::array<std::uint8_t, 65536> buffer{};
  for (;;) {
    s.release_due();
    timespec timeout{1, 0};
    if (!s.queue.empty()) {
      const Nanos wait = std::max(Nanos(0), s.queue.top().release - now());
      timeout.tv_sec = static_cast<time_t>(wait.count() / 1000000000);
      timeout.tv_nsec = static_cast<long>(wait.count() % 1000000000);
    }
    const int n = ::ppoll(fds.data(), fds.size(), &timeout, nullptr);
    if (n < 0 && errno != EINTR) sys_fail("ppoll");
    if (n <= 0) continue;
    if (fds.back().revents & POLLIN) return;
    for (std::size_t i = 0; i < s.n(); ++i) {
      if (!(fds[i].revents & POLLIN)) continue;
      // Drain: a burst must not wait for the next poll round.
      for (int k = 0; k < 256; ++k) {
        const ssize_t got = ::read(fds[i].fd, buffer.data(), buffer.size());
        if (got <= 0) break;
        s.forward(i, buffer.data(), static_cast<std::size_t>(got));
      }
    }
    if (s.control.get() >= 0 && (fds[control_index].revents & POLLIN)) {
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const ssize_t got = ::recvfrom(s.control.get(), buffer.data(), 4096, 0,
                                     reinterpret_cast<sockaddr*>(&from), &len);
      if (got > 0) {
        const std::string reply = command(std::string(reinterpret_cast<const char*>(buffer.data()),
                                                      static_cast<std::size_t>(got)));
        (void)::sendto(s.control.get(), reply.data(), reply.size(), 0,
                       reinterpret_cast<const sockaddr*>(&from), len);
      }
    }
  }
}

std::optional<std::string> control(int port, const std::string& command,
                                   std::chrono::milliseconds timeout) {
  const Fd sock(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  if (sock.get() < 0) sys_fail("socket");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::array<char, 65536> buffer{};
  while (std::chrono::steady_clock::now() < deadline) {
    (void)::sendto(sock.get(), command.data(), command.size(), 0,
                   reinterpret_cast<const sockaddr*>(&a), sizeof a);
    pollfd p{sock.get(), POLLIN, 0};
    if (::poll(&p, 1, 100) > 0) {
      const ssize_t got = ::recv(sock.get(), buffer.data(), buffer.size(), 0);
      if (got >= 0) return std::string(buffer.data(), static_cast<std::size_t>(got));
    }
  }
  return std::nullopt;
}

}  // namespace ethoarena::wan
