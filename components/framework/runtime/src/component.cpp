#include "ethoarena/runtime/component.hpp"

#include <fmt/format.h>

#include <sys/prctl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <atomic>
#include <algorithm>
#include <charconv>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <cstdlib>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "ethoarena/common/error.hpp"
#include "ethoarena/runtime/heartbeat.hpp"
#include "ethoarena/runtime/signals.hpp"
#include "ethoarena/runtime/waitset.hpp"

namespace ethoarena::runtime {

std::string ComponentContext::resolve(const std::string& relative) const {
  if (!relative.empty() && relative.front() == '/') return relative.substr(1);
  if (ns().empty()) return relative;
  return ns() + "/" + relative;
}

void ComponentContext::log(const std::string& message) const {
  if (verbosity() >= 0) std::fprintf(stderr, "[%s] %s\n", qualified_name().c_str(), message.c_str());
}

void ComponentContext::debug(const std::string& message) const {
  if (verbosity() > 0) std::fprintf(stderr, "[%s] %s\n", qualified_name().c_str(), message.c_str());
}

int verbosity_from_environment() {
  const char* text = std::getenv(kVerbosityEnv);
  if (text == nullptr || *text == '\0') return 0;
  int v = 0;
  const char* const end = text + std::strlen(text);
  const auto [ptr, ec] = std::from_chars(text, end, v);
  if (ec != std::errc() || ptr != end) return 0;
  return std::clamp(v, -1, 3);
}

namespace {
using SteadyClock = std::chrono::steady_clock;
using std::chrono::nanoseconds;

struct Options {
  std::string name;
  std::string ns;
  std::vector<std::string> params;
  std::string params_file;
  std::optional<int> domain;
  std::string dds_config;
  double rate_hz = 0;
  std::string clock = "realtime";
  double run_for_s = 0;
  double heartbeat_period_s = 1.0;
  int verbosity = 0;
};

class Runner final : public ComponentContext {
 public:
  Runner(Component& component, const Options& options, Parameters params, SignalWatcher& signals)
      : component_(component),
        name_(options.name),
        ns_(options.ns),
        qualified_(options.ns.empty() ? options.name : options.ns + "/" + options.name),
        params_(std::move(params)),
        mode_(clock_mode_from_string(options.clock)),
        rate_hz_(options.rate_hz),
        verbosity_(options.verbosity),
        run_for_(std::chrono::duration_cast<nanoseconds>(
            std::chrono::duration<double>(options.run_for_s))),
        participant_(make_domain(options)),
        waitset_(participant_),
        heartbeat_(participant_, qualified_, ns_,
                   std::chrono::duration_cast<nanoseconds>(
                       std::chrono::duration<double>(options.heartbeat_period_s))) {
    signals.set_callback([this](int) { request_stop(0); });
    if (signals.received() != 0) request_stop(0);
    start_heartbeat_thread();
  }
  ~Runner() override {
    detach_now_callbacks();
    stop_heartbeat_thread();
  }
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  // ComponentContext
  const Participant& participant() const override { return participant_; }
  const std::string& name() const override { return name_; }
  const std::string& ns() const override { return ns_; }
  const std::string& qualified_name() const override { return qualified_; }
  const Parameters& params() const override { return params_; }
  ClockMode clock_mode() const override { return mode_; }
  double rate_hz() const override { return rate_hz_; }
  int verbosity() const override { return verbosity_; }
  nanoseconds now() const override {
    if (mode_ == ClockMode::kLockstep) return sim_now_;
    return SteadyClock::now() - start_;
  }
  void on_data(dds_entity_t reader, std::function<void()> fn) override {
    waitset_.attach_reader(reader, static_cast<dds_attach_t>(callbacks_.size()));
    callbacks_.push_back(std::move(fn));
  }
  void on_data_now(dds_entity_t reader, std::function<void()> fn) override {
    now_callbacks_.push_back(
        std::make_unique<NowCallback>(NowCallback{reader, std::move(fn), this}));
  }
  void lockstep_ticks_from(dds_entity_t reader,
                           std::function<std::optional<Tick>()> newest) override {
    tick_source_reader_ = reader;
    tick_source_ = std::move(newest);
  }
  void lockstep_answered() override { answered_ = mode_ == ClockMode::kLockstep; }
  void lockstep_horizon(std::uint64_t seq) override {
    if (mode_ == ClockMode::kLockstep) horizon_ = seq;
  }
  void lockstep_on_receive_thread() override { rx_ticks_ = mode_ == ClockMode::kLockstep; }
  void request_stop(int exit_code) override {
    {
      const std::lock_guard lock(mutex_);
      if (!stop_) exit_code_ = exit_code;
      stop_ = true;
    }
    waitset_.trigger();
  }
  void set_exit_code(int exit_code) override {
    const std::lock_guard lock(mutex_);
    exit_code_ = exit_code;
  }
  void report_error(const std::string& message) override {
    {
      const std::lock_guard lock(mutex_);
      async_errors_.push_back(message);
    }
    waitset_.trigger();
  }

