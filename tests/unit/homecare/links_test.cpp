// The home-care system's network links, without a network: the ultrasonic and Pioneer packets
// (core/wire), the ultrasonic adapter's intake (every dropped datagram counted, and why) and the
// simulated Pioneer behind ethoarena-pioneer-sim (lock-step steps equal the in-process base; the
// base stops when commands go silent; it never moves sideways). References: the packet layout of
// core/wire packet.hpp, the in-process base (HomeWorld), circle geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare/home_world.hpp"
#include "ethoarena/homecare/pioneer_sim.hpp"
#include "ethoarena/homecare/ultrasonic_intake.hpp"
#include "ethoarena/wire/packet.hpp"
#include "homecare_test_support.hpp"

namespace ethoarena::homecare {
namespace {

using testing::scene;

wire::UltrasonicFrame frame(std::uint64_t seq, std::uint32_t tag = 1) {
  return {.seq = seq,
          .time_us = seq * 100000,
          .tag = tag,
          .readings = {{.beacon = 0, .tof_us = 5000}, {.beacon = 3, .tof_us = 6123}}};
}

TEST(UltrasonicPackets, FrameRoundTripsAndBadPacketsAreRefused) {
  const auto bytes = wire::encode(frame(7));
  ASSERT_GE(bytes.size(), wire::kHeaderSize);
  // The header: magic "EAUS", version 1, kind 4, length = the payload (core/wire packet.hpp).
  EXPECT_EQ(static_cast<char>(bytes[0]), 'E');
  EXPECT_EQ(static_cast<char>(bytes[2]), 'U');
  EXPECT_EQ(std::to_integer<int>(bytes[5]), 4);
  const auto d = wire::decode_ultrasonic(bytes);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(*d.value, frame(7));

  EXPECT_EQ(wire::decode_ultrasonic(std::span(bytes).first(bytes.size() - 1)).status,
            wire::DecodeStatus::kTruncated);
  auto other_version = bytes;
  other_version[4] = std::byte{2};
  EXPECT_EQ(wire::decode_ultrasonic(other_version).status, wire::DecodeStatus::kWrongVersion);
  const auto vision = wire::encode(wire::VisionFrame{});
  EXPECT_EQ(wire::decode_ultrasonic(vision).status, wire::DecodeStatus::kWrongMagic);
  wire::UltrasonicFrame big = frame(1);
  big.readings.assign(wire::kMaxUltrasonicReadings + 1, {.beacon = 1, .tof_us = 1});
  EXPECT_THROW((void)wire::encode(big), Error);
  wire::UltrasonicFrame far = frame(1);
  far.readings[0].beacon = 70000;  // beacon indices are 16-bit
  EXPECT_THROW((void)wire::encode(far), Error);
}

TEST(PioneerPackets, CommandAndStatusRoundTripAndNonFiniteIsRefused) {
  const wire::PioneerCommand c{.seq = 3,
                               .time_us = 9,
                               .v = 0.25,
                               .w = -0.5,
                               .step_s = 0.1,
                               .device = {.left_ear_deg = 90,
                                          .right_ear_deg = 60,
                                          .led = 4,
                                          .led_on = true,
                                          .speech = "Please come: the resident may have fallen."},
                               .stop = false};
  const auto dc = wire::decode_pioneer_command(wire::encode(c));
  ASSERT_TRUE(dc.ok());
  EXPECT_EQ(*dc.value, c);
  const wire::PioneerStatus s{.seq = 1, .x = 5.9, .y = 0.5, .theta = 1.0, .last_command_seq = 3};
  const auto bytes = wire::encode(s);
  const auto ds = wire::decode_pioneer_status(bytes);
  ASSERT_TRUE(ds.ok());
  EXPECT_EQ(*ds.value, s);
  // A status where a command is expected is of the right link but the wrong kind.
  EXPECT_EQ(wire::decode_pioneer_command(bytes).status, wire::DecodeStatus::kWrongKind);
  wire::PioneerCommand bad = c;
  bad.v = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)wire::encode(bad), Error);
  bad = c;
  bad.device.speech.assign(wire::kMaxSpeech + 1, 'a');
  EXPECT_THROW((void)wire::encode(bad), Error);
}

TEST(UltrasonicIntake, CountsEveryDroppedDatagramByItsReason) {
  UltrasonicIntake intake(1);
  EXPECT_TRUE(intake.accept(wire::encode(frame(1))).has_value());
  EXPECT_FALSE(intake.accept(wire::encode(frame(1))).has_value());     // a duplicate
  EXPECT_FALSE(intake.accept(wire::encode(frame(2, 9))).has_value());  // another tag
  const std::vector<std::byte> junk(40, std::byte{0x5A});
  EXPECT_FALSE(intake.accept(junk).has_value());
  const auto good = wire::encode(frame(3));
  EXPECT_FALSE(intake.accept(std::span(good).first(8)).has_value());
  const std::vector<std::byte> huge(5000, std::byte{0});
  EXPECT_FALSE(intake.accept(huge).has_value());
  intake.count_refused_source();
  EXPECT_TRUE(intake.accept(good).has_value());  // the stream goes on
  const UltrasonicIntakeStats& s = intake.stats();
  EXPECT_EQ(s.received, 8U);
  EXPECT_EQ(s.accepted, 2U);
  EXPECT_EQ(s.out_of_order, 1U);
  EXPECT_EQ(s.unknown_tag, 1U);
  EXPECT_EQ(s.wrong_magic, 1U);
  EXPECT_EQ(s.truncated, 1U);
  EXPECT_EQ(s.oversized, 1U);
  EXPECT_EQ(s.malformed, 3U);
  EXPECT_EQ(s.refused_source, 1U);
  EXPECT_EQ(s.received,
            s.accepted + s.out_of_order + s.unknown_tag + s.malformed + s.refused_source);
}

