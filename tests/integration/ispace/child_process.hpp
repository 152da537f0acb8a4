#pragma once
// A child process for integration tests: spawned with posix_spawn, output to a log file, terminated
// (SIGTERM, then SIGKILL after a deadline) when the object goes away.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace ethoarena::ispace_io::testing {

class ChildProcess {
 public:
  ChildProcess(const std::string& program, std::vector<std::string> args, std::filesystem::path log)
      : log_(std::move(log)) {
    args.insert(args.begin(), program);
    std::vector<char*> argv;
    for (std::string& a : args)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    const int rc = ::posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error("posix_spawn " + program + " failed");
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() { stop(); }

  void kill_hard() {
    if (pid_ > 0) ::kill(pid_, SIGKILL);
    reap(std::chrono::seconds(5));
  }

  /// SIGTERM and wait; SIGKILL if it does not end within `grace`. Returns the exit status if it
  /// exited.
  std::optional<int> stop(std::chrono::milliseconds grace = std::chrono::seconds(5)) {
    if (pid_ <= 0) return status_;
    ::kill(pid_, SIGTERM);
    if (!reap(grace)) {
      ::kill(pid_, SIGKILL);
      reap(std::chrono::seconds(5));
    }
    return status_;
  }

  [[nodiscard]] bool running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      record(status);
      return false;
    }
    return true;
  }

  [[nodiscard]] std::string output() const {
    std::ifstream in(log_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  void record(int status) {
    pid_ = -1;
    if (WIFEXITED(status)) status_ = WEXITSTATUS(status);
  }

  bool reap(std::chrono::milliseconds timeout) {
    // waitpid has no timeout: check it with WNOHANG against the deadline, in 1 ms steps.
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        record(status);
        return true;
      }
      if (r < 0) {
        pid_ = -1;
        return true;
      }
      sigset_t set;
      sigemptyset(&set);
      sigaddset(&set, SIGCHLD);
      const timespec tick{.tv_sec = 0, .tv_nsec = 1'000'000};
      (void)::sigtimedwait(&set, nullptr, &tick);
    }
    return false;
  }

  std::filesystem::path log_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

}  // namespace ethoarena::ispace_io::testing
