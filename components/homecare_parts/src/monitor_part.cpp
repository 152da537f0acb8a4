#include "ethoarena/homecare_parts/monitor_part.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare/brain.hpp"
#include "ethoarena/homecare/report.hpp"
#include "ethoarena/homecare_dds/convert.hpp"
#include "ethoarena/homecare_parts/run_parameters.hpp"

namespace ethoarena::homecare_parts {
namespace {
using Clock = std::chrono::steady_clock;
using runtime::Reader;
using runtime::Sample;
using runtime::Topic;
using runtime::Writer;
constexpr auto kBatch = std::chrono::milliseconds(20);  ///< steps per execution, by wall time
constexpr double kMaxSpeed = 10000.0;                   ///< real time: the largest speed-up

/// The answers of one part, by tick: the sample of a tick is waited for (an ack may overtake it).
template <class T>
class Inbox {
 public:
  Inbox(const runtime::Participant& p, const runtime::TopicSpec<T>& spec, std::string part)
      : topic_(p, spec), reader_(topic_), part_(std::move(part)) {}

  Sample<T> await(std::uint64_t tick, std::chrono::nanoseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    for (;;) {
      for (auto& s : reader_.take(64)) {
        if (s.valid() && s->tick >= tick) stash_.emplace(s->tick, std::move(s));
      }
      if (const auto it = stash_.find(tick); it != stash_.end()) {
        Sample<T> out = std::move(it->second);
        stash_.erase(stash_.begin(), std::next(it));
        return out;
      }
      if (Clock::now() >= deadline)
        throw Error(ErrorCategory::kMiddleware,
                    fmt::format("tick {}: no answer from the {}", tick, part_));
      (void)reader_.wait_for_data(deadline - Clock::now());
    }
  }

