#include "ethoarena/cyberdevice/cyberdevice_component.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ethoarena/common/error.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst/scene_inputs.hpp"
#include "ethoarena/sst_dds/convert.hpp"
#include "ethoarena/sst_dds/world_tick.hpp"

namespace ethoarena::cyberdevice {
namespace {
using runtime::Reader;
using runtime::Topic;
using runtime::Writer;
using Clock = std::chrono::steady_clock;

std::string describe(const sst::Action& a) {
  std::string out = sst::to_string(a.kind);
  if (a.target) out += " " + a.target->text;
  return out;
}
}  // namespace

DeviceRole device_role_from_string(const std::string& text) {
  if (text == "owner") return DeviceRole::kOwner;
  if (text == "stranger") return DeviceRole::kStranger;
  if (text == "toy") return DeviceRole::kToy;
  throw Error(ErrorCategory::kValidation,
              fmt::format("role '{}': expected owner, stranger or toy", text));
}

sst::Action parse_operator_command(const std::string& command, sst::Role who, double time) {
  // An operator command is a scenario statement without its time: reuse the scenario parser.
  const std::string text =
      fmt::format("duration {}\n{} {} {}\n", time + 1.0, time, sst::to_string(who), command);
  const sst::Scenario one = sst::Scenario::parse(
      text, fmt::format("operator command '{}'", command), {}, {.require_episodes = false});
  if (one.actions().size() != 1) {
    throw Error(ErrorCategory::kParse,
                fmt::format("operator command '{}': expected one action", command));
  }
  return one.actions().front();
}

struct CyberdeviceComponent::Topics {
  // Lock-step: the world updates on the ticks the devices need (docs/runtime.md, "Horizons").
  Topics(const runtime::Participant& p, bool lockstep)
      : world(p, lockstep ? sst_dds::topics::device_world : sst_dds::topics::world),
        intent(p, sst_dds::topics::device_intent),
        state(p, sst_dds::topics::device_state),
        op(p, sst_dds::topics::operator_command),
        operator_reader(op),
        intent_writer(intent),
        state_writer(state) {}
  Topic<sst_dds::WorldUpdate> world;
  Topic<sst_dds::DeviceIntent> intent;
  Topic<sst_dds::DeviceState> state;
  Topic<sst_dds::OperatorCommand> op;
  // A scripted device reads every update; a toy device only from its first operator command on
  // (follow_world): it needs the World's time only to date a command.
  std::optional<Reader<sst_dds::WorldUpdate>> world_reader;
  Reader<sst_dds::OperatorCommand> operator_reader;
  Writer<sst_dds::DeviceIntent> intent_writer;
  Writer<sst_dds::DeviceState> state_writer;
};

CyberdeviceComponent::CyberdeviceComponent() = default;
CyberdeviceComponent::~CyberdeviceComponent() = default;

void CyberdeviceComponent::declare(runtime::Parameters& p) {
  p.declare("role", "owner", "owner, stranger or toy");
  p.declare("id", "", "device id (default: the role)");
  p.declare("mode", "script",
            "script (scenario actions and operator commands) or operator (only operator commands)");
  p.declare("scenario", "", "scenario file (default: scenes/sst/standard.scenario)");
  p.declare("room", "", "room geometry file (default: scenes/sst/room.scene)");
  p.declare("lookahead_s", 0.25,
            "announce actions this long before they are due (at least the control period)");
  p.declare("horizon_s", 2.0,
            "lock-step: with nothing to announce, tell the clock master 'nothing from me' for up "
            "to this long (simulated) instead of answering every tick; 0: answer every tick");
}

void CyberdeviceComponent::on_configure(runtime::ComponentContext& ctx) {
  const auto& p = ctx.params();
  role_ = device_role_from_string(p.get_string("role"));
  id_ = p.get_string("id");
  if (id_.empty()) id_ = p.get_string("role");
  const std::string mode = p.get_string("mode");
  if (mode != "script" && mode != "operator") {
    throw Error(ErrorCategory::kValidation,
                fmt::format("mode '{}': expected script or operator", mode));
  }
  scripted_ = mode == "script" && role_ != DeviceRole::kToy;
  lookahead_ = p.get_double("lookahead_s");
  horizon_s_ = p.get_double("horizon_s");
  if (!(horizon_s_ >= 0)) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("horizon_s {}: expected 0 or more seconds", horizon_s_));
  }
  if (scripted_) {
    const sst::SceneInputs scene =
        sst::SceneInputs{.scenario = p.get_string("scenario"), .room = p.get_string("room")}
            .with_defaults();
    const std::string& path = scene.scenario;
    scenario_ =
        std::make_unique<sst::Scenario>(sst::Scenario::load(path, sst::Room::load(scene.room)));
    const auto& actions = scenario_->actions();
    for (std::size_t i = 0; i < actions.size(); ++i) {
      if (static_cast<std::uint8_t>(actions[i].who) == static_cast<std::uint8_t>(role_)) {
        script_.emplace_back(static_cast<std::uint32_t>(i), actions[i]);
      }
    }
    ctx.log(fmt::format("{} actions for {} from {}", script_.size(), p.get_string("role"), path));
  }
  topics_ = std::make_unique<Topics>(ctx.participant(),
                                     ctx.clock_mode() == runtime::ClockMode::kLockstep);
  publish_state(0);
  if (ctx.clock_mode() == runtime::ClockMode::kLockstep) {
    topics_->world_reader.emplace(topics_->world);
    sst_dds::tick_on_world_updates(ctx, *topics_->world_reader);  // one datagram per tick
    // Not on the receive thread (lockstep_on_receive_thread): a tick writes a reliable intent, and
    // a write that waits for a slow reader's acknowledgements there waits for itself
    // (docs/runtime.md). Operator commands are taken as they come, not only on the ticks this
    // device executes: inside a horizon it executes none (up to horizon_s of simulated time), and a
    // command waiting in the reader meanwhile would outlive its 300 ms lifespan when the run is
    // slow. Queued, it goes out with the device's next intent.
    ctx.on_data(topics_->operator_reader, [this, &ctx] { take_operator_commands(ctx); });
  } else {
    // A device without a script (the toy) has nothing to say to a world update until an operator
    // gives it a command: until then it does not subscribe, which spares it (and the arena) a
    // datagram and two thread wake-ups per step.
    if (scripted_) follow_world(ctx);
    ctx.on_data(topics_->operator_reader, [this, &ctx] {
      take_operator_commands(ctx);
      if (!operator_queue_.empty()) follow_world(ctx);
    });
  }
}

