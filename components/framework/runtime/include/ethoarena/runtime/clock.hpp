#pragma once
/// @file
/// Time for components. `realtime`: the component executes at its rate on the wall clock.
/// `lockstep`: a master publishes tick N ("ethoarena/clock/tick") with the simulated time and waits
/// until every registered participant acked N ("ethoarena/clock/ack") before tick N+1, so a
/// distributed run is as fast as its slowest member and gives the same result every time.
///
/// A Component gets this for free with `--clock lockstep` (on_execute runs once per tick, the ack
/// is sent when it returns). Stand-alone use:
/// @code
///   LockstepClient client(participant, "dog_brain");   // registers (ack 0)
///   while (auto tick = client.wait_tick(5s)) { work(tick->sim_time); client.ack(*tick); if
///   (tick->last) break; }
///
///   LockstepMaster master(participant, 50ms);
///   master.wait_for_participants({"dog_brain", "arena"}, 10s);
///   for (int i = 0; i < 100; ++i) master.step(5s);
/// @endcode

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/runtime/heartbeat.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/writer.hpp"

namespace ethoarena::runtime {

enum class ClockMode { kRealtime, kLockstep };
[[nodiscard]] std::string_view to_string(ClockMode mode) noexcept;
/// "realtime" or "lockstep"; throws Error(kUsage) otherwise.
[[nodiscard]] ClockMode clock_mode_from_string(std::string_view text);

/// One execution step.
struct Tick {
  std::uint64_t seq = 0;  ///< 1, 2, …
  std::chrono::nanoseconds
      sim_time{};  ///< simulated (lockstep) or elapsed wall time since activation
  std::chrono::nanoseconds dt{};
  bool last = false;  ///< lockstep: the master stops after this tick
};

/// The master waits for every registered participant. A participant leaves the wait set when its
/// ack instance loses its writer (it exited) or when its heartbeat (same name, when it sends one)
/// is dead — five of its heartbeat periods of silence. A participant that is merely paused or
/// slow (stale) is waited for, so a pause shorter than that loses nothing; one that comes back
/// (a restart registers again, or a late heartbeat) is waited for from the next tick on.
class LockstepMaster {
 public:
  LockstepMaster(const Participant& participant, std::chrono::nanoseconds dt,
                 std::chrono::nanoseconds start_time = {});

  /// Waits until every named participant registered; throws Error(kMiddleware) naming the missing
  /// ones.
  void wait_for_participants(const std::vector<std::string>& names,
                             std::chrono::nanoseconds timeout);
  /// Waits until at least `count` participants registered.
  void wait_for_participant_count(std::size_t count, std::chrono::nanoseconds timeout);
  /// The participants a tick waits for: registered, and not dead by their heartbeat.
  [[nodiscard]] std::set<std::string> registered();

  /// Publishes the next tick and waits for every registered participant's ack; throws
  /// Error(kMiddleware) naming the participants that did not answer within `timeout`.
  /// `take_answers` (see await_acks) lets answers count as acks.
  Tick step(std::chrono::nanoseconds timeout, bool last = false,
            const std::function<void()>& take_answers = {});

  /// Answers as acks. A client whose every answered tick ends with one sample on a topic the
  /// master's owner reads anyway (the SST dog brain's command, a device's intent, each naming its
  /// tick) need not send an ack datagram as well: the owner takes that sample and calls
  /// acknowledge(name, seq), which counts exactly as an ack of `seq` from `name`. Only registered
  /// participants are counted (registration, leaving and death stay the ack topic's and the
  /// heartbeat's). The client defers its own ack (ComponentContext::lockstep_answered), so a
  /// master that does not count answers still gets it, later.
  void acknowledge(const std::string& name, std::uint64_t seq);
  /// The waits of step() / await_acks also wake when `reader` has samples (an answer topic whose
  /// samples take_answers takes; it must take them all, or the wait returns at once).
  void wake_on(dds_entity_t reader);
  [[nodiscard]] std::uint64_t ticks_done() const noexcept { return seq_; }

