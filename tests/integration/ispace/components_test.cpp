// The Intelligent Space components as real processes on real DDS (loopback config, domains
// 100-149; these use 101, 110-115, 119 and 120), real UDP sockets and real pseudo-terminals.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include "ethoarena/ispace_dds/topics.hpp"
#include "ethoarena/ispace_io/udp.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "ethoarena/testing/process.hpp"
#include "ethoarena/wire/packet.hpp"
#include "wait_until.hpp"

namespace ethoarena::ispace_io {
namespace {

using ChildProcess = ethoarena::testing::Process;
using testing::wait_until;
using namespace std::chrono_literals;

const std::string kBin = ETHOARENA_BIN_DIR;
const std::string kLoopback =
    std::string("file://") + ETHOARENA_SOURCE_DIR + "/deploy/cyclonedds/loopback.xml";

std::uint16_t free_udp_port() {
  const UdpSocket probe(Endpoint{.address = 0x7F000001U, .port = 0});
  return probe.local_endpoint().port;
}

class IspaceProcesses : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("ethoarena-ispace-" + std::to_string(::getpid()) + "-" + info->name());
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "tags.yaml")
        << "tags: {1: owner, 2: stranger, 3: toy, 10: dog}\nmin_confidence: 0.5\n";
  }
  void TearDown() override {
    if (HasFailure()) {
      for (const auto& [name, child] : children_)
        std::cerr << "---- " << name << "\n" << child->output() << "\n";
    }
    children_.clear();
    std::filesystem::remove_all(dir_);
  }

  ChildProcess& start(const std::string& name, const std::string& program,
                      std::vector<std::string> args) {
    args.insert(args.end(),
                {"--domain", std::to_string(domain_), "--dds-config", kLoopback, "--name", name});
    args.insert(args.begin(), kBin + "/" + program);
    children_.emplace_back(
        name, std::make_unique<ChildProcess>(std::move(args), std::map<std::string, std::string>{},
                                             dir_, name));
    return *children_.back().second;
  }

  ChildProcess& child(const std::string& name) {
    for (auto& [n, c] : children_) {
      if (n == name) return *c;
    }
    throw std::runtime_error("no child " + name);
  }

  void use_domain(int domain) {
    domain_ = domain;
    participant_.emplace(runtime::DomainOptions{.domain_id = domain, .config = kLoopback});
  }

  std::filesystem::path dir_;
  int domain_ = 100;
  std::optional<runtime::Participant> participant_;
  std::vector<std::pair<std::string, std::unique_ptr<ChildProcess>>> children_;
};

std::vector<std::byte> vision_packet(std::uint64_t seq, double x) {
  return wire::encode(wire::VisionFrame{
      .seq = seq,
      .capture_time_us = seq,
      .objects = {{.id = 1, .pose = {.x = x, .y = 0.5, .heading = 0.0}, .confidence = 1.0F},
                  {.id = 42, .pose = {}, .confidence = 1.0F}}});
}

