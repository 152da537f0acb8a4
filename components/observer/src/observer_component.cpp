#include "ethoarena/observer/observer_component.hpp"

#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <filesystem>

#include "ethoarena/common/error.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst/dog_model.hpp"
#include "ethoarena/sst/report.hpp"
#include "ethoarena/sst/scene_inputs.hpp"
#include "ethoarena/sst_dds/convert.hpp"
#include "ethoarena/sst_dds/world_tick.hpp"

namespace ethoarena::observer {
namespace {
using runtime::Reader;
using runtime::Topic;
using runtime::Writer;
using Clock = std::chrono::steady_clock;
std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}.{:03}Z", tm.tm_year + 1900, tm.tm_mon + 1,
                     tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
}
}  // namespace

struct ObserverComponent::Topics {
  explicit Topics(const runtime::Participant& p)
      : world(p, sst_dds::topics::world),
        state(p, sst_dds::topics::dog_state),
        info(p, sst_dds::topics::dog_info),
        event(p, sst_dds::topics::observer_event),
        summary(p, sst_dds::topics::observer_summary),
        world_reader(world),
        // Deeper than the writer's keep-last 1: every step's state goes into the timeline.
        state_reader(state, {},
                     [] {
                       auto q = sst_dds::topics::dog_state.qos;
                       q.depth = 0;
                       return q;
                     }()),
        info_reader(info),
        event_writer(event),
        summary_writer(summary) {}
  Topic<sst_dds::WorldUpdate> world;
  Topic<sst_dds::DogState> state;
  Topic<sst_dds::DogInfo> info;
  Topic<sst_dds::ObserverEvent> event;
  Topic<sst_dds::ObserverSummary> summary;
  Reader<sst_dds::WorldUpdate> world_reader;
  Reader<sst_dds::DogState> state_reader;
  Reader<sst_dds::DogInfo> info_reader;
  Writer<sst_dds::ObserverEvent> event_writer;
  Writer<sst_dds::ObserverSummary> summary_writer;
};

ObserverComponent::ObserverComponent() = default;
ObserverComponent::~ObserverComponent() = default;

void ObserverComponent::declare(runtime::Parameters& p) {
  p.declare("out", "", "report directory written at the end (empty: publish only)");
  p.declare("scenario", "",
            "scenario file (default: scenes/sst/standard.scenario), for the episodes");
  p.declare("room", "", "room geometry file (default: scenes/sst/room.scene)");
  p.declare("seed", 1, "seed of the run (recorded in the report)");
  p.declare("model", "",
            "dog model file (default: scenes/sst/dog.model): its rule bases are hashed into the "
            "report's inputs");
  p.declare("dt", 0.1, "control period [s]");
}

void ObserverComponent::on_configure(runtime::ComponentContext& ctx) {
  const auto& p = ctx.params();
  out_ = p.get_string("out");
  const sst::SceneInputs scene =
      sst::SceneInputs{.scenario = p.get_string("scenario"), .room = p.get_string("room")}
          .with_defaults();
  scenario_path_ = scene.scenario;
  room_file_ = scene.room;
  room_ = sst::Room::load(room_file_);
  seed_ = static_cast<std::uint64_t>(p.get_int("seed"));
  model_path_ = sst::SceneInputs{.model = p.get_string("model")}.with_defaults().model;
  dt_ = p.get_double("dt");
  scenario_ = std::make_unique<sst::Scenario>(sst::Scenario::load(scenario_path_, room_));
  observer_ = std::make_unique<sst::Observer>(room_, scenario_->episodes(), scenario_->duration());
  topics_ = std::make_unique<Topics>(ctx.participant());
  self_ = ctx.qualified_name();
  monitor_.emplace(ctx.participant());
  sst_dds::tick_on_world_updates(ctx, topics_->world_reader);  // lock-step: one datagram per tick
  if (ctx.clock_mode() == runtime::ClockMode::kRealtime) {
    ctx.on_data(topics_->world_reader, [this, &ctx] { (void)take_updates(ctx, 0); });
  }
}

