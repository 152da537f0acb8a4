#include "ethoarena/system/process_group.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "ethoarena/common/error.hpp"

extern char** environ;

namespace ethoarena::system {
namespace {

int pidfd_open(pid_t pid) {
  return static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
}

}  // namespace

std::string ProcessExit::describe() const {
  if (signalled)
    return fmt::format("{} killed by signal {} ({})", name, signal, ::strsignal(signal));
  return fmt::format("{} exited with code {}", name, code);
}

ProcessGroup::~ProcessGroup() {
  try {
    (void)stop_all();
  } catch (...) {
  }
}

void ProcessGroup::start(const ProcessSpec& spec) {
  std::vector<std::string> argv_text;
  if (!spec.netns.empty()) argv_text = {"ip", "netns", "exec", spec.netns};
  argv_text.push_back(spec.executable.string());
  argv_text.insert(argv_text.end(), spec.args.begin(), spec.args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text)
    argv.push_back(a.data());
  argv.push_back(nullptr);

  std::map<std::string, std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const auto eq = entry.find('=');
    if (eq != std::string::npos) env[entry.substr(0, eq)] = entry.substr(eq + 1);
  }
  for (const auto& [k, v] : spec.env)
    env[k] = v;
  std::vector<std::string> env_text;
  for (const auto& [k, v] : env)
    env_text.push_back(k + "=" + v);
  std::vector<char*> envp;
  for (auto& e : env_text)
    envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = spec.log.string();
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Children start with default signal handling and an empty mask, whatever the parent blocks.
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  sigset_t all;
  sigfillset(&all);
  posix_spawnattr_setsigdefault(&attr, &all);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const char* program = spec.netns.empty() ? argv_text.front().c_str() : "/usr/sbin/ip";
  const int rc = ::posix_spawn(&pid, program, &actions, &attr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    throw Error(ErrorCategory::kIo,
                fmt::format("cannot start {} ({}): {}", spec.name, program, std::strerror(rc)));
  }
  const int fd = pidfd_open(pid);
  if (fd < 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    throw Error(ErrorCategory::kIo,
                fmt::format("pidfd_open({}): {}", spec.name, std::strerror(errno)));
  }
  children_.push_back({spec.name, pid, fd});
}

ProcessExit ProcessGroup::reap(Child& child) {
  int status = 0;
  ProcessExit exit{child.name};
  if (::waitpid(child.pid, &status, 0) == child.pid) {
    if (WIFSIGNALED(status)) {
      exit.signalled = true;
      exit.signal = WTERMSIG(status);
      exit.code = 128 + exit.signal;
    } else {
      exit.code = WEXITSTATUS(status);
    }
  }
  ::close(child.pidfd);
  child.pidfd = -1;
  child.pid = -1;
  return exit;
}

std::optional<ProcessExit> ProcessGroup::wait_any(std::chrono::milliseconds timeout) {
  std::vector<pollfd> fds;
  std::vector<Child*> owners;
  for (auto& c : children_) {
    if (c.pidfd >= 0) {
      fds.push_back({c.pidfd, POLLIN, 0});
      owners.push_back(&c);
    }
  }
  if (fds.empty()) return std::nullopt;
  const int n = ::poll(fds.data(), fds.size(), static_cast<int>(timeout.count()));
  if (n <= 0) return std::nullopt;
  for (std::size_t i = 0; i < fds.size(); ++i) {
    if ((fds[i].revents & POLLIN) != 0) return reap(*owners[i]);
  }
  return std::nullopt;
}

bool ProcessGroup::kill(const std::string& name, int signal) {
  for (auto& c : children_) {
    if (c.name == name && c.pid > 0) return ::kill(c.pid, signal) == 0;
  }
  return false;
}

bool ProcessGroup::running(const std::string& name) const {
  return std::any_of(children_.begin(), children_.end(),
                     [&](const Child& c) { return c.name == name && c.pid > 0; });
}

std::vector<std::string> ProcessGroup::running() const {
  std::vector<std::string> out;
  for (const auto& c : children_) {
    if (c.pid > 0) out.push_back(c.name);
  }
  return out;
}

std::vector<ProcessExit> ProcessGroup::stop_all(std::chrono::milliseconds grace) {
  std::vector<ProcessExit> exits;
  for (auto& c : children_) {
    if (c.pid > 0) ::kill(c.pid, SIGTERM);
  }
  const auto deadline = std::chrono::steady_clock::now() + grace;
  while (!running().empty()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    if (auto e = wait_any(left)) exits.push_back(*e);
  }
  for (auto& c : children_) {
    if (c.pid > 0) {
      ::kill(c.pid, SIGKILL);
      exits.push_back(reap(c));
    }
  }
  return exits;
}

}  // namespace ethoarena::system
