// The one default DDS configuration (deploy/cyclonedds/loopback.xml, used when CYCLONEDDS_URI is
// not set) and the domain of `ethoarena sst run`. Each test moves itself into a private network
// namespace (unshare(2): root only, else skipped) holding lo and a veth pair with a multicast
// address, 10.213.0.1: the interface Cyclone's built-in default would pick. Domains 160–163.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "ethoarena/testing/process.hpp"

namespace ethoarena {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::Bin;
using testing::Process;
using testing::ReadFile;
using testing::TempDir;

constexpr const char* kVethAddress = "10.213.0.1";

// Runs a command (for `ip`), true when it exited with 0.
bool RunIp(const std::vector<std::string>& argv, const fs::path& log_dir) {
  Process p(argv, {}, log_dir, "ip");
  const auto s = p.wait(10s);
  return s && s->exited && s->code == 0;
}

// The local IPv4 addresses of the UDP sockets `pid` holds (from /proc/PID/fd and /proc/net/udp).
std::vector<std::string> UdpAddresses(pid_t pid) {
  std::set<std::string> inodes;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    const auto target = fs::read_symlink(e.path(), ec).string();
    if (target.rfind("socket:[", 0) == 0) inodes.insert(target.substr(8, target.size() - 9));
  }
  std::vector<std::string> out;
  std::istringstream table(ReadFile("/proc/net/udp"));
  std::string line;
  std::getline(table, line);  // header
  while (std::getline(table, line)) {
    std::istringstream f(line);
    std::string sl, local, remote, st, queues, tr, retr, uid, timeout, inode;
    f >> sl >> local >> remote >> st >> queues >> tr >> retr >> uid >> timeout >> inode;
    if (inodes.count(inode) == 0) continue;
    in_addr a{};
    a.s_addr = static_cast<in_addr_t>(std::stoul(local.substr(0, 8), nullptr, 16));
    out.emplace_back(inet_ntoa(a));
  }
  return out;
}

class DdsDefaults : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::unshare(CLONE_NEWNET) != 0) GTEST_SKIP() << "needs root for a private network namespace";
    ASSERT_TRUE(RunIp({"/usr/sbin/ip", "link", "set", "lo", "up"}, dir_.path()));
    ASSERT_TRUE(RunIp({"/usr/sbin/ip", "link", "add", "ea0", "type", "veth", "peer", "name", "ea1"},
                      dir_.path()));
    ASSERT_TRUE(
        RunIp({"/usr/sbin/ip", "addr", "add", std::string(kVethAddress) + "/24", "dev", "ea0"},
              dir_.path()));
    ASSERT_TRUE(RunIp({"/usr/sbin/ip", "link", "set", "ea0", "up"}, dir_.path()));
    ASSERT_TRUE(RunIp({"/usr/sbin/ip", "link", "set", "ea1", "up"}, dir_.path()));
  }
  // No CYCLONEDDS_URI (empty counts as unset), so the default configuration applies.
  static std::map<std::string, std::string> NoUri(int domain) {
    return {{"CYCLONEDDS_URI", ""}, {"ETHOARENA_DOMAIN", std::to_string(domain)}};
  }
  TempDir dir_;
};

TEST_F(DdsDefaults, ComponentWithoutCycloneUriUsesOnlyLoopback) {
  Process pong({Bin("ethoarena-pong"), "--name", "pong"}, NoUri(160), dir_.path(), "pong");
  // Cyclone opens its transmit socket on the configured interface's address; wait for it.
  std::vector<std::string> addrs;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (std::chrono::steady_clock::now() < deadline && pong.running()) {
    addrs = UdpAddresses(pong.pid());
    if (std::find(addrs.begin(), addrs.end(), "127.0.0.1") != addrs.end()) break;
    std::this_thread::sleep_for(20ms);  // polling /proc: there is no event to wait on
  }
  ASSERT_TRUE(pong.running()) << pong.output();
  EXPECT_NE(std::find(addrs.begin(), addrs.end(), "127.0.0.1"), addrs.end())
      << "no socket on 127.0.0.1: the default loopback configuration was not used";
  for (const auto& a : addrs) {
    EXPECT_NE(a, kVethAddress) << "a socket is bound to the veth: Cyclone's built-in default";
    // Cyclone DDS 0.10 binds its receive sockets to the wildcard address whatever the config
    // (docs/distributed.md, "DDS configuration"); every other socket is on the named interface.
    EXPECT_TRUE(a == "127.0.0.1" || a == "0.0.0.0") << a;
  }
}