TEST_F(IspaceProcesses, VisionAdapterPublishesTheNewestOfABurstAndCountsBadPackets) {
  use_domain(101);
  const std::uint16_t port = free_udp_port();
  runtime::Topic<sst_dds::DevicePose> poses(*participant_, sst_dds::topics::pose);
  auto deep = sst_dds::topics::pose.qos;
  deep.depth = 0;  // keep every pose the adapter publishes
  runtime::Reader<sst_dds::DevicePose> pose_reader(poses, {}, deep);
  // v2 of the same poses (sst_dds::v2_topic of the adapter's pose_topic): both clocks named.
  runtime::Topic<sst_dds::DevicePoseV2> poses_v2(*participant_, sst_dds::topics::pose_v2);
  runtime::Reader<sst_dds::DevicePoseV2> pose_v2_reader(poses_v2, {}, sst_dds::topics::pose_v2.qos);
  runtime::Topic<ispace_dds::VisionStats> stats(
      *participant_, ispace_dds::topics::vision_stats);
  runtime::Reader<ispace_dds::VisionStats> stats_reader(stats);
  // A slow cycle (2 Hz) so that the whole burst lands in one or two cycles.
  const auto started = std::chrono::steady_clock::now();
  ChildProcess& adapter =
      start("vision_adapter", "ethoarena-vision-adapter",
            {"--listen", "127.0.0.1:" + std::to_string(port), "--map",
             (dir_ / "tags.yaml").string(), "--rate", "2", "--param", "stats_period=0.1"});
  std::optional<ispace_dds::VisionStats> last;
  const auto poll_stats = [&] {
    for (const auto& s : stats_reader.take()) {
      if (s.valid()) last = s.data();
    }
  };
  ASSERT_TRUE(wait_until(
      [&] {
        poll_stats();
        return last.has_value();
      },
      {}, 15s))
      << "adapter never came up";

  UdpSocket sender(Endpoint{.address = 0x7F000001U, .port = 0});
  const Endpoint to{.address = 0x7F000001U, .port = port};
  for (std::uint64_t seq = 1; seq <= 1000; ++seq)
    ASSERT_TRUE(sender.send_to(vision_packet(seq, 0.001 * seq), to));
  ASSERT_TRUE(wait_until(
      [&] {
        poll_stats();
        return last->received >= 1000;
      },
      {}, 10s));
  EXPECT_LE(last->published, 2U) << "one publication per cycle at most";
  EXPECT_EQ(last->published + last->dropped, 1000U);
  EXPECT_EQ(last->kernel_drops, 0U);
  EXPECT_EQ(last->unknown_tags, last->published);

  // Bad packets of every kind, then one good one: all counted, the adapter still publishes.
  auto truncated = vision_packet(2000, 9.0);
  truncated.resize(truncated.size() / 2);
  auto wrong_version = vision_packet(2001, 9.0);
  wrong_version[4] = std::byte{7};
  const std::vector<std::byte> oversized(wire::kMaxPacketSize + 1, std::byte{'E'});
  auto garbage = vision_packet(2002, 9.0);
  for (std::size_t i = wire::kHeaderSize; i < garbage.size(); ++i)
    garbage[i] = std::byte{0xFF};
  const std::vector<std::byte> foreign{std::byte{'G'}, std::byte{'E'}, std::byte{'T'},
                                       std::byte{' '}};
  for (const std::vector<std::byte>* d : std::initializer_list<const std::vector<std::byte>*>{
           &truncated, &wrong_version, &oversized, &garbage, &foreign}) {
    ASSERT_TRUE(sender.send_to(*d, to));
  }
  ASSERT_TRUE(sender.send_to(vision_packet(1001, 1.5), to));
  ASSERT_TRUE(wait_until(
      [&] {
        poll_stats();
        return last->received >= 1006;
      },
      {}, 10s));
  EXPECT_EQ(last->malformed, 5U);
  EXPECT_EQ(last->truncated, 1U);
  EXPECT_EQ(last->wrong_version, 1U);
  EXPECT_EQ(last->oversized, 1U);
  EXPECT_EQ(last->wrong_magic, 1U);
  EXPECT_EQ(last->last_seq, 1001U);
  EXPECT_TRUE(adapter.running());

  std::vector<double> xs;
  ASSERT_TRUE(wait_until(
      [&] {
        for (const auto& s : pose_reader.take()) {
          if (s.valid() && sst_dds::view(s->id) == "owner") xs.push_back(s->x);
        }
        return !xs.empty() && xs.back() == 1.5;
      },
      {}, 10s));
  EXPECT_EQ(xs.size(), last->published);
  EXPECT_DOUBLE_EQ(xs[xs.size() - 2], 1.0) << "the burst's newest packet (seq 1000) was published";
  // The v2 pose of the last packet: its capture time is the packet's (1001 us after the epoch),
  // its simulation time the adapter's clock (elapsed since it started, in real time).
  std::optional<sst_dds::DevicePoseV2> v2;
  ASSERT_TRUE(wait_until(
      [&] {
        for (const auto& s : pose_v2_reader.take()) {
          if (s.valid() && sst_dds::view(s->id) == "owner") v2 = s.data();
        }
        return v2 && v2->x == 1.5;
      },
      {}, 10s));
  EXPECT_EQ(v2->capture_time_ns, 1001 * 1000);
  EXPECT_EQ(v2->step, 1001U);
  EXPECT_GT(v2->sim_time, 0.0);
  EXPECT_LE(v2->sim_time,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  EXPECT_EQ(adapter.stop(), std::optional<int>(0));
}

TEST_F(IspaceProcesses, VisionAdapterRefusesSendersOutsideAllowAndASpoofedSequenceJump) {
  use_domain(120);
  const std::uint16_t port = free_udp_port();
  runtime::Topic<sst_dds::DevicePose> poses(*participant_, sst_dds::topics::pose);
  auto deep = sst_dds::topics::pose.qos;
  deep.depth = 0;
  runtime::Reader<sst_dds::DevicePose> pose_reader(poses, {}, deep);
  // v2 of the same poses (sst_dds::v2_topic of the adapter's pose_topic): both clocks named.
  runtime::Topic<sst_dds::DevicePoseV2> poses_v2(*participant_, sst_dds::topics::pose_v2);
  runtime::Reader<sst_dds::DevicePoseV2> pose_v2_reader(poses_v2, {}, sst_dds::topics::pose_v2.qos);
  runtime::Topic<ispace_dds::VisionStats> stats(
      *participant_, ispace_dds::topics::vision_stats);
  runtime::Reader<ispace_dds::VisionStats> stats_reader(stats);
  ChildProcess& adapter = start(
      "vision_adapter", "ethoarena-vision-adapter",
      {"--listen", "127.0.0.1:" + std::to_string(port), "--map", (dir_ / "tags.yaml").string(),
       "--allow", "127.0.0.1/32", "--param", "stats_period=0.1"});
  std::optional<ispace_dds::VisionStats> last;
  std::vector<double> xs;
  const auto poll = [&] {
    for (const auto& s : stats_reader.take()) {
      if (s.valid()) last = s.data();
    }
    for (const auto& s : pose_reader.take()) {
      if (s.valid() && sst_dds::view(s->id) == "owner") xs.push_back(s->x);
    }
  };
  const auto wait_received = [&](std::uint64_t n) {
    return wait_until(
        [&] {
          poll();
          return last && last->received >= n;
        },
        {}, 15s);
  };
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return last.has_value();
      },
      {}, 15s))
      << "adapter never came up";
  const Endpoint to{.address = 0x7F000001U, .port = port};
  UdpSocket camera(Endpoint{.address = 0x7F000001U, .port = 0});
  UdpSocket outside(Endpoint{.address = 0x7F000002U, .port = 0});  // loopback, but not allowed
  UdpSocket inside(Endpoint{.address = 0x7F000001U, .port = 0});   // allowed address, other port
  ASSERT_TRUE(camera.send_to(vision_packet(100, 1.0), to));
  ASSERT_TRUE(wait_received(1));
  ASSERT_TRUE(outside.send_to(vision_packet(101, 9.0), to));
  ASSERT_TRUE(inside.send_to(vision_packet(100 + 999, 9.0), to));
  ASSERT_TRUE(wait_received(3));
  EXPECT_EQ(last->refused_source, 1U);
  EXPECT_EQ(last->seq_jumps, 1U);
  // The next 50 genuine packets: none of them out of order.
  for (std::uint64_t seq = 101; seq <= 150; ++seq)
    ASSERT_TRUE(
        camera.send_to(vision_packet(seq, 1.0 + 0.01 * static_cast<double>(seq - 100)), to));
  ASSERT_TRUE(wait_received(53));
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return !xs.empty() && xs.back() == 1.5;
      },
      {}, 10s))
      << "the genuine stream's newest pose (seq 150) was published";
  EXPECT_EQ(last->out_of_order, 0U);
  EXPECT_EQ(last->last_seq, 150U);
  EXPECT_EQ(last->published + last->dropped, 51U);
  for (const double x : xs)
    EXPECT_LT(x, 2.0) << "a spoofed pose was published";
  EXPECT_TRUE(adapter.running());
  EXPECT_EQ(adapter.stop(), std::optional<int>(0));
}

