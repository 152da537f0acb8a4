#pragma once
// Child processes for integration and system tests: posix_spawn of a built binary with extra
// environment, stdout/stderr captured to files, waits with deadlines on a pidfd (no sleeps),
// SIGKILL on destruction.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace ethoarena::testing {

inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A scratch directory removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "ethoarena-test-XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct ExitStatus {
  bool exited = false;  ///< normal exit (else killed by a signal)
  int code = -1;        ///< exit code, or the signal number
};

class Process {
 public:
  /// Starts `argv[0]` (a path) with `env` added to (and overriding) the test's environment.
  /// With `terminal` (a pseudo-terminal's slave, pty.hpp) stdout and stderr go there instead of
  /// the log files, as in a user's shell.
  Process(std::vector<std::string> argv, const std::map<std::string, std::string>& env,
          const std::filesystem::path& log_dir, const std::string& label,
          const std::filesystem::path& terminal = {})
      : out_(log_dir / (label + ".out")), err_(log_dir / (label + ".err")) {
    std::map<std::string, std::string> merged;
    for (char** e = environ; *e != nullptr; ++e) {
      const std::string kv = *e;
      const auto eq = kv.find('=');
      if (eq != std::string::npos) merged[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    for (const auto& [k, v] : env)
      merged[k] = v;
    std::vector<std::string> env_strings;
    for (const auto& [k, v] : merged)
      env_strings.push_back(k + "=" + v);
    std::vector<char*> envp;
    for (auto& s : env_strings)
      envp.push_back(s.data());
    envp.push_back(nullptr);
    std::vector<char*> args;
    for (auto& a : argv)
      args.push_back(a.data());
    args.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (terminal.empty()) {
      posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
    } else {
      posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, terminal.c_str(), O_RDWR | O_NOCTTY,
                                       0);
      posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    }
    // Cyclone's sockets are not close-on-exec: without this every child held the test's DDS ports.
    posix_spawn_file_actions_addclosefrom_np(&actions, 3);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    // The test runner may have SIGINT/SIGTERM blocked or ignored: give children the defaults.
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attr, &none);
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    const int rc = posix_spawn(&pid_, args[0], &actions, &attr, args.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) throw std::runtime_error("posix_spawn " + argv[0] + ": " + std::to_string(rc));
    pidfd_ = static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0));
  }
  /// Starts `program args…` with the test's environment; output goes to `<log>.out` / `<log>.err`.
  Process(const std::string& program, std::vector<std::string> args, const std::filesystem::path& log)
      : Process(with_program(program, std::move(args)), {}, log.parent_path(), log.stem().string()) {}
  ~Process() {
    if (!status_) {
      ::kill(pid_, SIGKILL);
      (void)wait(std::chrono::seconds(10));
    }
    if (pidfd_ >= 0) ::close(pidfd_);
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  [[nodiscard]] pid_t pid() const { return pid_; }
  void signal(int signo) const {
    if (!status_) ::kill(pid_, signo);
  }

  /// True while the process has not ended.
  [[nodiscard]] bool running() { return !wait(std::chrono::milliseconds(0)).has_value(); }

  /// SIGTERM, then SIGKILL if it has not ended within `grace`. Returns the exit code if it exited
  /// normally (nullopt if a signal ended it).
  std::optional<int> stop(std::chrono::milliseconds grace = std::chrono::seconds(5)) {
    signal(SIGTERM);
    if (!wait(grace)) {
      signal(SIGKILL);
      (void)wait(std::chrono::seconds(10));
    }
    return exit_code();
  }

  /// SIGKILL and reap.
  void kill_hard() {
    signal(SIGKILL);
    (void)wait(std::chrono::seconds(10));
  }

  /// The exit code once the process has exited normally.
  [[nodiscard]] std::optional<int> exit_code() const {
    if (status_ && status_->exited) return status_->code;
    return std::nullopt;
  }

  /// Waits for the process to end; nullopt on timeout.
  std::optional<ExitStatus> wait(std::chrono::milliseconds timeout) {
    if (status_) return status_;
    if (pidfd_ >= 0) {
      pollfd p{pidfd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return std::nullopt;
    }
    int st = 0;
    if (::waitpid(pid_, &st, pidfd_ >= 0 ? 0 : WNOHANG) != pid_) return std::nullopt;
    ExitStatus s;
    s.exited = WIFEXITED(st);
    s.code = s.exited ? WEXITSTATUS(st) : WTERMSIG(st);
    status_ = s;
    return status_;
  }

  [[nodiscard]] std::string out() const { return ReadFile(out_); }
  [[nodiscard]] std::string err() const { return ReadFile(err_); }
  /// stdout followed by stderr, for failure messages.
  [[nodiscard]] std::string output() const { return out() + err(); }

 private:
  static std::vector<std::string> with_program(const std::string& program, std::vector<std::string> args) {
    args.insert(args.begin(), program);
    return args;
  }

  std::filesystem::path out_;
  std::filesystem::path err_;
  pid_t pid_ = -1;
  int pidfd_ = -1;
  std::optional<ExitStatus> status_;
};

inline std::string Bin(const std::string& name) {
  return std::string(ETHOARENA_BIN_DIR) + "/" + name;
}
inline std::string LoopbackUri() {
  return std::string("file://") + ETHOARENA_SOURCE_DIR + "/deploy/cyclonedds/loopback.xml";
}

}  // namespace ethoarena::testing
