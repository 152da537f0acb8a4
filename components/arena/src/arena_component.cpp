#include "ethoarena/arena/arena_component.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <utility>

#include "ethoarena/arena/scene_view.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/ispace_dds/topics.hpp"
#include "ethoarena/render/png.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst/scene_inputs.hpp"
#include "ethoarena/sst/statistics.hpp"
#include "ethoarena/sst_dds/convert.hpp"

namespace ethoarena::arena {
namespace {

using namespace std::chrono_literals;
using runtime::Reader;
using runtime::Topic;
using runtime::Writer;
using Clock = std::chrono::steady_clock;

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    std::string item = text.substr(start, end - start);
    const auto first = item.find_first_not_of(' ');
    const auto last = item.find_last_not_of(' ');
    if (first != std::string::npos) out.push_back(item.substr(first, last - first + 1));
    start = end + 1;
  }
  return out;
}

std::chrono::nanoseconds seconds(double s) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
}

sst::DogCommand stop_command(const std::optional<sst::Snapshot>& view) {
  sst::DogCommand stop;
  if (view) {
    stop.gaze = view->dog.gaze;
    stop.tail_length = view->dog.tail_length;
  }
  return stop;
}

}  // namespace

struct ArenaComponent::Topics {
  // `dog_colour`: frames are rendered, so the dog's state (its colour) is read. Without frames the
  // arena does not subscribe to it: one datagram and one wake-up less per tick.
  Topics(const runtime::Participant& p, bool dog_colour)
      : world(p, sst_dds::topics::world),
        pose(p, sst_dds::topics::pose),
        command(p, sst_dds::topics::dog_command),
        intent(p, sst_dds::topics::device_intent),
        dog_state(p, sst_dds::topics::dog_state),
        dog_info(p, sst_dds::topics::dog_info),
        frame(p, sst_dds::topics::frame),
        clock(p, sst_dds::topics::clock_control),
        world_writer(world),
        pose_writer(pose),
        pose_v2_writer(p, sst_dds::topics::pose_v2),
        frame_writer(frame),
        command_reader(command),
        intent_reader(intent),
        clock_reader(clock) {
    if (dog_colour) {
      dog_state_reader.emplace(dog_state);
      dog_info_reader.emplace(dog_info);
    }
  }

  Topic<sst_dds::WorldUpdate> world;
  Topic<sst_dds::DevicePose> pose;
  Topic<sst_dds::DogCommand> command;
  Topic<sst_dds::DeviceIntent> intent;
  Topic<sst_dds::DogState> dog_state;
  Topic<sst_dds::DogInfo> dog_info;
  Topic<sst_dds::Frame> frame;
  Topic<sst_dds::ClockControl> clock;  // the console's pause / step / speed (real time)
  Writer<sst_dds::WorldUpdate> world_writer;
  // Lock-step: the scripted devices' world updates, only on the ticks they need (publish_update).
  std::optional<Topic<sst_dds::WorldUpdate>> device_world;
  std::optional<Writer<sst_dds::WorldUpdate>> device_world_writer;
  Writer<sst_dds::DevicePose> pose_writer;
  // v2 (World time and the wall clock, each named) next to v1 during the deprecation window.
  Writer<sst_dds::DevicePoseV2> pose_v2_writer;
  Writer<sst_dds::Frame> frame_writer;
  Reader<sst_dds::DogCommand> command_reader;
  Reader<sst_dds::DeviceIntent> intent_reader;
  std::optional<Reader<sst_dds::DogState>> dog_state_reader;
  std::optional<Reader<sst_dds::DogInfo>> dog_info_reader;
  Reader<sst_dds::ClockControl> clock_reader;

  // Intelligent Space mode only: observed poses in, the tracked bodies' state out.
  struct Tracking {
    Tracking(const runtime::Participant& p, const std::string& observed_topic)
        : observed(p, observed_topic, sst_dds::topics::pose.qos),
          status(p, ispace_dds::topics::tracking),
          observed_reader(observed),
          status_writer(status) {}
    Topic<sst_dds::DevicePose> observed;
    Topic<ispace_dds::TrackedBody> status;
    Reader<sst_dds::DevicePose> observed_reader;
    Writer<ispace_dds::TrackedBody> status_writer;
  };
  std::optional<Tracking> tracking;
};