  int run() {
    if (!guarded([&] { component_.on_configure(*this); })) return finish();
    transition(Transition::kConfigure);
    if (!guarded([&] { component_.on_activate(*this); })) return finish();
    if (mode_ == ClockMode::kLockstep) {
      if (tick_source_ && rx_ticks_) {
        // Before registering: every tick for this participant comes after the master saw it
        // register, so none arrives before the listener (which sees only data that arrives).
        rx_callback_ = std::make_unique<NowCallback>(
            NowCallback{tick_source_reader_, [this] { rx_run_ticks(); }, this});
        attach_now_callback(*rx_callback_);
      }
      {
        const std::lock_guard lock(tick_mutex_);
        lockstep_.emplace(participant_, qualified_, /*read_ticks=*/!tick_source_);
      }
      if (rx_callback_) {
        // ticks from the listener (rx_run_ticks)
      } else if (tick_source_) {
        rx_ticks_ = false;
        waitset_.attach_reader(tick_source_reader_, kLockstepToken, DDS_NOT_READ_SAMPLE_STATE);
      } else {
        rx_ticks_ = false;
        waitset_.attach_reader(lockstep_->tick_reader(), kLockstepToken);
      }
    }
    start_ = SteadyClock::now();
    transition(Transition::kActivate);
    attach_now_callbacks();
    loop();
    return finish();
  }

 private:
  static constexpr dds_attach_t kLockstepToken = 1 << 30;

  static Participant make_domain(const Options& options) {
    DomainOptions d;
    d.domain_id = options.domain;
    if (!options.dds_config.empty()) d.config = options.dds_config;
    return Participant(d);
  }

  nanoseconds period() const {
    return std::chrono::duration_cast<nanoseconds>(std::chrono::duration<double>(1.0 / rate_hz_));
  }

  void transition(Transition t) {
    lifecycle_.apply(t);
    publish_heartbeat();
  }

  // On the main thread, at every state change: the heartbeat thread publishes this status from
  // then on.
  void publish_heartbeat() {
    {
      const std::lock_guard lock(status_mutex_);
      status_state_ = lifecycle_.state();
      status_error_ = last_error_;
      status_valid_ = true;
    }
    publish_status();
  }

  // Under the status lock, so a state change is never overtaken by an older status.
  void publish_status() {
    const std::lock_guard lock(status_mutex_);
    if (!status_valid_) return;  // the first heartbeat says "configured"
    try {
      heartbeat_.publish(status_state_, rate_hz_, measured_rate_, status_error_);
    } catch (const std::exception& e) {
      log(fmt::format("heartbeat: {}", e.what()));
    }
  }

  // The heartbeat says "this process runs and its DDS stack works", so it must not depend on the
  // main thread: a component blocked in a long wait (the lock-step master waiting for a slow
  // peer, a start-up wait) is busy, not hung. One runtime-owned thread publishes every period
  // from the first state change (on_configure done; before it the launcher's startup timeout
  // applies) until the final state. It stops only when the whole process does (SIGSTOP, a
  // debugger, a host that no longer schedules it) or DDS fails: that is what "hung" means.
  void start_heartbeat_thread() {
    heartbeat_thread_ = std::thread([this] {
      const auto period = heartbeat_.period();
      auto last = SteadyClock::now();
      std::uint64_t executions_at_last = executions_.load();
      std::unique_lock lock(thread_mutex_);
      while (!thread_stop_) {
        if (thread_cv_.wait_for(lock, period, [this] { return thread_stop_; })) break;
        lock.unlock();
        const auto now = SteadyClock::now();
        const double dt = std::chrono::duration<double>(now - last).count();
        const std::uint64_t executions = executions_.load();
        {
          const std::lock_guard status(status_mutex_);
          measured_rate_ = dt > 0 ? static_cast<double>(executions - executions_at_last) / dt : 0.0;
        }
        executions_at_last = executions;
        last = now;
        publish_status();
        lock.lock();
      }
    });
  }

