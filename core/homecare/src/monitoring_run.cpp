#include "ethoarena/homecare/monitoring_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ethoarena/common/scenes_dir.hpp"
#include "ethoarena/homecare/home_world.hpp"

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

RunOptions checked_options(RunOptions options) {
  if (options.scene_file.empty()) options.scene_file = default_scene_file();
  if (options.model_file.empty()) options.model_file = default_model_file();
  if (options.days < 1 || options.days > kMaxDays) {
    throw Error(ErrorCategory::kUsage,
                fmt::format("--days must be 1..{}, not {}", kMaxDays, options.days));
  }
  if (!(options.duration_s >= 0 && options.duration_s <= options.days * kDay)) {
    throw Error(
        ErrorCategory::kUsage,
        fmt::format("--duration must be in [0, {}] s (0: the whole days)", options.days * kDay));
  }
  if (options.trace_day < 1 || options.trace_day > options.days) {
    throw Error(ErrorCategory::kUsage,
                fmt::format("--timeline-day must be 1..{} (the days), not {}", options.days,
                            options.trace_day));
  }
  if (!(options.dt > 0 && options.dt <= 1)) {
    throw Error(ErrorCategory::kUsage, "the tick must be in (0, 1] s");
  }
  if (!(options.ultrasonic.rate_hz > 0 && options.ultrasonic.rate_hz <= 1 / options.dt + 1e-9)) {
    throw Error(ErrorCategory::kUsage, "the ultrasonic rate must be in (0, 1/tick] Hz");
  }
  return options;
}

RunSetup prepare_run(const RunOptions& options) {
  RunSetup setup{load_scene(options.scene_file), {}};
  const Apartment& apt = setup.scene.apartment;
  for (const auto& b : options.ultrasonic.failed) {
    if (std::none_of(apt.beacons.begin(), apt.beacons.end(),
                     [&](const Beacon& x) { return x.id == b; }))
      throw Error(ErrorCategory::kUsage, fmt::format("no beacon '{}' in the scene", b));
  }
  std::vector<std::string> zones;
  for (const auto& z : apt.zones)
    zones.push_back(z.name);
  setup.incidents = options.incidents;
  for (const auto& i : setup.incidents) {
    if (i.kind == IncidentKind::kWander && !i.target.empty() &&
        std::find(zones.begin(), zones.end(), i.target) == zones.end())
      throw Error(ErrorCategory::kUsage,
                  fmt::format("no forbidden zone '{}' in the scene", i.target));
    if (i.time >= options.days * kDay)
      throw Error(ErrorCategory::kUsage,
                  fmt::format("incident at {} is after the last day", clock_text(i.time)));
  }
  if (options.scripted) {
    const auto plan = scripted_incidents(options.days, options.seed, zones);
    setup.incidents.insert(setup.incidents.end(), plan.begin(), plan.end());
  }
  return setup;
}

RunSchedule run_schedule(const RunOptions& options) {
  const double dt = options.dt;
  const double duration = options.duration_s > 0 ? options.duration_s : options.days * kDay;
  RunSchedule s;
  s.ticks = static_cast<long long>(std::llround(duration / dt));
  s.frame_every = std::max(1LL, std::llround(1.0 / (options.ultrasonic.rate_hz * dt)));
  s.trace_every = std::max(1LL, std::llround(kTraceEvery / dt));
  s.trace_from = std::llround((options.trace_day - 1) * kDay / dt);
  s.trace_until = options.trace ? std::llround(options.trace_day * kDay / dt) : 0;
  return s;
}

RunRecorder::RunRecorder(const RunOptions& options, const Apartment& apartment,
                         std::vector<std::string> state_names) {
  result_.options = options;
  result_.scene_name = options.scene_file.filename().string();
  result_.days = options.days;
  result_.apartment = apartment;
  result_.observation_names = homecare::observation_names();
  result_.state_names = std::move(state_names);
  result_.positioning.histogram.assign(kBins + 1, 0);
}

void RunRecorder::fix(const Fix& fix, const Vec3& truth) {
  const double e = (fix.position - truth).norm();
  squared_ += e * e;
  result_.positioning.max = std::max(result_.positioning.max, e);
  ++result_.positioning.histogram[std::min(kBins, static_cast<std::size_t>(e / kBin))];
}

void RunRecorder::step(double t, const Alert& alert, const CaregiverEvents& ev,
                       const Alert& previous) {
  std::vector<AlertRecord>& alerts = result_.alerts;
  if (alert.id != 0 && (alerts.empty() || alerts.back().first.id != alert.id)) {
    AlertRecord r;
    r.first = alert;
    r.max_level = alert.level;
    alerts.push_back(r);
  }
  if (!alerts.empty() && alerts.back().first.id == alert.id) {
    auto& r = alerts.back();
    r.max_level = std::max(r.max_level, alert.level);
    if (alert.level == AlertLevel::kNone && r.cleared < 0) r.cleared = t;
  }
  if (ev.acknowledged) {
    for (auto& r : alerts)
      if (r.first.id == *ev.acknowledged && r.acknowledged < 0) r.acknowledged = t;
  }
  if (ev.robot_reached && !alerts.empty() && alerts.back().robot_reached < 0 &&
      alerts.back().first.id == previous.id)
    alerts.back().robot_reached = t;
}

