#pragma once
/// @file
/// The user-space WAN router of the labs test bed (docs/labs.md, "The WAN test bed"): one TUN
/// device per lab, created inside that lab's network namespace and given the lab's address; IPv4
/// packets read from one lab's device are forwarded to the device of the lab that holds their
/// destination address (multicast and broadcast: to every other lab) through the impairment model
/// of that ordered pair of labs (delay, jitter, loss, reordering, duplication, cut).
///
/// It is controlled by text datagrams on a UDP socket bound to 127.0.0.1:PORT in the router's own
/// namespace (`ethoarena-wan-router ctl PORT COMMAND`):
///   ping                    → "pong"
///   cut LAB | heal LAB      → both directions between LAB and every other lab
///   set LAB|* IMPAIRMENT    → e.g. "set * delay=20ms,jitter=5ms,loss=2%"
///   stats                   → one line per ordered pair and a totals line (JSON object)
/// SIGINT/SIGTERM end it (it prints the counters on stderr first).
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/wan/impairment.hpp"

namespace ethoarena::wan {

struct LinkSpec {
  std::string name;     ///< the lab
  std::string netns;    ///< the lab's named network namespace (/var/run/netns/NAME)
  std::string address;  ///< IPv4 address of the lab on its TUN device
  int prefix = 24;      ///< its prefix length
  std::string device = "wan0";
};

struct RouterOptions {
  std::vector<LinkSpec> links;
  Impairment impairment;  ///< the initial impairment of every ordered pair
  std::uint64_t seed = 1;
  int control_port = 0;  ///< UDP port on 127.0.0.1 (0: none)
  int mtu = 1500;
};

/// Parses "NAME:NETNS:A.B.C.D/PREFIX". Returns the error text in `error` on bad input.
[[nodiscard]] std::optional<LinkSpec> parse_link(const std::string& text, std::string& error);

class Router {
 public:
  /// Creates and configures every TUN device and the control socket; throws std::runtime_error
  /// with the reason (e.g. "cannot open /var/run/netns/x: No such file or directory").
  explicit Router(RouterOptions options);
  ~Router();
  Router(const Router&) = delete;
  Router& operator=(const Router&) = delete;

  /// Forwards until SIGINT/SIGTERM (blocked by the caller and passed as a signalfd).
  void run(int signal_fd);
  /// The counters as JSON (what `stats` answers).
  [[nodiscard]] std::string stats() const;
  /// Handles one control command; returns the reply.
  std::string command(const std::string& text);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// `ctl PORT COMMAND`: sends COMMAND to a router's control socket on 127.0.0.1:PORT and prints
/// the reply; resends every 100 ms until a reply comes or `timeout` passes. Returns the reply,
/// or nullopt on timeout.
[[nodiscard]] std::optional<std::string> control(int port, const std::string& command,
                                                 std::chrono::milliseconds timeout);

}  // namespace ethoarena::wan
