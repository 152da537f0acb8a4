// The files of deploy/ that start components: deploy/docker-compose.yml must run exactly the
// components of deploy/launch/sst.yaml (same binaries, names, arguments and parameters, so the two
// never drift), validate with docker-compose where it is installed, and both launch files must pass
// `ethoarena launch --check` against the real binaries. Nothing here pulls images or runs docker.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "ethoarena/launch/launch_file.hpp"
#include "ethoarena/cli/sst_distributed.hpp"
#include "ethoarena/testing/process.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const fs::path kDeploy = fs::path(ETHOARENA_SOURCE_DIR) / "deploy";

// What docker compose substitutes when the variable is unset: "${X:-default}" → "default".
std::string with_defaults(const std::string& value) {
  static const std::regex var(R"(\$\{[A-Za-z_][A-Za-z0-9_]*(:?-([^}]*))?\})");
  return std::regex_replace(value, var, "$2");
}

// A service key, directly or through the `<<: *component` merge key (yaml-cpp keeps `<<` as a
// plain key holding the anchored mapping).
YAML::Node field(const YAML::Node& service, const std::string& key) {
  if (service[key]) return service[key];
  if (service["<<"] && service["<<"][key]) return service["<<"][key];
  return {};
}

struct Command {
  std::string binary;
  std::string name;
  std::vector<std::string> args;  ///< everything but --name and --param
  std::map<std::string, std::string> params;
};

Command parse_command(const YAML::Node& command) {
  std::vector<std::string> words;
  if (command.IsSequence()) {
    for (const auto& w : command)
      words.push_back(with_defaults(w.as<std::string>()));
  } else {
    std::istringstream in(with_defaults(command.as<std::string>()));
    for (std::string w; in >> w;)
      words.push_back(w);
  }
  Command c;
  if (words.empty()) return c;
  c.binary = words.front();
  for (std::size_t i = 1; i < words.size(); ++i) {
    if (words[i] == "--name" && i + 1 < words.size()) {
      c.name = words[++i];
    } else if (words[i] == "--param" && i + 1 < words.size()) {
      const std::string& kv = words[++i];
      const auto eq = kv.find('=');
      c.params[kv.substr(0, eq)] = eq == std::string::npos ? "" : kv.substr(eq + 1);
    } else {
      c.args.push_back(words[i]);
    }
  }
  return c;
}

launch::LaunchSpec sst_spec() {
  cli::DistributedSstOptions o;
  o.out = "/tmp/unused";
  launch::ParseOptions parse;
  parse.search_path = {ETHOARENA_BIN_DIR};
  parse.variables = cli::sst_launch_variables(o, "/tmp/unused-frames");
  return launch::parse_launch_file(kDeploy / "launch" / "sst.yaml", parse);
}

class ComposeFile : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = YAML::LoadFile((kDeploy / "docker-compose.yml").string());
    ASSERT_TRUE(root_["services"] && root_["services"].IsMap());
  }
  YAML::Node root_;
};

TEST_F(ComposeFile, EveryComponentOfTheSstLaunchFileIsAServiceRunningTheSameCommand) {
  const launch::LaunchSpec spec = sst_spec();
  std::set<std::string> services;
  for (const auto& kv : root_["services"])
    services.insert(kv.first.as<std::string>());
  std::set<std::string> components;
  for (const auto& c : spec.components)
    components.insert(c.name);
  EXPECT_EQ(services, components);

  for (const auto& component : spec.components) {
    const YAML::Node service = root_["services"][component.name];
    if (!service) continue;  // reported above
    SCOPED_TRACE(component.name);
    ASSERT_TRUE(field(service, "command"));
    const Command cmd = parse_command(field(service, "command"));
    EXPECT_EQ(cmd.binary, component.binary_path.filename().string());
    EXPECT_TRUE(fs::exists(fs::path(ETHOARENA_BIN_DIR) / cmd.binary)) << cmd.binary;
    EXPECT_EQ(cmd.name, component.name);
    // The launcher passes args (then --clock) as sst.yaml lists them; compose must too.
    EXPECT_EQ(cmd.args, component.args);
    std::set<std::string> launch_keys;
    for (const auto& p : component.params)
      launch_keys.insert(p.key);
    std::set<std::string> compose_keys;
    for (const auto& [k, v] : cmd.params)
      compose_keys.insert(k);
    EXPECT_EQ(compose_keys, launch_keys);
    // …and the binary declares every one of them.
    const auto declared = launch::declared_parameters(fs::path(ETHOARENA_BIN_DIR) / cmd.binary);
    for (const auto& k : compose_keys) {
      EXPECT_TRUE(std::find(declared.begin(), declared.end(), k) != declared.end())
          << cmd.binary << " declares no parameter '" << k << "'";
    }
  }
}

