// DDS Security between labs on the WAN test bed (5 ms each way), with real participants
// (ethoarena-lab-agent) in the lab namespaces, certificates from components/framework/security:
// - the arena and brain labs (valid certificates, default roles) exchange poses and commands;
// - a device lab may not write the dog command: its writer is refused, the dog hears none;
// - a participant without security, and one with a certificate from another CA, see no topic
//   and their commands never reach the arena;
// - a lab with an expired certificate cannot even create its participant;
// - a capture on the router link of the brain lab holds no plaintext of the poses' id, while the
//   same capture does show the id of an unsecured pair on another domain (so it would see it).
// And `ethoarena launch FILE --lab NAME` across two secured labs (LabLaunch.*).
// Domains 202 (secured) and 203 (the unsecured pair).
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>

#include "ethoarena/launch/labs.hpp"
#include "lab_bed.hpp"
#include "sst_labs.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class LabSecurity : public ::testing::Test {
 protected:
  void SetUp() override {
    bed_.emplace("ea-lab-sec", std::vector<std::string>{"arena", "brain", "devices"},
                 "delay=5ms,jitter=1ms", dir_.path(), 7083, 7);
    if (!bed_->ok()) GTEST_SKIP() << bed_->error();
    make_lab_pki(dir_.path() / "pki");
    deployment_.max_participants = 10;
    for (const auto& l : bed_->labs())
      deployment_.labs.push_back(launch::LabSpec{.name = l.name,
                                                 .address = l.address,
                                                 .interface = "wan0",
                                                 .roles = {},
                                                 .components = {},
                                                 .where = {}});
  }

  // A Cyclone configuration file for a participant in `lab` with the certificates of `pki_lab`
  // in `pki` (empty: no security).
  fs::path config(const std::string& lab, const fs::path& pki, const std::string& pki_lab) {
    const fs::path file =
        dir_.path() / (lab + "-" + pki_lab + "-" + std::to_string(++configs_) + ".xml");
    std::ofstream(file) << launch::cyclone_lab_config(
        deployment_, *deployment_.lab(lab),
        pki.empty() ? std::string() : security::cyclone_security_xml(pki, pki_lab));
    return file;
  }

  std::unique_ptr<Process> agent(const std::string& lab, const fs::path& cfg, int domain,
                                 std::vector<std::string> args, const std::string& label) {
    std::vector<std::string> argv{"/usr/sbin/ip",
                                  "netns",
                                  "exec",
                                  bed_->lab(lab).netns,
                                  Bin("ethoarena-lab-agent"),
                                  "--domain",
                                  std::to_string(domain)};
    argv.insert(argv.end(), args.begin(), args.end());
    return std::make_unique<Process>(
        argv, std::map<std::string, std::string>{{"CYCLONEDDS_URI", "file://" + cfg.string()}},
        dir_.path(), label);
  }

  static nlohmann::json result(Process& p) {
    EXPECT_TRUE(p.wait(60s)) << p.output();
    EXPECT_EQ(p.exit_code(), 0) << p.output();
    try {
      return nlohmann::json::parse(p.out());
    } catch (const std::exception&) {
      ADD_FAILURE() << "no JSON from the agent: " << p.output();
      return {};
    }
  }

  TempDir dir_;
  std::optional<LabBed> bed_;
  launch::Deployment deployment_;
  int configs_ = 0;
};

TEST_F(LabSecurity, OnlyCertifiedAndPermittedLabsTakePart) {
  const fs::path pki = dir_.path() / "pki";
  // A second authority, whose "devices" certificate and permissions may do everything.
  const fs::path other = dir_.path() / "other";
  security::init_authority(other);
  security::add_lab(other,
                    security::LabRequest{.name = "devices", .may_write = {"*"}, .may_read = {"*"}});
  // Capture the brain lab's link for the whole exchange.
  const fs::path pcap = dir_.path() / "brain.pcap";
  Process capture({"/usr/sbin/ip", "netns", "exec", bed_->lab("brain").netns, "/usr/bin/tcpdump",
                   "-i", "wan0", "-U", "-s", "0", "-w", pcap.string(), "udp"},
                  {}, dir_.path(), "tcpdump");
  const std::vector<std::string> run{"--seconds", "8"};
  const auto with = [&](std::vector<std::string> a) {
    a.insert(a.end(), run.begin(), run.end());
    return a;
  };
  auto arena = agent("arena", config("arena", pki, "arena"), 202,
                     with({"--write-pose", "zebra-pose-42", "--read-commands"}), "arena");
  auto brain = agent("brain", config("brain", pki, "brain"), 202,
                     with({"--write-command", "brain-cmd", "--read-poses"}), "brain");
  auto device = agent("devices", config("devices", pki, "devices"), 202,
                      with({"--write-command", "device-cmd", "--read-poses"}), "device");
  auto plain = agent("devices", config("devices", {}, ""), 202,
                     with({"--write-command", "plain-cmd", "--read-poses"}), "plain");
  auto foreign = agent("devices", config("devices", other, "devices"), 202,
                       with({"--write-command", "foreign-cmd", "--read-poses"}), "foreign");
  // An unsecured pair on domain 203 between the same two labs: the capture's positive control.
  auto open_writer = agent("arena", config("arena", {}, ""), 203,
                           with({"--write-pose", "open-pose-77"}), "open_writer");
  auto open_reader =
      agent("brain", config("brain", {}, ""), 203, with({"--read-poses"}), "open_reader");

  const auto a = result(*arena);
  const auto b = result(*brain);
  const auto d = result(*device);
  const auto p = result(*plain);
  const auto f = result(*foreign);
  (void)result(*open_writer);
  const auto o = result(*open_reader);
  capture.signal(SIGINT);
  ASSERT_TRUE(capture.wait(10s));

  // Certified labs within their roles talk.
  EXPECT_GT(b["poses"].value("zebra-pose-42", 0), 10) << b.dump();
  EXPECT_GT(a["commands"].value("brain-cmd", 0), 10) << a.dump();
  // The device lab may read the world's poses but may not drive the dog.
  EXPECT_GT(d["poses"].value("zebra-pose-42", 0), 10) << d.dump();
  EXPECT_EQ(d.value("command_writer", "").rfind("refused", 0), 0U) << d.dump();
  // No certificate, or one from another CA: sees nothing, injects nothing.
  EXPECT_EQ(p["poses"].size(), 0U) << p.dump();
  EXPECT_EQ(f["poses"].size(), 0U) << f.dump();
  EXPECT_EQ(a["commands"].size(), 1U) << a.dump();  // only the brain's
  // On the wire: the unsecured id is there in plain text, the secured one is not.
  EXPECT_GT(o["poses"].value("open-pose-77", 0), 10) << o.dump();
  const std::string wire = read_file(pcap);
  EXPECT_GT(wire.size(), 10000U);
  EXPECT_NE(wire.find("open-pose-77"), std::string::npos);
  EXPECT_EQ(wire.find("zebra-pose-42"), std::string::npos);
  EXPECT_EQ(wire.find("brain-cmd"), std::string::npos);
}

