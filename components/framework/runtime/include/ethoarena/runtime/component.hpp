#pragma once
/// @file
/// The base of every ethoarena process. Derive from Component, override the hooks you need, and
/// call `run_component` from main (see components/framework/runtime/README.md):
/// @code
///   class Talker : public Component {
///     void declare(Parameters& p) override { p.declare("greeting", "hello"); }
///     void on_configure(ComponentContext& ctx) override {
///       topic_.emplace(ctx.participant(), "demo/state", TopicKind::kState);
///       writer_.emplace(*topic_);
///     }
///     void on_execute(ComponentContext& ctx, const Tick& tick) override { ... writer_->write(s); }
///     std::optional<Topic<DemoState>> topic_; std::optional<Writer<DemoState>> writer_;
///   };
///   int main(int argc, char** argv) { Talker t; return run_component(t, argc, argv, {.name =
///   "talker", .rate_hz = 10}); }
/// @endcode
/// run_component parses the command line (`--name --namespace --param k=v --params FILE --domain
/// --rate --clock realtime|lockstep --run-for --heartbeat-period -q -v`), prints the parameters
/// (only with -v), creates
/// the participant (ETHOARENA_DOMAIN / CYCLONEDDS_URI), drives the lifecycle, publishes the
/// heartbeat and stops cleanly on SIGINT/SIGTERM (exit 0). Exceptions from hooks move the component
/// to the error state (heartbeat carries the message) and give a non-zero exit.

#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/runtime/clock.hpp"
#include "ethoarena/runtime/lifecycle.hpp"
#include "ethoarena/runtime/parameters.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/reader.hpp"

namespace ethoarena::runtime {

/// Defaults of a component; each can be overridden on the command line.
struct ComponentInfo {
  std::string name;         ///< default --name
  std::string description;  ///< --help text
  double rate_hz = 0;       ///< default --rate (0 = only event driven)
  std::string ns;           ///< default --namespace
  /// default --heartbeat-period: stale after 2.5 periods of silence, dead (hung) after 5
  double heartbeat_period_s = 1.0;
};

class ComponentContext;

class Component {
 public:
  virtual ~Component() = default;
  /// Declare parameters and their defaults (called before the command line is applied).
  virtual void declare(Parameters& /*params*/) {}
  /// Create topics, readers and writers; read parameters.
  virtual void on_configure(ComponentContext& /*ctx*/) {}
  virtual void on_activate(ComponentContext& /*ctx*/) {}
  /// Called at the rate (realtime) or once per clock tick (lockstep) while active.
  virtual void on_execute(ComponentContext& /*ctx*/, const Tick& /*tick*/) {}
  virtual void on_deactivate(ComponentContext& /*ctx*/) {}
  virtual void on_shutdown(ComponentContext& /*ctx*/) {}
  /// An exception escaped a hook or a data callback. Return true to recover (back to active),
  /// false (default) to shut down with a non-zero exit code.
  virtual bool on_error(ComponentContext& /*ctx*/, const std::exception& /*error*/) {
    return false;
  }
};

/// What a component sees of the runtime while it runs.
class ComponentContext {
 public:
  virtual ~ComponentContext() = default;
  [[nodiscard]] virtual const Participant& participant() const = 0;
  [[nodiscard]] virtual const std::string& name() const = 0;
  [[nodiscard]] virtual const std::string& ns() const = 0;
  /// "<ns>/<name>" or "<name>"; the heartbeat key.
  [[nodiscard]] virtual const std::string& qualified_name() const = 0;
  [[nodiscard]] virtual const Parameters& params() const = 0;
  [[nodiscard]] virtual ClockMode clock_mode() const = 0;
  [[nodiscard]] virtual double rate_hz() const = 0;
  /// Current time: simulated in lockstep, elapsed since activation in realtime.
  [[nodiscard]] virtual std::chrono::nanoseconds now() const = 0;

