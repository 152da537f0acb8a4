#include "ethoarena/launch/launcher.hpp"

#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/eventfd.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>

#include "ethoarena/runtime/heartbeat.hpp"
#include "ethoarena/runtime/signals.hpp"

extern char** environ;

namespace ethoarena::launch {
namespace {
using SteadyClock = std::chrono::steady_clock;
namespace rt = ethoarena::runtime;

struct Child {
  const ComponentSpec* spec = nullptr;
  pid_t pid = -1;
  int pidfd = -1;
  int restarts = 0;
  bool running = false;
  bool done = false;  ///< exited successfully and not restarted
  bool seen_alive = false;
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

std::vector<std::string> child_environment(const LaunchSpec& spec) {
  std::map<std::string, std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string kv = *e;
    const auto eq = kv.find('=');
    if (eq != std::string::npos) env[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  if (spec.dds_config) env["CYCLONEDDS_URI"] = *spec.dds_config;
  if (spec.domain) env["ETHOARENA_DOMAIN"] = std::to_string(*spec.domain);
  std::vector<std::string> out;
  for (const auto& [k, v] : env)
    out.push_back(k + "=" + v);
  return out;
}

void spawn(Child& c, const std::vector<std::string>& env_strings) {
  std::vector<std::string> argv{c.spec->binary_path.string(), "--name", c.spec->name};
  if (!c.spec->ns.empty()) argv.insert(argv.end(), {"--namespace", c.spec->ns});
  argv.insert(argv.end(), c.spec->args.begin(), c.spec->args.end());
  for (const auto& p : c.spec->params)
    argv.insert(argv.end(), {"--param", p.key + "=" + p.value});
  std::vector<char*> args;
  for (auto& a : argv)
    args.push_back(a.data());
  args.push_back(nullptr);
  std::vector<std::string> env_copy = env_strings;
  std::vector<char*> envp;
  for (auto& e : env_copy)
    envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setpgroup(&attr, 0);  // own process group: the launcher decides when it stops
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const int rc = posix_spawn(&c.pid, args[0], nullptr, &attr, args.data(), envp.data());
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    throw Error(ErrorCategory::kRuntime, fmt::format("component '{}': cannot start {}: {}",
                                                     c.spec->name, argv[0], std::strerror(rc)));
  }
  c.pidfd = static_cast<int>(::syscall(SYS_pidfd_open, c.pid, 0));
  c.running = true;
  c.done = false;
  c.seen_alive = false;
  c.kill_reason.clear();
  c.started = SteadyClock::now();
}

// Reaps `c` if it ended; returns its wait status.
std::optional<int> reap(Child& c, bool block) {
  int status = 0;
  const pid_t r = ::waitpid(c.pid, &status, block ? 0 : WNOHANG);
  if (r != c.pid) return std::nullopt;
  c.running = false;
  if (c.pidfd >= 0) ::close(c.pidfd);
  c.pidfd = -1;
  return status;
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return fmt::format("exited with code {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return fmt::format("killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  return "ended";
}

void stop_all(std::vector<Child>& children, double grace_s,
              const std::function<void(const std::string&)>& log) {
  for (auto& c : children) {
    if (c.running) ::kill(-c.pid, SIGTERM);
  }
  const auto deadline = SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                                 std::chrono::duration<double>(grace_s));
  for (auto& c : children) {
    while (c.running) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - SteadyClock::now())
              .count();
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
    log(fmt::format("launch: '{}' did not stop within {:.1f} s: SIGKILL", c.spec->qualified_name(),
                    grace_s));
    ::kill(-c.pid, SIGKILL);
    (void)reap(c, true);
  }
}

}  // namespace

LaunchResult run_launch(const LaunchSpec& spec,
                        const std::function<void(const std::string&)>& log_fn) {
  const auto log =
      log_fn ? log_fn : [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  const Fd wake(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK));
  std::atomic<int> signalled{0};
  rt::SignalWatcher signals([&](int signo) {
    signalled = signo;
    const std::uint64_t one = 1;
    (void)!::write(wake.get(), &one, sizeof one);
  });
  const rt::Participant participant(
      rt::DomainOptions{.domain_id = spec.domain, .config = spec.dds_config});
  rt::HeartbeatMonitor monitor(participant);
  const auto env = child_environment(spec);

  std::vector<Child> children(spec.components.size());
  LaunchResult result;
  bool any_wait = false;
  for (std::size_t i = 0; i < children.size(); ++i) {
    children[i].spec = &spec.components[i];
    any_wait = any_wait || spec.components[i].wait;
  }
  try {
    for (auto& c : children) {
      spawn(c, env);
      log(fmt::format("launch: started '{}' (pid {}): {}", c.spec->qualified_name(), c.pid,
                      c.spec->binary_path.string()));
    }
  } catch (const Error& e) {
    stop_all(children, spec.grace_period_s, log);
    throw;
  }
  const auto startup = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(spec.startup_timeout_s));

