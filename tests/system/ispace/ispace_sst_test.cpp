// The Strange Situation Test in the Intelligent Space, end to end, as a user starts it:
//   ethoarena launch deploy/launch/ispace.yaml --set … (scenes/sst/short.scenario, 70 s)
// ten processes on DDS domain 133: the dog brain drives the simulated robot over its serial line,
// the simulated cameras film it, the vision adapter turns the UDP datagrams into observed poses,
// and the arena's dog follows them. The observer's report must show the findings that the
// in-process model shows for the same scenario, profile and seed (docs/sst.md, "What the tests
// establish"; the ones that survive the short scenario, see its header), with margins for a noisy
// real-time run.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/ispace_dds/topics.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "ethoarena/testing/process.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

constexpr int kDomain = 133;

fs::path source(const std::string& relative) {
  return fs::path(ETHOARENA_SOURCE_DIR) / relative;
}

/// The figures docs/sst.md's findings are judged on, from a report.json.
struct Findings {
  double contact_owner = 0, contact_stranger = 0;
  int owner_greetings = 0, stranger_greetings = 0;
  double greeting_owner = 0, greeting_stranger = 0;  ///< mean greeting totals
  double greeting_contact_owner = 0, greeting_contact_stranger = 0;
  double door_owner_away = 0, door_owner_there = 0;  ///< mean per episode: 3, 5, 6 vs 1, 2, 4, 7
  double exploring_ep1 = 0, exploring_ep7 = 0;

  static Findings of(const json& report) {
    const json& f = report.at("figures");
    Findings r;
    r.contact_owner = f.at("contact_owner_s");
    r.contact_stranger = f.at("contact_stranger_s");
    r.greeting_owner = f.at("greeting_owner");
    r.greeting_stranger = f.at("greeting_stranger");
    r.greeting_contact_owner = f.at("greeting_contact_owner_s");
    r.greeting_contact_stranger = f.at("greeting_contact_stranger_s");
    r.exploring_ep1 = f.at("exploring_ep1_s");
    r.exploring_ep7 = f.at("exploring_ep7_s");
    for (int n : {3, 5, 6})
      r.door_owner_away += f.at("door_ep" + std::to_string(n) + "_s").get<double>() / 3;
    for (int n : {1, 2, 4, 7})
      r.door_owner_there += f.at("door_ep" + std::to_string(n) + "_s").get<double>() / 4;
    for (const json& e : report.at("episodes")) {
      for (const json& g : e.at("scores").at("greetings"))
        ++(g.at("who") == "owner" ? r.owner_greetings : r.stranger_greetings);
    }
    return r;
  }
};

void expect_findings(const Findings& f, const std::string& run) {
  SCOPED_TRACE(run);
  // (1) more contact with the owner than with the stranger
  EXPECT_GT(f.contact_owner, f.contact_stranger + 2.0);
  // (4) the owner's two reunions greeted more intensely and longer than the stranger's two entries
  // (and nobody greeted at the start: whoever is there from the start did not walk in)
  EXPECT_EQ(f.owner_greetings, 2);
  EXPECT_EQ(f.stranger_greetings, 2);
  EXPECT_GT(f.greeting_owner, f.greeting_stranger);
  EXPECT_GT(f.greeting_contact_owner, f.greeting_contact_stranger + 1.0);
  // (2), more time at the door while the owner is away, holds here too but by a second or less (the
  // dog hardly reaches the door in 10 s alone): too thin to judge a noisy real-time run on.
  // Printed. (5) exploration declines: episode 1 above episode 7
  EXPECT_GT(f.exploring_ep1, f.exploring_ep7 + 2.0);
}

json read_json(const fs::path& file) {
  return json::parse(ReadFile(file));
}

/// What the test sees of the loop while it runs.
struct Live {
  std::vector<double> arena_to_robot_m;  ///< arena's dog vs the simulator's ground truth
  double robot_path_m = 0;
  std::uint64_t tracked_received = 0;
  std::uint64_t tracked_rejected = 0;
  bool tracked_fresh = false;
  bool bridge_on_vision = false;
  std::uint64_t bridge_commands = 0;
};

