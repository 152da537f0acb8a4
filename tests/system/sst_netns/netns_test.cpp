#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "sst_test_support.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;

bool sh(const std::string& command) {
  return std::system((command + " >/dev/null 2>&1").c_str()) == 0;
}

// Three namespaces ("hosts") on one Linux bridge that lives in a fourth namespace, so nothing
// touches the machine's own interfaces. Torn down in the destructor.
class Hosts {
 public:
  static constexpr const char* kNames[] = {"ea-sst-brain", "ea-sst-arena", "ea-sst-dev"};
  Hosts() {
    teardown();
    ok_ = sh("ip netns add ea-sst-br") && sh("ip -n ea-sst-br link add br0 type bridge") &&
          sh("ip -n ea-sst-br link set br0 type bridge mcast_snooping 0") &&
          sh("ip -n ea-sst-br link set br0 up");
    for (int i = 0; ok_ && i < 3; ++i) {
      const std::string ns = kNames[i];
      // (std::string("p") += …: GCC 12 warns falsely about "p" + std::to_string(i), -Wrestrict)
      const std::string peer = std::string("p") += std::to_string(i);
      ok_ = sh("ip netns add " + ns) && sh("ip -n " + ns + " link set lo up") &&
            sh("ip -n " + ns + " link add eth1 type veth peer name " + peer + " netns ea-sst-br") &&
            sh("ip -n ea-sst-br link set " + peer + " master br0") &&
            sh("ip -n ea-sst-br link set " + peer + " up") &&
            sh("ip -n " + ns + " addr add 10.77.0." + std::to_string(i + 1) + "/24 dev eth1") &&
            sh("ip -n " + ns + " link set eth1 up");
    }
  }
  ~Hosts() { teardown(); }
  Hosts(const Hosts&) = delete;
  Hosts& operator=(const Hosts&) = delete;
  [[nodiscard]] bool ok() const noexcept { return ok_; }

 private:
  static void teardown() {
    for (const char* n : kNames)
      sh(std::string("ip netns del ") + n);
    sh("ip netns del ea-sst-br");
  }
  bool ok_ = false;
};

TEST(SstNetns, ThreeHostsGiveTheLoopbackReport) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root (CAP_NET_ADMIN) to create network namespaces";
  const Hosts hosts;
  if (!hosts.ok()) GTEST_SKIP() << "cannot create network namespaces/veth/bridge here";
  const fs::path dir = fresh_dir("netns");
  cli::DistributedSstOptions o = standard_options(70, dir / "netns");
  o.scene.seed = 2;
  o.frames = false;
  o.frame_rate = 0;
  o.netns = {{"dog_brain", "ea-sst-brain"}, {"arena", "ea-sst-arena"},
             {"observer", "ea-sst-arena"},  {"owner", "ea-sst-dev"},
             {"stranger", "ea-sst-dev"},    {"toy", "ea-sst-dev"}};
  const fs::path config =
      fs::path(ETHOARENA_SOURCE_DIR) / "tests" / "system" / "sst_netns" / "netns.xml";
  for (const auto& [name, ns] : o.netns)
    o.dds_config[name] = config;
  const auto result = cli::run_distributed_sst(o);
  ASSERT_EQ(result.exit_code, 0) << (result.failures.empty() ? "" : result.failures.front());

  EXPECT_EQ(read_file(dir / "netns" / "report.json"), in_process_report(o, dir / "inprocess"));
}

}  // namespace
}  // namespace ethoarena::testing
