// VisionAdapter driven in the test's process: real loopback UDP senders (the genuine positioning
// system and spoofers on other addresses and ports), DDS out on a loopback domain of its own.
#include "ethoarena/vision_adapter/vision_adapter.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "ethoarena/ispace_io/udp.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/wire/packet.hpp"
#include "test_context.hpp"

namespace ethoarena::vision_adapter {
namespace {

using ispace_io::Endpoint;
using ispace_io::UdpSocket;
using namespace std::chrono_literals;
constexpr std::uint32_t kLocalhost = 0x7F000001U;

std::vector<std::byte> packet(std::uint64_t seq, double owner_x) {
  return wire::encode(wire::VisionFrame{
      .seq = seq,
      .capture_time_us = seq,
      .objects = {
          {.id = 1, .pose = {.x = owner_x, .y = 0.5, .heading = 0.0}, .confidence = 1.0F}}});
}

class AdapterOnUdp : public ::testing::Test {
 protected:
  void configure(int domain, const std::string& allow, const std::string& calibration = "") {
    {
      const UdpSocket probe(Endpoint{.address = kLocalhost, .port = 0});
      listen_ = probe.local_endpoint();
    }
    ctx_.emplace(domain, "vision_adapter");
    ctx_->declare(adapter_);
    auto& p = ctx_->mutable_params();
    p.set("listen", listen_.str());
    p.set("map", "{tags: {1: owner}}");
    p.set("allow", allow);
    p.set("calibration", calibration);
    p.set("stats_period", "0");  // every cycle
    adapter_.on_configure(*ctx_);
    poses_.emplace(ctx_->participant(), sst_dds::topics::pose);
    auto keep_all = sst_dds::topics::pose.qos;
    keep_all.depth = 0;
    pose_reader_.emplace(*poses_, runtime::ReaderListeners{}, keep_all);
    stats_.emplace(ctx_->participant(), ispace_dds::topics::vision_stats);
    stats_reader_.emplace(*stats_);
  }

  /// Runs adapter cycles until the stats say `received` datagrams arrived (or 5 s pass).
  bool cycle_until_received(std::uint64_t received) {
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (std::chrono::steady_clock::now() < deadline) {
      adapter_.on_execute(*ctx_, ctx_->tick());
      for (const auto& s : stats_reader_->take()) {
        if (s.valid()) last_ = s.data();
      }
      for (const auto& s : pose_reader_->take()) {
        if (s.valid()) {
          xs_.push_back(s->x);
          poses_seen_.push_back(s.data());
        }
      }
      if (last_ && last_->received >= received) return true;
      (void)stats_reader_->wait_for_data(20ms);
    }
    return false;
  }