void ObserverComponent::observe(const sst::Snapshot& after) {
  const sst::Frame& f = observer_->observe(after, dt_);
  ++steps_;
  last_step_ = after.step;
  tracks_.time.push_back(after.time);
  tracks_.dog.push_back(after.dog.position);
  for (int h = 0; h < sst::kHumanCount; ++h) {
    tracks_.humans[h].push_back(after.humans[h].position);
    tracks_.in_room[h].push_back(after.humans[h].in_room ? 1 : 0);
  }
  tracks_.toy.push_back(after.toy.position);
  sst_dds::ObserverEvent e{};
  e.step = after.step;
  e.time = after.time;
  e.episode = f.episode;
  runtime::copy_bounded(e.behaviour, sst::to_string(f.activity));
  e.contact_owner = f.contact_owner;
  e.contact_stranger = f.contact_stranger;
  topics_->event_writer.write(e);
}

bool ObserverComponent::take_updates(runtime::ComponentContext& ctx, std::uint64_t tick) {
  watch_peers(false);
  bool seen = false;
  // Lock-step: one update at a time, up to this tick's. The observer may be a tick behind
  // (LockstepMaster::allow_lag), so the next tick's update can be here already: it stays unread
  // and is executed (and acked) as its own tick.
  const std::size_t batch = tick == 0 ? 16 : 1;
  for (bool more = true; more && !seen;) {
    const auto samples = topics_->world_reader.take(batch);
    more = tick != 0 && !samples.empty();
    for (const auto& s : samples) {
      if (!s.valid()) continue;
      if (tick == 0 || s->tick >= tick) seen = true;
      // Each step's `after` arrives once; a repeated one (e.g. a late-joiner's latched copy) is
      // skipped.
      if (s->has_after && (steps_ == 0 || s->after.step > last_step_))
        observe(sst_dds::from_idl(s->after));
      if (s->phase == ethoarena_sst_PHASE_FINAL) finish(ctx);
    }
  }
  return seen;
}

void ObserverComponent::take_dog_topics() {
  for (const auto& s : topics_->info_reader.take(4)) {
    if (!s.valid()) continue;
    have_info_ = true;
    profile_.name = sst_dds::view(s->profile_name);
    profile_.file = sst_dds::view(s->profile_file);
    profile_.anxiety = s->anxiety;
    profile_.acceptance = s->acceptance;
    profile_.attachment = s->attachment;
    secondary_names_.clear();
    secondary_values_.clear();
    for (std::uint32_t i = 0; i < s->secondary._length; ++i) {
      secondary_names_.emplace_back(s->secondary._buffer[i].name);
      secondary_values_.push_back(s->secondary._buffer[i].value);
    }
    std::vector<std::string> names;
    for (std::uint32_t i = 0; i < s->state_names._length; ++i)
      names.emplace_back(s->state_names._buffer[i]);
    if (names != state_names_) {
      state_names_ = names;
      trace_ = automaton::Trace(state_names_);
    }
  }
  if (have_info_ && !early_states_.empty()) {
    for (const auto& [time, values] : early_states_) {
      if (values.size() != state_names_.size()) continue;
      ++states_seen_;
      trace_.append(time, values);
    }
    early_states_.clear();
  }
  for (const auto& s : topics_->state_reader.take(256)) {
    if (!s.valid()) continue;
    if (!have_info_) {
      if (early_states_.size() < kMaxEarlyStates) {
        early_states_.emplace_back(
            s->time, std::vector<double>(s->states._buffer, s->states._buffer + s->states._length));
      }
      continue;
    }
    if (s->states._length != state_names_.size()) continue;
    ++states_seen_;
    trace_.append(s->time, std::span<const double>(s->states._buffer, s->states._length));
  }
}

sst::RunInstant ObserverComponent::now_instant() const {
  return {tracks_.time.empty() ? 0.0 : tracks_.time.back(), utc_now()};
}