TEST_F(IspaceProcesses, BridgeDropsANaNCommandStopsTheRobotAndFollowsTheNextValidOne) {
  use_domain(119);
  // The test is the robot (a UDP peer) and the dog brain and the cameras (DDS writers).
  UdpSocket robot(Endpoint{.address = 0x7F000001U, .port = 0});
  ChildProcess& bridge = start("robot_bridge", "ethoarena-robot-bridge",
                               {"--udp", robot.local_endpoint().str(), "--param",
                                "command_timeout=30", "--param", "vision_timeout=30"});
  runtime::Topic<sst_dds::DogCommand> commands(
      *participant_, sst_dds::topics::dog_command);
  runtime::Writer<sst_dds::DogCommand> command_writer(commands);
  runtime::Topic<sst_dds::DevicePose> poses(*participant_, sst_dds::topics::pose);
  runtime::Writer<sst_dds::DevicePose> pose_writer(poses);
  runtime::Topic<ispace_dds::RobotState> states(
      *participant_, ispace_dds::topics::robot_status);
  runtime::Reader<ispace_dds::RobotState> state_reader(states);
  std::optional<ispace_dds::RobotState> state;
  sst_dds::DogCommand command{};
  runtime::copy_bounded(command.id, "dog");
  command.vx = 0.3;
  command.tail_rate = 1.0;
  command.tail_length = 0.5;
  sst_dds::DevicePose pose{};
  runtime::copy_bounded(pose.id, "dog");
  pose.in_room = true;
  std::optional<wire::RobotCommand> received;
  const auto next_command = [&] {
    std::vector<std::byte> datagram;
    for (const auto& s : state_reader.take()) {
      if (s.valid()) state = s.data();
    }
    while (robot.receive(datagram)) {
      const auto decoded = wire::decode_robot_command(datagram);
      if (decoded.ok()) received = *decoded.value;
    }
    return received;
  };
  const auto moving = [&] {
    const auto c = next_command();
    const auto* v = c ? std::get_if<wire::BaseVelocity>(&c->motion) : nullptr;
    return v != nullptr && !c->stop && v->vx > 0.05;
  };
  const auto stopped = [&] {
    const auto c = next_command();
    const auto* v = c ? std::get_if<wire::BaseVelocity>(&c->motion) : nullptr;
    return v != nullptr && c->stop && v->vx == 0.0 && v->vy == 0.0;
  };
  // Until discovery has matched, commands may be lost: keep publishing until the robot moves.
  ASSERT_TRUE(wait_until(
      [&] {
        pose_writer.write(pose);
        command_writer.write(command);
        return moving();
      },
      {robot.fd()}, 20s))
      << "robot never moved";
  // One bad command (the reproduction: gaze = NaN). Neither timeout (30 s) can stop the robot.
  command.gaze = std::numeric_limits<double>::quiet_NaN();
  command_writer.write(command);
  ASSERT_TRUE(wait_until(stopped, {robot.fd()}, 5s)) << "the robot was not told to stop";
  EXPECT_TRUE(bridge.running()) << "the bridge must survive a bad command";
  ASSERT_TRUE(wait_until(
      [&] {
        (void)next_command();
        return state && state->bad_commands == 1;
      },
      {}, 5s))
      << "the bridge's status counts the dropped command";
  EXPECT_TRUE(stopped()) << "stays stopped until a valid command arrives";
  command.gaze = 0.0;
  command_writer.write(command);
  ASSERT_TRUE(wait_until(moving, {robot.fd()}, 5s)) << "a valid command moves it again";
  EXPECT_TRUE(bridge.running());
  EXPECT_EQ(bridge.stop(), std::optional<int>(0));
  EXPECT_TRUE(wait_until(stopped, {robot.fd()}, 2s)) << "and the shutdown stops it";
}

