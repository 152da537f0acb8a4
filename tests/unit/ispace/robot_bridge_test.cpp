// RobotBridge driven in the test's process: DDS in (a loopback domain of its own), a real UDP
// socket as the robot.
#include "ethoarena/robot_bridge/robot_bridge.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ethoarena/ispace_io/udp.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/wire/packet.hpp"
#include "test_context.hpp"

namespace ethoarena::robot_bridge {
namespace {

using ispace_io::Endpoint;
using ispace_io::UdpSocket;
using namespace std::chrono_literals;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint32_t kLocalhost = 0x7F000001U;

sst_dds::DogCommand command(double vx, double gaze = 0.0) {
  sst_dds::DogCommand c{};
  runtime::copy_bounded(c.id, "dog");
  c.vx = vx;
  c.gaze = gaze;
  c.tail_rate = 1.0;
  c.tail_length = 0.5;
  return c;
}

TEST(CheckCommand, NamesTheFirstBadField) {
  EXPECT_EQ(check_command(command(0.2)), std::nullopt);
  EXPECT_EQ(check_command(command(0.2, kNaN)), "gaze is not finite");
  EXPECT_EQ(check_command(command(std::numeric_limits<double>::infinity())), "vx is not finite");
  auto c = command(0.0);
  c.tail_length = -kNaN;
  EXPECT_EQ(check_command(c), "tail_length is not finite");
  c = command(0.0);
  c.toy = 3;
  EXPECT_EQ(check_command(c), "toy action 3 is unknown");
}

/// The bridge on a UDP robot that the test plays with a plain socket.
class BridgeOnUdp : public ::testing::Test {
 protected:
  void configure(int domain, const std::vector<std::string>& assignments = {}) {
    ctx_.emplace(domain, "robot_bridge");
    ctx_->declare(bridge_);
    ctx_->mutable_params().set("udp", robot_.local_endpoint().str());
    // Neither timeout can be what stops the robot in these tests.
    ctx_->mutable_params().set("command_timeout", "30");
    ctx_->mutable_params().set("vision_timeout", "30");
    for (const std::string& a : assignments)
      ctx_->mutable_params().set_assignment(a);
    bridge_.on_configure(*ctx_);
    const auto& p = ctx_->participant();
    commands_.emplace(p, sst_dds::topics::dog_command);
    command_writer_.emplace(*commands_);
    poses_.emplace(p, sst_dds::topics::pose);
    pose_writer_.emplace(*poses_);
    states_.emplace(p, ispace_dds::topics::robot_status);
    state_reader_.emplace(*states_);
    sst_dds::DevicePose dog{};
    runtime::copy_bounded(dog.id, "dog");
    dog.in_room = true;
    pose_writer_->write(dog);
  }

  /// Runs bridge cycles until the robot receives a command for which `done` holds (or 5 s pass);
  /// `done` sees every command in order.
  template <class Done>
  bool run_until(Done done) {
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    std::vector<std::byte> datagram;
    while (std::chrono::steady_clock::now() < deadline) {
      bridge_.on_execute(*ctx_, ctx_->tick());
      take_states();
      while (robot_.receive(datagram, &bridge_endpoint_)) {
        const auto decoded = wire::decode_robot_command(datagram);
        if (decoded.ok() && done(*decoded.value)) return true;
      }
      (void)robot_.wait(std::chrono::steady_clock::now() + 20ms);
    }
    return false;
  }

  void take_states() {
    for (const auto& s : state_reader_->take()) {
      if (s.valid()) state_ = s.data();
    }
  }

  static bool moving(const wire::RobotCommand& c) {
    const auto* v = std::get_if<wire::BaseVelocity>(&c.motion);
    return !c.stop && v != nullptr && v->vx > 0.05;
  }
  static bool stopped(const wire::RobotCommand& c) {
    const auto* v = std::get_if<wire::BaseVelocity>(&c.motion);
    return c.stop && v != nullptr && v->vx == 0.0 && v->vy == 0.0 && v->omega == 0.0;
  }

