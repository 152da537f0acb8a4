#include "ethoarena/launch/launcher.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/eventfd.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <map>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/spawn.hpp"
#include "ethoarena/runtime/component.hpp"
#include "ethoarena/runtime/heartbeat.hpp"
#include "ethoarena/runtime/signals.hpp"

namespace ethoarena::launch {
namespace {
using SteadyClock = std::chrono::steady_clock;
namespace rt = ethoarena::runtime;
using std::chrono::milliseconds;

struct Child {
  const ComponentSpec* spec = nullptr;
  pid_t pid = -1;
  int pidfd = -1;
  int starts = 0;    ///< how often it was started (the log file is appended to after the first)
  int restarts = 0;  ///< restarts by policy
  bool running = false;
  bool done = false;  ///< ended and will not come back (exited 0, or failed and not required)
  bool seen_alive = false;
  bool seen_active = false;  ///< its heartbeat said `active` (it got past its start)
  bool silent = false;       ///< its heartbeat is stale (reported once, until it is heard again)
  SteadyClock::time_point started{};
  std::string kill_reason;  ///< set when the launcher killed it (hung, never started)
};

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

std::map<std::string, std::string> launch_environment(const LaunchSpec& spec) {
  std::map<std::string, std::string> env = current_environment();
  if (spec.dds_config) env["CYCLONEDDS_URI"] = *spec.dds_config;
  if (spec.domain) env["ETHOARENA_DOMAIN"] = std::to_string(*spec.domain);
  return env;
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return fmt::format("exited with code {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return fmt::format("killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  return "ended";
}

}  // namespace

struct Launcher::State {
  State(LaunchSpec s, LaunchOptions o)
      : spec(std::move(s)),
        options(std::move(o)),
        wake(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK)),
        // Before the participant: DDS threads inherit the blocked SIGINT/SIGTERM.
        signals([this](int signo) {
          signalled = signo;
          const std::uint64_t one = 1;
          (void)!::write(wake.get(), &one, sizeof one);
        }),
        env(launch_environment(spec)) {
    if (!options.log) {
      default_log = true;
      options.log = [quiet = options.verbosity < 0](const std::string& line) {
        if (!quiet) std::fprintf(stderr, "%s\n", line.c_str());
      };
    }
    env[rt::kVerbosityEnv] = std::to_string(options.verbosity);
    if (options.watch_heartbeats) {
      participant.emplace(rt::DomainOptions{.domain_id = spec.domain, .config = spec.dds_config});
      monitor.emplace(*participant);
    }
    children.resize(spec.components.size());
    for (std::size_t i = 0; i < children.size(); ++i) {
      children[i].spec = &spec.components[i];
      any_wait = any_wait || spec.components[i].wait;
    }
    if (!options.log_dir.empty()) std::filesystem::create_directories(options.log_dir);
  }

  void log(const std::string& line) const { options.log(line); }
  // A failure is printed also when quiet (-q prints only results and errors).
  void log_failure(const std::string& line) const {
    options.log(line);
    if (default_log && options.verbosity < 0) std::fprintf(stderr, "%s\n", line.c_str());
  }

  Child& child(const std::string& name) {
    for (auto& c : children) {
      if (c.spec->qualified_name() == name) return c;
    }
    throw Error(ErrorCategory::kUsage, fmt::format("launch: no component '{}'", name));
  }

  void spawn(Child& c) {
    const ComponentSpec& s = *c.spec;
    std::vector<std::string> argv = s.wrapper;
    argv.insert(argv.end(), {s.binary_path.string(), "--name", s.name});
    if (!s.ns.empty()) argv.insert(argv.end(), {"--namespace", s.ns});
    argv.insert(argv.end(), s.args.begin(), s.args.end());
    for (const auto& p : s.params)
      argv.insert(argv.end(), {"--param", p.key + "=" + p.value});
    SpawnDef def{.argv = std::move(argv), .env = env};
    for (const auto& [k, v] : s.env)
      def.env[k] = v;
    // An ethoarena component dies with the launcher (runtime: PR_SET_PDEATHSIG), so nothing is
    // orphaned when the launcher itself is killed.
    def.env["ETHOARENA_LAUNCHER_PID"] = std::to_string(::getpid());
    if (!options.log_dir.empty()) def.output = options.log_dir / (s.name + ".log");
    def.append = c.starts > 0;
    def.own_process_group = true;  // the launcher decides when its children stop
    // A wrapper (`ip netns exec …`) is looked up in $PATH; a component binary is a resolved path.
    def.search_path = !s.wrapper.empty();
    try {
      c.pid = ethoarena::spawn(def);
    } catch (const Error& e) {
      throw Error(ErrorCategory::kRuntime, fmt::format("component '{}': {}", s.name, e.detail()));
    }
    c.pidfd = static_cast<int>(::syscall(SYS_pidfd_open, c.pid, 0));
    ++c.starts;
    c.running = true;
    c.done = false;
    c.seen_alive = false;
    c.seen_active = false;
    c.silent = false;
    c.kill_reason.clear();
    c.started = SteadyClock::now();
    log(fmt::format("launch: started '{}' (pid {}): {}", s.qualified_name(), c.pid,
                    s.binary_path.string()));
  }

