// Labs in a launch file (docs/labs.md): the `labs:` section is parsed with located errors, gives
// each lab a unicast Cyclone DDS configuration and its ports, `--lab` keeps only that lab's
// components, `--check` checks the deployment (certificates included); and the security tooling
// (components/framework/security) issues certificates and signed documents that check — and
// refuses expired or foreign ones. No DDS traffic (the system tests in tests/system/labs do that).
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/launch/launch_file.hpp"
#include "ethoarena/security/documents.hpp"
#include "ethoarena/security/pki.hpp"
#include "ethoarena/testing/process.hpp"

namespace ethoarena::launch {
namespace {
using testing::Bin;
using testing::Process;
using testing::TempDir;
namespace fs = std::filesystem;

const char* const kComponents = R"(domain: 201
components:
  - {name: arena, binary: ethoarena-arena}
  - {name: observer, binary: ethoarena-observer}
  - {name: dog_brain, binary: ethoarena-dog-brain}
  - {name: owner, binary: ethoarena-cyberdevice}
)";

ParseOptions Unresolved() {
  ParseOptions o;
  o.resolve_binaries = false;
  o.check_parameters = false;
  return o;
}

LaunchSpec Parse(const std::string& labs) {
  return parse_launch_text(kComponents + labs, "labs.yaml", Unresolved());
}

const char* const kThreeLabs = R"(labs:
  arena: {address: 10.78.0.1, role: [arena, observer], components: [arena, observer]}
  brain: {address: 10.78.0.2, interface: wan0, role: brain, components: [dog_brain]}
  devices: {address: 10.78.0.3, role: device, components: [owner]}
)";

