#include "ethoarena/common/spawn.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <unistd.h>

#include <cstring>

#include "ethoarena/common/error.hpp"

extern char** environ;

namespace ethoarena {

namespace {

// posix_spawn's two attribute objects, destroyed whatever happens.
class SpawnAttributes {
 public:
  SpawnAttributes() {
    posix_spawn_file_actions_init(&actions_);
    posix_spawnattr_init(&attr_);
  }
  ~SpawnAttributes() {
    posix_spawnattr_destroy(&attr_);
    posix_spawn_file_actions_destroy(&actions_);
  }
  SpawnAttributes(const SpawnAttributes&) = delete;
  SpawnAttributes& operator=(const SpawnAttributes&) = delete;
  posix_spawn_file_actions_t* actions() { return &actions_; }
  posix_spawnattr_t* attr() { return &attr_; }

 private:
  posix_spawn_file_actions_t actions_{};
  posix_spawnattr_t attr_{};
};

void check(int rc, const char* what) {
  if (rc != 0) {
    throw Error(ErrorCategory::kRuntime,
                fmt::format("spawn: {} failed: {}", what, std::strerror(rc)));
  }
}

}  // namespace

std::map<std::string, std::string> current_environment() {
  std::map<std::string, std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string kv = *e;
    const auto eq = kv.find('=');
    if (eq != std::string::npos) env.emplace(kv.substr(0, eq), kv.substr(eq + 1));
  }
  return env;
}

pid_t spawn(const SpawnDef& def) {
  if (def.argv.empty() || def.argv.front().empty())
    throw Error(ErrorCategory::kUsage, "spawn: no program given");
  std::vector<std::string> argv = def.argv;  // posix_spawn takes char* const[]
  std::vector<char*> args;
  for (auto& a : argv)
    args.push_back(a.data());
  args.push_back(nullptr);
  std::vector<std::string> env_strings;
  for (const auto& [k, v] : def.env)
    env_strings.push_back(k + "=" + v);
  std::vector<char*> envp;
  for (auto& e : env_strings)
    envp.push_back(e.data());
  envp.push_back(nullptr);

  SpawnAttributes sa;
  // O_NOCTTY: a pseudo-terminal given as output must not become the child's controlling terminal.
  const int flags = O_WRONLY | O_CREAT | O_NOCTTY | (def.append ? O_APPEND : O_TRUNC);
  if (def.stdout_fd >= 0) {
    check(posix_spawn_file_actions_adddup2(sa.actions(), def.stdout_fd, STDOUT_FILENO), "dup2");
  } else if (!def.output.empty()) {
    check(posix_spawn_file_actions_addopen(sa.actions(), STDOUT_FILENO, def.output.c_str(), flags,
                                           0644),
          "open");
  }
  if (!def.error_output.empty()) {
    check(posix_spawn_file_actions_addopen(sa.actions(), STDERR_FILENO, def.error_output.c_str(),
                                           flags, 0644),
          "open");
  } else if (def.stdout_fd >= 0 || !def.output.empty()) {
    check(posix_spawn_file_actions_adddup2(sa.actions(), STDOUT_FILENO, STDERR_FILENO), "dup2");
  }
  check(posix_spawn_file_actions_addclosefrom_np(sa.actions(), STDERR_FILENO + 1), "closefrom");

  sigset_t none;
  sigemptyset(&none);
  check(posix_spawnattr_setsigmask(sa.attr(), &none), "sigmask");
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  check(posix_spawnattr_setsigdefault(sa.attr(), &defaults), "sigdefault");
  short spawn_flags = POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF;
  if (def.own_process_group) {
    check(posix_spawnattr_setpgroup(sa.attr(), 0), "setpgroup");
    spawn_flags |= POSIX_SPAWN_SETPGROUP;
  }
  check(posix_spawnattr_setflags(sa.attr(), spawn_flags), "setflags");

  pid_t pid = 0;
  const int rc =
      def.search_path
          ? posix_spawnp(&pid, args[0], sa.actions(), sa.attr(), args.data(), envp.data())
          : posix_spawn(&pid, args[0], sa.actions(), sa.attr(), args.data(), envp.data());
  if (rc != 0) {
    throw Error(ErrorCategory::kRuntime,
                fmt::format("cannot start {}: {}", def.argv.front(), std::strerror(rc)));
  }
  return pid;
}

}  // namespace ethoarena