ArenaComponent::ArenaComponent() = default;
ArenaComponent::~ArenaComponent() = default;

void ArenaComponent::declare(runtime::Parameters& p) {
  p.declare("scenario", "", "scenario file (default: scenes/sst/standard.scenario)");
  p.declare("room", "", "room geometry file (default: scenes/sst/room.scene)");
  p.declare("seed", 1, "seed of the World and the humans (as `ethoarena sst run --seed`)");
  p.declare("dt", 0.1, "control period [s]");
  p.declare("sync", "lockstep", "lockstep (clock master, deterministic) or realtime (wall clock)");
  p.declare("participants", "dog_brain,owner,stranger,observer",
            "lock-step participants to wait for before the first tick");
  p.declare("devices", "owner,stranger",
            "lock-step names of the scripted devices (an intent, or a horizon, on each tick they "
            "are waited for)");
  p.declare("dog_brain", "dog_brain", "lock-step name of the dog brain");
  p.declare("listeners", "observer",
            "lock-step participants that only listen: a tick waits for their ack of the tick "
            "listener_window before it (the last tick for all of it)");
  p.declare("listener_window", 1, "lock-step: how many ticks a listener may be behind (0: none)");
  p.declare("step_timeout_s", 10.0, "lock-step: longest wait for the acks of one tick");
  p.declare("start_timeout_s", 30.0,
            "longest wait at the start: lock-step for every participant, real time for the "
            "devices' announcements of the actions due at the start");
  p.declare("command_timeout_s", 0.5, "the dog stops when no command came for this long");
  p.declare("command_wait", 0.5,
            "real time: the share of a step the arena waits for the dog brain's answer to that "
            "step's view before it acts on the newest command (0 to 0.95; raise it over a WAN "
            "whose round trip exceeds half a step)");
  p.declare("frame_rate", 2.0, "frames per simulated second (0: no frames)");
  p.declare("frame_width", 640, "frame width [px]");
  p.declare("frame_height", 480, "frame height [px]");
  p.declare("jpeg_quality", 75, "JPEG quality of published frames");
  p.declare("frames_out", "", "directory for PNG frames (empty: none)");
  p.declare("dog_id", "dog", "device id of the dog");
  p.declare("owner_id", "owner", "device id of the owner");
  p.declare("stranger_id", "stranger", "device id of the stranger");
  p.declare("toy_id", "toy", "device id of the toy");
  p.declare("anxiety_state", "DogAnxietyLevel", "dog state shown as the dog's colour");
  p.declare("tracked", "",
            "Intelligent Space: device ids whose bodies follow observed poses instead of being "
            "simulated, e.g. dog or dog,owner,stranger,toy (needs sync realtime; empty: none)");
  p.declare("observed_pose_topic", ispace_dds::topics::kObservedPose,
            "DevicePose topic of the observed poses (the vision adapter's pose_topic)");
  p.declare("track_timeout_s", 0.5,
            "a tracked body with no observed pose for this long is held at its last pose");
  p.declare("track_window_s", 0.3, "observed poses of this many seconds smooth a tracked body");
  p.declare("track_start_timeout_s", 10.0,
            "longest wait for the first observed pose of every tracked body before the test "
            "starts (then it starts with the unseen ones held at their start poses)");
}