void CyberdeviceComponent::follow_world(runtime::ComponentContext& ctx) {
  if (topics_->world_reader) return;
  // Transient-local: the newest update comes as soon as the reader matches the arena's writer,
  // and a queued operator command goes out with it (as with any later update).
  topics_->world_reader.emplace(topics_->world);
  ctx.on_data(*topics_->world_reader, [this, &ctx] {
    take_operator_commands(ctx);
    for (const auto& s : topics_->world_reader->take(16)) {
      if (s.valid()) handle_update(ctx, s.data(), false);
    }
  });
}

void CyberdeviceComponent::publish_state(std::uint64_t step) {
  sst_dds::DeviceState s{};
  runtime::copy_bounded(s.id, id_);
  s.role = static_cast<std::uint8_t>(role_);
  runtime::copy_bounded(s.mode, scripted_ && !held_ ? "script" : "operator");
  runtime::copy_bounded(s.current_action, current_);
  s.actions_sent = sent_;
  s.step = step;
  topics_->state_writer.write(s);
}

void CyberdeviceComponent::take_operator_commands(runtime::ComponentContext& ctx) {
  for (const auto& s : topics_->operator_reader.take(16)) {
    if (!s.valid() || sst_dds::view(s->id) != id_) continue;
    const std::string command(sst_dds::view(s->command));
    if (command == "operator" || command == "script") {
      set_held(ctx, command == "operator");
      continue;
    }
    // The toy device acts through whoever holds the toy; by default the owner.
    const sst::Role who = role_ == DeviceRole::kStranger ? sst::Role::kStranger : sst::Role::kOwner;
    try {
      sst::Action a = parse_operator_command(command, who, time_);
      operator_queue_.emplace_back(kOperatorIndexBase + operator_seq_++, std::move(a));
      ctx.log(fmt::format("operator: {}", command));
    } catch (const Error& e) {
      ctx.log(fmt::format("operator command rejected: {}", e.what()));
    }
  }
}

void CyberdeviceComponent::set_held(runtime::ComponentContext& ctx, bool held) {
  if (role_ == DeviceRole::kToy || held == held_) return;
  held_ = held;
  if (!held_ && scripted_) {
    // Back to the script: the latest scripted action already due, again (now).
    for (std::size_t i = next_; i-- > 0;) {
      if (script_[i].second.time <= time_) {
        operator_queue_.emplace_back(kOperatorIndexBase + operator_seq_++, script_[i].second);
        break;
      }
    }
  }
  ctx.log(held_ ? "operator mode: an operator controls this person"
                : "script mode: the script controls this person again");
  publish_state(step_);
}

