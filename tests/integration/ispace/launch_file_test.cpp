// deploy/launch/ispace.yaml is consistent: the launcher's variables only, the Intelligent Space
// binaries exist, and the components agree on the pty link, the UDP port, the tag map and the pose
// topic; the arena follows the robot as the dog.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "ethoarena/sst/room.hpp"
#include "ethoarena/wire/vision_intake.hpp"

namespace {

struct Component {
  std::string executable;
  std::vector<std::string> args;
  std::map<std::string, std::string> params;
  [[nodiscard]] std::string arg(const std::string& flag) const {
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == flag) return args[i + 1];
    }
    return {};
  }
};

class IspaceLaunchFile : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = YAML::LoadFile(file_.string());
    for (const auto& c : root_["components"]) {
      Component comp{.executable = c["executable"].as<std::string>(), .args = {}, .params = {}};
      if (c["args"]) {
        for (const auto& a : c["args"])
          comp.args.push_back(a.as<std::string>());
      }
      if (c["params"]) {
        for (const auto& kv : c["params"])
          comp.params[kv.first.as<std::string>()] = kv.second.as<std::string>();
      }
      components_[c["name"].as<std::string>()] = comp;
    }
  }
  const std::filesystem::path file_ =
      std::filesystem::path(ETHOARENA_SOURCE_DIR) / "deploy/launch/ispace.yaml";
  YAML::Node root_;
  std::map<std::string, Component> components_;
};

TEST_F(IspaceLaunchFile, UsesOnlyItsDeclaredArguments) {
  // Every ${NAME} is declared in `args:` (a port, an address, a file a lab changes), and every
  // declared argument is used: the launcher refuses undeclared values, so a typo cannot hide.
  std::set<std::string> declared;
  for (const auto& kv : root_["args"])
    declared.insert(kv.first.as<std::string>());
  for (const char* a : {"out", "seed", "scenario", "profile", "model", "vision_port"})
    EXPECT_TRUE(declared.count(a)) << a;
  std::set<std::string> used;
  std::ifstream in(file_);
  std::string line;
  const std::regex var(R"(\$\{([a-z_]+)\})");
  while (std::getline(in, line)) {
    if (line.find('#') != std::string::npos) line = line.substr(0, line.find('#'));
    for (std::sregex_iterator it(line.begin(), line.end(), var), end; it != end; ++it) {
      EXPECT_TRUE(declared.count((*it)[1])) << "undeclared variable " << (*it)[1];
      used.insert((*it)[1]);
    }
  }
  EXPECT_EQ(used, declared);
  // The default vision port is the one docs/ispace.md names; a lab sets its own.
  EXPECT_EQ(root_["args"]["vision_port"]["default"].as<std::string>(), "7600");
  EXPECT_EQ(root_["launch"].as<std::string>(), "ispace");
  EXPECT_TRUE(std::filesystem::exists(file_.parent_path() / root_["dds_config"].as<std::string>()));
}

TEST_F(IspaceLaunchFile, TheLoopIsWiredConsistently) {
  for (const char* name : {"robot_sim", "vision_sim", "vision_adapter", "robot_bridge", "dog_brain",
                           "arena", "observer"}) {
    ASSERT_TRUE(components_.count(name)) << name;
  }
  for (const char* name : {"robot_sim", "vision_sim", "vision_adapter", "robot_bridge"}) {
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(ETHOARENA_BIN_DIR) /
                                        components_[name].executable))
        << components_[name].executable;
  }
  EXPECT_EQ(components_["robot_sim"].arg("--pty"), components_["robot_bridge"].arg("--serial"));
  EXPECT_EQ(components_["vision_sim"].arg("--send-to"),
            components_["vision_adapter"].arg("--listen"));
  EXPECT_EQ(components_["vision_sim"].arg("--map"), components_["vision_adapter"].arg("--map"));
  // Observed poses: one topic, of the adapter's own (the arena writes ethoarena/sst/pose).
  const std::string observed = components_["vision_adapter"].params["pose_topic"];
  EXPECT_EQ(observed, components_["robot_bridge"].params["pose_topic"]);
  EXPECT_EQ(observed, components_["arena"].params["observed_pose_topic"]);
  EXPECT_NE(observed, "ethoarena/sst/pose");
  // The arena's dog is the robot: tracked, in real time, starting where the robot starts.
  EXPECT_EQ(components_["arena"].params["tracked"], "dog");
  EXPECT_EQ(components_["arena"].params["sync"], "realtime");
  EXPECT_EQ(components_["robot_sim"].params["dog_id"], "dog");
  const ethoarena::sst::Room room;
  EXPECT_DOUBLE_EQ(std::stod(components_["robot_sim"].params["start_x"]), room.dog_start.x());
  EXPECT_DOUBLE_EQ(std::stod(components_["robot_sim"].params["start_y"]), room.dog_start.y());
  // The bridge fetches the arena's toy (the one the dog brain means), not the simulator's own.
  EXPECT_EQ(components_["robot_bridge"].params["toy_id"], "toy");
  EXPECT_NE(components_["robot_sim"].params["toy_id"], "toy");
  // The run is over when the report is written.
  EXPECT_EQ(root_["main"].as<std::string>(), "observer");
  const auto map =
      ethoarena::wire::TagMap::from_argument(components_["vision_adapter"].arg("--map"));
  std::set<std::string> devices;
  for (const auto& [tag, device] : map.tags())
    devices.insert(device);
  for (const char* device : {"dog", "owner", "stranger", "toy"})
    EXPECT_TRUE(devices.count(device)) << device;
  EXPECT_TRUE(devices.count(components_["robot_bridge"].params["toy_id"]));
}

}  // namespace