TEST(UltrasonicIntake, WireFrameKeepsTheSimulatorsReadings) {
  UltrasonicSimulator sonar(scene().apartment, {}, 4);
  const RangeFrame f = sonar.measure({2.0, 2.0, 1.4}, 12.3);
  ASSERT_FALSE(f.readings.empty());
  const RangeFrame back =
      to_range_frame(*wire::decode_ultrasonic(wire::encode(to_wire(f))).value, f.time);
  EXPECT_EQ(back.sequence, f.sequence);
  EXPECT_EQ(back.time, f.time);
  ASSERT_EQ(back.readings.size(), f.readings.size());
  for (std::size_t i = 0; i < f.readings.size(); ++i) {
    EXPECT_EQ(back.readings[i].beacon, f.readings[i].beacon);
    EXPECT_EQ(back.readings[i].tof_us, f.readings[i].tof_us);
  }
}

PioneerSimConfig at_dock(bool lockstep) {
  const Apartment& apt = scene().apartment;
  const Place& dock = apt.place(apt.dock_place);
  return {.start = {dock.at.x(), dock.at.y(), 0}, .lockstep = lockstep, .silence_s = 0.5};
}

TEST(PioneerSim, LockstepStepsAreExactlyTheInProcessBase) {
  // The in-process run's base: the robot of a HomeWorld (monitoring_run.cpp).
  const Apartment& apt = scene().apartment;
  const PioneerSimConfig config = at_dock(true);
  HomeWorld world(apt, config.start);
  const DiffDrive& reference = world.base();
  PioneerSim sim(apt, config);
  for (std::uint64_t i = 1; i <= 300; ++i) {
    const double v = 0.6 * std::sin(0.05 * static_cast<double>(i));
    const double w = 1.2 * std::cos(0.031 * static_cast<double>(i));
    world.drive({v, w}, 0.1);
    const auto status = sim.apply({.seq = i, .v = v, .w = w, .step_s = 0.1}, 0.0);
    ASSERT_TRUE(status.has_value());
    EXPECT_EQ(status->last_command_seq, i);
    ASSERT_EQ(status->x, reference.pose().x) << "step " << i;
    ASSERT_EQ(status->y, reference.pose().y) << "step " << i;
    ASSERT_EQ(status->theta, reference.pose().theta) << "step " << i;
  }
  // A command without a step only asks where it is.
  const auto still = sim.apply({.seq = 301, .v = 0.7, .step_s = 0}, 5.0);
  ASSERT_TRUE(still.has_value());
  EXPECT_EQ(still->x, reference.pose().x);
  sim.advance(100.0);  // wall time does not move a lock-step base
  EXPECT_EQ(sim.base().pose().x, reference.pose().x);
}

TEST(PioneerSim, StopsWhenCommandsGoSilentAndMovesAgainOnTheNextCommand) {
  PioneerSim sim(scene().apartment, at_dock(false));
  EXPECT_FALSE(sim.apply({.seq = 1, .v = 0.3}, 0.0).has_value());  // real time: no answer
  sim.advance(0.4);
  EXPECT_GT(sim.base().velocity().v, 0.1);
  EXPECT_FALSE(sim.stopped_by_silence());
  sim.advance(2.0);  // silent since 0.0: stopped at 0.5 s, decelerated (0.5 m/s²) by 2 s
  EXPECT_TRUE(sim.stopped_by_silence());
  EXPECT_EQ(sim.base().velocity().v, 0.0);
  const Pose2 parked = sim.base().pose();
  sim.advance(5.0);
  EXPECT_EQ(sim.base().pose().x, parked.x);
  EXPECT_EQ(sim.base().pose().y, parked.y);
  EXPECT_TRUE(sim.status(0).stopped_by_silence);
  (void)sim.apply({.seq = 2, .v = 0.3}, 5.0);
  EXPECT_FALSE(sim.stopped_by_silence());
  sim.advance(5.4);
  EXPECT_GT(sim.base().velocity().v, 0.1);
}

TEST(PioneerSim, NeverMovesSideways) {
  // Along an arc the chord's direction is the heading halfway through the step (circle geometry),
  // so the displacement across that direction is zero — whatever the commands, even a sideways
  // one the wire cannot express.
  PioneerSim sim(scene().apartment, at_dock(true));
  for (std::uint64_t i = 1; i <= 200; ++i) {
    const Pose2 before = sim.base().pose();
    const double v = 0.5 * std::sin(0.07 * static_cast<double>(i)) + 0.2;
    const double w = 1.5 * std::sin(0.13 * static_cast<double>(i));
    (void)sim.apply({.seq = i, .v = v, .w = w, .step_s = 0.1}, 0.0);
    const Pose2 after = sim.base().pose();
    const Vec2 d = after.position() - before.position();
    const double mid = before.theta + DiffDrive::wrap(after.theta - before.theta) / 2;
    EXPECT_NEAR(d.x() * -std::sin(mid) + d.y() * std::cos(mid), 0.0, 1e-12) << "step " << i;
  }
}

}  // namespace
}  // namespace ethoarena::homecare
