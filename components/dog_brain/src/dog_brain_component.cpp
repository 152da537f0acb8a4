#include "ethoarena/dog_brain/dog_brain_component.hpp"

#include <fmt/format.h>

#include <chrono>
#include <mutex>

#include "ethoarena/common/error.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst/scene_inputs.hpp"
#include "ethoarena/sst/statistics.hpp"
#include "ethoarena/sst_dds/convert.hpp"
#include "ethoarena/sst_dds/world_tick.hpp"

namespace ethoarena::dog_brain {
namespace {
using runtime::Reader;
using runtime::Topic;
using runtime::Writer;
using Clock = std::chrono::steady_clock;
}  // namespace

struct DogBrainComponent::Topics {
  Topics(const runtime::Participant& p, bool lockstep)
      : world(p, sst_dds::topics::world),
        // Lock-step: a command names its tick and the arena waits for exactly that one, also
        // across a pause of either process (docs/safety.md); the 300 ms lifespan would let it
        // expire in the arena's cache while the arena waits for a paused peer. (A writer takes
        // a policy it does not set from its topic, so the topic goes without it.) In real time
        // stale commands must expire.
        command(p, sst_dds::topics::dog_command.name,
                lockstep ? runtime::without_lifespan(sst_dds::topics::dog_command.qos)
                         : sst_dds::topics::dog_command.qos),
        state(p, sst_dds::topics::dog_state),
        info(p, sst_dds::topics::dog_info),
        profile(p, sst_dds::topics::dog_profile),
        world_reader(world),
        profile_reader(profile),
        command_writer(command),
        // The observer's timeline needs every step's state. Keep-last 1 lets a state the observer
        // has not acknowledged yet (it is paused, docs/safety.md) be replaced by the next one;
        // eight are more than a lock-step run ever has in flight. Late joiners still get the
        // newest per instance from their own keep-last 1 readers.
        state_writer(state, runtime::with_depth(sst_dds::topics::dog_state.qos, 8)),
        info_writer(info) {}
  Topic<sst_dds::WorldUpdate> world;
  Topic<sst_dds::DogCommand> command;
  Topic<sst_dds::DogState> state;
  Topic<sst_dds::DogInfo> info;
  Topic<sst_dds::DogProfile> profile;
  Reader<sst_dds::WorldUpdate> world_reader;
  Reader<sst_dds::DogProfile> profile_reader;
  Writer<sst_dds::DogCommand> command_writer;
  Writer<sst_dds::DogState> state_writer;
  Writer<sst_dds::DogInfo> info_writer;
};

DogBrainComponent::DogBrainComponent() = default;
DogBrainComponent::~DogBrainComponent() = default;

void DogBrainComponent::declare(runtime::Parameters& p) {
  p.declare("model", "", "dog model file (default: scenes/sst/dog.model)");
  p.declare("profile", "", "profile file (default: scenes/sst/profiles/typical.profile)");
  p.declare("seed", 1, "seed of the dog model (as `ethoarena sst run --seed`)");
  p.declare("dt", 0.1, "control period [s]");
  p.declare("room", "", "room geometry file (default: scenes/sst/room.scene)");
  p.declare("id", "dog", "device id of the dog");
}

void DogBrainComponent::on_configure(runtime::ComponentContext& ctx) {
  const auto& p = ctx.params();
  id_ = p.get_string("id");
  dt_ = p.get_double("dt");
  const sst::SceneInputs in = sst::SceneInputs{.profile = p.get_string("profile"),
                                                .model = p.get_string("model"),
                                                .room = p.get_string("room"),
                                                .seed = static_cast<std::uint64_t>(p.get_int("seed"))}
                                   .with_defaults();
  const sst::Profile profile = sst::Profile::load(in.profile);
  profile.validate();
  model_ = std::make_unique<sst::DogModel>(
      sst::DogModel::load(in.model, profile, in.seed, sst::Room::load(in.room)));
  model_->automaton().enable_trace(true);
  topics_ = std::make_unique<Topics>(ctx.participant(),
                                     ctx.clock_mode() == runtime::ClockMode::kLockstep);
  publish_info();
  sst_dds::tick_on_world_updates(ctx, topics_->world_reader);  // lock-step: one datagram per tick
  // Ticks run on the main thread, not on the receive thread (lockstep_on_receive_thread): a tick
  // writes the reliable command, which may have to wait for a slow reader (docs/runtime.md).
  if (ctx.clock_mode() == runtime::ClockMode::kRealtime) {
    // On the receive thread: the view's answer is the sense → act path (docs/perf.md). A profile
    // change applies at once, also while the arena is paused (the console's sliders). The two
    // callbacks may come from different receive threads: one lock keeps the model whole.
    ctx.on_data_now(topics_->profile_reader, [this, &ctx] {
      const std::lock_guard lock(model_mutex_);
      take_profile_changes(ctx);
    });
    ctx.on_data_now(topics_->world_reader, [this, &ctx] {
      const std::lock_guard lock(model_mutex_);
      take_profile_changes(ctx);
      for (const auto& s : topics_->world_reader.take(16)) {
        if (!s.valid()) continue;
        // The view's hop (arena → dog brain): DDS source time to now, one host's wall clock.
        if (s->phase == ethoarena_sst_PHASE_DECISION && view_hop_us_.size() < 1'000'000)
          view_hop_us_.push_back(static_cast<double>(dds_time() - s.info().source_timestamp) / 1e3);
        handle_update(s.data());
      }
      if (finished_) ctx.request_stop(0);
    });
  }
  ctx.log(fmt::format("model {}, profile {} (anxiety {}, acceptance {}, attachment {})", in.model,
                      profile.name, profile.anxiety, profile.acceptance, profile.attachment));
}

void DogBrainComponent::publish_info() {
  const sst::Profile& profile = model_->profile();
  sst_dds::DogInfo info{};
  runtime::copy_bounded(info.id, id_);
  runtime::copy_bounded(info.profile_name, profile.name);
  runtime::copy_bounded(info.profile_file, profile.file);
  info.anxiety = profile.anxiety;
  info.acceptance = profile.acceptance;
  info.attachment = profile.attachment;
  const auto& names = model_->secondary_names();
  const auto values = model_->secondary_values();
  std::vector<sst_dds::NamedValue> secondary(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    runtime::copy_bounded(secondary[i].name, names[i]);
    secondary[i].value = values[i];
  }
  info.secondary._buffer = secondary.data();
  info.secondary._length = info.secondary._maximum = static_cast<std::uint32_t>(secondary.size());
  const auto& state_names = model_->automaton().state_names();
  std::vector<std::array<char, 49>> name_buffers(state_names.size());
  for (std::size_t i = 0; i < state_names.size(); ++i) {
    const auto n = std::min<std::size_t>(state_names[i].size(), 48);
    std::copy_n(state_names[i].data(), n, name_buffers[i].data());
    name_buffers[i][n] = '\0';
  }
  static_assert(sizeof(info.state_names._buffer[0]) == 49);
  info.state_names._buffer =
      reinterpret_cast<decltype(info.state_names._buffer)>(name_buffers.data());
  info.state_names._length = info.state_names._maximum =
      static_cast<std::uint32_t>(name_buffers.size());
  topics_->info_writer.write(info);
}

void DogBrainComponent::take_profile_changes(runtime::ComponentContext& ctx) {
  for (const auto& s : topics_->profile_reader.take(4)) {
    if (!s.valid() || sst_dds::view(s->id) != id_) continue;
    sst::Profile profile = model_->profile();
    profile.anxiety = s->anxiety;
    profile.acceptance = s->acceptance;
    profile.attachment = s->attachment;
    try {
      profile.validate();
    } catch (const Error& e) {
      ctx.log(fmt::format("profile change ignored: {}", e.what()));
      continue;
    }
    model_->set_profile(profile);
    publish_info();
    ctx.log(fmt::format("profile changed: anxiety {}, acceptance {}, attachment {}",
                        profile.anxiety, profile.acceptance, profile.attachment));
  }
}

void DogBrainComponent::handle_update(const sst_dds::WorldUpdate& update) {
  if (update.phase == ethoarena_sst_PHASE_FINAL) {
    finished_ = true;
    return;
  }
  if (update.phase != ethoarena_sst_PHASE_DECISION || !update.has_decision) return;
  const sst::Snapshot view = sst_dds::from_idl(update.decision);
  const sst::DogCommand command = model_->step(view, dt_);
  ++decisions_;
  sst_dds::DogState state{};
  runtime::copy_bounded(state.id, id_);
  state.tick = update.tick;
  state.step = view.step;
  const auto& trace = model_->automaton().trace();
  std::vector<double> values;
  if (trace.size() > 0) {
    state.time = trace.time(trace.size() - 1);
    const auto last = trace.at(trace.size() - 1);
    values.assign(last.begin(), last.end());
  }
  state.states._buffer = values.data();
  state.states._length = state.states._maximum = static_cast<std::uint32_t>(values.size());
  // The state first: whoever acts on the command (the arena) may also want the state of that tick.
  topics_->state_writer.write(state);
  topics_->command_writer.write(sst_dds::to_idl(command, id_, update.tick, view.step));
}

void DogBrainComponent::on_shutdown(runtime::ComponentContext& ctx) {
  const std::lock_guard lock(model_mutex_);
  if (view_hop_us_.empty()) return;
  ctx.log(fmt::format(
      "view hop (arena -> dog brain) latency over {} steps: median {:.0f} us, "
      "p99 {:.0f} us",
      view_hop_us_.size(), sst::quantile(view_hop_us_, 0.5), sst::quantile(view_hop_us_, 0.99)));
}

void DogBrainComponent::on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) {
  // Lock-step: the arena published this tick's update before the tick; wait for it to arrive.
  take_profile_changes(ctx);
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  for (;;) {
    bool seen = false;
    for (const auto& s : topics_->world_reader.take(16)) {
      // Only this tick's update: a restarted brain also gets the latched older ones, which are
      // stale.
      if (!s.valid() || s->tick != tick.seq) continue;
      seen = true;
      const auto decided = decisions_;
      handle_update(s.data());
      // The command of this tick is the ack the arena counts: no ack datagram after it.
      if (decisions_ != decided) ctx.lockstep_answered();
    }
    if (seen) break;
    if (Clock::now() >= deadline) {
      throw Error(ErrorCategory::kMiddleware,
                  fmt::format("tick {}: no world update from the arena", tick.seq));
    }
    (void)topics_->world_reader.wait_for_data(deadline - Clock::now());
  }
}

}  // namespace ethoarena::dog_brain