  void stop_heartbeat_thread() {
    {
      const std::lock_guard lock(thread_mutex_);
      thread_stop_ = true;
    }
    thread_cv_.notify_all();
    if (heartbeat_thread_.joinable()) heartbeat_thread_.join();
  }

  // Runs a hook; on an exception asks the component whether to carry on. False = leave the loop.
  template <class Fn>
  bool guarded(Fn&& fn) {
    try {
      fn();
      return true;
    } catch (const std::exception& e) {
      return handle_error(e);
    }
  }

  bool handle_error(const std::exception& e) {
    last_error_ = e.what();
    // Whatever the verbosity: this is the line a launcher shows when the component fails.
    std::fprintf(stderr, "[%s] error: %s\n", qualified_.c_str(), last_error_.c_str());
    bool recover = false;
    try {
      recover = component_.on_error(*this, e);
    } catch (const std::exception& inner) {
      std::fprintf(stderr, "[%s] on_error failed: %s\n", qualified_.c_str(), inner.what());
    }
    if (recover) {
      publish_heartbeat();
      return true;
    }
    if (const auto* err = dynamic_cast<const Error*>(&e)) {
      failure_code_ = exit_code_for(err->category());
    } else {
      failure_code_ = exit_code::kSoftware;
    }
    lifecycle_.apply(Transition::kError);
    publish_heartbeat();
    return false;
  }

  bool stop_requested() {
    const std::lock_guard lock(mutex_);
    return stop_;
  }

  bool execute(const Tick& tick) {
    ++executions_;
    return guarded([&] { component_.on_execute(*this, tick); });
  }

  void loop() {
    auto next_exec = start_ + (rate_hz_ > 0 ? period() : nanoseconds::zero());
    const auto end = run_for_.count() > 0 ? start_ + run_for_ : SteadyClock::time_point::max();
    std::uint64_t seq = 0;
    while (!stop_requested()) {
      // Heartbeats come from their own thread; wake at least once a second anyway.
      auto wake = std::min(SteadyClock::now() + std::chrono::seconds(1), end);
      if (mode_ == ClockMode::kRealtime && rate_hz_ > 0) wake = std::min(wake, next_exec);
      if (rx_ticks_) {
        // The receive thread may defer an ack at any time: look every kDeferredAckDelay.
        wake = std::min(wake, SteadyClock::now() + kDeferredAckDelay);
      } else if (deferred_ack_) {
        wake = std::min(wake, deferred_ack_due_);
      }
      const auto tokens = waitset_.wait(wake - SteadyClock::now());
      if (!drain_async_errors()) return;
      if (rx_ticks_ && !rx_handle_failure()) return;
      for (const dds_attach_t token : tokens) {
        if (token >= 0 && static_cast<std::size_t>(token) < callbacks_.size()) {
          if (!guarded(callbacks_[static_cast<std::size_t>(token)])) return;
        } else if (token == kLockstepToken) {
          while (auto tick = next_tick()) {
            begin_tick(*tick);
            if (!execute(*tick)) return;
            end_tick(*tick);
          }
        }
      }
      {
        const std::lock_guard lock(tick_mutex_);
        if (deferred_ack_ && SteadyClock::now() >= deferred_ack_due_) {
          lockstep_->ack(*deferred_ack_);
          deferred_ack_.reset();
        }
      }
      const auto now = SteadyClock::now();
      if (mode_ == ClockMode::kRealtime && rate_hz_ > 0 && now >= next_exec) {
        if (!execute(Tick{++seq, now - start_, period(), false})) return;
        next_exec += period();
        if (next_exec < now) next_exec = now + period();  // overran: skip, do not burst
      }
      if (now >= end) request_stop(0);
    }
  }

