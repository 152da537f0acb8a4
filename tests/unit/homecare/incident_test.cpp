// Incident specs from the command line and the scripted plan.
#include "ethoarena/homecare/incident.hpp"

#include <gtest/gtest.h>

#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare/geometry.hpp"

namespace ethoarena::homecare {
namespace {

TEST(Incident, ParsesKindDayAndClock) {
  const IncidentSpec f = parse_incident("fall@2:14:30");
  EXPECT_EQ(f.kind, IncidentKind::kFall);
  EXPECT_DOUBLE_EQ(f.time, kDay + 14 * 3600 + 30 * 60);
  const IncidentSpec w = parse_incident("wander@1:02:10:05/stove");
  EXPECT_EQ(w.kind, IncidentKind::kWander);
  EXPECT_DOUBLE_EQ(w.time, 2 * 3600 + 10 * 60 + 5);
  EXPECT_EQ(w.target, "stove");
  EXPECT_EQ(parse_incident("inactive@3:09:00").kind, IncidentKind::kInactive);
}

TEST(Incident, RejectsMalformedSpecsAsUsageErrors) {
  for (const char* bad :
       {"fall", "fall@", "fly@1:10:00", "fall@0:10:00", "fall@1:24:00", "fall@1:10:60", "fall@1:10",
        "fall@1:10:00:00:00", "fall@1:10:00/", "fall@x:10:00", "fall@1:10:00:"}) {
    try {
      (void)parse_incident(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.category(), ErrorCategory::kUsage);
      EXPECT_NE(std::string(e.what()).find("KIND@DAY:HH:MM"), std::string::npos);
    }
  }
}

TEST(Incident, ScriptedPlanHasOneIncidentPerDayKindsInTurn) {
  const auto plan = scripted_incidents(30, 5, {"front_door", "stove"});
  ASSERT_EQ(plan.size(), 30u);
  int wanders = 0;
  for (std::size_t d = 0; d < plan.size(); ++d) {
    EXPECT_EQ(static_cast<int>(plan[d].kind), static_cast<int>(d % 3));
    EXPECT_GE(plan[d].time, d * kDay);
    EXPECT_LT(plan[d].time, 30 * kDay);
    if (plan[d].kind == IncidentKind::kWander) {
      EXPECT_EQ(plan[d].target, wanders++ % 2 == 0 ? "front_door" : "stove");
      const double tod = time_of_day(plan[d].time);
      EXPECT_TRUE(tod >= 23 * 3600 || tod < 4 * 3600) << tod;  // at night
    }
  }
  EXPECT_NE(scripted_incidents(30, 6, {"front_door"})[0].time, plan[0].time);  // seeded
}

}  // namespace
}  // namespace ethoarena::homecare
