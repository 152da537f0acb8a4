// ethoarena-wan-router: the user-space WAN impairment router of the labs test bed
// (docs/labs.md, "The WAN test bed"). Usage:
//   ethoarena-wan-router --link arena:ea-lab-arena:10.78.0.1/24 --link brain:…
//       [--impair delay=20ms,jitter=5ms,loss=2%] [--seed N] [--control-port P]
//   ethoarena-wan-router ctl PORT COMMAND…     (ping, stats, cut LAB, heal LAB, set LAB|* SPEC)
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "ethoarena/wan/router.hpp"

namespace {

constexpr int kUsage = 2;

int usage(const char* message) {
  std::fprintf(stderr,
               "ethoarena-wan-router: %s\n"
               "usage: ethoarena-wan-router --link NAME:NETNS:ADDR/PREFIX --link … [--impair SPEC]"
               " [--seed N] [--control-port P]\n"
               "       ethoarena-wan-router ctl PORT COMMAND…\n",
               message);
  return kUsage;
}

bool whole_number(const std::string& s, long long lo, long long hi, long long& out) {
  if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string::npos)
    return false;
  out = std::stoll(s);
  return out >= lo && out <= hi;
}

int ctl(int argc, char** argv) {
  long long port = 0;
  if (argc < 4 || !whole_number(argv[2], 1, 65535, port)) return usage("ctl PORT COMMAND…");
  std::string command;
  for (int i = 3; i < argc; ++i)
    command += (i > 3 ? " " : "") + std::string(argv[i]);
  const auto reply =
      ethoarena::wan::control(static_cast<int>(port), command, std::chrono::seconds(5));
  if (!reply) {
    std::fprintf(stderr, "ethoarena-wan-router: no answer on 127.0.0.1:%lld\n", port);
    return 1;
  }
  std::printf("%s\n", reply->c_str());
  return reply->rfind("error:", 0) == 0 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ethoarena::wan;
  if (argc > 1 && std::string(argv[1]) == "ctl") return ctl(argc, argv);
  RouterOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::printf(
          "ethoarena-wan-router: joins lab network namespaces through TUN devices and forwards\n"
          "IPv4 between them with delay, jitter, loss, reordering and duplication per packet.\n"
          "  --link NAME:NETNS:ADDR/PREFIX   a lab: TUN 'wan0' in /var/run/netns/NETNS with ADDR\n"
          "  --impair SPEC    delay=20ms,jitter=5ms,loss=2%%,reorder=0,duplicate=0 (one way)\n"
          "  --seed N         seed of the impairment model (default 1)\n"
          "  --control-port P UDP control socket on 127.0.0.1:P (ping, stats, cut, heal, set)\n"
          "  ctl PORT CMD…    send a control command and print the answer\n");
      return 0;
    }
    if (i + 1 >= argc) return usage(("missing value after " + arg).c_str());
    const std::string value = argv[++i];
    if (arg == "--link") {
      std::string error;
      auto link = parse_link(value, error);
      if (!link) return usage(error.c_str());
      options.links.push_back(*link);
    } else if (arg == "--impair") {
      auto parsed = parse_impairment(value, options.impairment);
      if (!parsed.value) return usage(parsed.error.c_str());
      options.impairment = *parsed.value;
    } else if (arg == "--seed") {
      long long seed = 0;
      if (!whole_number(value, 0, 999999999999999999LL, seed)) return usage("bad --seed");
      options.seed = static_cast<std::uint64_t>(seed);
    } else if (arg == "--control-port") {
      long long port = 0;
      if (!whole_number(value, 1, 65535, port)) return usage("--control-port must be 1..65535");
      options.control_port = static_cast<int>(port);
    } else {
      return usage(("unknown option " + arg).c_str());
    }
  }
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigprocmask(SIG_BLOCK, &signals, nullptr);
  const int sfd = signalfd(-1, &signals, SFD_CLOEXEC);
  try {
    Router router(options);
    std::fprintf(stderr, "wan-router: %zu labs, %s, ready\n", options.links.size(),
                 to_string(options.impairment).c_str());
    router.run(sfd);
    std::fprintf(stderr, "wan-router: %s\n", router.stats().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ethoarena-wan-router: %s\n", e.what());
    return 74;
  }
  ::close(sfd);
  return 0;
}