TEST(LaunchLabs, ParsesLabsAndGivesEachAUnicastConfig) {
  const LaunchSpec spec = Parse(kThreeLabs);
  ASSERT_TRUE(spec.deployment);
  const Deployment& d = *spec.deployment;
  ASSERT_EQ(d.labs.size(), 3U);
  EXPECT_EQ(d.labs[0].name, "arena");
  EXPECT_EQ(d.labs[0].roles, (std::vector<LabRole>{LabRole::kArena, LabRole::kObserver}));
  EXPECT_EQ(d.labs[1].interface, "wan0");
  EXPECT_EQ(d.lab_of("owner")->name, "devices");
  EXPECT_FALSE(d.security);
  // Two components in the largest lab + room for the launcher and tools.
  EXPECT_EQ(d.max_participants, 2 + kMinParticipantsPerLab);
  // Cyclone's port rule: 7400 + 250 × 201 = 57650; unicast discovery +10, data +11 + 2i.
  const PortRange ports = lab_ports(201, d);
  EXPECT_EQ(ports.first, 57660);
  EXPECT_EQ(ports.last, 57650 + 11 + 2 * 9);
  const std::string xml = cyclone_lab_config(d, d.labs[1]);
  EXPECT_NE(xml.find("<NetworkInterface name=\"wan0\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  EXPECT_NE(xml.find("<ParticipantIndex>auto</ParticipantIndex>"), std::string::npos);
  EXPECT_NE(xml.find("<MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>"), std::string::npos);
  // Loss repair across labs: heartbeats every 20 ms, NackDelay 10 ms (Cyclone: 100 ms, 100 ms).
  EXPECT_NE(xml.find("<HeartbeatInterval min=\"5ms\" minsched=\"10ms\">20ms</HeartbeatInterval>"),
            std::string::npos);
  EXPECT_NE(xml.find("<NackDelay>10ms</NackDelay>"), std::string::npos);
  for (const char* a : {"10.78.0.1", "10.78.0.2", "10.78.0.3"})
    EXPECT_NE(xml.find(std::string("<Peer Address=\"") + a + "\"/>"), std::string::npos) << a;
  EXPECT_NE(cyclone_lab_config(d, d.labs[0]).find("<NetworkInterface address=\"10.78.0.1\"/>"),
            std::string::npos);
  // --lab: only that lab's components, each on the lab's configuration.
  const LaunchSpec arena = lab_launch(spec, "arena", "<Security/>");
  ASSERT_EQ(arena.components.size(), 2U);
  EXPECT_EQ(arena.components[1].name, "observer");
  EXPECT_EQ(arena.components[0].env.at("CYCLONEDDS_URI"),
            cyclone_lab_config(d, d.labs[0], "<Security/>"));
  EXPECT_EQ(arena.dds_config, arena.components[0].env.at("CYCLONEDDS_URI"));
  try {
    (void)lab_launch(spec, "mars");
    ADD_FAILURE() << "no error for an unknown lab";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kUsage);
    EXPECT_NE(std::string(e.what()).find("no lab 'mars' (labs: arena, brain, devices)"),
              std::string::npos)
        << e.what();
  }
}

TEST(LaunchLabs, DeployFilePutsEverySstComponentInALab) {
  ParseOptions o = Unresolved();
  for (const char* v :
       {"seed", "scenario", "profile", "model", "room", "out", "frames_out", "frame_rate",
        "security_dir"})
    o.variables[v] = "1";
  o.variables["clock"] = o.variables["sync"] = "lockstep";
  o.variables["arena_address"] = "192.0.2.1";
  o.variables["brain_address"] = "198.51.100.2";
  o.variables["devices_address"] = "203.0.113.3";
  const LaunchSpec spec =
      parse_launch_file(fs::path(ETHOARENA_SOURCE_DIR) / "deploy" / "launch" / "sst-labs.yaml", o);
  ASSERT_TRUE(spec.deployment);
  EXPECT_TRUE(spec.deployment->security);
  ASSERT_EQ(spec.deployment->labs.size(), 3U);
  EXPECT_EQ(spec.deployment->lab_of("dog_brain")->address, "198.51.100.2");
  EXPECT_EQ(spec.deployment->lab_of("observer")->name, "arena");
  EXPECT_EQ(spec.deployment->lab("devices")->components,
            (std::vector<std::string>{"owner", "stranger", "toy"}));
  EXPECT_EQ(spec.components.size(), 6U);
}

TEST(LaunchLabs, SecurityDirIsRelativeToTheFile) {
  const LaunchSpec spec = parse_launch_text(
      std::string(kComponents) + kThreeLabs + "security: true\nsecurity_dir: ../pki\n",
      "/srv/run/labs.yaml", Unresolved());
  EXPECT_TRUE(spec.deployment->security);
  EXPECT_EQ(spec.deployment->security_dir, fs::path("/srv/pki"));
  EXPECT_EQ(Parse(kThreeLabs).deployment->security_dir.filename(), "security");
}

struct Bad {
  std::string labs;
  int line;
  int column;
  std::string message;
};

TEST(LaunchLabs, MistakesAreLocatedErrors) {
  // Lines count from the first line of kComponents (6 lines).
  const std::vector<Bad> cases = {
      {"labs: [a]\n", 7, 7, "'labs' must be a mapping"},
      {"labs:\n  a: {address: 10.0.0.1, components: [arena], colour: red}\n", 8, 47,
       "unknown key 'colour' in lab 'a'"},
      {"labs:\n  a: {address: 10.0.0.256, components: [arena]}\n", 8, 16,
       "address must be an IPv4 address"},
      {"labs:\n  a: {address: 10.0.0.1, components: [arena]}\n  b: {address: 10.0.0.1, "
       "components: [observer]}\n",
       9, 16, "address 10.0.0.1 is used by two labs"},
      {"labs:\n  a: {address: 10.0.0.1, components: [arena, nobody]}\n", 8, 46,
       "no component 'nobody'"},
      {"labs:\n  a: {address: 10.0.0.1, components: [arena]}\n  b: {address: 10.0.0.2, "
       "components: [arena]}\n",
       9, 39, "component 'arena' is in two labs ('a' and 'b')"},
      {"labs:\n  a: {address: 10.0.0.1, components: [arena]}\n", 8, 3,
       "component 'observer' is in no lab"},
      {"labs:\n  a: {address: 10.0.0.1, role: [arena, king], components: [arena]}\n", 8, 40,
       "a role is arena, brain, device, observer or reader"},
      {"labs:\n  \"a/b\": {address: 10.0.0.1, components: [arena]}\n", 8, 3,
       "lab name 'a/b' must be"},
      {"labs:\n  a: {address: 10.0.0.1, interface: \"a name far too long\", components: []}\n", 8,
       37, "interface must be a network interface name"},
      {"labs:\n  a: {address: 10.0.0.1}\n", 8, 6, "lab 'a' needs 'components'"},
      {"security: true\n", 7, 11, "'security' needs a 'labs' section"},
  };
  for (const auto& c : cases) {
    try {
      (void)Parse(c.labs);
      ADD_FAILURE() << "no error for:\n" << c.labs;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what() << "\nfor:\n"
                                                                          << c.labs;
      const auto where = e.where().value_or(SourceLocation{});
      EXPECT_EQ(where.line, c.line) << e.what();
      EXPECT_EQ(where.column, c.column) << e.what();
    }
  }
  try {
    (void)Parse(std::string(kThreeLabs) + "security: maybe\n");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("security must be true or false"), std::string::npos);
  }
}

