#include "ethoarena/homecare/monitoring_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ethoarena/common/scenes_dir.hpp"

namespace ethoarena::homecare {
namespace {

constexpr double kTraceEvery = 2.0;    ///< timeline sample period [s]
constexpr double kMatchBefore = 5.0;   ///< an alert this early still belongs to an incident [s]
constexpr double kMatchAfter = 120.0;  ///< … and this long after it ended [s]
constexpr double kBin = 0.005;         ///< positioning error histogram bin [m]
constexpr std::size_t kBins = 100;

std::filesystem::path scenes() {
#ifdef ETHOARENA_HOMECARE_SOURCE_SCENES
  return find_scenes_dir("homecare/apartment.home", ETHOARENA_HOMECARE_SOURCE_SCENES);
#else
  return find_scenes_dir("homecare/apartment.home", "");
#endif
}

}  // namespace

std::filesystem::path default_scene_file() {
  return scenes() / "homecare" / "apartment.home";
}
std::filesystem::path default_model_file() {
  return scenes() / "homecare" / "robot.model";
}

double IncidentResult::target() const {
  switch (record.spec.kind) {
    case IncidentKind::kFall:
      return kFallTarget;
    case IncidentKind::kWander:
      return kWanderTarget;
    case IncidentKind::kInactive:
      return 0;
  }
  return 0;
}

MonitoringRun::MonitoringRun(RunOptions options) : options_(std::move(options)) {
  if (options_.scene_file.empty()) options_.scene_file = default_scene_file();
  if (options_.model_file.empty()) options_.model_file = default_model_file();
  if (options_.days < 1 || options_.days > kMaxDays) {
    throw Error(ErrorCategory::kUsage,
                fmt::format("--days must be 1..{}, not {}", kMaxDays, options_.days));
  }
  if (!(options_.dt > 0 && options_.dt <= 1)) {
    throw Error(ErrorCategory::kUsage, "the tick must be in (0, 1] s");
  }
  if (!(options_.ultrasonic.rate_hz > 0 && options_.ultrasonic.rate_hz <= 1 / options_.dt + 1e-9)) {
    throw Error(ErrorCategory::kUsage, "the ultrasonic rate must be in (0, 1/tick] Hz");
  }
}

RunResult MonitoringRun::run() {
  const Scene scene = load_scene(options_.scene_file);
  const Apartment& apt = scene.apartment;
  for (const auto& b : options_.ultrasonic.failed) {
    if (std::none_of(apt.beacons.begin(), apt.beacons.end(),
                     [&](const Beacon& x) { return x.id == b; }))
      throw Error(ErrorCategory::kUsage, fmt::format("no beacon '{}' in the scene", b));
  }
  std::vector<std::string> zones;
  for (const auto& z : apt.zones)
    zones.push_back(z.name);
  std::vector<IncidentSpec> incidents = options_.incidents;
  for (const auto& i : incidents) {
    if (i.kind == IncidentKind::kWander && !i.target.empty() &&
        std::find(zones.begin(), zones.end(), i.target) == zones.end())
      throw Error(ErrorCategory::kUsage,
                  fmt::format("no forbidden zone '{}' in the scene", i.target));
    if (i.time >= options_.days * kDay)
      throw Error(ErrorCategory::kUsage,
                  fmt::format("incident at {} is after the last day", clock_text(i.time)));
  }
  if (options_.scripted) {
    const auto plan = scripted_incidents(options_.days, options_.seed, zones);
    incidents.insert(incidents.end(), plan.begin(), plan.end());
  }
  Brain brain = Brain::load(options_.model_file, apt, options_.brain);
  Resident resident(apt, scene.routine, incidents, options_.seed);
  UltrasonicSimulator sonar(apt, options_.ultrasonic, options_.seed);
  std::vector<Vec3> beacons;
  for (const auto& b : apt.beacons)
    beacons.push_back(b.at);
  Trilaterator trilaterator(beacons, options_.trilateration);
  const Place& dock = apt.place(apt.dock_place);
  DiffDrive robot(Pose2{dock.at.x(), dock.at.y(), 0});
  const FloorPlan body(apt, robot.limits().radius - 0.04, true);
  Caregiver caregiver(apt, options_.caregiver, options_.seed);

  RunResult result;
  result.options = options_;
  result.scene_name = options_.scene_file.filename().string();
  result.days = options_.days;
  result.apartment = apt;
  result.observation_names = observation_names();
  result.state_names = brain.automaton().state_names();
  result.positioning.histogram.assign(kBins + 1, 0);
  double sq = 0;

  const double dt = options_.dt;
  const auto ticks = static_cast<long long>(std::llround(options_.days * kDay / dt));
  const long long every = std::max(1LL, std::llround(1.0 / (options_.ultrasonic.rate_hz * dt)));
  const long long trace_every = std::max(1LL, std::llround(kTraceEvery / dt));
  const long long trace_until = options_.trace ? std::llround(kDay / dt) : 0;
  Bus prev;
  prev.robot = robot.pose();
  prev.resident = resident.state();
  std::vector<AlertRecord>& alerts = result.alerts;
  for (long long k = 1; k <= ticks; ++k) {
    const double t = static_cast<double>(k) * dt;
    Bus next;
    // Resident (ground truth), helped if the caregiver arrived in the last tick.
    if (prev.help) resident.help(t);
    resident.step(t, dt);
    next.resident = resident.state();
    // Ultrasonic cycle: the tag where it was at the end of the last tick.
    if (k % every == 0) {
      next.frame = sonar.measure(prev.resident.tag, t);
      next.frame_truth = prev.resident.tag;
    }
    // Adapter: trilateration of the last tick's frame.
    if (prev.frame) {
      next.fix = trilaterator.update(*prev.frame);
      next.fix_truth = prev.frame_truth;
      if (next.fix) {
        const double e = (next.fix->position - next.fix_truth).norm();
        sq += e * e;
        result.positioning.max = std::max(result.positioning.max, e);
        ++result.positioning.histogram[std::min(kBins, static_cast<std::size_t>(e / kBin))];
      }
    }
    // Brain.
    if (prev.ack) brain.acknowledge(*prev.ack);
    const BrainOutput out = brain.step(t, prev.fix, prev.robot, dt);
    next.drive = out.drive;
    next.alert = out.alert;
    next.device = out.device;
    // Robot base.
    robot.step(prev.drive, dt, [&](const Vec2& p) { return !body.free(p); });
    next.robot = robot.pose();
    // Caregiver.
    const CaregiverEvents ev =
        caregiver.step(t, prev.alert, prev.robot.position(), prev.resident.tag.head<2>());
    next.ack = ev.acknowledged;
    next.robot_reached = ev.robot_reached;
    next.help = ev.helped;

    // Records.
    if (out.alert.id != 0 && (alerts.empty() || alerts.back().first.id != out.alert.id)) {
      AlertRecord r;
      r.first = out.alert;
      r.max_level = out.alert.level;
      alerts.push_back(r);
    }
    if (!alerts.empty() && alerts.back().first.id == out.alert.id) {
      auto& r = alerts.back();
      r.max_level = std::max(r.max_level, out.alert.level);
      if (out.alert.level == AlertLevel::kNone && r.cleared < 0) r.cleared = t;
    }
    if (ev.acknowledged) {
      for (auto& r : alerts)
        if (r.first.id == *ev.acknowledged && r.acknowledged < 0) r.acknowledged = t;
    }
    if (ev.robot_reached && !alerts.empty() && alerts.back().robot_reached < 0 &&
        alerts.back().first.id == prev.alert.id)
      alerts.back().robot_reached = t;
    if (k <= trace_until && k % trace_every == 0) {
      TraceRow row{t,
                   next.resident.tag,
                   trilaterator.last() ? trilaterator.last()->position : Vec3::Zero(),
                   trilaterator.last().has_value(),
                   {},
                   {},
                   out.alert.level,
                   next.robot};
      for (const auto& n : result.observation_names)
        row.observations.push_back(brain.input(n));
      const auto s = brain.automaton().states();
      row.states.assign(s.begin(), s.end());
      result.trace.push_back(std::move(row));
    }
    prev = std::move(next);
  }
  auto& pos = result.positioning;
  const auto& c = trilaterator.counters();
  pos.frames = c.frames;
  pos.fixes = c.fixes;
  pos.readings = c.readings;
  pos.rejected = c.rejected;
  std::uint64_t n = 0;
  for (const auto h : pos.histogram)
    n += h;
  pos.rms = n ? std::sqrt(sq / static_cast<double>(n)) : 0;
  std::uint64_t acc = 0;
  for (std::size_t i = 0; i < pos.histogram.size(); ++i) {
    acc += pos.histogram[i];
    if (n && acc >= 0.95 * static_cast<double>(n)) {
      pos.p95 = (static_cast<double>(i) + 1) * kBin;
      break;
    }
  }
  evaluate(result, resident.incidents());
  return result;
}

void evaluate(RunResult& result, const std::vector<IncidentRecord>& incidents) {
  result.incidents.clear();
  for (auto& a : result.alerts)
    a.incident = -1;
  for (const auto& rec : incidents) {
    IncidentResult r;
    r.record = rec;
    r.happened = rec.start >= 0;
    result.incidents.push_back(r);
  }
  // Each alert belongs to the incident going on when it was raised (if any).
  for (std::size_t a = 0; a < result.alerts.size(); ++a) {
    auto& al = result.alerts[a];
    for (std::size_t i = 0; i < result.incidents.size(); ++i) {
      const auto& rec = result.incidents[i].record;
      if (rec.start < 0) continue;
      const double end = rec.end < 0 ? 1e18 : rec.end + kMatchAfter;
      if (al.first.raised >= rec.start - kMatchBefore && al.first.raised <= end) {
        al.incident = static_cast<int>(i);
        break;
      }
    }
    if (al.incident >= 0) {
      auto& inc = result.incidents[static_cast<std::size_t>(al.incident)];
      if (!inc.detected) {
        inc.detected = true;
        inc.alert = static_cast<int>(a);
        inc.detection_latency = std::max(0.0, al.first.raised - inc.record.start);
        inc.max_level = al.max_level;
        if (al.acknowledged >= 0) {
          inc.delivered = true;
          inc.delivery_latency = al.acknowledged - al.first.raised;
        }
      }
    }
  }
  result.false_alerts = 0;
  for (const auto& a : result.alerts)
    if (a.incident < 0) ++result.false_alerts;
  result.missed = 0;
  for (const auto& i : result.incidents)
    if (i.happened && !i.detected) ++result.missed;
}

}  // namespace ethoarena::homecare