void ArenaComponent::on_configure(runtime::ComponentContext& ctx) {
  const auto& p = ctx.params();
  const sst::SceneInputs scene =
      sst::SceneInputs{.scenario = p.get_string("scenario"), .room = p.get_string("room")}
          .with_defaults();
  scenario_path_ = scene.scenario;
  room_ = sst::Room::load(scene.room);
  seed_ = static_cast<std::uint64_t>(p.get_int("seed"));
  dt_ = p.get_double("dt");
  const std::string sync = p.get_string("sync");
  if (sync != "lockstep" && sync != "realtime") {
    throw Error(ErrorCategory::kValidation,
                fmt::format("sync '{}': expected lockstep or realtime", sync));
  }
  lockstep_ = sync == "lockstep";
  participants_ = split_list(p.get_string("participants"));
  devices_ = split_list(p.get_string("devices"));
  dog_brain_ = p.get_string("dog_brain");
  step_timeout_ = seconds(p.get_double("step_timeout_s"));
  start_timeout_ = seconds(p.get_double("start_timeout_s"));
  command_timeout_ = seconds(p.get_double("command_timeout_s"));
  command_wait_ = p.get_double("command_wait");
  if (!(command_wait_ >= 0.0 && command_wait_ <= 0.95)) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("command_wait {}: expected a share of the step from 0 to 0.95 (the "
                            "step itself needs the rest)",
                            command_wait_));
  }
  frame_rate_ = p.get_double("frame_rate");
  frame_width_ = static_cast<int>(p.get_int("frame_width"));
  frame_height_ = static_cast<int>(p.get_int("frame_height"));
  frames_out_ = p.get_string("frames_out");
  dog_id_ = p.get_string("dog_id");
  owner_id_ = p.get_string("owner_id");
  stranger_id_ = p.get_string("stranger_id");
  toy_id_ = p.get_string("toy_id");
  anxiety_state_ = p.get_string("anxiety_state");
  auto tracked =
      parse_tracked(p.get_string("tracked"), {dog_id_, owner_id_, stranger_id_, toy_id_});
  observed_topic_ = ctx.resolve(p.get_string("observed_pose_topic"));
  track_start_timeout_ = seconds(p.get_double("track_start_timeout_s"));
  if (!tracked.empty()) {
    if (lockstep_) {
      throw Error(ErrorCategory::kValidation,
                  "tracked bodies need sync realtime: a robot or a person does not wait for "
                  "lock-step ticks");
    }
    if (observed_topic_ == ctx.resolve(sst_dds::topics::pose.name)) {
      throw Error(ErrorCategory::kValidation,
                  fmt::format("observed_pose_topic {} is the arena's own pose topic: a tracked "
                              "body would follow itself (give the vision adapter a pose_topic of "
                              "its own)",
                              observed_topic_));
    }
    tracking_.emplace(std::move(tracked),
                      TrackerConfig{.window_s = p.get_double("track_window_s"),
                                    .timeout_s = p.get_double("track_timeout_s")});
  }

  const sst::Scenario scenario = sst::Scenario::load(scenario_path_, room_);
  for (std::size_t i = 0; i < scenario.actions().size(); ++i) {
    if (scenario.actions()[i].time <= 1e-9) first_actions_.push_back(static_cast<std::uint32_t>(i));
  }
  sim_ = std::make_unique<ArenaSim>(seed_, dt_, scenario.duration(), room_);
  episode_marks_ = scenario.episodes();
  room_ = sim_->world().settings().room;
  const bool frames = frame_rate_ > 0 || !frames_out_.empty();
  topics_ = std::make_unique<Topics>(ctx.participant(), frames);
  if (tracking_) {
    component_name_ = ctx.qualified_name();
    tracking_->attach(sim_->world());
    topics_->tracking.emplace(ctx.participant(), observed_topic_);
    std::vector<std::string> ids;
    for (const auto& d : tracking_->devices())
      ids.push_back(d.id);
    ctx.log(fmt::format("Intelligent Space: {} follow the observed poses on {}",
                        fmt::join(ids, ", "), observed_topic_));
  }
  if (lockstep_) {
    master_.emplace(ctx.participant(), seconds(dt_));
    // The dog brain's command and a device's intent are their acks (step_master).
    master_->wake_on(topics_->command_reader.handle());
    master_->wake_on(topics_->intent_reader.handle());
    topics_->device_world.emplace(ctx.participant(), sst_dds::topics::device_world);
    topics_->device_world_writer.emplace(*topics_->device_world);
    // The observer only listens: off the critical path (docs/runtime.md, "Listeners behind").
    const auto window =
        static_cast<std::uint64_t>(std::max<std::int64_t>(0, p.get_int("listener_window")));
    for (const auto& name : split_list(p.get_string("listeners")))
      master_->allow_lag(name, window);
  }
  if (frames) {
    gl_ = render::make_osmesa_context(frame_width_, frame_height_);
    renderer_ = std::make_unique<render::SceneRenderer>(*gl_);
    jpeg_ = std::make_unique<render::JpegEncoder>(static_cast<int>(p.get_int("jpeg_quality")));
    if (!frames_out_.empty()) std::filesystem::create_directories(frames_out_);
  }
  ctx.log(fmt::format("scenario {} ({:.0f} s), {} mode, dt {} s", scenario_path_,
                      scenario.duration(), sync, dt_));
}

