#pragma once
/// @file
/// The whole home-care system in one process, faster than real time: resident, ultrasonic
/// positioning (simulator + trilateration), the robot's brain, the Pioneer base, the caregiver.
///
/// Every part reads what the others published in the *previous* tick and publishes for the next
/// one (a `Bus`), exactly as separate processes do in lock-step; so the in-process run and the
/// distributed one compute the same thing. The evaluation matches alerts to the resident's
/// ground-truth incidents: detection latency (incident → first alert), delivery latency (alert →
/// acknowledged by the caregiver), missed incidents, false alerts, positioning error.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/homecare/alert.hpp"
#include "ethoarena/homecare/alert_device.hpp"
#include "ethoarena/homecare/brain.hpp"
#include "ethoarena/homecare/caregiver.hpp"
#include "ethoarena/homecare/incident.hpp"
#include "ethoarena/homecare/pioneer.hpp"
#include "ethoarena/homecare/resident.hpp"
#include "ethoarena/homecare/scene_file.hpp"
#include "ethoarena/homecare/trilateration.hpp"
#include "ethoarena/homecare/ultrasonic.hpp"

namespace ethoarena::homecare {

/// Detection targets (the functional requirements; tests assert them).
inline constexpr double kFallTarget = 60.0;    ///< a fall is alerted within [s]
inline constexpr double kWanderTarget = 30.0;  ///< a forbidden-zone entry is alerted within [s]
/// Longest run accepted [days].
inline constexpr int kMaxDays = 366;

struct RunOptions {
  std::filesystem::path scene_file;  ///< default: <scenes>/homecare/apartment.home
  std::filesystem::path model_file;  ///< default: <scenes>/homecare/robot.model
  std::uint64_t seed = 1;
  int days = 1;
  /// > 0: stop after this many simulated seconds (at most `days` days); 0: run the whole days.
  /// The report then says `duration_s` and counts false alerts per day over that time.
  double duration_s = 0;
  double dt = 0.1;  ///< tick [s]; the ultrasonic cycle runs every round(1 / (rate · dt)) ticks
  bool scripted = true;                 ///< add scripted_incidents(days, seed)
  std::vector<IncidentSpec> incidents;  ///< more (e.g. from --incident)
  UltrasonicSettings ultrasonic;
  TrilaterationSettings trilateration;
  CaregiverSettings caregiver;
  BrainSettings brain;
  bool trace = true;  ///< keep a timeline of day `trace_day` (every 2 s)
  int trace_day = 1;  ///< the day of the timeline, 1 … days
};

/// `<scenes>/homecare/…` defaults: $ETHOARENA_SCENES, else a `scenes/` found upwards from the
/// executable, else the source tree's.
[[nodiscard]] std::filesystem::path default_scene_file();
[[nodiscard]] std::filesystem::path default_model_file();

/// What one tick's parts published (read by the others in the next tick).
struct Bus {
  ResidentState resident;
  std::optional<RangeFrame> frame;
  Vec3 frame_truth = Vec3::Zero();  ///< where the tag was when `frame` was measured
  std::optional<Fix> fix;
  Vec3 fix_truth = Vec3::Zero();
  DriveCommand drive;
  Pose2 robot;
  Alert alert;
  AlertDeviceState device;
  std::optional<std::uint32_t> ack;
  bool robot_reached = false;
  bool help = false;
};

struct AlertRecord {
  Alert first;  ///< as raised
  AlertLevel max_level = AlertLevel::kNone;
  double cleared = -1;  ///< -1: still open at the end
  double acknowledged = -1;
  double robot_reached = -1;
  int incident = -1;  ///< index into RunResult::incidents; -1 = a false alert
};

struct IncidentResult {
  IncidentRecord record;
  bool happened = false;  ///< the condition occurred (a wander reached an active zone, …)
  bool detected = false;
  double detection_latency = -1;  ///< first alert − start [s]
  int alert = -1;                 ///< index into RunResult::alerts
  AlertLevel max_level = AlertLevel::kNone;
  bool delivered = false;
  double delivery_latency = -1;         ///< acknowledgement − first alert [s]
  [[nodiscard]] double target() const;  ///< kFallTarget, kWanderTarget or 0 (none)
};

struct PositioningStats {
  std::uint64_t frames = 0, fixes = 0, readings = 0, rejected = 0;
  double rms = 0, p95 = 0, max = 0;
  std::vector<std::uint64_t> histogram;  ///< errors in 5 mm bins up to 0.5 m (last bin: above)
};

struct TraceRow {
  double time;
  Vec3 truth;
  Vec3 fix;
  bool has_fix;
  std::vector<double> observations;
  std::vector<double> states;
  AlertLevel level;
  Pose2 robot;
};

struct RunResult {
  RunOptions options;
  std::string scene_name;
  int days = 0;
  std::vector<IncidentResult> incidents;
  std::vector<AlertRecord> alerts;
  int false_alerts = 0;
  int missed = 0;
  PositioningStats positioning;
  std::vector<std::string> observation_names;
  std::vector<std::string> state_names;
  std::vector<TraceRow> trace;  ///< day options.trace_day, every 2 s
  Apartment apartment;
};

/// The options with the default scene and model filled in, checked (Error kUsage otherwise).
[[nodiscard]] RunOptions checked_options(RunOptions options);

/// What every part of a run (in process, or each distributed process) derives from the options in
/// the same way: the scene, and the incident script (--incident ones checked against the scene,
/// then the scripted plan).
struct RunSetup {
  Scene scene;
  std::vector<IncidentSpec> incidents;
};
/// Loads the scene and builds the incident script; throws ethoarena::Error for bad inputs.
[[nodiscard]] RunSetup prepare_run(const RunOptions& options);

/// The schedule of a run in ticks of dt: step k (1 … ticks) is at time k · dt.
struct RunSchedule {
  long long ticks = 0;        ///< steps in the run
  long long frame_every = 1;  ///< an ultrasonic cycle every this many steps
  long long trace_every = 1;  ///< a timeline row every this many steps …
  long long trace_from = 0;   ///< … after this step …
  long long trace_until = 0;  ///< … up to this step (the timeline's day)
  [[nodiscard]] bool frame_due(long long k) const { return k % frame_every == 0; }
  [[nodiscard]] bool trace_due(long long k) const {
    return k > trace_from && k <= trace_until && k % trace_every == 0;
  }
};
[[nodiscard]] RunSchedule run_schedule(const RunOptions& options);

/// The records of a run, step by step, and the evaluation at the end: shared by the in-process
/// loop and the distributed run's monitor, so that both write the same report from the same
/// sequence of published values.
class RunRecorder {
 public:
  RunRecorder(const RunOptions& options, const Apartment& apartment,
              std::vector<std::string> state_names);
  /// A fix of step k and where the tag really was at its cycle.
  void fix(const Fix& fix, const Vec3& truth);
  /// Step k's alert (the brain's output), the caregiver's events, and the alert of step k − 1
  /// (the one the caregiver reacted to).
  void step(double t, const Alert& alert, const CaregiverEvents& events, const Alert& previous);
  /// A timeline row (RunSchedule::trace_due).
  void trace(TraceRow row) { result_.trace.push_back(std::move(row)); }
  /// The evaluation (positioning statistics, matching, latencies).
  [[nodiscard]] RunResult finish(const TrilaterationCounters& counters,
                                 const std::vector<IncidentRecord>& incidents);
  [[nodiscard]] const std::vector<std::string>& observation_names() const {
    return result_.observation_names;
  }

 private:
  RunResult result_;
  double squared_ = 0;
};

class MonitoringRun {
 public:
  explicit MonitoringRun(RunOptions options);
  /// Runs all days; throws ethoarena::Error for bad inputs (before anything runs).
  [[nodiscard]] RunResult run();

 private:
  RunOptions options_;
};

/// Fills the evaluation (matching, latencies, counts) from the raw records; used by the
/// in-process run and by the distributed run's collector.
void evaluate(RunResult& result, const std::vector<IncidentRecord>& incidents);

}  // namespace ethoarena::homecare