  void begin_tick(const Tick& tick) {
    // The master issued this tick, so it has what it waited for of the one before.
    deferred_ack_.reset();
    sim_now_ = tick.sim_time;
    answered_ = false;
    horizon_ = 0;
  }
  void end_tick(const Tick& tick) {
    if (tick.last) {
      lockstep_->ack(tick);
    } else if (horizon_ > tick.seq && horizon_ > acked_through_) {
      lockstep_->ack(horizon_);  // covers this tick and every one up to the horizon
      acked_through_ = horizon_;
    } else if (tick.seq <= acked_through_) {
      // Inside a horizon already acked: nothing to send (an answer is applied as it comes).
    } else if (answered_) {
      deferred_ack_ = tick.seq;
      deferred_ack_due_ = SteadyClock::now() + kDeferredAckDelay;
    } else {
      lockstep_->ack(tick);
    }
    if (tick.last) request_stop(0);
  }

  // lockstep_on_receive_thread: the ticks of the tick source, executed by its data-available
  // listener on Cyclone's receive thread. An exception stops the ticks there and goes to the main
  // thread (rx_handle_failure), which handles it as on the main thread.
  void rx_run_ticks() {
    const std::lock_guard lock(tick_mutex_);
    if (rx_failure_ || !lockstep_) return;  // not registered yet: no tick is for this one
    try {
      while (auto tick = next_tick()) {
        begin_tick(*tick);
        ++executions_;
        try {
          component_.on_execute(*this, *tick);
        } catch (...) {
          rx_failure_ = std::current_exception();
          rx_failed_tick_ = *tick;
          waitset_.trigger();
          return;
        }
        end_tick(*tick);
      }
    } catch (...) {  // DDS failing under next_tick or the ack
      rx_failure_ = std::current_exception();
      rx_failed_tick_.reset();
      waitset_.trigger();
    }
  }
  // False: leave the loop. A recovered failure acks its tick, as on the main thread.
  bool rx_handle_failure() {
    const std::lock_guard lock(tick_mutex_);
    if (!rx_failure_) return true;
    const std::exception_ptr failure = std::exchange(rx_failure_, nullptr);
    if (!guarded([&] { std::rethrow_exception(failure); })) return false;
    if (rx_failed_tick_) end_tick(*rx_failed_tick_);
    rx_failed_tick_.reset();
    return true;
  }

  // The next lock-step tick not executed yet, from the tick topic or the component's own source.
  std::optional<Tick> next_tick() {
    if (!tick_source_) return lockstep_->poll();
    auto tick = tick_source_();
    if (!tick || tick->seq <= last_source_tick_) return std::nullopt;
    last_source_tick_ = tick->seq;
    return tick;
  }

  bool drain_async_errors() {
    std::vector<std::string> errors;
    {
      const std::lock_guard lock(mutex_);
      errors.swap(async_errors_);
    }
    for (const auto& message : errors) {
      if (!handle_error(Error(ErrorCategory::kRuntime, message))) return false;
    }
    return true;
  }

  // on_data_now: a data-available listener per reader, on Cyclone's receive thread.
  struct NowCallback {
    dds_entity_t reader;
    std::function<void()> fn;
    Runner* runner;
  };
  static void run_now_callback(dds_entity_t /*reader*/, void* arg) {
    auto* cb = static_cast<NowCallback*>(arg);
    try {
      cb->fn();
    } catch (const std::exception& e) {
      cb->runner->report_error(e.what());
    }
  }
  void attach_now_callback(NowCallback& cb) {
    dds_listener_t* listener = dds_create_listener(&cb);
    dds_lset_data_available(listener, &Runner::run_now_callback);
    const dds_return_t rc = dds_set_listener(cb.reader, listener);  // copies it
    dds_delete_listener(listener);
    if (rc < 0) report_error(fmt::format("dds_set_listener failed: {}", dds_strretcode(rc)));
  }
  void attach_now_callbacks() {
    for (const auto& cb : now_callbacks_)
      attach_now_callback(*cb);
  }
  // Waits for a call in progress (dds_set_listener does); a reader already deleted is fine.
  void detach_now_callbacks() noexcept {
    if (rx_callback_) (void)dds_set_listener(rx_callback_->reader, nullptr);
    for (const auto& cb : now_callbacks_)
      (void)dds_set_listener(cb->reader, nullptr);
  }

