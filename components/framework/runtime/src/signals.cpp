#include "ethoarena/runtime/signals.hpp"

#include <poll.h>
#include <pthread.h>
#include <sys/eventfd.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <system_error>

namespace ethoarena::runtime {

struct SignalWatcher::State {
  int signal_fd = -1;
  int stop_fd = -1;
  std::mutex mutex;
  std::function<void(int)> callback;
  std::atomic<int> received{0};
  ~State() {
    if (signal_fd >= 0) ::close(signal_fd);
    if (stop_fd >= 0) ::close(stop_fd);
  }
};

SignalWatcher::SignalWatcher(std::function<void(int)> on_signal)
    : state_(std::make_shared<State>()) {
  state_->callback = std::move(on_signal);
  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  if (const int rc = pthread_sigmask(SIG_BLOCK, &mask, &previous_mask_); rc != 0) {
    throw std::system_error(rc, std::generic_category(), "pthread_sigmask");
  }
  state_->signal_fd = ::signalfd(-1, &mask, SFD_CLOEXEC);
  state_->stop_fd = ::eventfd(0, EFD_CLOEXEC);
  if (state_->signal_fd < 0 || state_->stop_fd < 0) {
    pthread_sigmask(SIG_SETMASK, &previous_mask_, nullptr);
    throw std::system_error(errno, std::generic_category(), "signalfd/eventfd");
  }
  thread_ = std::thread([state = state_] {
    pollfd fds[2] = {{state->signal_fd, POLLIN, 0}, {state->stop_fd, POLLIN, 0}};
    for (;;) {
      if (::poll(fds, 2, -1) < 0) {
        if (errno == EINTR) continue;
        return;
      }
      if (fds[1].revents != 0) return;
      if (fds[0].revents != 0) {
        signalfd_siginfo info{};
        if (::read(state->signal_fd, &info, sizeof info) != static_cast<ssize_t>(sizeof info))
          continue;
        const int signo = static_cast<int>(info.ssi_signo);
        int expected = 0;
        state->received.compare_exchange_strong(expected, signo);
        const std::lock_guard lock(state->mutex);
        if (state->callback) state->callback(signo);
      }
    }
  });
}

SignalWatcher::~SignalWatcher() {
  const std::uint64_t one = 1;
  (void)!::write(state_->stop_fd, &one, sizeof one);
  if (thread_.joinable()) thread_.join();
  // Unblocking with a signal pending would run its default action (termination) after a clean stop.
  sigset_t pending;
  sigemptyset(&pending);
  if (sigpending(&pending) == 0 && !sigismember(&pending, SIGINT) &&
      !sigismember(&pending, SIGTERM)) {
    pthread_sigmask(SIG_SETMASK, &previous_mask_, nullptr);
  }
}

void SignalWatcher::set_callback(std::function<void(int)> on_signal) {
  const std::lock_guard lock(state_->mutex);
  state_->callback = std::move(on_signal);
}

int SignalWatcher::received() const noexcept {
  return state_->received.load();
}

}  // namespace ethoarena::runtime