class SecurityPki : public ::testing::Test {
 protected:
  void SetUp() override {
    security::init_authority(dir_.path() / "pki");
    security::LabRequest r;
    r.name = "brain";
    r.may_write = security::role_writes(LabRole::kBrain);
    r.may_read = security::role_reads(LabRole::kBrain);
    security::add_lab(pki(), r);
  }
  [[nodiscard]] fs::path pki() const { return dir_.path() / "pki"; }
  TempDir dir_;
};

TEST_F(SecurityPki, IssuedLabChecksAndItsGrantNamesItsSubjectAndTopics) {
  EXPECT_EQ(security::check_lab(pki(), "brain"), std::vector<std::string>{});
  EXPECT_EQ(security::certificate_subject(pki() / "labs/brain/identity.pem"),
            "CN=brain,O=ethoarena");
  const std::string grant = testing::ReadFile(pki() / "labs/brain/permissions.xml");
  EXPECT_NE(grant.find("<subject_name>CN=brain,O=ethoarena</subject_name>"), std::string::npos);
  EXPECT_NE(grant.find("<topic>ethoarena/sst/dog/command</topic>"), std::string::npos);
  EXPECT_EQ(grant.find("<topic>ethoarena/sst/world</topic></topics><partitions><partition>*"
                       "</partition></partitions></publish>"),
            std::string::npos);  // the brain does not write the world
  EXPECT_NE(grant.find("<default>DENY</default>"), std::string::npos);
  const std::string gov = testing::ReadFile(pki() / "governance.xml");
  EXPECT_NE(gov.find("<enable_join_access_control>true</enable_join_access_control>"),
            std::string::npos);
  EXPECT_NE(gov.find("<data_protection_kind>ENCRYPT</data_protection_kind>"), std::string::npos);
  EXPECT_NE(gov.find("<discovery_protection_kind>ENCRYPT</discovery_protection_kind>"),
            std::string::npos);
  // The private keys are the owner's only.
  EXPECT_EQ(fs::status(pki() / "labs/brain/identity_key.pem").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(fs::status(pki() / "ca/identity_ca_key.pem").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  const std::string xml = security::cyclone_security_xml(pki(), "brain");
  EXPECT_NE(xml.find("libdds_security_auth.so"), std::string::npos);
  EXPECT_NE(xml.find("<Permissions>file:" + (pki() / "labs/brain/permissions.p7s").string()),
            std::string::npos);
}

TEST_F(SecurityPki, ExpiredTamperedAndForeignFilesAreFound) {
  security::LabRequest expired;
  expired.name = "old";
  expired.may_read = {"ethoarena/*"};
  expired.validity = {.not_before = -std::chrono::hours(48), .not_after = -std::chrono::hours(24)};
  security::add_lab(pki(), expired);
  const auto problems = security::check_lab(pki(), "old");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_NE(problems[0].find("certificate has expired"), std::string::npos) << problems[0];

  // A grant changed after signing no longer verifies.
  {
    std::string p7s = testing::ReadFile(pki() / "labs/brain/permissions.p7s");
    const auto at = p7s.find("ethoarena/sst/dog/command");
    ASSERT_NE(at, std::string::npos);
    p7s.replace(at, 25, "ethoarena/sst/dog/comman*");
    std::ofstream(pki() / "labs/brain/permissions.p7s") << p7s;
  }
  const auto tampered = security::check_lab(pki(), "brain");
  ASSERT_EQ(tampered.size(), 1U);
  EXPECT_NE(tampered[0].find("signature does not verify"), std::string::npos) << tampered[0];

  // A lab certificate from another authority is not ours.
  security::init_authority(dir_.path() / "other");
  security::LabRequest stranger;
  stranger.name = "intruder";
  stranger.may_read = {"ethoarena/*"};
  security::add_lab(dir_.path() / "other", stranger);
  fs::create_directories(pki() / "labs" / "intruder");
  for (const char* f : {"identity.pem", "identity_key.pem", "permissions.p7s"})
    fs::copy_file(dir_.path() / "other/labs/intruder" / f, pki() / "labs/intruder" / f);
  const auto foreign = security::check_lab(pki(), "intruder");
  EXPECT_EQ(foreign.size(), 2U);  // certificate and permissions
  // Same CA name, other key: the signature does not verify.
  EXPECT_NE(foreign.at(0).find("certificate signature failure"), std::string::npos)
      << foreign.at(0);
  // Missing files are named.
  EXPECT_NE(security::check_lab(pki(), "nobody").at(0).find("labs/nobody/identity.pem: missing"),
            std::string::npos);
}

TEST_F(SecurityPki, OutputRulesAndBadNames) {
  // A directory the user made is not replaced.
  fs::create_directories(dir_.path() / "mine");
  std::ofstream(dir_.path() / "mine" / "notes.txt") << "keep";
  EXPECT_THROW(security::init_authority(dir_.path() / "mine"), Error);
  EXPECT_EQ(testing::ReadFile(dir_.path() / "mine" / "notes.txt"), "keep");
  security::LabRequest bad;
  bad.name = "../escape";
  EXPECT_THROW(security::add_lab(pki(), bad), Error);
  bad.name = "ok";
  bad.may_write = {"<evil/>"};
  EXPECT_THROW(security::add_lab(pki(), bad), Error);
  EXPECT_THROW(security::add_lab(dir_.path() / "nothing-here", security::LabRequest{.name = "x"}),
               Error);
}

TEST(LaunchLabsCli, CheckPrintsPortsAndRefusesMissingCertificates) {
  const TempDir dir;
  const auto file = dir.path() / "labs.yaml";
  std::ofstream(file) << "domain: 201\ncomponents:\n  - {name: pong, binary: ethoarena-pong}\n"
                         "  - {name: ping, binary: ethoarena-ping}\nlabs:\n"
                         "  a: {address: 10.78.0.1, components: [pong]}\n"
                         "  b: {address: 10.78.0.2, components: [ping]}\nsecurity: true\n";
  Process check(Bin("ethoarena"), {"launch", file.string(), "--check"}, dir.path() / "check");
  ASSERT_TRUE(check.wait(std::chrono::seconds(30)));
  EXPECT_EQ(check.exit_code(), 65) << check.output();
  EXPECT_NE(check.out().find("lab a at 10.78.0.1 (reader): pong; open UDP 57660-57677"),
            std::string::npos)
      << check.output();
  EXPECT_NE(check.err().find("security/labs/a/identity.pem: missing"), std::string::npos)
      << check.err();
  // With certificates for both labs the deployment checks.
  Process init(Bin("ethoarena"), {"security", "init", "--out", (dir.path() / "security").string()},
               dir.path() / "init");
  ASSERT_TRUE(init.wait(std::chrono::seconds(30)));
  ASSERT_EQ(init.exit_code(), 0) << init.output();
  for (const char* lab : {"a", "b"}) {
    Process add(Bin("ethoarena"),
                {"security", "add-lab", lab, "--dir", (dir.path() / "security").string(), "--role",
                 "reader", "--may-write", "ethoarena/heartbeat,ethoarena/demo/*"},
                dir.path() / (std::string("add-") + lab));
    ASSERT_TRUE(add.wait(std::chrono::seconds(30)));
    ASSERT_EQ(add.exit_code(), 0) << add.output();
  }
  Process ok(Bin("ethoarena"), {"launch", file.string(), "--check"}, dir.path() / "ok");
  ASSERT_TRUE(ok.wait(std::chrono::seconds(30)));
  EXPECT_EQ(ok.exit_code(), 0) << ok.output();
  Process unknown(Bin("ethoarena"), {"launch", file.string(), "--lab", "c"}, dir.path() / "c");
  ASSERT_TRUE(unknown.wait(std::chrono::seconds(30)));
  EXPECT_EQ(unknown.exit_code(), 2) << unknown.output();
  EXPECT_NE(unknown.err().find("no lab 'c' (labs: a, b)"), std::string::npos) << unknown.err();
}

}  // namespace
}  // namespace ethoarena::launch