void ArenaComponent::on_execute(runtime::ComponentContext& ctx, const runtime::Tick& /*tick*/) {
  if (done_) return;
  if (!lockstep_) {
    // Observations are taken at the runtime's rate, not the World's, so their arrival times (which
    // decide staleness) are accurate to the millisecond.
    if (tracking_) take_observations(ctx);
    realtime_step(ctx);
    return;
  }
  // Run steps for a while, then give the runtime its turn (heartbeat, signals).
  const auto until = Clock::now() + 50ms;
  while (!done_ && Clock::now() < until)
    lockstep_step(ctx);
}

void ArenaComponent::publish_update(std::uint64_t tick, sst_dds::Phase phase,
                                    const std::optional<sst::Snapshot>& decision) {
  sst_dds::WorldUpdate u{};
  u.tick = tick;
  u.phase = phase;
  if (last_after_) {
    u.has_after = true;
    u.after = sst_dds::to_idl(*last_after_);
  }
  if (decision) {
    u.has_decision = true;
    u.decision = sst_dds::to_idl(*decision);
  }
  topics_->world_writer.write(u);
  if (topics_->device_world_writer && devices_need(tick, phase)) {
    topics_->device_world_writer->write(u);
  }
}

bool ArenaComponent::devices_need(std::uint64_t tick, sst_dds::Phase phase) {
  // The first and the last tick always; otherwise a tick beyond some device's horizon (a device
  // without one, e.g. held by an operator, has horizon 0 and gets every tick), also of a
  // participant not named in `devices` that gave one.
  if (phase != ethoarena_sst_PHASE_DECISION) return true;
  if (std::any_of(devices_.begin(), devices_.end(),
                  [&](const std::string& d) { return master_->horizon(d) < tick; })) {
    return true;
  }
  const auto& all = master_->horizons();
  return std::any_of(all.begin(), all.end(), [&](const auto& h) { return h.second < tick; });
}

void ArenaComponent::publish_poses(const sst::Snapshot& view) {
  const std::int64_t computed_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                       std::chrono::system_clock::now().time_since_epoch())
                                       .count();
  const auto pose = [&](const std::string& id, std::uint8_t kind, const sst::Vec2& position,
                        double heading, const sst::Vec2& velocity, bool in_room) {
    sst_dds::DevicePose p{};
    runtime::copy_bounded(p.id, id);
    p.kind = kind;
    p.x = position.x();
    p.y = position.y();
    p.heading = heading;
    p.vx = velocity.x();
    p.vy = velocity.y();
    p.in_room = in_room;
    p.step = view.step;
    p.time = view.time;
    topics_->pose_writer.write(p);
    topics_->pose_v2_writer.write(sst_dds::to_v2(p, view.time, computed_ns));
  };
  pose(dog_id_, 0, view.dog.position, view.dog.heading, view.dog.velocity, true);
  const auto& o = view.human(sst::Role::kOwner);
  pose(owner_id_, 1, o.position, o.heading, o.velocity, o.in_room);
  const auto& s = view.human(sst::Role::kStranger);
  pose(stranger_id_, 1, s.position, s.heading, s.velocity, s.in_room);
  pose(toy_id_, 2, view.toy.position, 0.0, view.toy.velocity, room_.inside(view.toy.position));
}

void ArenaComponent::take_intents(std::uint64_t tick, std::set<std::string>* heard) {
  for (const auto& s : topics_->intent_reader.take(64)) {
    if (!s.valid()) continue;
    for (std::uint32_t i = 0; i < s->actions._length; ++i) {
      const auto& a = s->actions._buffer[i];
      sim_->announce(sst_dds::from_idl(a), a.index);
    }
    if (heard != nullptr && s->tick == tick) {
      std::string component(sst_dds::view(s->component));
      if (master_) master_->acknowledge(component, tick);
      heard->insert(std::move(component));
    }
  }
}

void ArenaComponent::take_command(std::uint64_t tick) {
  for (const auto& s : topics_->command_reader.take(16)) {
    if (!s.valid() || s->tick != tick) continue;
    command_ = sst_dds::from_idl(s.data());
    master_->acknowledge(dog_brain_, tick);
  }
}