TEST_F(DdsDefaults, TopicListWithoutCycloneUriSeesALaunchedComponent) {
  // A launched run names deploy/cyclonedds/loopback.xml, as deploy/launch/sst.yaml does.
  const fs::path file = dir_.path() / "pong.yaml";
  std::ofstream(file) << "domain: 161\ndds_config: " << ETHOARENA_SOURCE_DIR
                      << "/deploy/cyclonedds/loopback.xml\ncomponents:\n"
                         "  - name: pong\n    binary: ethoarena-pong\n";
  Process launch({Bin("ethoarena"), "launch", file.string()}, {}, dir_.path(), "launch");
  Process list({Bin("ethoarena"), "topic", "list", "--timeout", "10", "--json"}, NoUri(161),
               dir_.path(), "list");
  const auto s = list.wait(30s);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->code, 0) << list.output() << launch.output();
  EXPECT_NE(list.out().find("ethoarena/demo/ping"), std::string::npos) << list.output();
  EXPECT_TRUE(launch.running()) << launch.output();
}

class SstRunDomain : public DdsDefaults {
 protected:
  // A launch directory whose sst.yaml starts one probe that records the domain it was given.
  void SetUp() override {
    DdsDefaults::SetUp();
    if (IsSkipped()) return;
    const fs::path probe = dir_.path() / "probe";
    std::ofstream(probe) << "#!/bin/sh\n"
                            "[ \"$1\" = --describe ] && { echo '{\"parameters\": {}}'; exit 0; }\n"
                            "echo \"$ETHOARENA_DOMAIN\" > \"$(dirname \"$0\")/domain\"\n";
    fs::permissions(probe, fs::perms::owner_all);
    std::ofstream(dir_.path() / "sst.yaml") << "launch: sst\ncomponents:\n"
                                               "  - name: probe\n    binary: ./probe\n";
  }
  // `ethoarena sst run` with `env` and `args`; the domain the probe saw.
  std::string DomainOfRun(std::map<std::string, std::string> env, std::vector<std::string> args) {
    env["ETHOARENA_LAUNCH_DIR"] = dir_.path().string();
    std::vector<std::string> argv = {Bin("ethoarena"), "sst", "run", "--out",
                                     (dir_.path() / "out").string()};
    argv.insert(argv.end(), args.begin(), args.end());
    Process run(argv, env, dir_.path(), "sst");
    const auto s = run.wait(60s);
    EXPECT_TRUE(s.has_value()) << "sst run did not end";
    last_output_ = run.output();
    std::string domain = ReadFile(dir_.path() / "domain");
    while (!domain.empty() && domain.back() == '\n')
      domain.pop_back();
    fs::remove(dir_.path() / "domain");
    return domain;
  }
  std::string last_output_;
};

TEST_F(SstRunDomain, EthoarenaDomainIsTheRunsDomain) {
  EXPECT_EQ(DomainOfRun({{"ETHOARENA_DOMAIN", "162"}}, {}), "162") << last_output_;
  EXPECT_NE(last_output_.find("on DDS domain 162"), std::string::npos) << last_output_;
}

TEST_F(SstRunDomain, DomainOptionOverridesEthoarenaDomain) {
  EXPECT_EQ(DomainOfRun({{"ETHOARENA_DOMAIN", "162"}}, {"--domain", "163"}), "163") << last_output_;
}

TEST_F(SstRunDomain, WithoutEthoarenaDomainTheRunGetsAPrivateDomain) {
  const std::string domain = DomainOfRun({{"ETHOARENA_DOMAIN", ""}}, {});
  ASSERT_FALSE(domain.empty()) << last_output_;
  EXPECT_GE(std::stoi(domain), 200);
  EXPECT_LE(std::stoi(domain), 231);
}

}  // namespace
}  // namespace ethoarena