void ObserverComponent::watch_peers(bool final) {
  const auto now = Clock::now();
  if (!final && now < next_watch_) return;
  next_watch_ = now + std::chrono::milliseconds(100);
  const sst::RunInstant here = now_instant();
  for (const auto& peer : monitor_->snapshot()) {
    if (peer.name == self_) continue;
    auto [it, fresh] = peers_.try_emplace(peer.name);
    PeerWatch& w = it->second;
    if (!fresh && peer.pid != w.pid && !w.open_loss) {
      // Restarted between two looks (e.g. by a restart policy): it was away in between.
      lost_.push_back({peer.name, fmt::format("restarted (pid {} → {})", w.pid, peer.pid), w.heard,
                       here, true});
    }
    if (fresh || peer.seq != w.seq || peer.pid != w.pid) {
      w.seq = peer.seq;
      w.pid = peer.pid;
      w.heard = here;
    }
    const bool said_goodbye =
        peer.state == runtime::LifecycleState::kFinalized && peer.last_error.empty();
    if (peer.liveness == runtime::Liveness::kAlive) {
      if (w.open_loss) {
        lost_[*w.open_loss].to = here;
        lost_[*w.open_loss].back = true;
        w.open_loss.reset();
      }
      continue;
    }
    // Dead (five silent periods, or an error); at the end also stale: not heard from now.
    const bool lost = peer.liveness == runtime::Liveness::kDead || final;
    if (!lost || said_goodbye || w.open_loss) continue;
    sst::ComponentLoss loss;
    loss.component = peer.name;
    loss.reason = !peer.last_error.empty()
                      ? fmt::format("error: {}", peer.last_error)
                      : fmt::format("no heartbeat for {:.1f} s (period {:.1f} s): killed or hung",
                                    peer.age_s, peer.period_s);
    loss.from = w.heard;
    w.open_loss = lost_.size();
    lost_.push_back(std::move(loss));
  }
  if (final) {
    for (auto& [name, w] : peers_) {
      if (w.open_loss) lost_[*w.open_loss].to = here;
    }
  }
}

void ObserverComponent::finish(runtime::ComponentContext& ctx) {
  if (finished_) return;
  finished_ = true;
  // The dog brain's last state was sent before its last ack; give it a moment to arrive.
  const auto deadline = Clock::now() + std::chrono::seconds(2);
  take_dog_topics();
  while ((!have_info_ || trace_.size() < steps_) && Clock::now() < deadline) {
    (void)topics_->state_reader.wait_for_data(std::chrono::milliseconds(50));
    take_dog_topics();
  }
  if (!have_info_)
    ctx.log("warning: no DogInfo from the dog brain: profile and secondary parameters missing");
  if (trace_.size() != steps_) {
    ctx.log(fmt::format("warning: {} dog states for {} steps: timeline.csv is partial",
                        trace_.size(), steps_));
  }
  sst::RunResult r;
  r.scenario_file = scenario_->file();
  r.room_file = room_file_;
  r.room = room_;
  r.profile = profile_;
  r.seed = seed_;
  r.dt = dt_;
  r.episodes_marks = scenario_->episodes();
  r.episodes = observer_->summary();
  r.frames = observer_->frames();
  r.trace = trace_;
  r.tracks = tracks_;
  r.secondary_names = secondary_names_;
  r.secondary_values = secondary_values_;
  r.steps = steps_;
  // Provenance as in process: the files, hashed now; the rule bases are the ones the model names.
  try {
    r.inputs =
        sst::input_files(r.scenario_file, profile_.file, model_path_,
                         sst::DogModel::load(model_path_, profile_, seed_).rule_base_files(),
                         room_file_);
  } catch (const std::exception& e) {
    ctx.log(fmt::format("warning: the report's inputs are not recorded: {}", e.what()));
  }
  watch_peers(true);
  r.lost = lost_;
  for (const auto& l : lost_) {
    ctx.log(fmt::format("degraded run: '{}' lost from {:.1f} s to {:.1f} s ({})", l.component,
                        l.from.sim_s, l.to.sim_s, l.reason));
  }
  const std::string json = sst::report_json(r);
  if (!out_.empty()) {
    sst::write_report(r, out_);
    ctx.log(fmt::format("{} steps observed; report written to {}", steps_, out_));
  }
  sst_dds::ObserverSummary summary{};
  summary.steps = steps_;
  summary.duration = scenario_->duration();
  summary.report_json = const_cast<char*>(json.c_str());  // borrowed for the write
  topics_->summary_writer.write(summary);
  (void)topics_->summary_writer.wait_for_acks(std::chrono::seconds(1));
  ctx.request_stop(0);
}

void ObserverComponent::on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) {
  take_dog_topics();
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  while (!take_updates(ctx, tick.seq)) {
    if (Clock::now() >= deadline) {
      throw Error(ErrorCategory::kMiddleware,
                  fmt::format("tick {}: no world update from the arena", tick.seq));
    }
    (void)topics_->world_reader.wait_for_data(deadline - Clock::now());
  }
}

}  // namespace ethoarena::observer