RunResult RunRecorder::finish(const TrilaterationCounters& c,
                              const std::vector<IncidentRecord>& incidents) {
  auto& pos = result_.positioning;
  pos.frames = c.frames;
  pos.fixes = c.fixes;
  pos.readings = c.readings;
  pos.rejected = c.rejected;
  std::uint64_t n = 0;
  for (const auto h : pos.histogram)
    n += h;
  pos.rms = n ? std::sqrt(squared_ / static_cast<double>(n)) : 0;
  std::uint64_t acc = 0;
  for (std::size_t i = 0; i < pos.histogram.size(); ++i) {
    acc += pos.histogram[i];
    if (n && acc >= 0.95 * static_cast<double>(n)) {
      pos.p95 = (static_cast<double>(i) + 1) * kBin;
      break;
    }
  }
  evaluate(result_, incidents);
  return std::move(result_);
}

MonitoringRun::MonitoringRun(RunOptions options) : options_(checked_options(std::move(options))) {}

RunResult MonitoringRun::run() {
  const RunSetup setup = prepare_run(options_);
  const Apartment& apt = setup.scene.apartment;
  Brain brain = Brain::load(options_.model_file, apt, options_.brain);
  Resident resident(apt, setup.scene.routine, setup.incidents, options_.seed);
  UltrasonicSimulator sonar(apt, options_.ultrasonic, options_.seed);
  Trilaterator trilaterator = Trilaterator::for_apartment(apt, options_.trilateration);
  const Place& dock = apt.place(apt.dock_place);
  HomeWorld world(apt, Pose2{dock.at.x(), dock.at.y(), 0});
  Caregiver caregiver(apt, options_.caregiver, options_.seed);
  RunRecorder recorder(options_, apt, brain.automaton().state_names());

  const double dt = options_.dt;
  const RunSchedule schedule = run_schedule(options_);
  Bus prev;
  prev.robot = world.base().pose();
  prev.resident = resident.state();
  for (long long k = 1; k <= schedule.ticks; ++k) {
    const double t = static_cast<double>(k) * dt;
    Bus next;
    // Resident (ground truth), helped if the caregiver arrived in the last tick.
    if (prev.help) resident.help(t);
    resident.step(t, dt);
    next.resident = resident.state();
    // Ultrasonic cycle: the tag where it was at the end of the last tick.
    if (schedule.frame_due(k)) {
      next.frame = sonar.measure(prev.resident.tag, t, prev.robot);
      next.frame_truth = prev.resident.tag;
    }
    // Adapter: trilateration of the last tick's frame.
    if (prev.frame) {
      next.fix = trilaterator.update(*prev.frame);
      next.fix_truth = prev.frame_truth;
      if (next.fix) recorder.fix(*next.fix, next.fix_truth);
    }
    // Brain.
    if (prev.ack) brain.acknowledge(*prev.ack);
    const BrainOutput out = brain.step(t, prev.fix, prev.robot, dt);
    next.drive = out.drive;
    next.alert = out.alert;
    next.device = out.device;
    // Robot base.
    world.drive(prev.drive, dt);
    next.robot = world.base().pose();
    // Caregiver.
    const CaregiverEvents ev =
        caregiver.step(t, prev.alert, prev.robot.position(), prev.resident.tag.head<2>());
    next.ack = ev.acknowledged;
    next.robot_reached = ev.robot_reached;
    next.help = ev.helped;

    recorder.step(t, out.alert, ev, prev.alert);
    if (schedule.trace_due(k)) {
      TraceRow row{t,
                   next.resident.tag,
                   trilaterator.last() ? trilaterator.last()->position : Vec3::Zero(),
                   trilaterator.last().has_value(),
                   {},
                   {},
                   out.alert.level,
                   next.robot};
      for (const auto& n : recorder.observation_names())
        row.observations.push_back(brain.input(n));
      const auto st = brain.automaton().states();
      row.states.assign(st.begin(), st.end());
      recorder.trace(std::move(row));
    }
    prev = std::move(next);
  }
  return recorder.finish(trilaterator.counters(), resident.incidents());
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
  // Each alert belongs to the incident going on when it was raised (the latest begun, when live
  // incidents follow each other closely), else to the first whose window around it holds it.
  for (std::size_t a = 0; a < result.alerts.size(); ++a) {
    auto& al = result.alerts[a];
    const double t = al.first.raised;
    int going_on = -1;
    int in_window = -1;
    for (std::size_t i = 0; i < result.incidents.size(); ++i) {
      const auto& rec = result.incidents[i].record;
      if (rec.start < 0) continue;
      const double end = rec.end < 0 ? 1e18 : rec.end;
      if (t >= rec.start && t <= end &&
          (going_on < 0 ||
           rec.start >= result.incidents[static_cast<std::size_t>(going_on)].record.start))
        going_on = static_cast<int>(i);
      if (in_window < 0 && t >= rec.start - kMatchBefore && t <= end + kMatchAfter)
        in_window = static_cast<int>(i);
    }
    al.incident = going_on >= 0 ? going_on : in_window;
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
