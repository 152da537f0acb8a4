#include "ethoarena/wan/impairment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace ethoarena::wan {
namespace {

using std::chrono::milliseconds;

Impairment wan(double loss = 0.0, double reorder = 0.0, double duplicate = 0.0) {
  Impairment i;
  i.delay = milliseconds(20);
  i.jitter = milliseconds(5);
  i.loss = loss;
  i.reorder = reorder;
  i.duplicate = duplicate;
  return i;
}

// Packets arriving every 1 ms; returns every release time, in arrival order (copies adjacent).
std::vector<std::vector<Nanos>> run(ImpairedDirection& d, int packets) {
  std::vector<std::vector<Nanos>> out;
  for (int k = 0; k < packets; ++k)
    out.push_back(d.offer(milliseconds(k)));
  return out;
}

TEST(WanImpairment, SameSeedGivesTheSameSchedule) {
  ImpairedDirection a(wan(0.02, 0.01, 0.01), 7);
  ImpairedDirection b(wan(0.02, 0.01, 0.01), 7);
  ImpairedDirection c(wan(0.02, 0.01, 0.01), 8);
  const auto ra = run(a, 5000);
  EXPECT_EQ(ra, run(b, 5000));
  EXPECT_NE(ra, run(c, 5000));
}

TEST(WanImpairment, DelayStaysWithinTheJitterBandAndOrderIsKept) {
  ImpairedDirection d(wan(), 1);
  Nanos previous{0};
  Nanos min = Nanos::max();
  Nanos max = Nanos::min();
  for (int k = 0; k < 10000; ++k) {
    const Nanos arrival = milliseconds(k);
    const auto r = d.offer(arrival);
    ASSERT_EQ(r.size(), 1U);
    // In order: never before the packet before it.
    EXPECT_GE(r[0], previous);
    previous = r[0];
    min = std::min(min, r[0] - arrival);
    max = std::max(max, r[0] - arrival);
  }
  // The own jittered time is in [15, 25] ms; holding order may only push it later, by at most
  // the band's width (the previous packet's worst case minus this one's arrival gap).
  EXPECT_GE(min, milliseconds(15));
  EXPECT_LE(max, milliseconds(25));
  EXPECT_LT(min, milliseconds(16));  // the band is really used
  EXPECT_GT(max, milliseconds(24));
  EXPECT_EQ(d.counters().reordered, 0U);
  EXPECT_EQ(d.counters().sent, 10000U);
}

TEST(WanImpairment, LossRateMatchesItsProbability) {
  ImpairedDirection d(wan(0.02), 3);
  const int n = 100000;
  (void)run(d, n);
  // Binomial(100000, 0.02): mean 2000, sd 44; ±5 sd.
  EXPECT_NEAR(static_cast<double>(d.counters().lost), 2000.0, 221.0);
  EXPECT_EQ(d.counters().sent + d.counters().lost, static_cast<std::uint64_t>(n));
}

TEST(WanImpairment, ReorderingLetsPacketsOvertake) {
  ImpairedDirection d(wan(0.0, 0.2), 5);
  const auto r = run(d, 10000);
  std::uint64_t overtaken = 0;
  Nanos latest{0};
  for (const auto& copies : r) {
    if (copies[0] < latest) ++overtaken;
    latest = std::max(latest, copies[0]);
  }
  EXPECT_GT(overtaken, 100U);
  EXPECT_EQ(d.counters().reordered, overtaken);
}

TEST(WanImpairment, DuplicatesFollowTheOriginal) {
  ImpairedDirection d(wan(0.0, 0.0, 0.05), 9);
  const auto r = run(d, 20000);
  std::uint64_t twice = 0;
  for (const auto& copies : r) {
    if (copies.size() == 2) {
      ++twice;
      EXPECT_EQ(copies[1] - copies[0], std::chrono::microseconds(100));
    }
  }
  EXPECT_EQ(twice, d.counters().duplicated);
  EXPECT_NEAR(static_cast<double>(twice), 1000.0, 5 * std::sqrt(20000 * 0.05 * 0.95));
}

TEST(WanImpairment, CutDropsEverythingUntilHealed) {
  ImpairedDirection d(wan(), 1);
  EXPECT_EQ(d.offer(milliseconds(0)).size(), 1U);
  d.cut();
  for (int k = 1; k <= 100; ++k)
    EXPECT_TRUE(d.offer(milliseconds(k)).empty());
  d.heal();
  EXPECT_EQ(d.offer(milliseconds(101)).size(), 1U);
  EXPECT_EQ(d.counters().cut, 100U);
  EXPECT_EQ(d.counters().sent, 2U);
}

TEST(WanImpairment, CutDoesNotShiftTheRandomSequence) {
  // The decisions after a heal are those of an uncut direction with the same seed: a test's
  // partition does not change what happens to the packets after it.
  ImpairedDirection cut(wan(0.1), 4);
  ImpairedDirection plain(wan(0.1), 4);
  for (int k = 0; k < 100; ++k) {
    if (k == 10) cut.cut();
    if (k == 20) cut.heal();
    const auto a = cut.offer(milliseconds(k));
    const auto b = plain.offer(milliseconds(k));
    if (k >= 20 && k < 30) {
      EXPECT_EQ(a.size(), b.size()) << k;
    }
  }
}

TEST(WanImpairment, ParsesSpecs) {
  const auto p = parse_impairment("delay=20ms,jitter=2500us,loss=2%,reorder=0.01,duplicate=0");
  ASSERT_TRUE(p.value) << p.error;
  EXPECT_EQ(p.value->delay, milliseconds(20));
  EXPECT_EQ(p.value->jitter, std::chrono::microseconds(2500));
  EXPECT_DOUBLE_EQ(p.value->loss, 0.02);
  EXPECT_DOUBLE_EQ(p.value->reorder, 0.01);
  for (const char* bad : {"delay=20", "delay=-1ms", "loss=150%", "loss=nan", "speed=1", "delay",
                          "delay=1e300s", "jitter=ms"}) {
    const auto e = parse_impairment(bad);
    EXPECT_FALSE(e.value) << bad;
    EXPECT_FALSE(e.error.empty()) << bad;
  }
  // Only the named fields change.
  const auto partial = parse_impairment("loss=1%", *p.value);
  ASSERT_TRUE(partial.value);
  EXPECT_EQ(partial.value->delay, milliseconds(20));
  EXPECT_DOUBLE_EQ(partial.value->loss, 0.01);
}

}  // namespace
}  // namespace ethoarena::wan
