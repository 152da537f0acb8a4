#include "ethoarena/wire/vision_intake.hpp"

#include <gtest/gtest.h>

#include "ethoarena/common/error.hpp"

namespace ethoarena::wire {
namespace {

TagMap test_map() {
  return TagMap::parse("tags: {1: owner, 2: stranger, 3: toy, 10: dog}\nmin_confidence: 0.5\n");
}

std::vector<std::byte> packet(std::uint64_t seq, std::uint64_t time_us = 1'000'000,
                              double x = 0.0) {
  return encode(VisionFrame{
      .seq = seq,
      .capture_time_us = time_us,
      .objects = {{.id = 1, .pose = {.x = x, .y = 0.0, .heading = 0.0}, .confidence = 1.0F},
                  {.id = 99, .pose = {}, .confidence = 1.0F},
                  {.id = 3, .pose = {}, .confidence = 0.1F}}});
}

std::vector<std::vector<std::byte>> one(std::vector<std::byte> datagram) {
  std::vector<std::vector<std::byte>> out;
  out.push_back(std::move(datagram));
  return out;
}

TEST(TagMap, ParsesAndRejects) {
  const TagMap map = test_map();
  ASSERT_NE(map.device(10), nullptr);
  EXPECT_EQ(*map.device(10), "dog");
  EXPECT_EQ(map.device(4), nullptr);
  EXPECT_THROW((void)TagMap::parse("nothing: here"), Error);
  EXPECT_THROW((void)TagMap::parse("tags: {x: owner}"), Error);
  EXPECT_THROW((void)TagMap::parse("tags: {1: owner}\nmin_confidence: 3"), Error);
  EXPECT_THROW((void)TagMap::parse("tags: [1, 2"), Error);
  // Not a map at all (found by fuzz_wire_config): an Error, not yaml-cpp's BadSubscript.
  EXPECT_THROW((void)TagMap::parse("rrotatoi"), Error);
  EXPECT_THROW((void)TagMap::parse("- 1\n- 2\n"), Error);
  const TagMap inline_map = TagMap::from_argument(" {tags: {10: dog}, min_confidence: 0.2}");
  ASSERT_NE(inline_map.device(10), nullptr);
  EXPECT_FLOAT_EQ(inline_map.min_confidence(), 0.2F);
  EXPECT_THROW((void)TagMap::from_argument("/nonexistent/tags.yaml"), Error);
}

TEST(VisionIntake, BurstPublishesOnlyTheNewest) {
  VisionIntake intake(test_map());
  std::vector<std::vector<std::byte>> burst;
  for (std::uint64_t seq = 1; seq <= 1000; ++seq)
    burst.push_back(packet(seq, 1'000'000 + seq, static_cast<double>(seq)));
  const auto result = intake.process(burst, 2'000'000);
  ASSERT_TRUE(result.frame);
  EXPECT_EQ(result.frame->seq, 1000U);
  ASSERT_EQ(result.poses.size(), 1U);
  EXPECT_EQ(result.poses[0].device, "owner");
  EXPECT_DOUBLE_EQ(result.poses[0].pose.x, 1000.0);
  EXPECT_EQ(intake.stats().received, 1000U);
  EXPECT_EQ(intake.stats().published, 1U);
  EXPECT_EQ(intake.stats().dropped, 999U);
  EXPECT_EQ(intake.stats().unknown_tags, 1U);
  EXPECT_EQ(intake.stats().low_confidence, 1U);
}

TEST(VisionIntake, BadPacketsAreCountedByKind) {
  VisionIntake intake(test_map());
  auto wrong_version = packet(5);
  wrong_version[4] = std::byte{9};
  auto truncated = packet(6);
  truncated.resize(truncated.size() - 3);
  std::vector<std::byte> oversized(kMaxPacketSize + 10, std::byte{'E'});
  auto garbage = packet(7);
  garbage[kHeaderSize] = std::byte{0xFF};
  const std::vector<std::vector<std::byte>> queue{
      packet(4), wrong_version, truncated,
      oversized, garbage,       std::vector<std::byte>{std::byte{'x'}}};
  const auto result = intake.process(queue, 0);
  ASSERT_TRUE(result.frame);
  EXPECT_EQ(result.frame->seq, 4U);
  const IntakeStats& s = intake.stats();
  EXPECT_EQ(s.wrong_version, 1U);
  EXPECT_EQ(s.truncated, 1U);
  EXPECT_EQ(s.oversized, 1U);
  EXPECT_EQ(s.wrong_magic, 1U);
  EXPECT_EQ(s.malformed, 5U);
  EXPECT_EQ(s.published, 1U);
}

TEST(VisionIntake, OutOfOrderAndStale) {
  VisionIntake intake(test_map(), {.max_age_us = 500'000});
  EXPECT_TRUE(intake.process(one(packet(50, 1'000'000)), 1'100'000).frame);
  EXPECT_FALSE(intake.process(one(packet(49, 1'000'000)), 1'100'000).frame);
  EXPECT_FALSE(intake.process(one(packet(50, 1'000'000)), 1'100'000).frame);  // duplicate
  EXPECT_EQ(intake.stats().out_of_order, 2U);
  EXPECT_FALSE(intake.process(one(packet(51, 1'000'000)), 2'000'000).frame);
  EXPECT_EQ(intake.stats().stale, 1U);
  // An empty cycle publishes nothing and counts nothing.
  const IntakeStats before = intake.stats();
  EXPECT_FALSE(intake.process({}, 4'000'000).frame);
  EXPECT_EQ(intake.stats(), before);
}

// One packet per cycle, as the adapter sees a 30 Hz sender at its 20 Hz cycle most of the time.
std::optional<std::uint64_t> feed(VisionIntake& intake, std::uint64_t seq,
                                  std::uint64_t source = 1) {
  const std::vector<std::uint64_t> sources{source};
  const auto result = intake.process(one(packet(seq, seq)), sources, seq);
  if (!result.frame) return std::nullopt;
  return result.frame->seq;
}

TEST(VisionIntakeSequence, OneSpoofedJumpIsRefusedAndTheGenuineStreamContinuesWithoutDrops) {
  VisionIntake intake(test_map());
  for (std::uint64_t seq = 1; seq <= 20; ++seq)
    ASSERT_EQ(feed(intake, seq), seq);
  // The reproduction of the report: seq = last + 999, from another source port.
  EXPECT_EQ(feed(intake, 20 + 999, /*source=*/2), std::nullopt);
  EXPECT_EQ(intake.stats().seq_jumps, 1U);
  for (std::uint64_t seq = 21; seq <= 70; ++seq)
    EXPECT_EQ(feed(intake, seq), seq) << "genuine packet " << seq << " refused";
  EXPECT_EQ(intake.stats().out_of_order, 0U);
  EXPECT_EQ(intake.stats().published, 70U);
  EXPECT_EQ(intake.stats().resyncs, 0U);
}

TEST(VisionIntakeSequence, ASpoofedJumpFromTheGenuineSourceIsRefusedToo) {
  VisionIntake intake(test_map());
  ASSERT_EQ(feed(intake, 100), 100U);
  EXPECT_EQ(feed(intake, 100 + 999), std::nullopt);
  EXPECT_EQ(feed(intake, 101), 101U);
  // Two agreeing jumps are not enough (resync_packets = 3) when a genuine packet lies between.
  EXPECT_EQ(feed(intake, 5000), std::nullopt);
  EXPECT_EQ(feed(intake, 5001), std::nullopt);
  EXPECT_EQ(feed(intake, 102), 102U);
  EXPECT_EQ(feed(intake, 5002), std::nullopt);
  EXPECT_EQ(intake.stats().seq_jumps, 4U);
  EXPECT_EQ(intake.stats().resyncs, 0U);
}

TEST(VisionIntakeSequence, ACameraRestartedWithANewBaseIsFollowedAfterThreePackets) {
  VisionIntake intake(test_map());
  for (std::uint64_t seq = 5000; seq <= 5010; ++seq)
    ASSERT_EQ(feed(intake, seq), seq);
  // The positioning system restarts at 1 (backwards) ...
  EXPECT_EQ(feed(intake, 1), std::nullopt);
  EXPECT_EQ(feed(intake, 2), std::nullopt);
  EXPECT_EQ(feed(intake, 3), 3U) << "the third consecutive packet re-synchronises";
  EXPECT_EQ(feed(intake, 4), 4U);
  EXPECT_EQ(intake.stats().out_of_order, 2U);
  EXPECT_EQ(intake.stats().resyncs, 1U);
  // ... or forwards, far ahead (a new base), with a lost frame in between.
  EXPECT_EQ(feed(intake, 90'000), std::nullopt);
  EXPECT_EQ(feed(intake, 90'002), std::nullopt);
  EXPECT_EQ(feed(intake, 90'003), 90'003U);
  EXPECT_EQ(intake.stats().seq_jumps, 2U);
  EXPECT_EQ(intake.stats().resyncs, 2U);
}

TEST(VisionIntakeSequence, CandidatesMustComeFromOneSourceAndAgree) {
  VisionIntake intake(test_map());
  ASSERT_EQ(feed(intake, 10), 10U);
  // Three far packets from three sources, then three that do not follow each other.
  EXPECT_EQ(feed(intake, 3000, 2), std::nullopt);
  EXPECT_EQ(feed(intake, 3001, 3), std::nullopt);
  EXPECT_EQ(feed(intake, 3002, 4), std::nullopt);
  EXPECT_EQ(feed(intake, 4000, 2), std::nullopt);
  EXPECT_EQ(feed(intake, 3999, 2), std::nullopt);
  EXPECT_EQ(feed(intake, 9000, 2), std::nullopt);
  EXPECT_EQ(intake.stats().resyncs, 0U);
  EXPECT_EQ(feed(intake, 11), 11U);
}

TEST(VisionIntakeSequence, ABurstAcrossARestartPublishesTheRestartedStreamsNewest) {
  VisionIntake intake(test_map());
  ASSERT_EQ(feed(intake, 700), 700U);
  std::vector<std::vector<std::byte>> burst;
  for (const std::uint64_t seq : {701U, 702U, 1U, 2U, 3U, 4U})
    burst.push_back(packet(seq, seq));
  const auto result = intake.process(burst, 0);
  ASSERT_TRUE(result.frame);
  EXPECT_EQ(result.frame->seq, 4U);
  EXPECT_EQ(intake.stats().resyncs, 1U);
  EXPECT_EQ(intake.stats().out_of_order, 2U);  // 1 and 2, before the resync at 3
  EXPECT_EQ(intake.stats().dropped, 3U);       // 701, 702, 3 superseded by 4
}

TEST(VisionIntakeSequence, RefusedSourcesAreCountedAsReceived) {
  VisionIntake intake(test_map());
  intake.count_refused_source();
  EXPECT_EQ(intake.stats().received, 1U);
  EXPECT_EQ(intake.stats().refused_source, 1U);
  EXPECT_EQ(intake.stats().malformed, 0U);
}

}  // namespace
}  // namespace ethoarena::wire