/// The whole loop: robot simulator (pty) -> truth -> vision simulator -> UDP -> vision adapter ->
/// pose
/// -> robot bridge (serial) -> robot simulator, driven by a fake dog brain.
class IspaceLoop : public IspaceProcesses {
 protected:
  void start_loop(int domain, const std::vector<std::string>& robot_params,
                  const std::vector<std::string>& bridge_params, bool udp_robot = false,
                  const std::vector<std::string>& vision_params = {}) {
    use_domain(domain);
    const std::uint16_t port = free_udp_port();
    const std::string robot_udp = "127.0.0.1:" + std::to_string(free_udp_port());
    const std::string link = (dir_ / "robot").string();
    const std::string map = (dir_ / "tags.yaml").string();
    std::vector<std::string> sim_args{udp_robot ? "--udp" : "--pty", udp_robot ? robot_udp : link};
    sim_args.insert(sim_args.end(), robot_params.begin(), robot_params.end());
    start("robot_sim", "ethoarena-robot-sim", sim_args);
    start("vision_adapter", "ethoarena-vision-adapter",
          {"--listen", "127.0.0.1:" + std::to_string(port), "--map", map});
    std::vector<std::string> vision_args{"--send-to", "127.0.0.1:" + std::to_string(port),
                                         "--map",     map,
                                         "--param",   "noise_m=0.002",
                                         "--param",   "noise_rad=0.005"};
    vision_args.insert(vision_args.end(), vision_params.begin(), vision_params.end());
    start("vision_sim", "ethoarena-vision-sim", vision_args);
    std::vector<std::string> bridge_args{udp_robot ? "--udp" : "--serial",
                                         udp_robot ? robot_udp : link};
    bridge_args.insert(bridge_args.end(), bridge_params.begin(), bridge_params.end());
    start("robot_bridge", "ethoarena-robot-bridge", bridge_args);
    sim_topic_.emplace(*participant_, ispace_dds::topics::sim_robot.name, ispace_dds::topics::robot_status.qos,
                       runtime::TopicType<ispace_dds::RobotState>::descriptor());
    sim_reader_.emplace(*sim_topic_);
    bridge_topic_.emplace(*participant_, ispace_dds::topics::robot_status);
    bridge_reader_.emplace(*bridge_topic_);
  }