void ArenaComponent::step_master(std::uint64_t tick, bool last) {
  heard_.clear();
  command_.reset();
  (void)master_->step(step_timeout_, last, [&] {
    take_command(tick);
    take_intents(tick, &heard_);
  });
}

void ArenaComponent::wait_for_intents(runtime::ComponentContext& ctx, std::uint64_t tick) {
  std::set<std::string>& heard = heard_;
  const auto deadline = Clock::now() + step_timeout_;
  for (;;) {
    take_intents(tick, &heard);
    const auto registered = master_->registered();
    std::vector<std::string> missing;
    for (const auto& d : devices_) {
      // A horizon at or beyond this tick: the device said it has nothing to announce until then.
      if (heard.count(d) != 0 || master_->horizon(d) >= tick) continue;
      if (registered.count(d) == 0) {
        if (lost_devices_.insert(d).second) {
          ctx.log(fmt::format(
              "device '{}' is not running: its human carries on with the last action", d));
        }
        continue;
      }
      lost_devices_.erase(d);
      missing.push_back(d);
    }
    if (missing.empty()) return;
    if (Clock::now() >= deadline) {
      throw Error(ErrorCategory::kMiddleware, fmt::format("tick {}: no intent from device(s) {}",
                                                          tick, fmt::join(missing, ", ")));
    }
    // A device that dies meanwhile leaves `registered` by its heartbeat: look again every 100 ms.
    (void)topics_->intent_reader.wait_for_data(
        std::min<std::chrono::nanoseconds>(deadline - Clock::now(), 100ms));
  }
}

sst::DogCommand ArenaComponent::wait_for_command(runtime::ComponentContext& ctx,
                                                 std::uint64_t tick) {
  const bool brain_running = master_->registered().count(dog_brain_) != 0;
  const auto deadline = Clock::now() + (brain_running ? command_timeout_ + 1s : 0s);
  for (;;) {
    take_command(tick);  // or step_master already had it
    if (command_) {
      if (dog_stopped_reported_) ctx.log("dog brain is back: the dog moves again");
      dog_stopped_reported_ = false;
      return *std::exchange(command_, std::nullopt);
    }
    if (Clock::now() >= deadline) break;
    (void)topics_->command_reader.wait_for_data(deadline - Clock::now());
  }
  if (!dog_stopped_reported_) {
    ctx.log(fmt::format("no command from the dog brain for tick {}: the dog is stopped", tick));
    dog_stopped_reported_ = true;
  }
  return stop_command(last_after_);
}

sst::DogCommand ArenaComponent::latest_command(runtime::ComponentContext& ctx) {
  for (const auto& s : topics_->command_reader.take(16)) {
    if (s.valid() && s->step == last_decision_step_ && last_decision_at_ != Clock::time_point{} &&
        !fresh_command_) {
      // sense → decide → act: the view went out, the dog brain's answer to it came back.
      latencies_us_.push_back(
          std::chrono::duration<double, std::micro>(Clock::now() - last_decision_at_).count());
      // Its second hop alone (brain → arena): DDS source time to now, one host's wall clock.
      command_hop_us_.push_back(static_cast<double>(dds_time() - s.info().source_timestamp) / 1e3);
      fresh_command_ = true;
    }
    if (s.valid()) {
      latest_ = sst_dds::from_idl(s.data());
      latest_at_ = Clock::now();
    }
  }
  if (latest_ && Clock::now() - latest_at_ <= command_timeout_) {
    if (dog_stopped_reported_) ctx.log("dog brain is back: the dog moves again");
    dog_stopped_reported_ = false;
    return *latest_;
  }
  if (!dog_stopped_reported_) {
    ctx.log("no fresh command from the dog brain: the dog is stopped");
    dog_stopped_reported_ = true;
  }
  return stop_command(last_after_);
}

void ArenaComponent::take_dog_state() {
  if (!topics_->dog_state_reader) return;  // no frames: the colour is never shown
  for (const auto& s : topics_->dog_info_reader->take(4)) {
    if (!s.valid()) continue;
    anxiety_index_.reset();
    for (std::uint32_t i = 0; i < s->state_names._length; ++i) {
      if (anxiety_state_ == s->state_names._buffer[i]) anxiety_index_ = i;
    }
  }
  for (const auto& s : topics_->dog_state_reader->take(16)) {
    if (s.valid() && anxiety_index_ && *anxiety_index_ < s->states._length) {
      anxiety_ = s->states._buffer[*anxiety_index_];
    }
  }
}

