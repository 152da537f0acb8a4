#include "ethoarena/runtime/qos.hpp"

#include <gtest/gtest.h>

#include "ethoarena/common/error.hpp"

namespace ethoarena::runtime {
namespace {
using std::chrono::milliseconds;

struct PresetCase {
  TopicKind kind;
  bool reliable;
  bool transient_local;
  std::optional<milliseconds> liveliness;
  std::optional<milliseconds> lifespan;
};

class QosPreset : public ::testing::TestWithParam<PresetCase> {};

// The QoS presets of docs/runtime.md ("QoS presets").
INSTANTIATE_TEST_SUITE_P(
    MiddlewareTable, QosPreset,
    ::testing::Values(
        PresetCase{TopicKind::kState, true, true, milliseconds(2000), std::nullopt},
        PresetCase{TopicKind::kSensorStream, false, false, std::nullopt, std::nullopt},
        PresetCase{TopicKind::kCommand, true, false, std::nullopt, milliseconds(300)},
        PresetCase{TopicKind::kFrame, true, false, std::nullopt, std::nullopt},
        PresetCase{TopicKind::kParameter, true, true, std::nullopt, std::nullopt},
        PresetCase{TopicKind::kHeartbeat, true, true, milliseconds(1000), std::nullopt}),
    [](const auto& info) { return std::string(to_string(info.param.kind)); });

TEST_P(QosPreset, MatchesTable) {
  const auto& c = GetParam();
  const QosSpec q = preset(c.kind);
  EXPECT_EQ(q.reliable, c.reliable);
  EXPECT_EQ(q.depth, 1);
  EXPECT_EQ(q.transient_local, c.transient_local);
  EXPECT_EQ(q.liveliness_lease, c.liveliness);
  EXPECT_EQ(q.lifespan, c.lifespan);
}

TEST_P(QosPreset, RoundTripsThroughDdsQos) {
  const QosSpec q = preset(GetParam().kind);
  const Qos dds(q);
  EXPECT_EQ(read_qos(dds.get()), q);
}

TEST_P(QosPreset, KindNameRoundTrips) {
  EXPECT_EQ(topic_kind_from_string(to_string(GetParam().kind)), GetParam().kind);
}

TEST(Qos, KeepAllAndDeadline) {
  QosSpec q = preset(TopicKind::kState);
  q.depth = 0;
  q.deadline = milliseconds(250);
  const Qos dds(q);
  EXPECT_EQ(read_qos(dds.get()), q);
  EXPECT_EQ(describe(q), "reliable keep-all transient-local liveliness 2000ms deadline 250ms");
}

TEST(Qos, UnknownKindNameThrows) {
  EXPECT_THROW((void)topic_kind_from_string("video"), Error);
}

}  // namespace
}  // namespace ethoarena::runtime
