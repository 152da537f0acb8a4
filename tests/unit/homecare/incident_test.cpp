// Incident specs from the command line and the scripted plan.
#include "ethoarena/homecare/incident.hpp"

#include <gtest/gtest.h>

#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare/geometry.hpp"
#include "ethoarena/homecare/monitoring_run.hpp"
#include "ethoarena/homecare/resident.hpp"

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

// A live incident (an operator's command) joins the script at the step it is added in, never in
// the past, and waits for the one going on.
TEST(Incident, LiveIncidentBeginsAtItsStepAfterTheOneGoingOn) {
  RunOptions o;
  o.scripted = false;
  const RunSetup setup = prepare_run(checked_options(o));
  Resident r(setup.scene.apartment, setup.scene.routine, {}, 1);
  constexpr double dt = 0.1;
  double t = 0;
  for (; t < 100; t += dt)
    r.step(t, dt);
  EXPECT_TRUE(r.incidents().empty());
  r.add_incident({.kind = IncidentKind::kFall, .time = 5});  // asked for the past: begins now
  r.add_incident({.kind = IncidentKind::kInactive, .time = 0});
  ASSERT_EQ(r.incidents().size(), 2U);
  EXPECT_EQ(r.incidents()[0].spec.kind, IncidentKind::kFall);  // equal times: in order added
  EXPECT_GE(r.incidents()[0].spec.time, 99.0);
  r.step(t, dt);
  EXPECT_EQ(r.state().incident, 0);
  EXPECT_NEAR(r.incidents()[0].start, t, 1e-9);  // a fall begins where the resident is
  EXPECT_EQ(r.state().posture, Posture::kLie);
  for (int i = 0; i < 600; ++i)  // a minute later the fall is still going on, the other waits
    r.step(t += dt, dt);
  EXPECT_EQ(r.state().incident, 0);
  EXPECT_LT(r.incidents()[1].start, 0);
  r.help(t);
  r.step(t += dt, dt);
  EXPECT_EQ(r.state().incident, 1);  // helped: the waiting one begins
}

}  // namespace
}  // namespace ethoarena::homecare