void ArenaComponent::lockstep_step(runtime::ComponentContext& ctx) {
  if (!started_) {
    ctx.log(fmt::format("waiting for {}", fmt::join(participants_, ", ")));
    master_->wait_for_participants(participants_, start_timeout_);
    const sst::Snapshot initial = sim_->world().snapshot();
    publish_poses(initial);
    const std::uint64_t tick = master_->ticks_done() + 1;
    publish_update(tick, ethoarena_sst_PHASE_INITIAL, initial);
    step_master(tick, false);
    wait_for_intents(ctx, tick);
    started_ = true;
    started_at_ = Clock::now();
    maybe_render(initial, true);
    return;
  }
  const std::uint64_t tick = master_->ticks_done() + 1;
  if (sim_->finished()) {
    publish_update(tick, ethoarena_sst_PHASE_FINAL, std::nullopt);
    step_master(tick, true);
    if (last_after_) maybe_render(*last_after_, true);
    const double wall = std::chrono::duration<double>(Clock::now() - started_at_).count();
    ctx.log(fmt::format(
        "done: {} steps, {} frames in {:.2f} s wall-clock ({:.0f} us per lock-step step)",
        sim_->steps(), frame_seq_, wall, 1e6 * wall / std::max<double>(1, sim_->steps())));
    done_ = true;
    ctx.request_stop(0);
    return;
  }
  const sst::Snapshot decision = sim_->begin_step();
  publish_update(tick, ethoarena_sst_PHASE_DECISION, decision);
  step_master(tick, false);
  const sst::DogCommand command = wait_for_command(ctx, tick);
  wait_for_intents(ctx, tick);
  take_dog_state();
  last_after_ = sim_->end_step(command);
  publish_poses(*last_after_);
  maybe_render(*last_after_, false);
}

double ArenaComponent::since_start_s() const {
  return std::chrono::duration<double>(Clock::now() - created_at_).count();
}

void ArenaComponent::take_observations(runtime::ComponentContext& ctx) {
  for (const auto& s : topics_->tracking->observed_reader.take(64)) {
    if (!s.valid()) continue;
    (void)tracking_->observe(sst_dds::view(s->id), s->time, {s->x, s->y}, s->heading,
                             since_start_s());
  }
  const auto lines = tracking_->update(since_start_s());
  for (const auto& line : lines)
    ctx.log(line);
  if (!lines.empty() || Clock::now() >= next_tracking_status_) publish_tracking();
}

void ArenaComponent::publish_tracking() {
  next_tracking_status_ = Clock::now() + 500ms;
  const double time = sim_->world().time();
  for (const auto& st : tracking_->status(since_start_s())) {
    ispace_dds::TrackedBody out{};
    runtime::copy_bounded(out.id, st.id);
    runtime::copy_bounded(out.component, component_name_);
    out.state = static_cast<std::uint8_t>(st.state);
    out.age_s = st.age_s.value_or(-1.0);
    if (st.estimate) {
      out.x = st.estimate->position.x();
      out.y = st.estimate->position.y();
      out.heading = st.estimate->heading;
      out.vx = st.estimate->velocity.x();
      out.vy = st.estimate->velocity.y();
    }
    out.received = st.counters.received;
    out.rejected = st.counters.rejected;
    out.out_of_order = st.counters.out_of_order;
    out.stale_events = st.counters.stale_events;
    out.time = time;
    topics_->tracking->status_writer.write(out);
  }
}

