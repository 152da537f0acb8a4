#include "ethoarena/homecare/report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "ethoarena/common/svg.hpp"

namespace ethoarena::homecare {
namespace {

using ordered = nlohmann::ordered_json;

double ms(double v) {
  return std::round(v * 1000) / 1000;
}
double mm(double v) {
  return std::round(v * 1e4) / 1e4;
}

ordered incident_json(const IncidentResult& r) {
  ordered j;
  j["kind"] = to_string(r.record.spec.kind);
  j["scheduled"] = clock_text(r.record.spec.time);
  j["happened"] = r.happened;
  j["start_s"] = ms(r.record.start);
  j["start"] = r.happened ? clock_text(r.record.start) : "";
  j["end_s"] = ms(r.record.end);
  j["room"] = r.record.room;
  if (r.record.spec.kind == IncidentKind::kWander) j["zone"] = r.record.zone;
  j["detected"] = r.detected;
  j["detection_latency_s"] = ms(r.detection_latency);
  j["target_s"] = r.target();
  j["within_target"] = r.detected && (r.target() == 0 || r.detection_latency <= r.target());
  j["max_level"] = to_string(r.max_level);
  j["delivered"] = r.delivered;
  j["delivery_latency_s"] = ms(r.delivery_latency);
  j["helped"] = r.record.helped;
  return j;
}

struct KindSummary {
  int happened = 0, detected = 0, within = 0;
  double worst = 0, sum = 0;
};

/// The days simulated (a fraction with --duration).
double simulated_days(const RunResult& r) {
  return r.options.duration_s > 0 ? r.options.duration_s / kDay : r.days;
}

}  // namespace

std::string report_json(const RunResult& r) {
  ordered j;
  j["format"] = "ethoarena.homecare.report/1";
  j["program"] = {{"name", "ethoarena"}, {"version", ETHOARENA_VERSION}};
  j["scene"] = r.scene_name;
  j["seed"] = r.options.seed;
  j["days"] = r.days;
  if (r.options.duration_s > 0) j["duration_s"] = r.options.duration_s;
  j["dt_s"] = r.options.dt;
  j["ultrasonic"] = {{"rate_hz", r.options.ultrasonic.rate_hz},
                     {"sigma_m", r.options.ultrasonic.sigma_m},
                     {"dropout", r.options.ultrasonic.dropout},
                     {"outlier", r.options.ultrasonic.outlier},
                     {"failed_beacons", r.options.ultrasonic.failed}};
  ordered incidents = ordered::array();
  for (const auto& i : r.incidents)
    incidents.push_back(incident_json(i));
  j["incidents"] = incidents;
  ordered alerts = ordered::array();
  for (const auto& a : r.alerts) {
    alerts.push_back({{"id", a.first.id},
                      {"raised", clock_text(a.first.raised)},
                      {"raised_s", ms(a.first.raised)},
                      {"reason", to_string(a.first.reason)},
                      {"room", a.first.room},
                      {"text", a.first.text()},
                      {"max_level", to_string(a.max_level)},
                      {"acknowledged_s", ms(a.acknowledged)},
                      {"robot_reached_s", ms(a.robot_reached)},
                      {"cleared_s", ms(a.cleared)},
                      {"incident", a.incident}});
  }
  j["alerts"] = alerts;
  KindSummary kinds[kIncidentKinds];
  int delivered = 0;
  double delivery_sum = 0, delivery_worst = 0;
  for (const auto& i : r.incidents) {
    if (!i.happened) continue;
    auto& k = kinds[static_cast<int>(i.record.spec.kind)];
    ++k.happened;
    if (i.detected) {
      ++k.detected;
      k.sum += i.detection_latency;
      k.worst = std::max(k.worst, i.detection_latency);
      if (i.target() == 0 || i.detection_latency <= i.target()) ++k.within;
    }
    if (i.delivered) {
      ++delivered;
      delivery_sum += i.delivery_latency;
      delivery_worst = std::max(delivery_worst, i.delivery_latency);
    }
  }
  ordered summary;
  for (int k = 0; k < kIncidentKinds; ++k) {
    const auto& s = kinds[k];
    summary[to_string(static_cast<IncidentKind>(k))] = {
        {"happened", s.happened},
        {"detected", s.detected},
        {"within_target", s.within},
        {"mean_detection_latency_s", ms(s.detected ? s.sum / s.detected : 0)},
        {"max_detection_latency_s", ms(s.worst)}};
  }
  j["summary"] = {
      {"by_kind", summary},
      {"missed", r.missed},
      {"false_alerts", r.false_alerts},
      {"false_alerts_per_day", ms(static_cast<double>(r.false_alerts) / simulated_days(r))},
      {"delivered", delivered},
      {"mean_delivery_latency_s", ms(delivered ? delivery_sum / delivered : 0)},
      {"max_delivery_latency_s", ms(delivery_worst)}};
  const auto& p = r.positioning;
  j["positioning"] = {{"frames", p.frames},
                      {"fixes", p.fixes},
                      {"fix_rate", p.frames ? mm(static_cast<double>(p.fixes) / p.frames) : 0},
                      {"readings", p.readings},
                      {"rejected_readings", p.rejected},
                      {"rms_error_m", mm(p.rms)},
                      {"p95_error_m", mm(p.p95)},
                      {"max_error_m", mm(p.max)}};
  return j.dump(2) + "\n";
}

std::string report_text(const RunResult& r) {
  std::string s = fmt::format("home-care monitoring: {} day(s), seed {}, scene {}\n\n", r.days,
                              r.options.seed, r.scene_name);
  s += fmt::format("{:<9} {:<13} {:<9} {:>9} {:>8} {:>10} {:>8}  {}\n", "incident", "start", "room",
                   "detected", "latency", "delivered", "level", "");
  for (const auto& i : r.incidents) {
    if (!i.happened) {
      s += fmt::format("{:<9} {:<13} (did not happen: {})\n", to_string(i.record.spec.kind),
                       clock_text(i.record.spec.time), "no active zone reached / nothing to do");
      continue;
    }
    const bool ok = i.detected && (i.target() == 0 || i.detection_latency <= i.target());
    s += fmt::format("{:<9} {:<13} {:<9} {:>9} {:>7.1f}s {:>9.1f}s {:>8}  {}\n",
                     to_string(i.record.spec.kind), clock_text(i.record.start), i.record.room,
                     i.detected ? "yes" : "MISSED", i.detection_latency, i.delivery_latency,
                     to_string(i.max_level), ok ? "" : (i.detected ? "late" : "missed"));
  }
  s += fmt::format("\nmissed incidents: {}   false alerts: {} ({:.3f} per day)\n", r.missed,
                   r.false_alerts, static_cast<double>(r.false_alerts) / simulated_days(r));
  for (const auto& a : r.alerts) {
    if (a.incident >= 0) continue;
    s += fmt::format("  false alert {} at {}: {}\n", a.first.id, clock_text(a.first.raised),
                     a.first.text());
  }
  const auto& p = r.positioning;
  s += fmt::format(
      "positioning: {} frames, {} fixes ({:.1f} %), error RMS {:.1f} cm, p95 {:.1f} cm, max {:.1f} "
      "cm, {} of {} readings rejected\n",
      p.frames, p.fixes, p.frames ? 100.0 * p.fixes / p.frames : 0.0, p.rms * 100, p.p95 * 100,
      p.max * 100, p.rejected, p.readings);
  return s;
}

namespace {

void write_latency_svg(const RunResult& r, const std::filesystem::path& file) {
  svg::Chart chart;
  chart.title = "Detection and delivery latency per incident";
  svg::Panel det{"Detection latency (incident → first alert)", "incident", "s", {}, {}};
  svg::Panel del{"Delivery latency (first alert → acknowledged)", "incident", "s", {}, {}};
  for (int k = 0; k < kIncidentKinds; ++k) {
    svg::Series s{to_string(static_cast<IncidentKind>(k)), {}, {}, svg::palette(k), true, false};
    svg::Series d = s;
    for (std::size_t i = 0; i < r.incidents.size(); ++i) {
      const auto& inc = r.incidents[i];
      if (static_cast<int>(inc.record.spec.kind) != k || !inc.detected) continue;
      s.x.push_back(static_cast<double>(i + 1));
      s.y.push_back(inc.detection_latency);
      if (inc.delivered) {
        d.x.push_back(static_cast<double>(i + 1));
        d.y.push_back(inc.delivery_latency);
      }
    }
    if (!s.x.empty()) det.series.push_back(s);
    if (!d.x.empty()) del.series.push_back(d);
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, r.incidents.size()));
  det.series.push_back(
      {"fall target 60 s", {0.5, n + 0.5}, {kFallTarget, kFallTarget}, "red", false, false});
  det.series.push_back({"wander target 30 s",
                        {0.5, n + 0.5},
                        {kWanderTarget, kWanderTarget},
                        "orange",
                        false,
                        false});
  chart.panels = {det, del};
  svg::write_chart(chart, file);
}

void write_positioning_svg(const RunResult& r, const std::filesystem::path& file) {
  svg::Chart chart;
  chart.title = fmt::format("Positioning error (RMS {:.1f} cm, p95 {:.1f} cm)",
                            r.positioning.rms * 100, r.positioning.p95 * 100);
  svg::Series s{"share of fixes", {}, {}, "", false, true};
  const auto& h = r.positioning.histogram;
  double n = 0;
  for (const auto v : h)
    n += static_cast<double>(v);
  for (std::size_t i = 0; i + 1 < h.size(); ++i) {
    s.x.push_back(static_cast<double>(i) * 0.5);
    s.y.push_back(n > 0 ? static_cast<double>(h[i]) / n : 0);
  }
  chart.panels = {{"3-D error of each fix", "error [cm] (5 mm bins)", "share", {s}, {}}};
  svg::write_chart(chart, file);
}

void write_day_svg(const RunResult& r, const std::filesystem::path& file) {
  svg::Chart chart;
  chart.title = fmt::format("Day {}: tag height, observations, automaton states, alert level",
                            r.options.trace_day);
  std::vector<double> hours;
  for (const auto& row : r.trace)
    hours.push_back(row.time / 3600);
  auto series = [&](std::string label, auto f) {
    svg::Series s{std::move(label), hours, {}, "", false, false};
    for (const auto& row : r.trace)
      s.y.push_back(f(row));
    return s;
  };
  svg::Panel height{"Neck-tag height",
                    "hour",
                    "m",
                    {series("true", [](const TraceRow& x) { return x.truth.z(); }),
                     series("fix", [](const TraceRow& x) { return x.fix.z(); })},
                    std::pair{0.0, 2.0}};
  svg::Panel obs{"Observations", "hour", "", {}, {}};
  for (std::size_t i = 0; i < r.observation_names.size(); ++i) {
    if (r.observation_names[i] == "FixAge") continue;
    obs.series.push_back(
        series(r.observation_names[i], [i](const TraceRow& x) { return x.observations[i]; }));
  }
  svg::Panel states{"Automaton states", "hour", "", {}, std::pair{0.0, 1.0}};
  for (std::size_t i = 0; i < r.state_names.size(); ++i)
    states.series.push_back(
        series(r.state_names[i], [i](const TraceRow& x) { return x.states[i]; }));
  svg::Panel level{
      "Alert level (0 none, 1 notify, 2 sound, 3 deliver)", "hour", "", {}, std::pair{0.0, 3.0}};
  auto lv = series("level", [](const TraceRow& x) { return static_cast<double>(x.level); });
  lv.step = true;
  level.series.push_back(lv);
  chart.panels = {height, obs, states, level};
  svg::write_chart(chart, file);
}

void write_plan_svg(const RunResult& r, const std::filesystem::path& file) {
  const Apartment& a = r.apartment;
  const double scale = 80, pad = 30;
  svg::Canvas c(a.width * scale + 2 * pad, a.depth * scale + 2 * pad + 20);
  auto X = [&](double x) { return pad + x * scale; };
  auto Y = [&](double y) { return pad + (a.depth - y) * scale; };
  auto box = [&](const Rect& b, const svg::Style& st) {
    c.rect(X(b.x0), Y(b.y1), b.width() * scale, b.depth() * scale, st);
  };
  for (const auto& room : a.rooms) {
    for (const auto& part : room.parts)
      box(part, {"#444", "#fafafa", 2, 1, ""});
  }
  for (const auto& room : a.rooms)
    c.text(X(room.parts.front().x0) + 6, Y(room.parts.front().y1) + 16, room.name, 13);
  for (const auto& d : a.doorways)
    box(d.area, {"none", d.front_door ? "#8b4513" : "#fafafa", 0, 1, ""});
  for (const auto& z : a.zones) {
    box(z.area, {"red", "red", 1, 0.15, "4,3"});
    c.text(X(z.area.x0) + 3, Y(z.area.y0) - 4, z.name + " (night)", 10, "start", "red");
  }
  for (const auto& f : a.furniture) {
    box(f.footprint, {"#888", f.rest ? "#d8e8d0" : "#e0e0e0", 1, 1, ""});
  }
  std::vector<std::pair<double, double>> res, rob;
  for (const auto& row : r.trace) {
    res.emplace_back(X(row.truth.x()), Y(row.truth.y()));
    rob.emplace_back(X(row.robot.x), Y(row.robot.y));
  }
  if (!res.empty()) c.polyline(res, {"#1f77b4", "none", 1, 0.6, ""});
  if (!rob.empty()) c.polyline(rob, {"#2ca02c", "none", 1.2, 0.8, "5,3"});
  for (const auto& b : a.beacons)
    c.circle(X(b.at.x()), Y(b.at.y()), 3, {"black", "black", 1, 1, ""});
  for (const auto& i : r.incidents) {
    if (!i.happened) continue;
    const std::string colour = i.detected ? "#d62728" : "black";
    c.circle(X(i.record.at.x()), Y(i.record.at.y()), 6, {colour, "none", 2, 1, ""});
  }
  c.text(pad, a.depth * scale + 2 * pad + 12,
         fmt::format("blue: resident day {0} · green dashed: robot day {0} · dots: beacons · red "
                     "circles: incidents (black: missed) · red zones: forbidden at night",
                     r.options.trace_day),
         11);
  c.write(file);
}

}  // namespace