  for (;;) {
    std::vector<pollfd> fds{{wake.get(), POLLIN, 0}};
    for (const auto& c : children) {
      if (c.running && c.pidfd >= 0) fds.push_back({c.pidfd, POLLIN, 0});
    }
    // Exits and signals wake us at once; heartbeats are re-checked every 100 ms.
    (void)::poll(fds.data(), fds.size(), 100);
    if (signalled != 0) {
      log(fmt::format("launch: {} received: stopping all components", strsignal(signalled)));
      result = LaunchResult{0, "", "stopped by signal"};
      break;
    }
    bool failed = false;
    for (auto& c : children) {
      if (!c.running) continue;
      const auto st = reap(c, false);
      if (!st) continue;
      const bool ok = WIFEXITED(*st) && WEXITSTATUS(*st) == 0 && c.kill_reason.empty();
      const std::string why = c.kill_reason.empty() ? describe_status(*st) : c.kill_reason;
      log(fmt::format("launch: '{}' {}", c.spec->qualified_name(), why));
      const bool restart = c.spec->restart == RestartPolicy::kAlways ||
                           (c.spec->restart == RestartPolicy::kOnFailure && !ok);
      if (restart && c.restarts < c.spec->max_restarts) {
        ++c.restarts;
        spawn(c, env);
        log(fmt::format("launch: restarted '{}' ({}/{}) as pid {}", c.spec->qualified_name(),
                        c.restarts, c.spec->max_restarts, c.pid));
        continue;
      }
      if (!ok && !c.spec->required) {
        log(fmt::format("launch: '{}' failed but is not required: continuing",
                        c.spec->qualified_name()));
        c.done = true;
        continue;
      }
      if (!ok) {
        result = LaunchResult{
            1, c.spec->qualified_name(),
            restart ? fmt::format("{} (gave up after {} restarts)", why, c.restarts) : why};
        failed = true;
        break;
      }
      c.done = true;
    }
    if (failed) break;

    // Heartbeats: a running process whose heartbeat went dead is hung; one that never sent one
    // within the startup timeout did not start properly. Either is killed and handled as an exit.
    const auto now = SteadyClock::now();
    for (const auto& peer : monitor.snapshot()) {
      for (auto& c : children) {
        if (!c.running || peer.name != c.spec->qualified_name() ||
            peer.pid != static_cast<std::uint32_t>(c.pid))
          continue;
        if (peer.liveness == rt::Liveness::kAlive) {
          if (!c.seen_alive)
            log(fmt::format("launch: '{}' is alive ({})", c.spec->qualified_name(),
                            rt::to_string(peer.state)));
          c.seen_alive = true;
        } else if (peer.liveness == rt::Liveness::kDead && c.seen_alive && c.kill_reason.empty() &&
                   peer.state != rt::LifecycleState::kFinalized) {
          c.kill_reason = "heartbeat lost (process hung): killed";
          ::kill(-c.pid, SIGKILL);
        }
      }
    }
    for (auto& c : children) {
      if (c.running && !c.seen_alive && c.kill_reason.empty() && now - c.started > startup) {
        c.kill_reason =
            fmt::format("sent no heartbeat within {:.1f} s: killed", spec.startup_timeout_s);
        ::kill(-c.pid, SIGKILL);
      }
    }

    const bool waits_done =
        any_wait && std::all_of(children.begin(), children.end(),
                                [](const Child& c) { return !c.spec->wait || c.done; });
    const bool all_done =
        std::all_of(children.begin(), children.end(), [](const Child& c) { return c.done; });
    if (waits_done || all_done) {
      log("launch: done");
      result = LaunchResult{0, "", "done"};
      break;
    }
  }
  stop_all(children, spec.grace_period_s, log);
  if (result.exit_code != 0)
    log(fmt::format("launch: FAILED: component '{}' {}", result.failed, result.reason));
  return result;
}

}  // namespace ethoarena::launch
