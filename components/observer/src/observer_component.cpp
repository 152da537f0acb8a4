#include "ethoarena/observer/observer_component.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "ethoarena/common/error.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst/report.hpp"
#include "ethoarena/sst/scene_inputs.hpp"
#include "ethoarena/sst_dds/convert.hpp"

namespace ethoarena::observer {
namespace {
using runtime::Reader;
using runtime::Topic;
using runtime::Writer;
using Clock = std::chrono::steady_clock;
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
  p.declare("seed", 1, "seed of the run (recorded in the report)");
  p.declare("dt", 0.1, "control period [s]");
}

void ObserverComponent::on_configure(runtime::ComponentContext& ctx) {
  const auto& p = ctx.params();
  out_ = p.get_string("out");
  scenario_path_ = sst::SceneInputs{.scenario = p.get_string("scenario")}.with_defaults().scenario;
  seed_ = static_cast<std::uint64_t>(p.get_int("seed"));
  dt_ = p.get_double("dt");
  scenario_ = std::make_unique<sst::Scenario>(sst::Scenario::load(scenario_path_));
  observer_ = std::make_unique<sst::Observer>(room_, scenario_->episodes(), scenario_->duration());
  topics_ = std::make_unique<Topics>(ctx.participant());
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
  bool seen = false;
  for (const auto& s : topics_->world_reader.take(16)) {
    if (!s.valid()) continue;
    if (tick == 0 || s->tick == tick) seen = true;
    // Each step's `after` arrives once; a repeated one (e.g. a late-joiner's latched copy) is
    // skipped.
    if (s->has_after && (steps_ == 0 || s->after.step > last_step_))
      observe(sst_dds::from_idl(s->after));
    if (s->phase == ethoarena_sst_PHASE_FINAL) finish(ctx);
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
  for (const auto& s : topics_->state_reader.take(256)) {
    if (!s.valid() || s->states._length != state_names_.size()) continue;
    ++states_seen_;
    trace_.append(s->time, std::span<const double>(s->states._buffer, s->states._length));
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
