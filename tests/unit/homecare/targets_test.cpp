// The functional targets of the home-care system (docs/homecare.md): over 30 simulated days with
// one scripted incident a day and 10 seeds, every fall is alerted within 60 s, every forbidden-zone
// entry within 30 s, no incident is missed, and the normal routine gives at most 0.1 false alerts
// per day; positioning RMS stays within 5 cm. One test per seed (CTest runs them in parallel).
// CI runs 3 days per seed (30 days, 30 incidents, every kind once a seed: a simulated day costs
// about a second, and CI must stay lean; 1 day under the sanitizers); ETHOARENA_HOMECARE_DAYS=30 runs the full 30 days
// per seed (docs/homecare.md gives the result of that run).
#include <gtest/gtest.h>

#include <cstdlib>

#include "ethoarena/homecare/monitoring_run.hpp"
#include "ethoarena/homecare/report.hpp"
#include "homecare_test_support.hpp"

namespace ethoarena::homecare {
namespace {

int days() {
  if (const char* env = std::getenv("ETHOARENA_HOMECARE_DAYS"); env && *env) {
    const int d = std::atoi(env);
    if (d >= 1 && d <= kMaxDays) return d;
  }
  return testing::kSanitizedBuild ? 1 : 3;
}

class Targets : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(Targets, EveryFallWithin60sEveryZoneEntryWithin30sNoneMissedFewFalseAlerts) {
  const int kDays = days();
  RunOptions o;
  o.scene_file = testing::scene_file();
  o.model_file = testing::model_file();
  o.days = kDays;
  o.seed = GetParam();
  o.trace = false;
  const RunResult r = MonitoringRun(o).run();
  int falls = 0, wanders = 0, inactive = 0;
  for (const auto& i : r.incidents) {
    if (!i.happened) continue;
    ASSERT_TRUE(i.detected) << to_string(i.record.spec.kind) << " at "
                            << clock_text(i.record.start);
    switch (i.record.spec.kind) {
      case IncidentKind::kFall:
        ++falls;
        EXPECT_LE(i.detection_latency, kFallTarget) << clock_text(i.record.start);
        break;
      case IncidentKind::kWander:
        ++wanders;
        EXPECT_LE(i.detection_latency, kWanderTarget) << clock_text(i.record.start);
        break;
      case IncidentKind::kInactive:
        ++inactive;
        break;
    }
  }
  // The script really produced the incidents (one per day, kinds in turn).
  EXPECT_EQ(falls, (kDays + 2) / 3);
  EXPECT_EQ(wanders, (kDays + 1) / 3);
  EXPECT_EQ(inactive, kDays / 3);
  EXPECT_EQ(r.missed, 0);
  EXPECT_LE(r.false_alerts, 0.1 * kDays) << report_text(r);
  EXPECT_LE(r.positioning.rms, 0.05);
  RecordProperty("false_alerts", r.false_alerts);
}

#if ETHOARENA_SANITIZED_BUILD  // testing::kSanitizedBuild, as the preprocessor sees it
// Under the sanitizers a simulated day costs ~43 s (the Bullet world and its rays): one seed (one
// day) runs the code paths there; the Release build checks the targets on all ten.
INSTANTIATE_TEST_SUITE_P(OneSeed, Targets, ::testing::Values<std::uint64_t>(1));
#else
INSTANTIATE_TEST_SUITE_P(TenSeeds, Targets, ::testing::Range<std::uint64_t>(1, 11));
#endif

}  // namespace
}  // namespace ethoarena::homecare