  int finish() {
    detach_now_callbacks();  // waits for a tick running on the receive thread
    if (deferred_ack_ && lockstep_) {
      (void)guarded([&] { lockstep_->ack(*deferred_ack_); });
      deferred_ack_.reset();
    }
    if (lifecycle_.state() == LifecycleState::kActive) {
      (void)guarded([&] { component_.on_deactivate(*this); });
      if (lifecycle_.state() == LifecycleState::kActive) transition(Transition::kDeactivate);
    }
    (void)guarded([&] { component_.on_shutdown(*this); });
    lifecycle_.apply(Transition::kShutdown);
    stop_heartbeat_thread();  // the final state is the last heartbeat
    publish_heartbeat();
    // Let readers (component list, launcher, tests) see the final state before the writer goes.
    try {
      (void)heartbeat_.flush(std::chrono::seconds(1));
    } catch (const std::exception&) {
    }
    const std::lock_guard lock(mutex_);
    return failure_code_ != 0 ? failure_code_ : exit_code_;
  }

  Component& component_;
  std::string name_;
  std::string ns_;
  std::string qualified_;
  Parameters params_;
  ClockMode mode_;
  double rate_hz_;
  int verbosity_;
  nanoseconds run_for_;
  Participant participant_;
  WaitSet waitset_;
  HeartbeatPublisher heartbeat_;
  std::optional<LockstepClient> lockstep_;
  dds_entity_t tick_source_reader_ = 0;
  std::function<std::optional<Tick>()> tick_source_;
  std::uint64_t last_source_tick_ = 0;
  // Lock-step ticks on the receive thread (rx): everything below is under tick_mutex_ then.
  std::mutex tick_mutex_;
  bool rx_ticks_ = false;
  std::exception_ptr rx_failure_;
  std::unique_ptr<NowCallback> rx_callback_;
  std::optional<Tick> rx_failed_tick_;
  bool answered_ = false;                      ///< on_execute called lockstep_answered()
  std::uint64_t horizon_ = 0;                  ///< on_execute's lockstep_horizon() of this tick
  std::uint64_t acked_through_ = 0;            ///< the highest horizon acked
  std::optional<std::uint64_t> deferred_ack_;  ///< a tick answered, not acked yet
  SteadyClock::time_point deferred_ack_due_{};
  // A deque: on_data from a running callback appends without moving the one that runs.
  std::deque<std::function<void()>> callbacks_;
  std::vector<std::unique_ptr<NowCallback>> now_callbacks_;
  Lifecycle lifecycle_;
  SteadyClock::time_point start_ = SteadyClock::now();
  nanoseconds sim_now_{};
  std::atomic<std::uint64_t> executions_{0};
  std::string last_error_;  ///< main thread
  int failure_code_ = 0;

  // What the heartbeat thread publishes.
  std::mutex status_mutex_;
  bool status_valid_ = false;
  LifecycleState status_state_ = LifecycleState::kUnconfigured;
  std::string status_error_;
  double measured_rate_ = 0;
  // The heartbeat thread (last members: it uses the ones above).
  std::mutex thread_mutex_;
  std::condition_variable thread_cv_;
  bool thread_stop_ = false;
  std::thread heartbeat_thread_;