std::uint64_t CyberdeviceComponent::lockstep_horizon(const sst_dds::WorldUpdate& u) const {
  if (!scripted_ || held_ || !operator_queue_.empty() || !u.has_decision || u.decision.step == 0 ||
      !(horizon_s_ > 0)) {
    return 0;
  }
  // One tick per step of dt; the World's time is the sum of its steps (dt from the view itself).
  const double dt = u.decision.time / static_cast<double>(u.decision.step);
  if (!(dt > 0)) return 0;
  // The first time something may be due: the next action's announcement, two steps before the
  // end (the final tick is always answered), or horizon_s from now. Tick n + k has the time
  // time_ + k dt; a margin of dt/1000 keeps rounding of the World's sum on the safe side.
  double until = std::min(scenario_->duration() - 2 * dt, time_ + horizon_s_);
  if (next_ < script_.size()) until = std::min(until, script_[next_].second.time - lookahead_);
  const double k = std::floor((until - 1e-3 * dt - time_) / dt);
  // A horizon of one tick would look like an early ack to the master (LockstepMaster::horizon).
  if (!(k >= 2)) return 0;
  return u.tick + static_cast<std::uint64_t>(k);
}

bool CyberdeviceComponent::handle_update(runtime::ComponentContext& ctx,
                                         const sst_dds::WorldUpdate& u, bool always_send) {
  if (u.phase == ethoarena_sst_PHASE_FINAL) {
    finished_ = true;
    if (ctx.clock_mode() == runtime::ClockMode::kRealtime) ctx.request_stop(0);
    if (!always_send) return false;
  }
  std::vector<sst_dds::HumanAction> actions;
  std::uint64_t step = 0;
  if (u.has_decision) {
    time_ = u.decision.time;
    step = u.decision.step;
    step_ = step;
    while (next_ < script_.size() && script_[next_].second.time <= time_ + lookahead_) {
      if (!held_) {  // held by an operator: the script's actions are skipped
        actions.push_back(sst_dds::to_idl(script_[next_].second, script_[next_].first));
        current_ = describe(script_[next_].second);
      }
      ++next_;
    }
  }
  for (auto& [index, action] : operator_queue_) {
    action.time = time_;  // due now
    actions.push_back(sst_dds::to_idl(action, index));
    current_ = describe(action);
  }
  operator_queue_.clear();
  if (actions.empty()) {
    if (!always_send) return false;
    // Inside the horizon given: the master does not wait for an answer, so none is sent.
    if (u.tick <= promised_ && u.phase != ethoarena_sst_PHASE_FINAL) return false;
    // Nothing due for a while: a horizon instead of an empty intent each tick. Only on a tick
    // without an intent: an ack beyond the tick must never overtake this tick's intent.
    if (const std::uint64_t horizon = lockstep_horizon(u); horizon > u.tick) {
      promised_ = horizon;
      ctx.lockstep_horizon(horizon);
      return false;
    }
  }
  sst_dds::DeviceIntent intent{};
  runtime::copy_bounded(intent.id, id_);
  runtime::copy_bounded(intent.component, ctx.qualified_name());
  intent.role = static_cast<std::uint8_t>(role_);
  intent.tick = u.tick;
  intent.actions._buffer = actions.data();
  intent.actions._length = intent.actions._maximum = static_cast<std::uint32_t>(actions.size());
  topics_->intent_writer.write(intent);
  if (!actions.empty()) {
    sent_ += static_cast<std::uint32_t>(actions.size());
    publish_state(step);
  }
  return true;
}

void CyberdeviceComponent::on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) {
  take_operator_commands(ctx);
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  for (;;) {
    // One update at a time, in order, up to this tick's: inside a horizon the arena does not wait
    // for this device, so the next tick's update may be here already; it stays unread and is
    // executed as its own tick (a taken one would be a tick never answered).
    bool seen = false;
    for (auto samples = topics_->world_reader->take(1); !samples.empty() && !seen;
         samples = topics_->world_reader->take(1)) {
      const auto& s = samples.front();
      if (!s.valid()) continue;
      seen = s->tick >= tick.seq;
      // The intent of this tick is the ack the arena counts; without one, a horizon was given.
      if (handle_update(ctx, s.data(), true) && seen) ctx.lockstep_answered();
      if (seen) break;
    }
    if (seen) return;
    if (Clock::now() >= deadline) {
      throw Error(ErrorCategory::kMiddleware,
                  fmt::format("tick {}: no world update from the arena", tick.seq));
    }
    (void)topics_->world_reader->wait_for_data(deadline - Clock::now());
  }
}

}  // namespace ethoarena::cyberdevice