  /// Calls `fn` on the component's main thread whenever `reader` has data (fn must take the data).
  /// May be called from a hook or from such a callback (main thread) at any time.
  virtual void on_data(dds_entity_t reader, std::function<void()> fn) = 0;
  template <class T>
  void on_data(const Reader<T>& reader, std::function<void()> fn) {
    on_data(reader.handle(), std::move(fn));
  }
  /// Like on_data, but `fn` runs on Cyclone's receive thread as soon as the data is there: one
  /// thread switch less, for an answer on the critical path (the dog brain in real time). While
  /// the component is active `fn` is the only code touching what it touches (the main thread
  /// runs no hooks of a component that only reacts to data); an exception from it is handled as
  /// report_error's. Attached when the component becomes active, removed (waiting for a running
  /// call) before on_deactivate. The default (a context that is no component runner) is on_data.
  virtual void on_data_now(dds_entity_t reader, std::function<void()> fn) {
    on_data(reader, std::move(fn));
  }
  template <class T>
  void on_data_now(const Reader<T>& reader, std::function<void()> fn) {
    on_data_now(reader.handle(), std::move(fn));
  }
  /// Lock-step: take the ticks from `reader` instead of the master's tick topic. For a component
  /// whose every tick begins with one sample it reads anyway that names the tick (the SST's world
  /// update): the master then sends it one datagram per tick instead of two. `newest` is called on
  /// the main thread when `reader` has unread samples; it returns the newest tick they name (the
  /// samples read, not taken: on_execute takes them) or nothing. Each tick is executed and acked
  /// once, in order, as with the tick topic; a tick the master issues with `last` must be marked
  /// `last` here too. Call it in on_configure. The default (a context that is no component
  /// runner) ignores it.
  virtual void lockstep_ticks_from(dds_entity_t /*reader*/,
                                   std::function<std::optional<Tick>()> /*newest*/) {}
  /// Lock-step, from on_execute: this tick's answer went out on a topic whose master counts it as
  /// the ack (LockstepMaster::acknowledge; the SST arena counts the dog brain's command and a
  /// device's intent). The runtime then holds the tick's ack back: when the next tick comes first,
  /// the master evidently had what it needed and the ack datagram is never sent; otherwise it is
  /// sent `kDeferredAckDelay` after the tick, so a master that does not count answers (a replay)
  /// still gets every ack, only later. A `last` tick is acked at once. The default (a context that
  /// is no component runner) ignores it.
  virtual void lockstep_answered() {}
  static constexpr std::chrono::milliseconds kDeferredAckDelay{20};
  /// Lock-step, from on_execute of a tick that wrote no answer: "nothing from me up to tick
  /// `seq`" (a horizon, > this tick; the master takes only one of at least this tick + 2 for a
  /// horizon, see LockstepMaster::horizon). The runtime acks `seq` at once instead of this tick,
  /// and acks none of the ticks up to `seq` (unless a `last` one, or a later horizon); the master
  /// does not wait for this component until tick seq + 1 (LockstepMaster::horizon). A component
  /// that must answer sooner after all (an operator took over) answers as usual; only its synchrony
  /// with the ticks waits for the horizon. Ignored at or below this tick and outside lock-step.
  virtual void lockstep_horizon(std::uint64_t /*seq*/) {}
  /// Lock-step with lockstep_ticks_from, from on_configure: execute each tick on Cyclone's
  /// receive thread as its sample arrives (one thread switch less per tick, as on_data_now) rather
  /// than on the main thread. Only for a component whose on_execute needs nothing else to arrive
  /// (it must not wait for another topic: the receive thread delivers it) and that has no main
  /// thread callbacks touching the same state. Errors are handled on the main thread, as always.
  /// The default (a context that is no component runner) ignores it.
  virtual void lockstep_on_receive_thread() {}
  /// Ends the run after the current step; `exit_code` becomes the process exit code. Thread-safe.
  virtual void request_stop(int exit_code = 0) = 0;
  /// Sets the exit code the process will return (e.g. from on_shutdown when a result is negative).
  virtual void set_exit_code(int exit_code) = 0;
  /// Reports an error raised on another thread (e.g. a listener callback). Thread-safe.
  virtual void report_error(const std::string& message) = 0;
  /// "<ns>/<relative>" when a namespace is set, else `relative`; a leading '/' makes a name
  /// absolute.
  [[nodiscard]] std::string resolve(const std::string& relative) const;
  /// -1 quiet, 0 normal, > 0 verbose: the component's `-q`/`-v`, else $ETHOARENA_VERBOSITY (which
  /// `ethoarena [-q|-v] launch` sets for the components it starts), else 0.
  [[nodiscard]] virtual int verbosity() const { return 0; }
  /// One log line on stderr: "[name] message"; nothing when quiet (errors are printed by the
  /// runtime whatever the verbosity).
  void log(const std::string& message) const;
  /// As log, but only when verbose.
  void debug(const std::string& message) const;
};

/// Name of the environment variable a launcher passes its verbosity in (-1, 0, 1, …).
inline constexpr const char* kVerbosityEnv = "ETHOARENA_VERBOSITY";
/// The verbosity in $ETHOARENA_VERBOSITY (0 when unset or not a number; clamped to -1..3).
[[nodiscard]] int verbosity_from_environment();

/// Parses argv, runs the lifecycle of `component` and returns the process exit code. Never throws:
/// errors are printed as one line on stderr ("<name>: <category> error: …").
int run_component(Component& component, int argc, char** argv, const ComponentInfo& info);

}  // namespace ethoarena::runtime