  /// Horizons. An ack whose seq is beyond the tick being waited for ("nothing from me up to tick
  /// H") lets the master run ticks up to H without waiting for that participant (every wait counts
  /// the highest seq acked). horizon() is the highest such seq `name` announced (0: none), so the
  /// owner can tell "it promised silence" from "it acked this tick" (whose answer may still be on
  /// its way). Only an ack at least two beyond the tick being waited for is a horizon: the next
  /// tick's ack may come early from a client that sees that tick before the master publishes it.
  [[nodiscard]] std::uint64_t horizon(const std::string& name) const;
  /// Every participant that announced a horizon, with its highest one (a leave removes it).
  [[nodiscard]] const std::map<std::string, std::uint64_t>& horizons() const noexcept {
    return horizon_;
  }

  /// Listeners one tick (or `window` ticks) behind. step(n) then waits for `name`'s ack of n −
  /// window instead of n, so a participant that only listens (it answers nothing the next tick
  /// needs) leaves the critical path; a `last` step still waits for its ack of the last tick.
  /// Its samples must be deep enough to hold window + 1 unread ticks. await_acks (the replay) is
  /// not affected.
  void allow_lag(const std::string& name, std::uint64_t window);

  /// The two halves of step() for a master that issues given ticks (a replay re-issues recorded
  /// ones, with their seq, times and `last`, and releases other samples between the two):
  /// publishes `tick` (stamped `source_time` when given) and returns the participants whose acks
  /// it needs, i.e. those registered now. The next step() continues after `tick.seq`.
  std::set<std::string> publish(const ClockTick& tick,
                                std::optional<dds_time_t> source_time = std::nullopt);
  /// Waits until every participant of `expected` that is still registered acked `seq`; throws
  /// Error(kMiddleware) naming those that did not within `timeout`. `take_answers`, when given, is
  /// called before each look at the acks (it takes the answer topics and calls acknowledge()).
  void await_acks(std::uint64_t seq, const std::set<std::string>& expected,
                  std::chrono::nanoseconds timeout, const std::function<void()>& take_answers = {});
  /// Readers matched by the tick writer.
  [[nodiscard]] int tick_readers() const { return tick_writer_.matched(); }

 private:
  void drain();
  void await(std::uint64_t seq, const std::set<std::string>& expected,
             std::chrono::nanoseconds timeout, const std::function<void()>& take_answers,
             bool lagged);
  /// Peers whose heartbeat is dead (refreshed at most every 50 ms).
  [[nodiscard]] std::set<std::string> dead();

  Topic<ClockTick> tick_topic_;
  Topic<ClockAck> ack_topic_;
  Writer<ClockTick> tick_writer_;
  Reader<ClockAck> ack_reader_;
  DataWaiter waiter_;  ///< the ack reader and the readers of wake_on
  std::chrono::nanoseconds dt_;
  std::chrono::nanoseconds sim_time_;
  std::uint64_t seq_ = 0;
  std::map<std::string, std::uint64_t> acked_;  ///< participant → last acked seq
  std::map<std::string, std::uint64_t> horizon_;  ///< participant → its highest horizon ack
  std::map<std::string, std::uint64_t> lag_;      ///< participant → ticks it may be behind
  HeartbeatMonitor heartbeats_;
  std::set<std::string> dead_;  ///< heartbeats dead at dead_checked_
  std::chrono::steady_clock::time_point dead_checked_{};
};

class LockstepClient {
 public:
  /// Registers `name` with the master (ack 0). Without `read_ticks` the client only acks: it
  /// learns of ticks from a topic of its own (ComponentContext::lockstep_ticks_from), and the
  /// master's tick reaches it not at all (no reader, no datagram). poll() then finds nothing.
  LockstepClient(const Participant& participant, std::string name, bool read_ticks = true);

  /// The next tick not yet seen, without blocking.
  [[nodiscard]] std::optional<Tick> poll();
  /// Waits for the next tick (nullopt on timeout).
  [[nodiscard]] std::optional<Tick> wait_tick(std::chrono::nanoseconds timeout);
  /// Tells the master that `tick` is done.
  void ack(const Tick& tick);
  /// Acks with seq `seq` (a deferred ack: the highest tick done).
  void ack(std::uint64_t seq);
  /// The tick reader, to attach to a waitset.
  [[nodiscard]] dds_entity_t tick_reader() const noexcept {
    return tick_reader_ ? tick_reader_->handle() : 0;
  }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

 private:
  std::string name_;
  Topic<ClockTick> tick_topic_;
  Topic<ClockAck> ack_topic_;
  std::optional<Reader<ClockTick>> tick_reader_;
  Writer<ClockAck> ack_writer_;
  std::uint64_t last_seen_ = 0;
};

}  // namespace ethoarena::runtime