TEST_F(LabSecurity, ExpiredCertificateIsRefused) {
  const fs::path pki = dir_.path() / "pki";
  security::add_lab(
      pki, security::LabRequest{.name = "late",
                                .may_write = security::role_writes(launch::LabRole::kDevice),
                                .may_read = {"ethoarena/*"},
                                .validity = {.not_before = -std::chrono::hours(48),
                                             .not_after = -std::chrono::hours(1)}});
  auto late = agent("devices", config("devices", pki, "late"), 202,
                    {"--read-poses", "--seconds", "1"}, "late");
  ASSERT_TRUE(late->wait(30s));
  EXPECT_EQ(late->exit_code(), 4) << late->output();
  EXPECT_NE(late->err().find("expired"), std::string::npos) << late->err();
}

}  // namespace
}  // namespace ethoarena::testing

namespace ethoarena::testing {
namespace {

// `ethoarena launch FILE --lab NAME` on each of two lab hosts: each starts only its own
// component, on the lab's secured unicast configuration, and says when the other lab is there;
// ping (lab b) measures 100 samples (5 s: heartbeats come once a second) from pong (lab a)
// across the router. Domain 202.
TEST(LabLaunch, EachLabStartsItsOwnComponentsAndHearsTheOther) {
  const TempDir dir;
  LabBed bed("ea-lab-ll", {"a", "b"}, "delay=5ms,jitter=1ms,loss=2%", dir.path(), 7085, 9);
  if (!bed.ok()) GTEST_SKIP() << bed.error();
  security::init_authority(dir.path() / "security");
  for (const char* lab : {"a", "b"})
    security::add_lab(dir.path() / "security",
                      security::LabRequest{.name = lab,
                                           .may_write = {"ethoarena/heartbeat", "ethoarena/demo/*"},
                                           .may_read = {"ethoarena/*"}});
  const auto file = dir.path() / "pingpong.yaml";
  std::ofstream(file)
      << "domain: 202\ncomponents:\n"
         "  - {name: pong, binary: ethoarena-pong}\n"
         "  - {name: ping, binary: ethoarena-ping, params: {count: 100}, wait: true}\n"
         "labs:\n"
         "  a: {address: 10.78.0.1, interface: wan0, components: [pong]}\n"
         "  b: {address: 10.78.0.2, interface: wan0, components: [ping]}\n"
         "security: true\n";
  const auto lab = [&](const std::string& name) {
    return std::make_unique<Process>(
        std::vector<std::string>{"/usr/sbin/ip", "netns", "exec", bed.lab(name).netns,
                                 Bin("ethoarena"), "launch", file.string(), "--lab", name},
        std::map<std::string, std::string>{}, dir.path(), "lab-" + name);
  };
  auto a = lab("a");
  auto b = lab("b");
  ASSERT_TRUE(b->wait(std::chrono::seconds(60))) << b->output();
  EXPECT_EQ(b->exit_code(), 0) << b->output();
  EXPECT_NE(b->err().find("launch: lab 'a' is here"), std::string::npos) << b->err();
  EXPECT_NE(b->output().find("ping: 100 samples"), std::string::npos) << b->output();
  EXPECT_EQ(b->output().find("started 'pong'"), std::string::npos);  // only its own component
  (void)a->stop(std::chrono::seconds(10));
  EXPECT_NE(a->err().find("launch: lab 'b' is here"), std::string::npos) << a->err();
  EXPECT_EQ(a->output().find("started 'ping'"), std::string::npos);
}

}  // namespace
}  // namespace ethoarena::testing
