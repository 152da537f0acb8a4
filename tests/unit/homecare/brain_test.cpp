// The robot's brain (FRI automaton + home-care rule bases) on scripted positioning fixes: the three
// incident kinds raise alerts, the normal events do not, alerts escalate and an acknowledgement
// calls the delivery off.
#include "ethoarena/homecare/brain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>

#include "ethoarena/common/error.hpp"
#include "homecare_test_support.hpp"

namespace ethoarena::homecare {
namespace {

struct Outcome {
  double first_alert = -1;
  AlertReason reason = AlertReason::kLyingOnFloor;
  std::string room;
  std::vector<std::pair<double, AlertLevel>> levels;  ///< each change
  Pose2 robot;
  double final_need = 0;
};

/// Runs the brain at 10 Hz from `t0` for `seconds` on exact fixes of `tag(t)`, with the robot
/// base in the loop. `on_step` may act (e.g. acknowledge).
Outcome drive(Brain& brain, double t0, double seconds, const std::function<Vec3(double)>& tag,
              const std::function<void(double, Brain&)>& on_step = {}) {
  const Apartment& a = testing::scene().apartment;
  DiffDrive robot(Pose2{a.place(a.dock_place).at.x(), a.place(a.dock_place).at.y(), 0});
  const FloorPlan body(a, 0.22, true);
  Outcome out;
  AlertLevel last = AlertLevel::kNone;
  for (double t = t0; t < t0 + seconds; t += 0.1) {
    const Fix fix{t, tag(t), 4, 0};
    const BrainOutput o = brain.step(t, fix, robot.pose(), 0.1);
    robot.step(o.drive, 0.1, [&](const Vec2& p) { return !body.free(p); });
    if (o.alert.id != 0 && out.first_alert < 0) {
      out.first_alert = o.alert.raised;
      out.reason = o.alert.reason;
      out.room = o.alert.room;
    }
    if (o.alert.level != last) {
      out.levels.emplace_back(t, o.alert.level);
      last = o.alert.level;
    }
    if (on_step) on_step(t, brain);
  }
  out.robot = robot.pose();
  out.final_need = brain.state("ResidentNeedsHelp");
  return out;
}

Brain load() {
  return Brain::load(testing::model_file(), testing::scene().apartment);
}

constexpr double kNoon = 12 * 3600.0;

TEST(Brain, LyingOnTheFloorRaisesAnAlertThatEscalatesToDelivery) {
  Brain b = load();
  const Vec3 stand(8.0, 2.2, 1.42), floor(8.0, 2.2, 0.12);
  const double fall = kNoon + 60;
  const Outcome o = drive(b, kNoon, 240, [&](double t) { return t < fall ? stand : floor; });
  ASSERT_GE(o.first_alert, 0);
  EXPECT_GE(o.first_alert, fall + 5);   // not at the first low fix (that could be bending down)
  EXPECT_LE(o.first_alert, fall + 30);  // well inside the 60 s target
  EXPECT_EQ(o.reason, AlertReason::kLyingOnFloor);
  EXPECT_EQ(o.room, "kitchen");
  // notify → sound → deliver, in that order, and the robot drove to the caregiver.
  ASSERT_GE(o.levels.size(), 3u);
  EXPECT_EQ(o.levels[0].second, AlertLevel::kNotify);
  EXPECT_EQ(o.levels[1].second, AlertLevel::kSound);
  EXPECT_EQ(o.levels[2].second, AlertLevel::kDeliver);
  EXPECT_LE(o.levels[2].first - fall, 90);
  const Vec2 caregiver = testing::scene().apartment.place("caregiver").at;
  EXPECT_LT((o.robot.position() - caregiver).norm(), 1.5);
  EXPECT_GT(b.state("GoToCaregiver"), 0.5);
}

TEST(Brain, NormalEventsDoNotAlarm) {
  const Apartment& a = testing::scene().apartment;
  Brain b = load();
  // Night in bed (the tag at bed height), a long afternoon on the sofa, lying on the sofa, bending
  // down for 8 s, standing at the stove for 40 minutes, a daytime visit to the front door.
  Outcome o = drive(b, 1 * 3600.0, 2 * 3600, [&](double) { return Vec3(1.3, 6.6, 0.67); });
  EXPECT_LT(o.first_alert, 0) << "in bed";
  o = drive(b, 15 * 3600.0, 3 * 3600, [&](double) { return Vec3(1.4, 0.75, 1.03); });
  EXPECT_LT(o.first_alert, 0) << "on the sofa";
  o = drive(b, 18 * 3600.0, 1200, [&](double) { return Vec3(1.4, 0.75, 0.57); });
  EXPECT_LT(o.first_alert, 0) << "lying on the sofa";
  o = drive(b, kNoon, 60, [&](double t) {
    return Vec3(3.0, 2.5, t > kNoon + 20 && t < kNoon + 28 ? 0.72 : 1.42);
  });
  EXPECT_LT(o.first_alert, 0) << "bending down";
  o = drive(b, 11 * 3600.0, 2400,
            [&](double) { return Vec3(a.place("stove").at.x(), a.place("stove").at.y(), 1.42); });
  EXPECT_LT(o.first_alert, 0) << "cooking";
  o = drive(b, 10 * 3600.0, 300, [&](double) { return Vec3(8.8, 7.4, 1.42); });
  EXPECT_LT(o.first_alert, 0) << "front door by day";
  EXPECT_LT(b.state("ResidentNeedsHelp"), 0.1);
}

TEST(Brain, ForbiddenZoneAtNightRaisesAnAlertWithinSeconds) {
  Brain b = load();
  const double t0 = 23 * 3600.0;
  const Outcome o = drive(b, t0, 120, [&](double t) {
    return t < t0 + 30 ? Vec3(8.0, 5.0, 1.42) : Vec3(8.8, 7.4, 1.42);
  });
  ASSERT_GE(o.first_alert, 0);
  EXPECT_LE(o.first_alert - (t0 + 30), 15);  // target: 30 s
  EXPECT_EQ(o.reason, AlertReason::kForbiddenZone);
  EXPECT_EQ(b.alert().zone, "front_door");
}

TEST(Brain, StandingStillWhereNobodyStaysAlarmsAfterAboutTwentyMinutes) {
  Brain b = load();
  const Vec3 spot(7.2, 5.0, 1.42);  // the hall, away from every place
  ASSERT_GT(testing::scene().apartment.distance_to_nearest_place(spot.head<2>()), 1.0);
  const Outcome o = drive(b, 9 * 3600.0, 40 * 60, [&](double) { return spot; });
  ASSERT_GE(o.first_alert, 0);
  EXPECT_GE(o.first_alert - 9 * 3600.0, 10 * 60);
  EXPECT_LE(o.first_alert - 9 * 3600.0, 25 * 60);
  EXPECT_EQ(o.reason, AlertReason::kInactivity);
}

TEST(Brain, AcknowledgementCallsTheDeliveryOffAndTheAlertClosesWhenTheResidentIsUp) {
  Brain b = load();
  const double fall = kNoon + 10;
  double acked = -1;
  const Outcome o = drive(
      b, kNoon, 400,
      [&](double t) {
        return t < fall || t > fall + 200 ? Vec3(8, 2.2, 1.42) : Vec3(8, 2.2, 0.12);
      },
      [&](double t, Brain& br) {
        if (acked < 0 && br.alert().id != 0 && t > br.alert().raised + 5) {
          br.acknowledge(br.alert().id);
          acked = t;
        }
        if (acked > 0 && t > acked + 30 && t < fall + 200) {
          EXPECT_LT(br.state("GoToCaregiver"), 0.2) << t;
          EXPECT_GT(br.state("GoToResident"), 0.5) << t;
        }
      });
  ASSERT_GT(acked, 0);
  EXPECT_EQ(o.levels.back().second, AlertLevel::kNone);  // closed after the resident got up
  EXPECT_LT(o.final_need, 0.25);
  b.acknowledge(999);  // an unknown id changes nothing
  EXPECT_EQ(b.alert().level, AlertLevel::kNone);
}

// Issue 16: a fall in the forbidden zone while the zone's alert is open (acknowledged) is a more
// urgent condition: the zone's alert closes and a new lying-on-the-floor alert, unacknowledged, is
// raised and escalates again (the caregiver is called again).
TEST(Brain, FallInsideTheZoneWhileItsAlertIsOpenRaisesANewAlertThatEscalates) {
  Brain b = load();
  const double t0 = 23 * 3600.0, fall = t0 + 60;
  const Vec3 door(8.8, 7.4, 1.42), door_floor(8.8, 7.4, 0.12);
  std::uint32_t zone_alert = 0, fall_alert = 0;
  double zone_closed = -1, fall_raised = -1;
  AlertLevel fall_max = AlertLevel::kNone;
  (void)drive(
      b, t0, 240, [&](double t) { return t < fall ? door : door_floor; },
      [&](double t, Brain& br) {
        const Alert& a = br.alert();
        if (zone_alert == 0 && a.id != 0) {
          zone_alert = a.id;
          EXPECT_EQ(a.reason, AlertReason::kForbiddenZone);
        }
        if (a.id == zone_alert && !a.acknowledged && t > a.raised + 5) br.acknowledge(a.id);
        if (zone_alert != 0 && a.id == zone_alert && a.level == AlertLevel::kNone &&
            zone_closed < 0)
          zone_closed = t;
        if (a.id != 0 && a.id != zone_alert && fall_alert == 0) {
          fall_alert = a.id;
          fall_raised = a.raised;
          EXPECT_EQ(a.reason, AlertReason::kLyingOnFloor);
          EXPECT_FALSE(a.acknowledged);
        }
        if (a.id == fall_alert) fall_max = std::max(fall_max, a.level);
      });
  ASSERT_NE(zone_alert, 0u);
  ASSERT_NE(fall_alert, 0u) << "no alert of its own for the fall";
  EXPECT_GE(zone_closed, fall);               // the zone's alert held until the fall ...
  EXPECT_LE(zone_closed, fall_raised);        // ... and closed before the fall's was raised
  EXPECT_GE(fall_raised, fall + 5);           // not at the first low fix
  EXPECT_LE(fall_raised, fall + 60);          // the fall target
  EXPECT_EQ(fall_max, AlertLevel::kDeliver);  // unacknowledged, it escalated all the way
}

// Lying on the floor in the zone from the start: the zone's alert comes first (6 s against 20 s),
// the fall's supersedes it, and the lesser zone condition, still there, never takes over again.
TEST(Brain, LyingInTheZoneEndsWithOneFallAlertThatIsNotSupersededBack) {
  Brain b = load();
  const double t0 = 23 * 3600.0;
  std::vector<std::pair<std::uint32_t, AlertReason>> alerts;
  (void)drive(
      b, t0, 180, [&](double) { return Vec3(8.8, 7.4, 0.12); },
      [&](double, Brain& br) {
        const Alert& a = br.alert();
        if (a.id != 0 && (alerts.empty() || alerts.back().first != a.id))
          alerts.emplace_back(a.id, a.reason);
      });
  ASSERT_EQ(alerts.size(), 2u);
  EXPECT_EQ(alerts[0].second, AlertReason::kForbiddenZone);
  EXPECT_EQ(alerts[1].second, AlertReason::kLyingOnFloor);
  EXPECT_NE(b.alert().level, AlertLevel::kNone);  // still open: the resident is still down
}

TEST(Brain, ModelWithoutARequiredStateIsRejectedNamingTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "homecare_brain_test";
  std::filesystem::create_directories(dir);
  const auto model = dir / "partial.model";
  std::ofstream(model) << "state ResidentNeedsHelp "
                       << (testing::scenes() / "rulebases" / "ResidentNeedsHelp.fll").string()
                       << " level 1\n";
  try {
    (void)Brain::load(model, testing::scene().apartment);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("partial.model"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("AlertUrgency"), std::string::npos) << e.what();
  }
  std::ofstream(model) << "stat ResidentNeedsHelp x level 1\n";
  try {
    (void)Brain::load(model, testing::scene().apartment);
    FAIL();
  } catch (const Error& e) {
    ASSERT_TRUE(e.where().has_value());
    EXPECT_EQ(e.where()->line, 1);
    EXPECT_NE(std::string(e.what()).find("expected state or alias"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ethoarena::homecare