  UdpSocket robot_{Endpoint{.address = kLocalhost, .port = 0}};
  Endpoint bridge_endpoint_;
  RobotBridge bridge_;
  std::optional<ispace_test::TestContext> ctx_;
  std::optional<runtime::Topic<sst_dds::DogCommand>> commands_;
  std::optional<runtime::Writer<sst_dds::DogCommand>> command_writer_;
  std::optional<runtime::Topic<sst_dds::DevicePose>> poses_;
  std::optional<runtime::Writer<sst_dds::DevicePose>> pose_writer_;
  std::optional<runtime::Topic<ispace_dds::RobotState>> states_;
  std::optional<runtime::Reader<ispace_dds::RobotState>> state_reader_;
  std::optional<ispace_dds::RobotState> state_;
};

TEST_F(BridgeOnUdp, ABadCommandIsDroppedAndStopsTheRobotUntilAValidOneArrives) {
  configure(116);
  command_writer_->write(command(0.3));
  ASSERT_TRUE(run_until(moving)) << "never moved on a valid command";

  ::testing::internal::CaptureStderr();
  command_writer_->write(command(0.3, kNaN));
  ASSERT_TRUE(run_until(stopped)) << "a NaN gaze must stop the robot";
  // More bad commands: still stopped, each counted, one log line for all of them.
  for (int i = 0; i < 5; ++i)  // within the reader's depth (8)
    command_writer_->write(command(0.3, kNaN));
  int cycles = 0;
  EXPECT_TRUE(run_until([&](const wire::RobotCommand& c) {
    EXPECT_TRUE(stopped(c)) << "moved without a valid command";
    return ++cycles == 10;
  }));
  const std::string log = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(log.find("dropped a bad dog command (gaze is not finite)"), std::string::npos) << log;
  EXPECT_EQ(log.find("dropped a bad dog command", log.find("dropped a bad dog command") + 1),
            std::string::npos)
      << "rate-limited: one line for six bad commands within 5 s\n"
      << log;

  command_writer_->write(command(0.3));
  ASSERT_TRUE(run_until(moving)) << "a valid command after the bad ones moves the robot again";
  ASSERT_TRUE(state_);
  EXPECT_EQ(state_->bad_commands, 6U);
  EXPECT_EQ(state_->bad_poses, 0U);
}

TEST_F(BridgeOnUdp, ANonFinitePoseIsDroppedAndCounted) {
  configure(121);
  command_writer_->write(command(0.3));
  ASSERT_TRUE(run_until(moving));
  sst_dds::DevicePose bad{};
  runtime::copy_bounded(bad.id, "dog");
  bad.x = kNaN;
  bad.in_room = true;
  pose_writer_->write(bad);
  // The bridge keeps steering with the valid pose it had; every command stays sendable.
  ASSERT_TRUE(run_until([&](const wire::RobotCommand& c) {
    EXPECT_TRUE(moving(c));
    return state_ && state_->bad_poses == 1;
  }));
  EXPECT_DOUBLE_EQ(state_->x, 0.0);
  EXPECT_EQ(state_->pose_source, 1) << "vision";
}

TEST_F(BridgeOnUdp, StatusIsAcceptedOnlyFromTheRobotsAddressAndPort) {
  configure(117);
  // The first command tells the test where the bridge listens: on loopback, not 0.0.0.0.
  ASSERT_TRUE(run_until([](const wire::RobotCommand&) { return true; }));
  EXPECT_EQ(bridge_endpoint_.address, kLocalhost);

  const auto status = [](float battery, const char* text) {
    return wire::encode(wire::RobotStatus{
        .seq = 1, .online = true, .battery = battery, .error_code = 0, .error_text = text});
  };
  // Forged from another address, and from the robot's address but another port ...
  UdpSocket other_address(Endpoint{.address = 0x7F000002U, .port = 0});
  UdpSocket other_port(Endpoint{.address = kLocalhost, .port = 0});
  ASSERT_TRUE(other_address.send_to(status(0.11F, "forged"), bridge_endpoint_));
  ASSERT_TRUE(other_port.send_to(status(0.22F, "forged"), bridge_endpoint_));
  // ... then the genuine one, from the robot's socket.
  ASSERT_TRUE(robot_.send_to(status(0.9F, ""), bridge_endpoint_));
  ASSERT_TRUE(
      run_until([&](const wire::RobotCommand&) { return state_ && state_->status_received >= 1; }));
  EXPECT_EQ(state_->status_received, 1U);
  EXPECT_EQ(state_->foreign_status, 2U);
  EXPECT_FLOAT_EQ(state_->battery, 0.9F);
  EXPECT_TRUE(state_->link_up);
}

TEST_F(BridgeOnUdp, BindsTheGivenLocalAddress) {
  std::uint16_t port = 0;
  {
    const UdpSocket probe(Endpoint{.address = kLocalhost, .port = 0});
    port = probe.local_endpoint().port;
  }
  configure(122, {"bind=127.0.0.1:" + std::to_string(port)});
  ASSERT_TRUE(run_until([](const wire::RobotCommand&) { return true; }));
  EXPECT_EQ(bridge_endpoint_, (Endpoint{.address = kLocalhost, .port = port}));
}

}  // namespace
}  // namespace ethoarena::robot_bridge
