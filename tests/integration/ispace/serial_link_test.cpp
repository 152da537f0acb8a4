#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "ethoarena/common/error.hpp"
#include "ethoarena/ispace_io/robot_link.hpp"
#include "ethoarena/wire/packet.hpp"
#include "wait_until.hpp"

namespace ethoarena::ispace_io {
namespace {

using testing::wait_until;
using namespace std::string_view_literals;

class SerialLinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("ethoarena-ispace-" + std::to_string(::getpid()) + "-" + info->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  [[nodiscard]] std::filesystem::path link() const { return dir_ / "robot"; }

  std::filesystem::path dir_;
};

std::vector<std::byte> text(std::string_view s) {
  std::vector<std::byte> out;
  for (const char c : s)
    out.push_back(static_cast<std::byte>(c));
  return out;
}

TEST_F(SerialLinkTest, GarbageIsSkippedAndCrcErrorCounted) {
  PtyRobotPort robot(link());
  const auto bridge = make_serial_link(link(), 115200);
  ASSERT_TRUE(bridge->connected());
  robot.write_raw(text("line noise \xA5\xA5 \x5A"));
  robot.send({.seq = 1, .online = true});
  auto damaged = wire::encode_frame(wire::encode(wire::RobotStatus{.seq = 2, .online = true}));
  damaged[7] ^= std::byte{0x40};
  robot.write_raw(damaged);
  robot.write_raw(text("\x00\x01\x02"sv));
  robot.send({.seq = 3, .online = true, .gripper = wire::GripperState::kHolding});

  std::vector<wire::RobotStatus> statuses;
  ASSERT_TRUE(wait_until(
      [&] {
        bridge->poll(statuses);
        return statuses.size() >= 2;
      },
      {bridge->fd()}));
  ASSERT_EQ(statuses.size(), 2U);
  EXPECT_EQ(statuses[0].seq, 1U);
  EXPECT_EQ(statuses[1].seq, 3U);
  EXPECT_EQ(statuses[1].gripper, wire::GripperState::kHolding);
  EXPECT_EQ(bridge->stats().crc_errors, 1U);
  EXPECT_GE(bridge->stats().skipped_bytes, 14U);
}

TEST_F(SerialLinkTest, CommandsReachTheRobot) {
  PtyRobotPort robot(link());
  const auto bridge = make_serial_link(link(), 57600);
  const wire::RobotCommand command{.seq = 5,
                                   .motion = wire::Pose2{.x = 1.0, .y = 2.0, .heading = 0.5},
                                   .gripper = wire::GripperCommand::kClose,
                                   .tail = {.wag_rate_hz = 3.0, .length = 1.0}};
  ASSERT_TRUE(bridge->send(command));
  std::vector<wire::RobotCommand> commands;
  ASSERT_TRUE(wait_until(
      [&] {
        robot.poll(commands);
        return !commands.empty();
      },
      {robot.fd()}));
  EXPECT_EQ(commands[0], command);
}

TEST_F(SerialLinkTest, ReconnectsAfterThePtyIsClosedAndReopened) {
  PtyRobotPort robot(link());
  const auto bridge = make_serial_link(link(), 115200, std::chrono::milliseconds(20));
  ASSERT_TRUE(bridge->connected());
  std::vector<wire::RobotStatus> statuses;
  robot.close();
  ASSERT_TRUE(wait_until(
      [&] {
        bridge->poll(statuses);
        return !bridge->connected();
      },
      {bridge->fd()}));
  EXPECT_FALSE(bridge->send({}));
  robot.reopen();
  ASSERT_TRUE(wait_until(
      [&] {
        bridge->poll(statuses);
        return bridge->connected();
      },
      {}));
  EXPECT_EQ(bridge->stats().connects, 2U);
  EXPECT_EQ(bridge->stats().disconnects, 1U);
  robot.send({.seq = 9, .online = true});
  ASSERT_TRUE(wait_until(
      [&] {
        bridge->poll(statuses);
        return !statuses.empty();
      },
      {bridge->fd()}));
  EXPECT_EQ(statuses.back().seq, 9U);
  ASSERT_TRUE(bridge->send({.seq = 10}));
  std::vector<wire::RobotCommand> commands;
  ASSERT_TRUE(wait_until(
      [&] {
        robot.poll(commands);
        return !commands.empty();
      },
      {robot.fd()}));
  EXPECT_EQ(commands[0].seq, 10U);
}

TEST_F(SerialLinkTest, MissingDeviceIsRetriedNotFatal) {
  const auto bridge = make_serial_link(link(), 115200, std::chrono::milliseconds(20));
  EXPECT_FALSE(bridge->connected());
  PtyRobotPort robot(link());
  std::vector<wire::RobotStatus> statuses;
  EXPECT_TRUE(wait_until(
      [&] {
        bridge->poll(statuses);
        return bridge->connected();
      },
      {}));
  EXPECT_THROW((void)make_serial_link(link(), 12345), Error);
}

}  // namespace
}  // namespace ethoarena::ispace_io