  ChildProcess& start_dog(const std::string& name, double vx, double vy, int toy) {
    return start(name, "ispace_fake_dog",
                 {"--param", "vx=" + std::to_string(vx), "--param", "vy=" + std::to_string(vy),
                  "--param", "toy=" + std::to_string(toy)});
  }

  void poll() {
    for (const auto& s : sim_reader_->take()) {
      if (s.valid()) robot_ = s.data();
    }
    for (const auto& s : bridge_reader_->take()) {
      if (s.valid()) bridge_ = s.data();
    }
  }

  [[nodiscard]] double speed() const { return robot_ ? std::hypot(robot_->vx, robot_->vy) : 0.0; }

  std::optional<runtime::Topic<ispace_dds::RobotState>> sim_topic_;
  std::optional<runtime::Reader<ispace_dds::RobotState>> sim_reader_;
  std::optional<runtime::Topic<ispace_dds::RobotState>> bridge_topic_;
  std::optional<runtime::Reader<ispace_dds::RobotState>> bridge_reader_;
  std::optional<ispace_dds::RobotState> robot_;   ///< simulator's truth
  std::optional<ispace_dds::RobotState> bridge_;  ///< bridge's view
};

TEST_F(IspaceLoop, BridgeStopsTheRobotWithinItsTimeoutAfterTheDogBrainIsKilled) {
  // The simulator's own failsafe is off: only the bridge can stop it.
  start_loop(110, {"--param", "failsafe_timeout=0"}, {"--param", "command_timeout=0.5"});
  ChildProcess& dog = start_dog("dog_brain", 0.25, 0.0, 0);
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return speed() > 0.2;
      },
      {}, 20s))
      << "robot never started moving";
  EXPECT_EQ(bridge_->pose_source, 1) << "steering with the vision pose";
  dog.kill_hard();
  const auto killed = std::chrono::steady_clock::now();
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return speed() < 1e-3;
      },
      {}, 5s));
  const double stopped_after =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  // 0.5 s timeout + one 50 ms bridge cycle + deceleration at the robot's 2 m/s² limit (0.125 s) +
  // the simulator's 50 ms status period, with room for scheduling on a loaded 2-core machine.
  EXPECT_LT(stopped_after, 1.2);
  std::cerr << "robot stopped " << stopped_after << " s after the dog brain was killed\n";
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return bridge_ && bridge_->timed_out;
      },
      {}, 2s));
}