  // Reaps `c` if it ended; returns its wait status.
  static std::optional<int> reap(Child& c, bool block) {
    int status = 0;
    const pid_t r = ::waitpid(c.pid, &status, block ? 0 : WNOHANG);
    if (r != c.pid) return std::nullopt;
    c.running = false;
    if (c.pidfd >= 0) ::close(c.pidfd);
    c.pidfd = -1;
    return status;
  }

  void fail(const Child& c, const std::string& why) {
    const std::string failure = fmt::format("component '{}' {}", c.spec->qualified_name(), why);
    failures.push_back(failure);
    if (failed.empty()) {
      failed = c.spec->qualified_name();
      failed_reason = why;
    }
    if (options.on_failure) options.on_failure(failure);
  }

  void handle_exit(Child& c, int status, std::vector<ComponentExit>& exits) {
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && c.kill_reason.empty();
    const std::string why = c.kill_reason.empty() ? describe_status(status) : c.kill_reason;
    const std::string name = c.spec->qualified_name();
    log(fmt::format("launch: '{}' {}", name, why));
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    const bool at_start = monitor && !c.seen_active && c.kill_reason.empty() && code > 0;
    exits.push_back(ComponentExit{name, ok, why, code, at_start});
    if (at_start && options.fail_on_start_error) {
      c.done = true;
      fail(c, fmt::format("{} at start", why));
      end(exit_code::kFailure, failed_reason);
      outcome->start_error_code = code;
      outcome->start_error = last_output_line(c);
      return;
    }
    const bool restart = c.spec->restart == RestartPolicy::kAlways ||
                         (c.spec->restart == RestartPolicy::kOnFailure && !ok);
    if (restart && c.restarts < c.spec->max_restarts) {
      ++c.restarts;
      spawn(c);
      log(fmt::format("launch: restarted '{}' ({}/{}) as pid {}", name, c.restarts,
                      c.spec->max_restarts, c.pid));
      return;
    }
    c.done = true;
    if (ok) return;
    fail(c, restart ? fmt::format("{} (gave up after {} restarts)", why, c.restarts) : why);
    if (!c.spec->required) {
      log(fmt::format("launch: '{}' failed but is not required: continuing", name));
      return;
    }
    end(exit_code::kFailure, failed_reason);
  }

