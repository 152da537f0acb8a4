#include "ethoarena/ispace_io/udp.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include "ethoarena/common/error.hpp"
#include "ethoarena/ispace_io/robot_link.hpp"
#include "ethoarena/wire/packet.hpp"
#include "ethoarena/wire/vision_intake.hpp"
#include "wait_until.hpp"

namespace ethoarena::ispace_io {
namespace {

using testing::wait_until;

const Endpoint kLoopbackAny{.address = 0x7F000001U, .port = 0};

Endpoint local_endpoint_of(int fd) {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  EXPECT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len), 0);
  return {.address = ntohl(a.sin_addr.s_addr), .port = ntohs(a.sin_port)};
}

std::vector<std::byte> vision_packet(std::uint64_t seq) {
  return wire::encode(wire::VisionFrame{
      .seq = seq,
      .capture_time_us = seq,
      .objects = {{.id = 1,
                   .pose = {.x = static_cast<double>(seq), .y = 0.0, .heading = 0.0},
                   .confidence = 1.0F}}});
}

wire::TagMap tag_map() {
  return wire::TagMap({{1, "owner"}});
}

TEST(UdpEndpoint, Parses) {
  EXPECT_EQ(parse_endpoint("127.0.0.1:7000"), (Endpoint{.address = 0x7F000001U, .port = 7000}));
  EXPECT_EQ(parse_endpoint("localhost:1").address, 0x7F000001U);
  EXPECT_EQ(parse_endpoint("127.0.0.1:7000").str(), "127.0.0.1:7000");
  EXPECT_THROW((void)parse_endpoint("127.0.0.1"), Error);
  EXPECT_THROW((void)parse_endpoint("127.0.0.1:70000"), Error);
  EXPECT_THROW((void)parse_endpoint(":5"), Error);
}

TEST(UdpVision, BurstOfAThousandPublishesOnlyTheNewest) {
  UdpSocket receiver(kLoopbackAny);
  UdpSocket sender(kLoopbackAny);
  const Endpoint to = receiver.local_endpoint();
  for (std::uint64_t seq = 1; seq <= 1000; ++seq)
    ASSERT_TRUE(sender.send_to(vision_packet(seq), to));

  // Everything queued since the previous cycle is one cycle's input.
  std::vector<std::vector<std::byte>> queue;
  std::uint32_t kernel_drops = 0;
  ASSERT_TRUE(wait_until(
      [&] {
        kernel_drops += receiver.drain(queue, wire::kMaxPacketSize).kernel_drops;
        return !queue.empty() && wire::decode_vision(queue.back()).value->seq == 1000;
      },
      {receiver.fd()}));
  EXPECT_EQ(kernel_drops, 0U);
  EXPECT_EQ(queue.size(), 1000U);
  wire::VisionIntake intake(tag_map());
  const auto result = intake.process(queue, 0);
  ASSERT_TRUE(result.frame);
  EXPECT_EQ(result.frame->seq, 1000U);
  ASSERT_EQ(result.poses.size(), 1U);
  EXPECT_DOUBLE_EQ(result.poses[0].pose.x, 1000.0);
  EXPECT_EQ(intake.stats().published, 1U);
  EXPECT_EQ(intake.stats().dropped, 999U);
  // The next cycle has nothing new.
  queue.clear();
  (void)receiver.drain(queue, wire::kMaxPacketSize);
  EXPECT_FALSE(intake.process(queue, 0).frame);
}

