// The in-process run: reproducible, the report as documented, the normal routine alarm-free, the
// resident's normal events really happen (so the false-alert figure means something), and bad
// input fails before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare/monitoring_run.hpp"
#include "ethoarena/homecare/report.hpp"
#include "homecare_test_support.hpp"

namespace ethoarena::homecare {
namespace {

RunOptions options(int days, std::uint64_t seed) {
  RunOptions o;
  o.scene_file = testing::scene_file();
  o.model_file = testing::model_file();
  o.days = days;
  o.seed = seed;
  return o;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Run, SameSeedSameReportOtherSeedOtherDay) {
  if (testing::kSanitizedBuild) GTEST_SKIP() << "three one-day runs: run in the Release build";
  const RunResult a = MonitoringRun(options(1, 4)).run();
  const RunResult b = MonitoringRun(options(1, 4)).run();
  const RunResult c = MonitoringRun(options(1, 5)).run();
  EXPECT_EQ(report_json(a), report_json(b));
  EXPECT_NE(report_json(a), report_json(c));
}

TEST(Run, ReportDirectoryHoldsTheDocumentedFiles) {
  RunOptions o = options(1, 2);
  o.incidents.push_back(parse_incident("fall@1:10:00"));
  const RunResult r = MonitoringRun(o).run();
  const auto dir = std::filesystem::temp_directory_path() / "homecare_run_test_out";
  std::filesystem::remove_all(dir);
  write_report(r, dir, {});
  for (const char* f : {"report.json", "report.txt", "latency.svg", "positioning.svg", "day1.svg",
                        "plan.svg", "timeline.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const auto j = nlohmann::json::parse(slurp(dir / "report.json"));
  EXPECT_EQ(j["format"], "ethoarena.homecare.report/1");
  ASSERT_EQ(j["incidents"].size(), 2u);  // the scripted one of day 1 and ours
  for (const auto& i : j["incidents"]) {
    EXPECT_TRUE(i["happened"].get<bool>());
    EXPECT_TRUE(i["detected"].get<bool>());
    EXPECT_TRUE(i["within_target"].get<bool>());
    EXPECT_GT(i["detection_latency_s"].get<double>(), 0);
  }
  EXPECT_EQ(j["summary"]["missed"], 0);
  EXPECT_LE(j["positioning"]["rms_error_m"].get<double>(), 0.05);
  EXPECT_NE(slurp(dir / "report.txt").find("missed incidents: 0"), std::string::npos);
  // A second write replaces our own output (it carries the marker) …
  EXPECT_NO_THROW(write_report(r, dir, {}));
  // … but never a user's directory.
  const auto user = std::filesystem::temp_directory_path() / "homecare_run_test_user";
  std::filesystem::create_directories(user);
  std::ofstream(user / "thesis.tex") << "precious";
  EXPECT_THROW(write_report(r, user, {}), Error);
  EXPECT_EQ(slurp(user / "thesis.tex"), "precious");
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(user);
}

TEST(Run, NormalRoutineWithItsNormalEventsRaisesNoAlert) {
  if (testing::kSanitizedBuild) GTEST_SKIP() << "three full days: run in the Release build";
  RunOptions o = options(3, 7);
  o.scripted = false;
  o.trace = true;
  const RunResult r = MonitoringRun(o).run();
  EXPECT_TRUE(r.alerts.empty()) << report_text(r);
  // The normal events the rule bases must tolerate did happen on day 1 (trace every 2 s):
  int in_bed_night = 0, bending = 0, sofa = 0, bathroom_night = 0;
  const Apartment& a = r.apartment;
  for (const auto& row : r.trace) {
    const double tod = time_of_day(row.time);
    const Vec2 xy = row.truth.head<2>();
    const auto* f = a.rest_furniture_at(xy);
    if (f && f->name == "bed" && (tod < 6 * 3600 || tod > 22.5 * 3600)) ++in_bed_night;
    if (row.truth.z() > 0.6 && row.truth.z() < 0.8 && !f) ++bending;
    if (f && f->name == "sofa") ++sofa;
    if (a.room_name(xy) == "bathroom" && tod < 6 * 3600) ++bathroom_night;
  }
  EXPECT_GT(in_bed_night * 2, 6 * 3600);  // hours lying in bed
  EXPECT_GT(sofa * 2, 2 * 3600);          // hours sitting on the sofa
  EXPECT_GT(bending, 0);                  // bent down at least once
  (void)bathroom_night;                   // seeded: may or may not happen on day 1
}

/// The shipped scene with the front door forbidden all day (00:00–23:59 instead of 22:00–06:00),
/// so that a run about a wander needs minutes of simulated time, not a day.
std::filesystem::path scene_with_front_door_forbidden_all_day() {
  std::string text = slurp(testing::scene_file());
  const std::string night = "forbidden front_door 7.8 6.6 10 8    22:00 06:00";
  const auto at = text.find(night);
  if (at == std::string::npos) return {};
  text.replace(at, night.size(), "forbidden front_door 7.8 6.6 10 8    00:00 23:59");
  const auto file = std::filesystem::temp_directory_path() / "homecare_run_test_all_day.home";
  std::ofstream(file) << text;
  return file;
}

// Issue 16, reproduced in process: a wander into the forbidden zone, then a fall asked for 0.4 s
// later. The fall begins when the caregiver ends the wander, the resident lying in the zone whose
// alert is open and acknowledged; the fall still gets an alert of its own, within its target, and
// it is delivered; the wander's alert closes. In the same run the reverse order: a fall, then a
// wander asked for 0.4 s later, begun when the fall is helped.
TEST(Run, OverlappingIncidentsEachGetTheirOwnAlertAndEveryAlertCloses) {
  RunOptions o = options(1, 1);
  o.scene_file = scene_with_front_door_forbidden_all_day();
  ASSERT_FALSE(o.scene_file.empty()) << "the shipped scene's front_door line changed";
  o.scripted = false;
  const double first = 10, second = first + 20 * 60;
  const auto at = [](IncidentSpec spec, double t) {
    spec.time = t;
    return spec;
  };
  const IncidentSpec wander = parse_incident("wander@1:00:00/front_door");
  const IncidentSpec fall = parse_incident("fall@1:00:00");
  o.incidents = {at(wander, first), at(fall, first + 0.4), at(fall, second),
                 at(wander, second + 0.4)};
  o.duration_s = second + 10 * 60;
  const RunResult r = MonitoringRun(o).run();
  std::filesystem::remove(o.scene_file);
  ASSERT_EQ(r.incidents.size(), 4u) << report_text(r);
  for (const auto& i : r.incidents) {
    ASSERT_TRUE(i.happened) << report_text(r);
    ASSERT_TRUE(i.detected) << report_text(r);
    EXPECT_LE(i.detection_latency, i.target()) << report_text(r);
    EXPECT_TRUE(i.delivered) << report_text(r);
  }
  const IncidentResult& w = r.incidents[0];
  const IncidentResult& f = r.incidents[1];
  ASSERT_EQ(f.record.spec.kind, IncidentKind::kFall);
  EXPECT_NEAR(f.record.start, w.record.end,
              0.2);                         // the overlap: the fall began as the wander ended
  EXPECT_EQ(f.record.room, w.record.room);  // where the wander was
  const AlertRecord& wa = r.alerts.at(static_cast<std::size_t>(w.alert));
  const AlertRecord& fa = r.alerts.at(static_cast<std::size_t>(f.alert));
  EXPECT_EQ(wa.first.reason, AlertReason::kForbiddenZone);
  EXPECT_EQ(fa.first.reason, AlertReason::kLyingOnFloor);
  EXPECT_NE(fa.first.id, wa.first.id);
  EXPECT_LE(wa.cleared, fa.first.raised);  // closed (superseded) before the fall's was raised
  for (const auto& a : r.alerts)
    EXPECT_GE(a.cleared, 0) << "alert " << a.first.id << " never closed\n" << report_text(r);
  EXPECT_EQ(r.missed, 0);
  EXPECT_EQ(r.false_alerts, 0);
}

TEST(Run, BadInputFailsBeforeAnythingRuns) {
  RunOptions o = options(1, 1);
  o.days = 0;
  EXPECT_THROW(MonitoringRun{o}, Error);
  o = options(1, 1);
  o.ultrasonic.failed = {"X9"};
  EXPECT_THROW((void)MonitoringRun(o).run(), Error);
  o = options(1, 1);
  o.incidents.push_back(parse_incident("fall@2:10:00"));  // after the last day
  EXPECT_THROW((void)MonitoringRun(o).run(), Error);
  o = options(1, 1);
  o.incidents.push_back(parse_incident("wander@1:23:00/garden"));
  EXPECT_THROW((void)MonitoringRun(o).run(), Error);
  o = options(2, 1);
  o.trace_day = 3;  // the timeline of a day the run does not have
  EXPECT_THROW(MonitoringRun{o}, Error);
}

// `--timeline-day N`: the timeline's rows are day N's, every 2 s (43200 a day), none of another.
TEST(Run, TimelineShowsTheDayAskedFor) {
  RunOptions o = options(3, 1);
  o.trace_day = 2;
  const RunSchedule s = run_schedule(o);
  long long rows = 0, first = 0, last = 0;
  for (long long k = 1; k <= s.ticks; ++k) {
    if (!s.trace_due(k)) continue;
    if (rows++ == 0) first = k;
    last = k;
  }
  EXPECT_EQ(rows, 43200);
  EXPECT_DOUBLE_EQ(static_cast<double>(first) * o.dt, kDay + 2.0);
  EXPECT_DOUBLE_EQ(static_cast<double>(last) * o.dt, 2 * kDay);
  o.trace = false;
  const RunSchedule none = run_schedule(o);
  for (long long k = 1; k <= none.ticks; ++k)
    ASSERT_FALSE(none.trace_due(k));
}

TEST(Evaluate, MatchesAlertsToIncidentsAndCountsTheRestAsFalse) {
  RunResult r;
  r.days = 2;
  const auto record = [](IncidentKind kind, double start, double end) {
    IncidentRecord rec;
    rec.spec.kind = kind;
    rec.spec.time = start < 0 ? 5000 : start;
    rec.start = start;
    rec.end = end;
    return rec;
  };
  const IncidentRecord fall = record(IncidentKind::kFall, 100, 400);
  const IncidentRecord never = record(IncidentKind::kWander, -1, 5900);
  const IncidentRecord missed = record(IncidentKind::kInactive, 9000, 12000);
  AlertRecord a1;
  a1.first.id = 1;
  a1.first.raised = 118;
  a1.acknowledged = 160;
  AlertRecord a2;
  a2.first.id = 2;
  a2.first.raised = 3000;  // nothing going on
  r.alerts = {a1, a2};
  evaluate(r, {fall, never, missed});
  ASSERT_EQ(r.incidents.size(), 3u);
  EXPECT_TRUE(r.incidents[0].detected);
  EXPECT_DOUBLE_EQ(r.incidents[0].detection_latency, 18);
  EXPECT_DOUBLE_EQ(r.incidents[0].delivery_latency, 42);
  EXPECT_FALSE(r.incidents[1].happened);
  EXPECT_FALSE(r.incidents[2].detected);
  EXPECT_EQ(r.missed, 1);
  EXPECT_EQ(r.false_alerts, 1);
  EXPECT_EQ(r.alerts[1].incident, -1);
}

// Live incidents may follow each other within the after-window of the first: an alert raised while
// the second is going on is the second's (a real-time run: a wander helped at 52 s, a fall at 74 s
// alerted at 89.5 s); one raised in the first's window with nothing going on stays the first's.
TEST(Evaluate, AnAlertIsTheIncidentsGoingOnWhenItWasRaised) {
  RunResult r;
  r.days = 1;
  const auto record = [](IncidentKind kind, double start, double end) {
    IncidentRecord rec;
    rec.spec.kind = kind;
    rec.spec.time = start;
    rec.start = start;
    rec.end = end;
    return rec;
  };
  AlertRecord zone;
  zone.first.id = 1;
  zone.first.raised = 14.5;
  AlertRecord lying;
  lying.first.id = 2;
  lying.first.raised = 89.5;
  AlertRecord late;
  late.first.id = 3;
  late.first.raised = 60;  // between the two: nothing going on
  r.alerts = {zone, lying, late};
  evaluate(r,
           {record(IncidentKind::kWander, 10.4, 51.8), record(IncidentKind::kFall, 73.9, 158.6)});
  EXPECT_EQ(r.alerts[0].incident, 0);
  EXPECT_EQ(r.alerts[1].incident, 1);
  EXPECT_EQ(r.alerts[2].incident,
            0);  // the first window that holds it (the wander's ends at 171.8)
  EXPECT_TRUE(r.incidents[1].detected);
  EXPECT_NEAR(r.incidents[1].detection_latency, 15.6, 1e-9);
  EXPECT_EQ(r.missed, 0);
}

}  // namespace
}  // namespace ethoarena::homecare