  Endpoint listen_;
  VisionAdapter adapter_;
  std::optional<ispace_test::TestContext> ctx_;
  std::optional<runtime::Topic<sst_dds::DevicePose>> poses_;
  std::optional<runtime::Reader<sst_dds::DevicePose>> pose_reader_;
  std::optional<runtime::Topic<ispace_dds::VisionStats>> stats_;
  std::optional<runtime::Reader<ispace_dds::VisionStats>> stats_reader_;
  std::optional<ispace_dds::VisionStats> last_;
  std::vector<double> xs_;  ///< every published owner x, in order
  std::vector<sst_dds::DevicePose> poses_seen_;
};

TEST_F(AdapterOnUdp, CalibrationFileCarriesPosesIntoTheRoomFrame) {
  // Cameras surveyed from the room's lower-right corner with their x axis along the room's y axis
  // (docs/ispace.md): vision (2.0, 0.5) heading 0 is room (5.5, 2.0) heading π/2, by hand.
  const auto file = std::filesystem::temp_directory_path() /
                    ("ethoarena-calibration-" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(file);
    out << "pairs:\n  - {vision: [0, 0], room: [6, 0]}\n  - {vision: [1, 0], room: [6, 1]}\n"
           "  - {vision: [0, 1], room: [5, 0]}\n";
  }
  configure(173, "", file.string());
  std::filesystem::remove(file);
  UdpSocket camera(Endpoint{.address = kLocalhost, .port = 0});
  ASSERT_TRUE(camera.send_to(packet(1, 2.0), listen_));
  ASSERT_TRUE(cycle_until_received(1));
  ASSERT_EQ(poses_seen_.size(), 1U);
  EXPECT_NEAR(poses_seen_[0].x, 5.5, 1e-9);
  EXPECT_NEAR(poses_seen_[0].y, 2.0, 1e-9);
  EXPECT_NEAR(poses_seen_[0].heading, std::numbers::pi / 2, 1e-9);
}

TEST_F(AdapterOnUdp, SpoofedDatagramsNeitherMoveThePoseNorStallTheGenuineStream) {
  configure(118, "127.0.0.1/32");
  UdpSocket camera(Endpoint{.address = kLocalhost, .port = 0});
  UdpSocket spoofer_outside(Endpoint{.address = 0x7F000002U, .port = 0});  // not allowed
  UdpSocket spoofer_inside(Endpoint{.address = kLocalhost, .port = 0});    // allowed, other port
  ASSERT_TRUE(camera.send_to(packet(10, 1.0), listen_));
  ASSERT_TRUE(cycle_until_received(1));
  ASSERT_EQ(xs_, std::vector<double>{1.0});

  ASSERT_TRUE(spoofer_outside.send_to(packet(11, 9.0), listen_));
  ASSERT_TRUE(spoofer_inside.send_to(packet(10 + 999, 9.0), listen_));
  ASSERT_TRUE(cycle_until_received(3));
  EXPECT_EQ(last_->refused_source, 1U);
  EXPECT_EQ(last_->seq_jumps, 1U);
  // The genuine stream goes on, one packet per cycle: every one of the next 50 is published.
  for (std::uint64_t seq = 11; seq <= 60; ++seq) {
    ASSERT_TRUE(camera.send_to(packet(seq, 1.0 + 0.01 * static_cast<double>(seq - 10)), listen_));
    ASSERT_TRUE(cycle_until_received(3 + seq - 10));
  }
  EXPECT_EQ(last_->out_of_order, 0U);
  EXPECT_EQ(last_->dropped, 0U);
  EXPECT_EQ(last_->published, 51U);
  EXPECT_EQ(last_->last_seq, 60U);
  EXPECT_EQ(last_->resyncs, 0U);
  ASSERT_EQ(xs_.size(), 51U);
  for (const double x : xs_)
    EXPECT_LT(x, 2.0) << "a spoofed pose was published";
  EXPECT_DOUBLE_EQ(xs_.back(), 1.5);
}

TEST_F(AdapterOnUdp, ARestartedCameraOnANewPortIsFollowedAfterThreePackets) {
  configure(123, "");
  {
    UdpSocket camera(Endpoint{.address = kLocalhost, .port = 0});
    ASSERT_TRUE(camera.send_to(packet(5000, 1.0), listen_));
    ASSERT_TRUE(cycle_until_received(1));
  }
  UdpSocket restarted(Endpoint{.address = kLocalhost, .port = 0});
  for (std::uint64_t seq = 1; seq <= 3; ++seq) {
    ASSERT_TRUE(restarted.send_to(packet(seq, 2.0 + static_cast<double>(seq)), listen_));
    ASSERT_TRUE(cycle_until_received(1 + seq));
  }
  EXPECT_EQ(last_->out_of_order, 2U);
  EXPECT_EQ(last_->resyncs, 1U);
  EXPECT_EQ(last_->last_seq, 3U);
  EXPECT_EQ(xs_, (std::vector<double>{1.0, 5.0}));
}

TEST_F(AdapterOnUdp, BadAllowListIsAUsageError) {
  ctx_.emplace(124, "vision_adapter");
  ctx_->declare(adapter_);
  ctx_->mutable_params().set("map", "{tags: {1: owner}}");
  ctx_->mutable_params().set("listen", "127.0.0.1:0");
  ctx_->mutable_params().set("allow", "127.0.0.1/40");
  try {
    adapter_.on_configure(*ctx_);
    ADD_FAILURE() << "accepted /40";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kUsage);
  }
}

}  // namespace
}  // namespace ethoarena::vision_adapter