TEST_F(ComposeFile, EveryServiceGetsTheDomainAndAMountedCycloneConfig) {
  for (const auto& kv : root_["services"]) {
    const std::string name = kv.first.as<std::string>();
    SCOPED_TRACE(name);
    const YAML::Node env = field(kv.second, "environment");
    ASSERT_TRUE(env && env.IsMap());
    ASSERT_TRUE(env["ETHOARENA_DOMAIN"]);
    ASSERT_TRUE(env["CYCLONEDDS_URI"]);
    const std::string uri = env["CYCLONEDDS_URI"].as<std::string>();
    ASSERT_EQ(uri.rfind("file://", 0), 0U) << uri;
    const std::string config = uri.substr(7);
    bool mounted = false;
    for (const auto& v : field(kv.second, "volumes")) {
      const std::string spec = with_defaults(v.as<std::string>());
      const auto colon = spec.find(':');
      if (spec.substr(colon + 1, config.size()) != config) continue;
      mounted = true;
      // The host side exists (relative to the compose file) and is a Cyclone config.
      const fs::path host = kDeploy / spec.substr(0, colon);
      ASSERT_TRUE(fs::exists(host)) << host;
      EXPECT_NE(ReadFile(host).find("<CycloneDDS"), std::string::npos) << host;
    }
    EXPECT_TRUE(mounted) << "no volume provides " << config;
    // A user-defined network (or the host's), never the default one.
    const YAML::Node networks = field(kv.second, "networks");
    const YAML::Node mode = field(kv.second, "network_mode");
    EXPECT_TRUE((networks && networks.size() > 0) || (mode && mode.as<std::string>() == "host"));
  }
  const std::string dockerfile = ReadFile(kDeploy / "Dockerfile");
  EXPECT_NE(dockerfile.find("FROM debian:12"), std::string::npos);
  EXPECT_NE(dockerfile.find("deploy/packages.txt"), std::string::npos);
}

std::optional<fs::path> in_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::istringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path p = fs::path(dir) / program;
    if (!dir.empty() && ::access(p.c_str(), X_OK) == 0) return p;
  }
  return std::nullopt;
}

TEST_F(ComposeFile, DockerComposeAcceptsIt) {
  const TempDir dir;
  const std::string file = (kDeploy / "docker-compose.yml").string();
  std::vector<std::string> command;
  if (const auto v1 = in_path("docker-compose")) {
    command = {v1->string(), "-f", file, "config", "-q"};
  } else if (const auto docker = in_path("docker")) {
    Process probe({docker->string(), "compose", "version"}, {}, dir.path(), "probe");
    const auto st = probe.wait(30s);
    if (!st || st->code != 0) GTEST_SKIP() << "neither docker-compose nor docker compose here";
    command = {docker->string(), "compose", "-f", file, "config", "-q"};
  } else {
    GTEST_SKIP() << "neither docker-compose nor docker compose here";
  }
  Process config(command, {}, dir.path(), "config");
  const auto st = config.wait(60s);
  ASSERT_TRUE(st);
  EXPECT_TRUE(st->exited);
  EXPECT_EQ(st->code, 0) << config.output();
}

// Both launch files of deploy/launch go through the one launcher: `ethoarena launch --check`
// validates every binary and parameter without starting anything.
TEST(DeployLaunchFiles, SstAndIspaceLaunchFilesPassTheLaunchersCheck) {
  const TempDir dir;
  const std::vector<std::string> sets = {
      "--set",
      "seed=1",
      "--set",
      "scenario=" + (fs::path(ETHOARENA_SOURCE_DIR) / "scenes/sst/standard.scenario").string(),
      "--set",
      "profile=p",
      "--set",
      "model=m",
      "--set",
      "out=" + (dir.path() / "out").string(),
      "--set",
      "frames_out=",
      "--set",
      "frame_rate=1",
      "--set",
      "clock=lockstep",
      "--set",
      "sync=lockstep",
      "--set",
      "console=127.0.0.1:0",
      "--set",
      "console_tokens="};
  for (const auto& [file, count] :
       std::vector<std::pair<std::string, std::string>>{{"sst.yaml", "7"}, {"ispace.yaml", ""}}) {
    SCOPED_TRACE(file);
    std::vector<std::string> args{Bin("ethoarena"), "launch", "--check",
                                  (kDeploy / "launch" / file).string()};
    // sst.yaml gets every variable `ethoarena sst run` fills in; ispace.yaml declares its own
    // arguments with defaults and needs only `out`.
    if (file == "sst.yaml") {
      args.insert(args.end(), sets.begin(), sets.end());
    } else {
      args.insert(args.end(), {"--set", "out=" + (dir.path() / "out").string()});
    }
    Process check(args, {}, dir.path(), "check");
    const auto st = check.wait(60s);
    ASSERT_TRUE(st);
    EXPECT_EQ(st->code, 0) << check.output();
    EXPECT_NE(check.out().find(" components OK"), std::string::npos) << check.output();
    if (!count.empty()) {
      EXPECT_NE(check.out().find(": " + count + " components OK"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace ethoarena::testing