  // The last non-empty line `c` printed (its log file's last 4 KiB); empty without a log_dir.
  std::string last_output_line(const Child& c) const {
    if (options.log_dir.empty()) return {};
    const int fd =
        ::open((options.log_dir / (c.spec->name + ".log")).c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return {};
    const Fd file(fd);
    const off_t size = ::lseek(fd, 0, SEEK_END);
    const off_t from = std::max<off_t>(0, size - 4096);
    std::string tail(static_cast<std::size_t>(size - from), '\0');
    const ssize_t n = ::pread(fd, tail.data(), tail.size(), from);
    tail.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r' || tail.back() == ' '))
      tail.pop_back();
    const auto nl = tail.rfind('\n');
    return nl == std::string::npos ? tail : tail.substr(nl + 1);
  }

  void end(int code, const std::string& reason) {
    if (outcome) return;
    outcome = LaunchResult{code, failed, reason, failures};
  }

  // Heartbeats: a running process whose heartbeat is dead — nothing for five of the periods it
  // announces (LivenessTracker's rule; DDS lease events only make it stale) — is hung; one that
  // never sent one within the startup timeout did not start properly. Either is killed and
  // handled as an exit. A stale one (paused, overloaded) is only logged: it may come back.
  void check_heartbeats() {
    if (!monitor) return;
    const auto now = SteadyClock::now();
    for (const auto& peer : monitor->snapshot()) {
      for (auto& c : children) {
        if (!c.running || peer.name != c.spec->qualified_name() ||
            peer.pid != static_cast<std::uint32_t>(c.pid))
          continue;
        if (peer.liveness == rt::Liveness::kAlive) {
          if (!c.seen_alive)
            log(fmt::format("launch: '{}' is alive ({})", c.spec->qualified_name(),
                            rt::to_string(peer.state)));
          if (c.silent) log(fmt::format("launch: '{}' is heard again", c.spec->qualified_name()));
          c.seen_alive = true;
          c.silent = false;
          if (peer.state == rt::LifecycleState::kActive) c.seen_active = true;
        } else if (peer.liveness == rt::Liveness::kStale && c.seen_alive && !c.silent) {
          log(fmt::format("launch: '{}' is silent (no heartbeat for {:.1f} s; hung after {:.1f} s)",
                          c.spec->qualified_name(), peer.age_s,
                          rt::LivenessTracker::Thresholds{}.dead_periods * peer.period_s));
          c.silent = true;
        } else if (peer.liveness == rt::Liveness::kDead && c.seen_alive && c.kill_reason.empty() &&
                   peer.state != rt::LifecycleState::kFinalized) {
          c.kill_reason = fmt::format(
              "heartbeat lost: none for {:.1f} s ({} periods of {:.1f} s) while the process "
              "runs: hung, killed",
              peer.age_s, rt::LivenessTracker::Thresholds{}.dead_periods, peer.period_s);
          ::kill(-c.pid, SIGKILL);
        }
      }
    }
    const auto startup = std::chrono::duration_cast<SteadyClock::duration>(
        std::chrono::duration<double>(spec.startup_timeout_s));
    for (auto& c : children) {
      if (c.running && !c.seen_alive && c.kill_reason.empty() && now - c.started > startup) {
        c.kill_reason =
            fmt::format("sent no heartbeat within {:.1f} s: killed", spec.startup_timeout_s);
        ::kill(-c.pid, SIGKILL);
      }
    }
  }

  void check_done() {
    if (outcome) return;
    const bool waits_done =
        any_wait && std::all_of(children.begin(), children.end(),
                                [](const Child& c) { return !c.spec->wait || c.done; });
    const bool all_done =
        std::all_of(children.begin(), children.end(), [](const Child& c) { return c.done; });
    if (waits_done || all_done) {
      log("launch: done");
      end(failures.empty() ? exit_code::kOk : exit_code::kFailure, "done");
    }
  }

  void stop_all() {
    for (auto& c : children) {
      if (c.running) ::kill(-c.pid, SIGTERM);
    }
    const auto deadline =
        SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                 std::chrono::duration<double>(spec.grace_period_s));
    for (auto& c : children) {
      while (c.running) {
        const auto left =
            std::chrono::duration_cast<milliseconds>(deadline - SteadyClock::now()).count();
        if (left <= 0) break;
        pollfd p{c.pidfd, POLLIN, 0};
        if (c.pidfd >= 0) (void)::poll(&p, 1, static_cast<int>(std::min<long>(left, 100)));
        if (const auto st = reap(c, false))
          log(fmt::format("launch: '{}' stopped ({})", c.spec->qualified_name(),
                          describe_status(*st)));
      }
    }
    for (auto& c : children) {
      if (!c.running) continue;
      log(fmt::format("launch: '{}' did not stop within {:.1f} s: SIGKILL",
                      c.spec->qualified_name(), spec.grace_period_s));
      ::kill(-c.pid, SIGKILL);
      (void)reap(c, true);
    }
  }