bool ArenaComponent::realtime_ready(runtime::ComponentContext& ctx) {
  const auto now = Clock::now();
  if (!initial_sent_) {
    // As lock-step's first tick: the devices see the initial view and announce what is due at the
    // start before the World's first step. Without it those actions fire a step late, and a person
    // who is there from the start walks in and is greeted.
    const sst::Snapshot initial = sim_->world().snapshot();
    publish_poses(initial);
    publish_update(0, ethoarena_sst_PHASE_INITIAL, initial);
    initial_sent_ = true;
    actions_deadline_ = now + start_timeout_;
    track_deadline_ = now + track_start_timeout_;
  }
  take_intents(0, nullptr);
  const auto missing_actions = [&] {
    return static_cast<std::size_t>(
        std::count_if(first_actions_.begin(), first_actions_.end(),
                      [&](std::uint32_t index) { return !sim_->announced(index); }));
  };
  bool ready = true;
  if (!actions_wait_done_) {
    if (missing_actions() == 0) {
      actions_wait_done_ = true;
    } else if (now >= actions_deadline_) {
      ctx.log(
          fmt::format("{} of the scenario's first actions were not announced by the devices "
                      "within {:.0f} s: the test starts without them",
                      missing_actions(), std::chrono::duration<double>(start_timeout_).count()));
      actions_wait_done_ = true;
    } else {
      if (!actions_wait_reported_) {
        ctx.log(fmt::format(
            "waiting up to {:.0f} s for the devices to announce the scenario's "
            "{} first actions",
            std::chrono::duration<double>(start_timeout_).count(), first_actions_.size()));
        actions_wait_reported_ = true;
      }
      ready = false;
    }
  }
  if (tracking_ && !tracking_wait_done_) {
    if (tracking_->all_observed()) {
      tracking_wait_done_ = true;
    } else if (now >= track_deadline_) {
      ctx.log(fmt::format(
          "no observed pose of {} yet: the test starts with them held at their start poses",
          fmt::join(tracking_->unobserved(), ", ")));
      tracking_wait_done_ = true;
    } else {
      if (!tracking_wait_reported_) {
        ctx.log(fmt::format("waiting up to {:.0f} s for the first observed pose of {}",
                            std::chrono::duration<double>(track_start_timeout_).count(),
                            fmt::join(tracking_->unobserved(), ", ")));
        tracking_wait_reported_ = true;
      }
      ready = false;
    }
  }
  return ready;
}

void ArenaComponent::realtime_step(runtime::ComponentContext& ctx) {
  // The runtime calls this at its (high) rate; the World advances by dt per dt of wall time.
  if (!started_) {
    if (!realtime_ready(ctx)) return;
    started_ = true;
  }
  const auto now = Clock::now();
  take_clock_control(ctx);
  const auto period = seconds(dt_ / clock_speed_);
  if (clock_paused_) {
    if (clock_steps_pending_ == 0) return;
    --clock_steps_pending_;                     // one single step, now
    next_realtime_step_ = Clock::time_point{};  // resuming paces from then on
  } else {
    if (next_realtime_step_ == Clock::time_point{}) next_realtime_step_ = now;
    if (now < next_realtime_step_) return;
    next_realtime_step_ += period;
    if (next_realtime_step_ < now) next_realtime_step_ = now + period;  // overran: no burst
  }
  take_intents(0, nullptr);
  take_dog_state();
  if (sim_->finished()) {
    publish_update(0, ethoarena_sst_PHASE_FINAL, std::nullopt);
    done_ = true;
    ctx.log(fmt::format("done: {} steps, {} frames", sim_->steps(), frame_seq_));
    ctx.request_stop(0);
    return;
  }
  const sst::Snapshot decision = sim_->begin_step();
  publish_update(0, ethoarena_sst_PHASE_DECISION, decision);
  last_decision_step_ = decision.step;
  last_decision_at_ = Clock::now();
  // Act on the answer to this very view if the brain gives it within `command_wait` of a step (on
  // one host it does in well under a millisecond); otherwise on its newest command, until that is
  // too old.
  const auto budget =
      last_decision_at_ + seconds(dt_ * command_wait_ / std::max(1.0, clock_speed_));
  while (!fresh_command_ && Clock::now() < budget) {
    if (!topics_->command_reader.wait_for_data(budget - Clock::now())) break;
    (void)latest_command(ctx);
  }
  const sst::DogCommand command = latest_command(ctx);
  if (!fresh_command_) ++late_command_steps_;
  fresh_command_ = false;  // after the take: an answer taken here belongs to this step only
  if (tracking_) tracking_->apply(sim_->world());
  last_after_ = sim_->end_step(command);
  publish_poses(*last_after_);
  maybe_render(*last_after_, false);
}

