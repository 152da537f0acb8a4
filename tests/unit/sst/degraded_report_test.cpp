// The degraded-run section of the report (docs/safety.md): present exactly when components were
// lost, naming each with its interval on both clocks, and absent from a complete run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "ethoarena/sst/report.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::sst {
namespace {

RunResult WithLosses() {
  RunResult r = testing::standard_run();
  r.lost.push_back({"owner",
                    "no heartbeat for 5.1 s (period 1.0 s): killed or hung",
                    {87.5, "2025-05-01T10:00:03.250Z"},
                    {840.0, "2025-05-01T10:00:20.125Z"},
                    false});
  r.lost.push_back({"dog_brain",
                    "restarted (pid 10 → 11)",
                    {100.3, "2025-05-01T10:00:04.000Z"},
                    {101.0, "2025-05-01T10:00:05.500Z"},
                    true});
  return r;
}

TEST(DegradedReport, CompleteRunHasNoDegradedSection) {
  const auto& r = testing::standard_run();
  ASSERT_TRUE(r.lost.empty());
  EXPECT_FALSE(nlohmann::json::parse(report_json(r)).contains("degraded"));
  EXPECT_EQ(report_text(r).find("DEGRADED"), std::string::npos);
}

TEST(DegradedReport, JsonNamesEachLostComponentAndItsInterval) {
  const auto j = nlohmann::json::parse(report_json(WithLosses()));
  ASSERT_TRUE(j.contains("degraded"));
  const auto& c = j["degraded"]["components"];
  ASSERT_EQ(c.size(), 2U);
  EXPECT_EQ(c[0]["component"], "owner");
  EXPECT_EQ(c[0]["from"]["sim_s"], 87.5);
  EXPECT_EQ(c[0]["from"]["wall_utc"], "2025-05-01T10:00:03.250Z");
  EXPECT_EQ(c[0]["to"]["sim_s"], 840.0);
  EXPECT_EQ(c[0]["to"]["wall_utc"], "2025-05-01T10:00:20.125Z");
  EXPECT_EQ(c[0]["until"], "end of run");
  EXPECT_EQ(c[1]["component"], "dog_brain");
  EXPECT_EQ(c[1]["from"]["sim_s"], 100.3);
  EXPECT_EQ(c[1]["until"], "back");
  // The rest of the report is unchanged.
  auto without = j;
  without.erase("degraded");
  EXPECT_EQ(without, nlohmann::json::parse(report_json(testing::standard_run())));
}

TEST(DegradedReport, TextShowsTheLossUnderTheHeader) {
  const std::string text = report_text(WithLosses());
  const auto block = text.find("DEGRADED RUN");
  ASSERT_NE(block, std::string::npos) << text;
  EXPECT_LT(block, text.find("Seconds per episode"));
  EXPECT_NE(
      text.find("  owner      lost from 87.5 s (2025-05-01T10:00:03.250Z) to the end, 840.0 s "
                "(2025-05-01T10:00:20.125Z): no heartbeat for 5.1 s"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("  dog_brain  lost from 100.3 s (2025-05-01T10:00:04.000Z) to its return at "
                      "101.0 s (2025-05-01T10:00:05.500Z): restarted"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace ethoarena::sst
