// The WAN router of the labs test bed, measured from the outside with real UDP sockets in two lab
// namespaces: the round trip takes twice the configured one-way delay (never less than the jitter
// band allows), the packets it drops are exactly the ones its loss counters report, reordering
// and duplication really happen on the wire, and a cut link carries nothing until it is healed.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>
#include <vector>

#include "lab_bed.hpp"

namespace ethoarena::testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

int udp_socket(const std::string& netns, const std::string& address, int port) {
  int fd = -1;
  in_netns(netns, [&] {
    fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    ::inet_pton(AF_INET, address.c_str(), &a.sin_addr);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0)
      throw std::runtime_error("bind " + address);
  });
  return fd;
}

// Echoes every datagram back to its sender until stopped.
class Echo {
 public:
  explicit Echo(int fd) : fd_(fd), thread_([this] { loop(); }) {}
  ~Echo() {
    stop_ = true;
    thread_.join();
    ::close(fd_);
  }
  Echo(const Echo&) = delete;
  Echo& operator=(const Echo&) = delete;

 private:
  void loop() {
    char buf[2048];
    while (!stop_) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const ssize_t n =
          ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
      if (n > 0)
        (void)::sendto(fd_, buf, static_cast<std::size_t>(n), 0, reinterpret_cast<sockaddr*>(&from),
                       len);
    }
  }
  int fd_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

struct Probe {
  std::vector<double> rtt_ms;      // per reply, in arrival order
  std::vector<std::uint32_t> seq;  // per reply, in arrival order
};

// Sends `count` numbered datagrams from `fd` to `to`, one every `gap`, and collects the replies
// until `settle` after the last one was sent.
Probe probe(int fd, const std::string& to, int count, std::chrono::microseconds gap,
            std::chrono::milliseconds settle = 400ms) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(9000);
  ::inet_pton(AF_INET, to.c_str(), &a.sin_addr);
  std::vector<Clock::time_point> sent(static_cast<std::size_t>(count));
  Probe out;
  const auto receive_until = [&](Clock::time_point until) {
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
      pollfd p{fd, POLLIN, 0};
      if (left.count() < 0 || ::poll(&p, 1, static_cast<int>(left.count()) + 1) <= 0) return;
      std::uint32_t seq = 0;
      if (::recv(fd, &seq, sizeof seq, 0) != sizeof seq || seq >= sent.size()) continue;
      out.seq.push_back(seq);
      out.rtt_ms.push_back(
          std::chrono::duration<double, std::milli>(Clock::now() - sent[seq]).count());
    }
  };
  for (std::uint32_t k = 0; k < static_cast<std::uint32_t>(count); ++k) {
    sent[k] = Clock::now();
    (void)::sendto(fd, &k, sizeof k, 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
    receive_until(sent[k] + gap);
  }
  receive_until(Clock::now() + settle);
  return out;
}

nlohmann::json stats(LabBed& bed) {
  const auto s = bed.ctl("stats");
  return s ? nlohmann::json::parse(*s) : nlohmann::json{};
}

nlohmann::json pair(const nlohmann::json& stats, const std::string& from, const std::string& to) {
  for (const auto& p : stats.at("pairs"))
    if (p.at("from") == from && p.at("to") == to) return p;
  return {};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

TEST(WanRouter, RoundTripIsTwiceTheDelayAndLossIsWhatItCounts) {
  const TempDir logs;
  LabBed bed("ea-wan-rt", {"a", "b"}, "delay=20ms,jitter=5ms,loss=10%", logs.path(), 7071, 11);
  if (!bed.ok()) GTEST_SKIP() << bed.error();
  const int client = udp_socket(bed.lab("a").netns, bed.lab("a").address, 0);
  const Echo echo(udp_socket(bed.lab("b").netns, bed.lab("b").address, 9000));
  const int n = 400;
  const Probe p = probe(client, bed.lab("b").address, n, 2ms);
  ::close(client);
  // Every round trip crosses the router twice: at least 2 × (20 − 5) ms.
  ASSERT_FALSE(p.rtt_ms.empty());
  EXPECT_GE(*std::min_element(p.rtt_ms.begin(), p.rtt_ms.end()), 30.0);
  const double m = median(p.rtt_ms);
  EXPECT_GE(m, 38.0);
  EXPECT_LT(m, 90.0);  // generous: 2 × 20 ms plus scheduling on a loaded 2-core machine
  std::printf("UDP RTT through the router (delay 20 ms ±5 ms each way): median %.1f ms over %zu\n",
              m, p.rtt_ms.size());
  // What did not come back is exactly what the router says it dropped, on the way there or back.
  const auto s = stats(bed);
  const auto ab = pair(s, "a", "b");
  const auto ba = pair(s, "b", "a");
  EXPECT_EQ(ab.at("received").get<int>(), n);
  EXPECT_EQ(ab.at("sent").get<int>(), ba.at("received").get<int>());
  EXPECT_EQ(static_cast<int>(p.rtt_ms.size()),
            n - ab.at("lost").get<int>() - ba.at("lost").get<int>());
  // 10 % each way: about 19 % of the round trips fail.
  EXPECT_GT(n - static_cast<int>(p.rtt_ms.size()), n / 10);
  EXPECT_LT(n - static_cast<int>(p.rtt_ms.size()), n * 3 / 10);
}

TEST(WanRouter, ReordersDuplicatesAndCutsAtRuntime) {
  const TempDir logs;
  LabBed bed("ea-wan-rd", {"a", "b"}, "delay=5ms,jitter=4ms", logs.path(), 7072, 3);
  if (!bed.ok()) GTEST_SKIP() << bed.error();
  const int client = udp_socket(bed.lab("a").netns, bed.lab("a").address, 0);
  const Echo echo(udp_socket(bed.lab("b").netns, bed.lab("b").address, 9000));
  // In order without reordering, whatever the jitter.
  Probe p = probe(client, bed.lab("b").address, 200, 500us, 100ms);
  EXPECT_EQ(p.seq.size(), 200U);
  EXPECT_TRUE(std::is_sorted(p.seq.begin(), p.seq.end()));
  // Changed at runtime: half the packets may overtake, a fifth is sent twice.
  ASSERT_EQ(bed.ctl("set * reorder=50%,duplicate=20%").value_or(""), "ok");
  p = probe(client, bed.lab("b").address, 200, 500us, 100ms);
  EXPECT_FALSE(std::is_sorted(p.seq.begin(), p.seq.end()));
  EXPECT_GT(p.seq.size(), 200U);  // duplicates came back
  EXPECT_EQ(std::set<std::uint32_t>(p.seq.begin(), p.seq.end()).size(), 200U);
  // Cut: nothing crosses; healed: everything does again.
  ASSERT_EQ(bed.ctl("set * reorder=0,duplicate=0").value_or(""), "ok");
  ASSERT_EQ(bed.ctl("cut b").value_or(""), "ok");
  p = probe(client, bed.lab("b").address, 50, 1ms, 100ms);
  EXPECT_TRUE(p.seq.empty());
  EXPECT_EQ(pair(stats(bed), "a", "b").at("cut").get<int>(), 50);
  ASSERT_EQ(bed.ctl("heal b").value_or(""), "ok");
  p = probe(client, bed.lab("b").address, 50, 1ms, 100ms);
  EXPECT_EQ(p.seq.size(), 50U);
  EXPECT_EQ(bed.ctl("cut nowhere").value_or(""), "error: unknown lab 'nowhere'");
  ::close(client);
}

}  // namespace
}  // namespace ethoarena::testing