 private:
  Topic<T> topic_;
  Reader<T> reader_;
  std::string part_;
  std::map<std::uint64_t, Sample<T>> stash_;
};

}  // namespace

struct MonitorPart::Topics {
  explicit Topics(const runtime::Participant& p)
      : tick(p, homecare_dds::topics::tick),
        tick_writer(tick),
        resident(p, homecare_dds::topics::resident_step, "resident"),
        fix(p, homecare_dds::topics::fix_step, "ultrasonic adapter"),
        brain(p, homecare_dds::topics::brain_step, "brain"),
        robot(p, homecare_dds::topics::robot_step, "robot bridge"),
        caregiver(p, homecare_dds::topics::caregiver_step, "caregiver") {}
  Topic<homecare_dds::TickView> tick;
  Writer<homecare_dds::TickView> tick_writer;
  Inbox<homecare_dds::ResidentStep> resident;
  Inbox<homecare_dds::FixStep> fix;
  Inbox<homecare_dds::BrainStep> brain;
  Inbox<homecare_dds::RobotStep> robot;
  Inbox<homecare_dds::CaregiverStep> caregiver;
};

/// What the parts published in the previous step (the in-process run's Bus).
struct MonitorPart::Previous {
  homecare::Vec3 tag = homecare::Vec3::Zero();
  bool has_frame = false;  ///< an ultrasonic frame was measured in this step …
  homecare::Vec3 frame_truth = homecare::Vec3::Zero();  ///< … of the tag here
  bool has_fix = false;
  homecare_dds::TagFix fix{};
  homecare_dds::DriveCommand drive{};
  homecare_dds::DeviceCommand device{};
  homecare_dds::RobotState robot{};
  homecare_dds::Alert alert_idl{};
  homecare::Alert alert;
  std::optional<std::uint32_t> ack;
  bool help = false;
  homecare::TrilaterationCounters counters;
};

MonitorPart::MonitorPart() = default;
MonitorPart::~MonitorPart() = default;

void MonitorPart::declare(runtime::Parameters& p) {
  declare_run_parameters(p);
  p.declare("out", "", "report directory to write (empty: none)");
  p.declare("force", false, "also replace a non-empty directory that is no earlier report");
  p.declare("participants",
            "resident,caregiver,brain,ultrasonic_sim,ultrasonic_adapter,pioneer_bridge",
            "the lock-step parts to wait for (component names, comma-separated)");
  p.declare("start_timeout", 30, "seconds to wait for every part to register");
  p.declare("step_timeout", 10, "seconds to wait for a tick's acks and answers");
  p.declare("speed", 0.0,
            "real time: simulated seconds per wall-clock second (0: lock-step as fast as "
            "possible)");
}

void MonitorPart::on_configure(runtime::ComponentContext& ctx) {
  const auto& p = ctx.params();
  options_ = run_options(p);
  setup_ = std::make_unique<homecare::RunSetup>(homecare::prepare_run(options_));
  schedule_ = homecare::run_schedule(options_);
  // The state names of the report: the model read as the brain reads it (also checks it here).
  const homecare::Brain brain =
      homecare::Brain::load(options_.model_file, setup_->scene.apartment, options_.brain);
  recorder_ = std::make_unique<homecare::RunRecorder>(options_, setup_->scene.apartment,
                                                      brain.automaton().state_names());
  out_ = p.get_string("out");
  force_ = p.get_bool("force");
  if (!out_.empty()) check_output_dir(out_, OutputPolicy{.verb = "homecare run", .force = force_});
  participants_ = comma_list(p.get_string("participants"));
  start_timeout_ = std::chrono::seconds(p.get_int("start_timeout"));
  step_timeout_ = std::chrono::seconds(p.get_int("step_timeout"));
  speed_ = p.get_double("speed");
  if (!std::isfinite(speed_) || speed_ < 0 || speed_ > kMaxSpeed)
    throw Error(ErrorCategory::kUsage,
                fmt::format("speed {} is not in [0, {}] (0: lock-step)", speed_, kMaxSpeed));
  topics_ = std::make_unique<Topics>(ctx.participant());
  prev_ = std::make_unique<Previous>();
  master_.emplace(
      ctx.participant(),
      std::chrono::nanoseconds(static_cast<std::int64_t>(std::llround(options_.dt * 1e9))));
  ctx.log(fmt::format("{} steps of {} s, seed {}, {} incidents scripted; parts: {}",
                      schedule_.ticks, options_.dt, options_.seed, setup_->incidents.size(),
                      fmt::join(participants_, ", ")));
}

std::uint64_t MonitorPart::publish(std::uint8_t phase, long long step, bool last) {
  const std::uint64_t tick = master_->ticks_done() + 1;
  const Previous& b = *prev_;
  homecare_dds::TickView v{};
  v.tick = tick;
  v.phase = phase;
  v.step = static_cast<std::uint64_t>(step);
  v.dt = options_.dt;
  v.tag_x = b.tag.x();
  v.tag_y = b.tag.y();
  v.tag_z = b.tag.z();
  v.has_fix = b.has_fix;
  v.fix = b.fix;
  v.frame_step = b.has_frame && step > 1 ? static_cast<std::uint64_t>(step - 1) : 0;
  v.drive = b.drive;
  v.device = b.device;
  v.robot = b.robot;
  v.alert = b.alert_idl;
  v.has_ack = b.ack.has_value();
  v.ack = b.ack.value_or(0);
  v.help = b.help;
  topics_->tick_writer.write(v);
  (void)master_->step(step_timeout_, last);
  return tick;
}

void MonitorPart::begin(runtime::ComponentContext& ctx) {
  ctx.log(fmt::format("waiting for {}", fmt::join(participants_, ", ")));
  master_->wait_for_participants(participants_, start_timeout_);
  const std::uint64_t tick = publish(homecare_dds::kPhaseInitial, 0, false);
  const auto resident = topics_->resident.await(tick, step_timeout_);
  const auto robot = topics_->robot.await(tick, step_timeout_);
  prev_->tag = {resident->tag_x, resident->tag_y, resident->tag_z};
  prev_->robot = robot->robot;
  started_ = true;
  started_at_ = Clock::now();
  paced_from_ = ctx.now();
  if (speed_ > 0)
    ctx.log(fmt::format("real time, {} x the wall clock: {:.1f} s simulated in {:.1f} s", speed_,
                        static_cast<double>(schedule_.ticks) * options_.dt,
                        static_cast<double>(schedule_.ticks) * options_.dt / speed_));
}

void MonitorPart::step(long long k) {
  const double t = static_cast<double>(k) * options_.dt;
  const std::uint64_t tick = publish(homecare_dds::kPhaseStep, k, false);
  const auto resident = topics_->resident.await(tick, step_timeout_);
  const auto fix = topics_->fix.await(tick, step_timeout_);
  const auto brain = topics_->brain.await(tick, step_timeout_);
  const auto robot = topics_->robot.await(tick, step_timeout_);
  const auto caregiver = topics_->caregiver.await(tick, step_timeout_);
  Previous& prev = *prev_;
  Previous next;
  next.tag = {resident->tag_x, resident->tag_y, resident->tag_z};
  if (schedule_.frame_due(k)) {
    next.has_frame = true;
    next.frame_truth = prev.tag;
  }
  next.has_fix = fix->has_fix;
  next.fix = fix->fix;
  if (fix->has_fix) recorder_->fix(homecare_dds::from_idl(fix->fix), prev.frame_truth);
  next.counters = {.frames = fix->frames,
                   .fixes = fix->fixes,
                   .readings = fix->readings,
                   .rejected = fix->rejected,
                   .no_fix = 0};
  next.drive = brain->drive;
  next.device = brain->device;
  next.alert_idl = brain->alert;
  next.alert = homecare_dds::from_idl(brain->alert);
  next.robot = robot->robot;
  homecare::CaregiverEvents ev;
  if (caregiver->has_ack) ev.acknowledged = caregiver->ack;
  ev.robot_reached = caregiver->robot_reached;
  ev.helped = caregiver->helped;
  next.ack = ev.acknowledged;
  next.help = ev.helped;

  recorder_->step(t, next.alert, ev, prev.alert);
  if (schedule_.trace_due(k)) {
    homecare::TraceRow row{t,
                           next.tag,
                           fix->has_last ? homecare::Vec3{fix->last.x, fix->last.y, fix->last.z}
                                         : homecare::Vec3::Zero(),
                           fix->has_last,
                           {},
                           {},
                           next.alert.level,
                           homecare_dds::pose_of(next.robot)};
    row.observations.assign(brain->observations._buffer,
                            brain->observations._buffer + brain->observations._length);
    row.states.assign(brain->states._buffer, brain->states._buffer + brain->states._length);
    recorder_->trace(std::move(row));
  }
  prev = std::move(next);
}

void MonitorPart::finish(runtime::ComponentContext& ctx) {
  const std::uint64_t tick = publish(homecare_dds::kPhaseFinal, schedule_.ticks, true);
  const auto resident = topics_->resident.await(tick, step_timeout_);
  std::vector<homecare::IncidentRecord> incidents;
  for (std::uint32_t i = 0; i < resident->incidents._length; ++i)
    incidents.push_back(homecare_dds::from_idl(resident->incidents._buffer[i]));
  result_ = recorder_->finish(prev_->counters, incidents);
  const double wall = std::chrono::duration<double>(Clock::now() - started_at_).count();
  ctx.log(fmt::format("done: {} steps in {:.2f} s wall-clock ({:.0f} us per lock-step step)",
                      schedule_.ticks, wall,
                      1e6 * wall / std::max<double>(1, static_cast<double>(schedule_.ticks))));
  if (speed_ > 0)
    ctx.log(
        fmt::format("real time, {} x: at most {:.2f} s simulated ({:.3f} s wall) behind the "
                    "clock",
                    speed_, max_lag_s_, max_lag_s_ / speed_));
  if (!out_.empty()) {
    homecare::write_report(*result_, out_, OutputPolicy{.verb = "homecare run", .force = force_});
    ctx.log("report written to " + out_);
  }
  ctx.request_stop(0);
}

void MonitorPart::on_execute(runtime::ComponentContext& ctx, const runtime::Tick& /*tick*/) {
  if (result_) return;
  if (!started_) {
    begin(ctx);
    return;
  }
  const auto until = Clock::now() + kBatch;
  long long due = schedule_.ticks;
  if (speed_ > 0) {
    // The steps the scaled wall clock has reached (step k at k * dt / speed after the start).
    const double elapsed = std::chrono::duration<double>(ctx.now() - paced_from_).count();
    due = std::min(due, static_cast<long long>(std::floor(elapsed * speed_ / options_.dt)));
    max_lag_s_ = std::max(max_lag_s_, static_cast<double>(due - k_ - 1) * options_.dt);
  }
  while (k_ < due && Clock::now() < until)
    step(++k_);
  if (k_ >= schedule_.ticks) finish(ctx);
}

}  // namespace ethoarena::homecare_parts
