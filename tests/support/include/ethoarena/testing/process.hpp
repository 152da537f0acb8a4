#pragma once
// Child processes for integration and system tests: a built binary started (common/spawn.hpp) with
// extra environment, stdout/stderr captured to files, waits with deadlines on a pidfd (no sleeps),
// SIGKILL on destruction.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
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

#include "ethoarena/common/spawn.hpp"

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
    SpawnDef def{.argv = std::move(argv), .env = current_environment()};
    for (const auto& [k, v] : env)
      def.env[k] = v;
    if (terminal.empty()) {
      def.output = out_;
      def.error_output = err_;
    } else {
      def.output = terminal;  // stdout and stderr, as in a user's shell
    }
    pid_ = spawn(def);
    pidfd_ = static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0));
  }
  /// Starts `program args…` with the test's environment; output goes to `<log>.out` / `<log>.err`.
  Process(const std::string& program, std::vector<std::string> args,
          const std::filesystem::path& log)
      : Process(with_program(program, std::move(args)), {}, log.parent_path(),
                log.stem().string()) {}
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
  static std::vector<std::string> with_program(const std::string& program,
                                               std::vector<std::string> args) {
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
