// Multi-host test: three network namespaces ("hosts") on a Linux bridge, addresses only inside the
// namespaces, one component per namespace, discovery by multicast pinned to each namespace's veth.
// Skipped (with the reason) where namespaces cannot be created, e.g. without CAP_NET_ADMIN.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <random>

#include "ethoarena/testing/process.hpp"

namespace ethoarena::testing {
namespace {
using namespace std::chrono_literals;

constexpr int kDomain = 40;

class ThreeHosts : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "needs root (CAP_NET_ADMIN) to create network namespaces";
    // Unique per run, at most 15 characters for interface names.
    std::random_device rd;
    tag_ = std::to_string(::getpid() % 100000) + std::to_string(rd() % 10);
    bridge_ = "eab" + tag_;
    std::string why;
    if (!Ip({"link", "add", bridge_, "type", "bridge", "mcast_snooping", "0"}, &why)) {
      GTEST_SKIP() << "cannot create a Linux bridge: " << why;
    }
    created_bridge_ = true;
    ASSERT_TRUE(Ip({"link", "set", bridge_, "up"}, &why)) << why;
    for (int i = 0; i < 3; ++i) {
      const std::string ns = "ea" + tag_ + "h" + std::to_string(i);
      const std::string host_end = "eav" + tag_ + std::to_string(i);
      const std::string ns_end = "eai" + tag_ + std::to_string(i);
      if (!Ip({"netns", "add", ns}, &why))
        GTEST_SKIP() << "cannot create network namespaces: " << why;
      namespaces_.push_back(ns);
      ASSERT_TRUE(Ip({"link", "add", host_end, "type", "veth", "peer", "name", ns_end}, &why))
          << why;
      ASSERT_TRUE(Ip({"link", "set", ns_end, "netns", ns}, &why)) << why;
      ASSERT_TRUE(Ip({"link", "set", host_end, "master", bridge_, "up"}, &why)) << why;
      ASSERT_TRUE(
          Ip({"-n", ns, "addr", "add", "10.231.7." + std::to_string(i + 1) + "/24", "dev", ns_end},
             &why))
          << why;
      ASSERT_TRUE(Ip({"-n", ns, "link", "set", ns_end, "up"}, &why)) << why;
      ASSERT_TRUE(Ip({"-n", ns, "link", "set", "lo", "up"}, &why)) << why;
      const auto config = dir_.path() / ("host" + std::to_string(i) + ".xml");
      std::ofstream(config)
          << "<CycloneDDS><Domain Id=\"any\"><General><Interfaces><NetworkInterface name=\""
          << ns_end
          << "\" multicast=\"true\"/></Interfaces></General><Discovery><LeaseDuration>2s"
             "</LeaseDuration></Discovery></Domain></CycloneDDS>\n";
      configs_.push_back("file://" + config.string());
    }
  }

  void TearDown() override {
    processes_.clear();  // SIGKILLs whatever is still running, before its namespace goes
    for (const auto& ns : namespaces_)
      (void)Ip({"netns", "del", ns}, nullptr);  // veths go with them
    if (created_bridge_) (void)Ip({"link", "del", bridge_}, nullptr);
  }

  bool Ip(std::vector<std::string> args, std::string* why) {
    args.insert(args.begin(), "/usr/sbin/ip");
    Process p(std::move(args), {}, dir_.path(), "ip");
    const auto st = p.wait(10s);
    if (st && st->exited && st->code == 0) return true;
    if (why != nullptr) *why = p.err();
    return false;
  }

  Process& StartOn(int host, std::vector<std::string> argv, const std::string& label) {
    argv.insert(argv.begin(),
                {"/usr/sbin/ip", "netns", "exec", namespaces_[static_cast<std::size_t>(host)]});
    processes_.push_back(
        std::make_unique<Process>(std::move(argv),
                                  std::map<std::string, std::string>{
                                      {"CYCLONEDDS_URI", configs_[static_cast<std::size_t>(host)]},
                                      {"ETHOARENA_DOMAIN", std::to_string(kDomain)}},
                                  dir_.path(), label));
    return *processes_.back();
  }

  TempDir dir_;
  std::string tag_;
  std::string bridge_;
  bool created_bridge_ = false;
  std::vector<std::string> namespaces_;
  std::vector<std::string> configs_;
  std::vector<std::unique_ptr<Process>> processes_;
};

TEST_F(ThreeHosts, ComponentsInThreeNamespacesDiscoverEachOtherAndExchangeData) {
  Process& pong = StartOn(0, {Bin("ethoarena-pong")}, "pong");
  Process& ping = StartOn(1,
                          {Bin("ethoarena-ping"), "--rate", "50", "--param", "count=20", "--param",
                           "state_keys=2", "--run-for", "60"},
                          "ping");
  // Host 2 sees both components (heartbeats) and receives ping's state.
  Process& list = StartOn(2,
                          {Bin("ethoarena"), "component", "list", "--timeout", "30", "--wait-for",
                           "ping", "--wait-for", "pong"},
                          "list");
  Process& echo = StartOn(
      2, {Bin("ethoarena"), "topic", "echo", "ethoarena/demo/state", "-n", "2", "--timeout", "30"},
      "echo");
  const auto list_st = list.wait(40s);
  ASSERT_TRUE(list_st);
  EXPECT_EQ(list_st->code, 0) << list.out() << list.err();
  const auto echo_st = echo.wait(40s);
  ASSERT_TRUE(echo_st);
  EXPECT_EQ(echo_st->code, 0) << echo.err();
  EXPECT_NE(echo.out().find(R"("id":"key0")"), std::string::npos) << echo.out();
  // ping (host 1) ↔ pong (host 0): 20 round trips.
  const auto ping_st = ping.wait(60s);
  ASSERT_TRUE(ping_st);
  EXPECT_EQ(ping_st->code, 0) << ping.err();
  EXPECT_NE(ping.out().find("ping: 20 samples"), std::string::npos) << ping.out();
  pong.signal(SIGTERM);
  const auto pong_st = pong.wait(10s);
  ASSERT_TRUE(pong_st);
  EXPECT_EQ(pong_st->code, 0) << pong.err();
}

}  // namespace
}  // namespace ethoarena::testing