void ArenaComponent::take_clock_control(runtime::ComponentContext& ctx) {
  for (const auto& s : topics_->clock_reader.take(8)) {
    if (!s.valid()) continue;
    const bool was_paused = clock_paused_;
    clock_paused_ = s->paused;
    if (std::isfinite(s->speed) && s->speed >= 0.1 && s->speed <= 10.0) clock_speed_ = s->speed;
    // Steps asked for while paused; a first sample (a late arena) or a resume owes none.
    if (s->steps > clock_steps_seen_ && clock_paused_ && was_paused)
      clock_steps_pending_ += s->steps - clock_steps_seen_;
    if (!clock_paused_) clock_steps_pending_ = 0;
    clock_steps_seen_ = s->steps;
    ctx.log(fmt::format("clock control from {}: {}, speed {}", sst_dds::view(s->sender),
                        clock_paused_ ? "paused" : "running", clock_speed_));
  }
}

void ArenaComponent::maybe_render(const sst::Snapshot& view, bool force) {
  if (!renderer_) return;
  if (!force && (frame_rate_ <= 0 || view.time + 1e-9 < next_frame_time_)) return;
  if (frame_rate_ > 0) next_frame_time_ = view.time + 1.0 / frame_rate_ - 1e-9;
  const render::Image& image = renderer_->render(to_scene(room_, view, anxiety_));
  // The JPEG is made only for a subscriber (the topic is volatile: a frame nobody reads is gone).
  if (topics_->frame_writer.matched() > 0) publish_frame(view, image);
  if (!frames_out_.empty()) {
    // Each frame carries what it shows (tEXt chunks) and index.csv maps frames to simulated time
    // and episode (docs/sst.md, "Frames").
    int episode = 0;
    for (const auto& m : episode_marks_) {
      if (m.start <= view.time + 1e-9) episode = m.number;
    }
    const std::string name = fmt::format("frame_{:06d}.png", frame_seq_);
    const std::filesystem::path dir(frames_out_);
    render::write_png(dir / name, image, 1,
                      {{"ethoarena:frame", std::to_string(frame_seq_)},
                       {"ethoarena:step", std::to_string(view.step)},
                       {"ethoarena:time_s", fmt::format("{:.3f}", view.time)},
                       {"ethoarena:episode", std::to_string(episode)}});
    std::ofstream index(dir / "index.csv", std::ios::app);
    if (frame_seq_ == 0) index << "frame,file,step,time_s,episode\n";
    index << fmt::format("{},{},{},{:.3f},{}\n", frame_seq_, name, view.step, view.time, episode);
  }
  ++frame_seq_;
}

void ArenaComponent::publish_frame(const sst::Snapshot& view, const render::Image& image) {
  const auto jpeg = jpeg_->encode(image);
  sst_dds::Frame f{};
  runtime::copy_bounded(f.camera, "overview");
  f.seq = frame_seq_;
  f.step = view.step;
  f.time = view.time;
  f.width = static_cast<std::uint32_t>(image.width);
  f.height = static_cast<std::uint32_t>(image.height);
  runtime::copy_bounded(f.encoding, "jpeg");
  f.rendered_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  f.data._buffer = const_cast<std::uint8_t*>(jpeg.data());  // borrowed for the write, never freed
  f.data._length = static_cast<std::uint32_t>(jpeg.size());
  f.data._maximum = f.data._length;
  f.data._release = false;
  topics_->frame_writer.write(f);
}

void ArenaComponent::on_shutdown(runtime::ComponentContext& ctx) {
  const auto summary = [&](const char* what, const std::vector<double>& us) {
    if (us.empty()) return;
    ctx.log(fmt::format("{} over {} steps: median {:.0f} us, p99 {:.0f} us", what, us.size(),
                        sst::quantile(us, 0.5), sst::quantile(us, 0.99)));
  };
  summary("sense-decide-act latency", latencies_us_);
  summary("command hop (dog brain -> arena) latency", command_hop_us_);
  if (!lockstep_ && sim_ && sim_->steps() > 0) {
    ctx.log(
        fmt::format("{} of {} real-time steps acted on an older command (the step's answer "
                    "came after command_wait)",
                    late_command_steps_, sim_->steps()));
  }
  renderer_.reset();
  gl_.reset();
}

}  // namespace ethoarena::arena