TEST(UdpVision, BadDatagramsAreDroppedAndCountedAndTheNextGoodOneIsPublished) {
  UdpSocket receiver(kLoopbackAny);
  UdpSocket sender(kLoopbackAny);
  const Endpoint to = receiver.local_endpoint();
  auto truncated = vision_packet(2);
  truncated.resize(truncated.size() - 2);
  auto wrong_version = vision_packet(3);
  wrong_version[4] = std::byte{2};
  const std::vector<std::byte> oversized(wire::kMaxPacketSize + 100, std::byte{'E'});
  const std::vector<std::byte> text{std::byte{'h'}, std::byte{'i'}};
  auto garbage = vision_packet(4);
  for (std::size_t i = wire::kHeaderSize; i < garbage.size(); ++i)
    garbage[i] = std::byte{0xFF};
  for (const std::vector<std::byte>* d : std::initializer_list<const std::vector<std::byte>*>{
           &truncated, &wrong_version, &oversized, &text, &garbage})
    ASSERT_TRUE(sender.send_to(*d, to));
  ASSERT_TRUE(sender.send_to(vision_packet(5), to));

  std::vector<std::vector<std::byte>> queue;
  wire::VisionIntake intake(tag_map());
  std::size_t oversized_seen = 0;
  ASSERT_TRUE(wait_until(
      [&] {
        const DrainResult r = receiver.drain(queue, wire::kMaxPacketSize);
        oversized_seen += r.oversized;
        return queue.size() + oversized_seen == 6;
      },
      {receiver.fd()}));
  for (std::size_t i = 0; i < oversized_seen; ++i)
    intake.count_oversized();
  const auto result = intake.process(queue, 0);
  ASSERT_TRUE(result.frame);
  EXPECT_EQ(result.frame->seq, 5U);
  const wire::IntakeStats& s = intake.stats();
  EXPECT_EQ(s.received, 6U);
  EXPECT_EQ(s.malformed, 5U);
  EXPECT_EQ(s.truncated, 1U);
  EXPECT_EQ(s.wrong_version, 1U);
  EXPECT_EQ(s.oversized, 1U);
  EXPECT_EQ(s.wrong_magic, 1U);
  EXPECT_EQ(s.published, 1U);
}

TEST(UdpRobotLink, CommandsAndStatusBothWays) {
  UdpRobotPort robot(kLoopbackAny);
  const auto link = make_udp_link(robot.local_endpoint(), std::chrono::milliseconds(500));
  EXPECT_FALSE(link->connected());
  wire::RobotCommand command{.seq = 7, .motion = wire::BaseVelocity{.vx = 0.2}};
  ASSERT_TRUE(link->send(command));
  std::vector<wire::RobotCommand> commands;
  ASSERT_TRUE(wait_until(
      [&] {
        robot.poll(commands);
        return !commands.empty();
      },
      {robot.fd()}));
  EXPECT_EQ(commands[0], command);
  robot.send(wire::RobotStatus{.seq = 1, .online = true, .last_command_seq = 7});
  std::vector<wire::RobotStatus> statuses;
  ASSERT_TRUE(wait_until(
      [&] {
        link->poll(statuses);
        return !statuses.empty();
      },
      {link->fd()}));
  EXPECT_EQ(statuses[0].last_command_seq, 7U);
  EXPECT_TRUE(link->connected());
  // The robot falls silent: after the peer timeout the link reports it offline.
  EXPECT_TRUE(wait_until(
      [&] {
        link->poll(statuses);
        return !link->connected();
      },
      {link->fd()}));
  EXPECT_EQ(link->stats().disconnects, 1U);
}

TEST(UdpRobotLink, StatusFromAnotherAddressOrPortIsCountedNotAccepted) {
  UdpRobotPort robot(kLoopbackAny);
  const auto link = make_udp_link(robot.local_endpoint());
  // Bound to loopback (the address that routes to this robot), never 0.0.0.0.
  EXPECT_EQ(local_endpoint_of(link->fd()).address, 0x7F000001U);
  ASSERT_TRUE(link->send(wire::RobotCommand{.seq = 1}));
  std::vector<wire::RobotCommand> commands;
  ASSERT_TRUE(wait_until(
      [&] {
        robot.poll(commands);
        return !commands.empty();
      },
      {robot.fd()}));
  const Endpoint bridge = local_endpoint_of(link->fd());
  UdpSocket other_address(Endpoint{.address = 0x7F000002U, .port = 0});
  UdpSocket other_port(kLoopbackAny);
  const auto forged = wire::encode(wire::RobotStatus{.seq = 9, .online = true, .battery = 0.1F});
  ASSERT_TRUE(other_address.send_to(forged, bridge));
  ASSERT_TRUE(other_port.send_to(forged, bridge));
  robot.send(wire::RobotStatus{.seq = 1, .online = true, .battery = 0.8F});
  std::vector<wire::RobotStatus> statuses;
  ASSERT_TRUE(wait_until(
      [&] {
        link->poll(statuses);
        return !statuses.empty();
      },
      {link->fd()}));
  ASSERT_EQ(statuses.size(), 1U);
  EXPECT_FLOAT_EQ(statuses[0].battery, 0.8F);
  EXPECT_EQ(link->stats().foreign, 2U);
  EXPECT_EQ(link->stats().received, 1U);
}

}  // namespace
}  // namespace ethoarena::ispace_io