  LaunchSpec spec;
  LaunchOptions options;
  Fd wake;
  std::atomic<int> signalled{0};
  rt::SignalWatcher signals;
  std::map<std::string, std::string> env;
  std::optional<rt::Participant> participant;
  std::optional<rt::HeartbeatMonitor> monitor;
  std::vector<Child> children;
  bool any_wait = false;
  bool default_log = false;  ///< options.log is the launcher's own (stderr, by verbosity)
  bool started = false;
  std::vector<std::string> failures;
  std::string failed;
  std::string failed_reason;
  std::optional<LaunchResult> outcome;
};

Launcher::Launcher(LaunchSpec spec, LaunchOptions options)
    : state_(std::make_unique<State>(std::move(spec), std::move(options))) {}

Launcher::~Launcher() {
  try {
    stop();
  } catch (...) {
    // Destructors do not throw; stop() only logs.
  }
}

void Launcher::start() {
  state_->started = true;
  try {
    for (auto& c : state_->children) {
      if (!c.running) state_->spawn(c);
    }
  } catch (const Error&) {
    state_->stop_all();
    throw;
  }
}

void Launcher::start_component(const std::string& name) {
  Child& c = state_->child(name);
  if (c.running)
    throw Error(ErrorCategory::kUsage, fmt::format("launch: '{}' is already running", name));
  state_->spawn(c);
}

bool Launcher::kill(const std::string& name, int signal) {
  const Child& c = state_->child(name);
  return c.running && ::kill(c.pid, signal) == 0;
}

bool Launcher::running(const std::string& name) const {
  return state_->child(name).running;
}

std::vector<std::string> Launcher::running() const {
  std::vector<std::string> out;
  for (const auto& c : state_->children) {
    if (c.running) out.push_back(c.spec->qualified_name());
  }
  return out;
}

std::vector<ComponentExit> Launcher::supervise(milliseconds timeout) {
  State& s = *state_;
  std::vector<ComponentExit> exits;
  const auto deadline = SteadyClock::now() + timeout;
  while (!s.outcome) {
    std::vector<pollfd> fds{{s.wake.get(), POLLIN, 0}};
    for (const auto& c : s.children) {
      if (c.running && c.pidfd >= 0) fds.push_back({c.pidfd, POLLIN, 0});
    }
    // Exits and signals wake us at once; heartbeats are re-checked at least every 100 ms.
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - SteadyClock::now());
    (void)::poll(fds.data(), fds.size(),
                 static_cast<int>(std::clamp<milliseconds::rep>(left.count(), 0, 100)));
    if (s.signalled != 0) {
      s.log(fmt::format("launch: {} received: stopping all components", strsignal(s.signalled)));
      s.end(s.failures.empty() ? exit_code::kOk : exit_code::kFailure, "stopped by signal");
      s.outcome->signal = s.signalled;
      break;
    }
    for (auto& c : s.children) {
      if (!c.running) continue;
      if (const auto st = State::reap(c, false)) s.handle_exit(c, *st, exits);
      if (s.outcome) break;
    }
    if (!s.outcome) s.check_heartbeats();
    s.check_done();
    if (!exits.empty() || SteadyClock::now() >= deadline) break;
  }
  return exits;
}

const std::optional<LaunchResult>& Launcher::outcome() const noexcept {
  return state_->outcome;
}

LaunchResult Launcher::run(std::optional<milliseconds> time_limit) {
  State& s = *state_;
  // Once started, a component that ended stays ended: run() only supervises.
  if (!s.started) start();
  const auto deadline =
      time_limit ? SteadyClock::now() + *time_limit : SteadyClock::time_point::max();
  while (!s.outcome) {
    const auto now = SteadyClock::now();
    if (now >= deadline) {
      std::vector<std::string> still;
      for (const auto& c : s.children) {
        if (c.running) still.push_back(c.spec->qualified_name());
      }
      const std::string reason =
          fmt::format("time limit of {:.0f} s reached (still running: {})",
                      std::chrono::duration<double>(*time_limit).count(), fmt::join(still, ", "));
      s.failures.push_back(reason);
      if (s.options.on_failure) s.options.on_failure(reason);
      s.end(exit_code::kSoftware, reason);
      break;
    }
    (void)supervise(
        std::min(std::chrono::duration_cast<milliseconds>(deadline - now), milliseconds(1000)));
  }
  s.outcome->failures = s.failures;
  stop();
  for (const auto& f : s.outcome->failures)
    s.log_failure(fmt::format("launch: FAILED: {}", f));
  return *s.outcome;
}

void Launcher::stop() {
  state_->stop_all();
}

const std::vector<std::string>& Launcher::failures() const noexcept {
  return state_->failures;
}

const LaunchSpec& Launcher::spec() const noexcept {
  return state_->spec;
}

LaunchResult run_launch(const LaunchSpec& spec, const LaunchOptions& options) {
  Launcher launcher(spec, options);
  return launcher.run();
}

}  // namespace ethoarena::launch