TEST_F(IspaceLoop, BridgeStopsTheRobotWhenItShutsDown) {
  start_loop(114, {"--param", "failsafe_timeout=0"}, {});
  start_dog("dog_brain", 0.25, 0.0, 0);
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return speed() > 0.2;
      },
      {}, 20s))
      << "robot never started moving";
  const auto stopping = std::chrono::steady_clock::now();
  EXPECT_EQ(child("robot_bridge").stop(), std::optional<int>(0));
  // The dog brain still commands motion and the robot's failsafe is off: only the bridge's last
  // command can have stopped it.
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return speed() < 1e-3;
      },
      {}, 3s));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - stopping).count(),
            1.5);
}

TEST_F(IspaceLoop, GripSequenceEndsWithTheToyHeldThenReleaseLeavesItBehind) {
  start_loop(111, {"--param", "start_heading=2.5", "--param", "toy_x=1.0", "--param", "toy_y=-0.6"},
             {});
  ChildProcess& fetch = start_dog("dog_brain", 0.0, 0.0, 1);
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return robot_ && robot_->gripper == 4;
      },
      {}, 40s))
      << "toy never held; bridge phase " << (bridge_ ? int{bridge_->grip_phase} : -1);
  // The bridge hears "holding" one status report after the simulator's truth says so.
  EXPECT_TRUE(wait_until(
      [&] {
        poll();
        return bridge_ && bridge_->grip_phase == 4;
      },
      {}, 2s));
  fetch.stop();
  start_dog("dog_brain_release", 0.0, 0.0, 2);
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return robot_->gripper == 1 && bridge_ && bridge_->grip_phase == 0;
      },
      {}, 20s));
  EXPECT_GT(std::hypot(robot_->x - robot_->toy_x, robot_->y - robot_->toy_y), 0.45)
      << "backed off the toy";
}

TEST_F(IspaceLoop, BridgeDrivesTheRobotOverUdpToo) {
  start_loop(113, {}, {}, /*udp_robot=*/true);
  start_dog("dog_brain", 0.0, 0.2, 0);
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return speed() > 0.15 && bridge_ && bridge_->link_up;
      },
      {}, 20s));
  // Facing its direction of motion (+y) after the turn.
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return std::abs(robot_->heading - 1.5707963) < 0.1;
      },
      {}, 10s));
  EXPECT_GT(bridge_->status_received, 0U);
  EXPECT_EQ(bridge_->crc_errors, 0U);
}

TEST_F(IspaceLoop, BridgeKeepsDrivingOnOdometryWhileVisionLosesTheRobot) {
  // Long occlusions (0.8 s, beyond the bridge's 0.3 s vision timeout), often.
  start_loop(115, {"--param", "failsafe_timeout=0"}, {}, false,
             {"--param", "occlusion_rate=1.5", "--param", "occlusion_s=0.8"});
  start_dog("dog_brain", 0.15, 0.0, 0);
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return speed() > 0.1 && bridge_ && bridge_->pose_source == 2;
      },
      {}, 20s))
      << "never drove on odometry";
  // Still moving while blind, and the odometry estimate stays near the truth.
  EXPECT_GT(speed(), 0.1);
  EXPECT_NEAR(bridge_->x, robot_->x, 0.1);
  EXPECT_NEAR(bridge_->y, robot_->y, 0.1);
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return bridge_->pose_source == 1;
      },
      {}, 10s))
      << "vision never came back";
}

TEST_F(IspaceLoop, BridgeReconnectsAfterTheSerialLineDropsAndComesBack) {
  start_loop(112, {"--param", "reopen_every=1.0", "--param", "reopen_gap=0.3"}, {});
  start_dog("dog_brain", 0.05, 0.0, 0);
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return bridge_ && bridge_->connects >= 3 && bridge_->link_up;
      },
      {}, 20s));
  EXPECT_GE(bridge_->disconnects, 2U);
  const std::uint64_t received = bridge_->status_received;
  ASSERT_TRUE(wait_until(
      [&] {
        poll();
        return bridge_->status_received > received + 5;
      },
      {}, 5s))
      << "status flows again after the reconnect";
}

}  // namespace
}  // namespace ethoarena::ispace_io