  std::mutex mutex_;
  bool stop_ = false;
  int exit_code_ = 0;
  std::vector<std::string> async_errors_;
};

}  // namespace

int run_component(Component& component, int argc, char** argv, const ComponentInfo& info) {
  const std::string program = info.name.empty() ? std::string("component") : info.name;
  try {
    // First, before DDS starts threads: they inherit the blocked SIGINT/SIGTERM.
    SignalWatcher signals{nullptr};
    // Started directly by a launcher (its child, not through a forking wrapper): stop (SIGTERM,
    // handled like Ctrl-C) when the launcher dies, so a killed launcher orphans nothing.
    if (const char* launcher = std::getenv("ETHOARENA_LAUNCHER_PID");
        launcher && std::to_string(::getppid()) == launcher) {
      if (::prctl(PR_SET_PDEATHSIG, SIGTERM) != 0) {
        std::fprintf(stderr, "%s: prctl(PR_SET_PDEATHSIG) failed\n", program.c_str());
      } else if (std::to_string(::getppid()) != launcher) {
        return exit_code::kSoftware;  // the launcher died between the two checks
      }
    }
    Parameters params;
    component.declare(params);

    Options options;
    options.name = info.name;
    options.ns = info.ns;
    options.rate_hz = info.rate_hz;
    options.heartbeat_period_s = info.heartbeat_period_s;
    CLI::App app{info.description, program};
    app.add_option("--name", options.name, "Component name (heartbeat key)")->capture_default_str();
    app.add_option("--namespace,--ns", options.ns,
                   "Namespace prefixed to the name and relative topics");
    app.add_option("--param,-p", options.params,
                   "Set a parameter: key=value (repeatable, after --params)");
    app.add_option("--params", options.params_file, "YAML file of parameters (key: value)");
    app.add_option("--domain", options.domain,
                   "DDS domain id (default: $ETHOARENA_DOMAIN, else 0)");
    app.add_option("--dds-config", options.dds_config,
                   "Cyclone DDS config (XML or file://…) instead of $CYCLONEDDS_URI");
    app.add_option("--rate", options.rate_hz, "Execute rate in Hz (0 = event driven)")
        ->capture_default_str();
    app.add_option("--clock", options.clock, "realtime or lockstep")
        ->capture_default_str()
        ->check(CLI::IsMember({"realtime", "lockstep"}));
    app.add_option("--run-for", options.run_for_s,
                   "Stop after this many seconds (0 = until signalled)");
    app.add_option("--heartbeat-period", options.heartbeat_period_s, "Seconds between heartbeats")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    bool describe = false;
    bool quiet = false;
    int verbose = 0;
    app.add_flag("-q,--quiet", quiet, "Print only errors (default: $ETHOARENA_VERBOSITY)");
    app.add_flag("-v,--verbose", verbose,
                 "Print more, e.g. every parameter at start (repeatable; default: "
                 "$ETHOARENA_VERBOSITY)");
    app.add_flag(
        "--describe", describe,
        "Print the component's declared parameters as JSON and exit (used by `ethoarena launch`)");
    std::string footer = "Parameters (--param key=value):\n";
    for (const auto& [key, p] : params.entries()) {
      footer += fmt::format("  {} = {}    {}\n", key, Parameters::to_text(p.value), p.description);
    }
    if (params.entries().empty()) footer += "  (none)\n";
    footer += "Environment: ETHOARENA_DOMAIN (domain id), CYCLONEDDS_URI (DDS config)";
    app.footer(footer);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      // CLI11's own codes (105–114) become the convention: 0 for --help, 2 for a usage error.
      return app.exit(e) == 0 ? exit_code::kOk : exit_code::kUsage;
    }
    if (describe) {
      nlohmann::json j{
          {"name", options.name}, {"description", info.description}, {"rate_hz", options.rate_hz}};
      j["parameters"] = nlohmann::json::object();
      for (const auto& [key, p] : params.entries()) {
        static constexpr const char* kTypes[] = {"bool", "int", "double", "string"};
        j["parameters"][key] = {{"type", kTypes[p.value.index()]},
                                {"default", Parameters::to_text(p.value)},
                                {"description", p.description}};
      }
      std::printf("%s\n", j.dump(2).c_str());
      return exit_code::kOk;
    }
    if (options.name.empty()) throw Error(ErrorCategory::kUsage, "--name must not be empty");
    if (!options.params_file.empty()) params.load_yaml_file(options.params_file);
    for (const auto& p : options.params)
      params.set_assignment(p);
    if (options.rate_hz < 0) throw Error(ErrorCategory::kUsage, "--rate must not be negative");

    options.verbosity = quiet ? -1 : verbose > 0 ? verbose : verbosity_from_environment();
    if (options.verbosity > 0) {
      std::fprintf(stderr, "[%s] parameters:\n%s", options.name.c_str(),
                   params.entries().empty() ? "  (none)\n" : params.dump().c_str());
    }
    Runner runner(component, options, std::move(params), signals);
    return runner.run();
  } catch (const Error& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    return exit_code_for(e.category());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program.c_str(), e.what());
    return exit_code::kSoftware;
  }
}

}  // namespace ethoarena::runtime