TEST(IspaceSst, TheRobotIsTheDogAndTheInProcessFindingsHold) {
  const TempDir dir;
  const std::string scenario = source("scenes/sst/short.scenario").string();
  const std::string profile = source("scenes/sst/profiles/typical.profile").string();
  const std::string model = source("scenes/sst/dog.model").string();
  const std::string seed = "1";

  // The in-process model on the same inputs: the findings to reproduce.
  Process inprocess(
      {Bin("ethoarena"), "-q", "sst", "run", "--inprocess", "--scenario", scenario, "--profile",
       profile, "--model", model, "--seed", seed, "--out", (dir.path() / "inprocess").string()},
      {}, dir.path(), "inprocess");
  ASSERT_EQ(inprocess.wait(60s).value_or(ExitStatus{}).code, 0) << inprocess.output();
  const Findings expected = Findings::of(read_json(dir.path() / "inprocess" / "report.json"));
  expect_findings(expected, "in-process");
  ASSERT_FALSE(HasFailure()) << "the in-process model does not show the findings to reproduce";

  const runtime::Participant participant(
      runtime::DomainOptions{.domain_id = kDomain, .config = LoopbackUri()});
  const runtime::Topic<sst_dds::DevicePose> truth_topic(
      participant, ispace_dds::topics::kTruth, sst_dds::topics::pose.qos,
      runtime::TopicType<sst_dds::DevicePose>::descriptor());
  const runtime::Topic<sst_dds::DevicePose> pose_topic(
      participant, sst_dds::topics::pose);
  const runtime::Topic<ispace_dds::TrackedBody> tracking_topic(
      participant, ispace_dds::topics::tracking);
  const runtime::Topic<ispace_dds::RobotState> bridge_topic(
      participant, ispace_dds::topics::robot_status);
  const runtime::Reader<sst_dds::DevicePose> truth(truth_topic);
  const runtime::Reader<sst_dds::DevicePose> poses(pose_topic);
  const runtime::Reader<ispace_dds::TrackedBody> tracking(tracking_topic);
  const runtime::Reader<ispace_dds::RobotState> bridge(bridge_topic);

  const fs::path out = dir.path() / "ispace";
  Process launch(
      {Bin("ethoarena"), "launch", source("deploy/launch/ispace.yaml").string(), "--domain",
       std::to_string(kDomain), "--set", "seed=" + seed, "--set", "scenario=" + scenario, "--set",
       "profile=" + profile, "--set", "model=" + model, "--set", "out=" + out.string()},
      {}, dir.path(), "launch");
  Live live;
  std::optional<std::pair<Clock::time_point, sst_dds::DevicePose>> robot;
  std::optional<ExitStatus> status;
  const auto deadline = Clock::now() + 150s;
  while (!status && Clock::now() < deadline) {
    for (const auto& s : truth.take()) {
      if (!s.valid() || sst_dds::view(s->id) != "dog") continue;
      if (robot) live.robot_path_m += std::hypot(s->x - robot->second.x, s->y - robot->second.y);
      robot = {Clock::now(), s.data()};
    }
    for (const auto& s : poses.take()) {
      if (!s.valid() || sst_dds::view(s->id) != "dog" || !robot) continue;
      if (Clock::now() - robot->first < 100ms)
        live.arena_to_robot_m.push_back(std::hypot(s->x - robot->second.x, s->y - robot->second.y));
    }
    for (const auto& s : tracking.take()) {
      if (!s.valid() || sst_dds::view(s->id) != "dog") continue;
      live.tracked_received = std::max(live.tracked_received, s->received);
      live.tracked_rejected = std::max(live.tracked_rejected, s->rejected);
      live.tracked_fresh = live.tracked_fresh || s->state == 1;
    }
    for (const auto& s : bridge.take()) {
      if (!s.valid()) continue;
      live.bridge_on_vision = live.bridge_on_vision || (s->link_up && s->pose_source == 1);
      live.bridge_commands = std::max(live.bridge_commands, s->commands_sent);
    }
    (void)truth.wait_for_data(50ms);
    status = launch.wait(0ms);
  }
  ASSERT_TRUE(status.has_value()) << "the launch did not end\n" << launch.output();
  ASSERT_TRUE(status->exited);
  ASSERT_EQ(status->code, 0) << launch.output();
  const std::string log = launch.err();
  EXPECT_NE(log.find("[arena] dog: first observed pose at"), std::string::npos) << log;
  EXPECT_NE(log.find("[observer] 700 steps observed"), std::string::npos) << log;

  // The dog brain drove the robot, and the arena's dog was where the robot really was.
  EXPECT_GT(live.robot_path_m, 5.0);
  ASSERT_GT(live.arena_to_robot_m.size(), 300U);
  std::sort(live.arena_to_robot_m.begin(), live.arena_to_robot_m.end());
  const double median = live.arena_to_robot_m[live.arena_to_robot_m.size() / 2];
  const double p90 = live.arena_to_robot_m[live.arena_to_robot_m.size() * 9 / 10];
  std::printf(
      "robot drove %.1f m; arena's dog to the robot's true pose: median %.3f m, p90 %.3f m "
      "(%zu samples)\n",
      live.robot_path_m, median, p90, live.arena_to_robot_m.size());
  EXPECT_LT(median, 0.15);
  EXPECT_TRUE(live.tracked_fresh);
  EXPECT_GT(live.tracked_received, 700U);  // the adapter's 20 Hz for 70 s, less occlusions
  EXPECT_EQ(live.tracked_rejected, 0U);
  EXPECT_TRUE(live.bridge_on_vision);
  EXPECT_GT(live.bridge_commands, 700U);

  // The observer's report of the Intelligent Space run shows the in-process findings.
  const json report = read_json(out / "report.json");
  EXPECT_EQ(report.at("seed"), 1);
  EXPECT_EQ(report.at("profile").at("name"), "typical-secure");
  EXPECT_EQ(report.at("episodes").size(), 7U);
  const Findings found = Findings::of(report);
  std::printf(
      "findings (in-process | ispace): contact O %.1f|%.1f S %.1f|%.1f; greeting O %.1f|%.1f S "
      "%.1f|%.1f; greeting contact O %.1f|%.1f S %.1f|%.1f; door owner away %.1f|%.1f there "
      "%.1f|%.1f; exploring ep1 %.1f|%.1f ep7 %.1f|%.1f\n",
      expected.contact_owner, found.contact_owner, expected.contact_stranger,
      found.contact_stranger, expected.greeting_owner, found.greeting_owner,
      expected.greeting_stranger, found.greeting_stranger, expected.greeting_contact_owner,
      found.greeting_contact_owner, expected.greeting_contact_stranger,
      found.greeting_contact_stranger, expected.door_owner_away, found.door_owner_away,
      expected.door_owner_there, found.door_owner_there, expected.exploring_ep1,
      found.exploring_ep1, expected.exploring_ep7, found.exploring_ep7);
  expect_findings(found, "Intelligent Space");
}

}  // namespace
}  // namespace ethoarena::testing