std::string timeline_csv(const RunResult& r) {
  std::string s = "time_s,true_x,true_y,true_z,fix_x,fix_y,fix_z";
  for (const auto& n : r.observation_names)
    s += "," + n;
  for (const auto& n : r.state_names)
    s += "," + n;
  s += ",alert_level,robot_x,robot_y,robot_theta\n";
  for (const auto& row : r.trace) {
    s += fmt::format("{:.1f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f}", row.time, row.truth.x(),
                     row.truth.y(), row.truth.z(), row.fix.x(), row.fix.y(), row.fix.z());
    for (const double v : row.observations)
      s += fmt::format(",{:.3f}", v);
    for (const double v : row.states)
      s += fmt::format(",{:.4f}", v);
    s += fmt::format(",{},{:.3f},{:.3f},{:.3f}\n", static_cast<int>(row.level), row.robot.x,
                     row.robot.y, row.robot.theta);
  }
  return s;
}

void write_report(const RunResult& result, const std::filesystem::path& dir,
                  const OutputPolicy& policy) {
  StagedOutputDir out(dir, policy);
  write_file_atomically(out.path("report.json"), report_json(result));
  write_file_atomically(out.path("report.txt"), report_text(result));
  write_latency_svg(result, out.path("latency.svg"));
  write_positioning_svg(result, out.path("positioning.svg"));
  if (!result.trace.empty()) {
    write_file_atomically(out.path("timeline.csv"), timeline_csv(result));
    write_day_svg(result, out.path(fmt::format("day{}.svg", result.options.trace_day)));
  }
  write_plan_svg(result, out.path("plan.svg"));
  out.commit();
}

}  // namespace ethoarena::homecare
