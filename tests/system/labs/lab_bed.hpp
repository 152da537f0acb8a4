#pragma once
// The labs test bed (docs/labs.md, "The WAN test bed"): one network namespace per lab and one for
// the router, joined by ethoarena-wan-router (a TUN device `wan0` per lab, 10.78.0.N/24), with
// sockets opened inside any of them and control commands sent to the router. Needs root; tests
// skip when namespaces cannot be made. Named namespaces are global: callers hold
// /tmp/ethoarena-netns.lock (tests/system/labs/CMakeLists.txt runs them under flock).
#include <fcntl.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "ethoarena/testing/process.hpp"
#include "ethoarena/wan/router.hpp"

namespace ethoarena::testing {

inline bool shell(const std::string& command) {
  return std::system((command + " >/dev/null 2>&1").c_str()) == 0;
}

/// Runs `work` on a thread that entered the named network namespace `netns`; sockets it opens
/// stay in that namespace and can be used from any thread.
inline void in_netns(const std::string& netns, const std::function<void()>& work) {
  std::exception_ptr error;
  std::thread t([&] {
    try {
      const int fd = ::open(("/var/run/netns/" + netns).c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0) throw std::runtime_error("no network namespace " + netns);
      const int rc = ::setns(fd, CLONE_NEWNET);
      ::close(fd);
      if (rc != 0) throw std::runtime_error("cannot enter " + netns);
      work();
    } catch (...) {
      error = std::current_exception();
    }
  });
  t.join();
  if (error) std::rethrow_exception(error);
}

class LabBed {
 public:
  struct Lab {
    std::string name;
    std::string netns;
    std::string address;
  };

  /// Namespaces `<prefix>-router` and `<prefix>-<lab>` for each lab (lab i gets 10.78.0.(i+1)),
  /// the router started with `impairment` and `seed`, its control socket on `control_port`.
  LabBed(std::string prefix, const std::vector<std::string>& labs, const std::string& impairment,
         const std::filesystem::path& log_dir, int control_port = 7070, std::uint64_t seed = 1)
      : prefix_(std::move(prefix)), port_(control_port) {
    for (std::size_t i = 0; i < labs.size(); ++i)
      labs_.push_back({labs[i], prefix_ + "-" + labs[i], "10.78.0." + std::to_string(i + 1)});
    teardown();
    std::error_code ec;
    std::filesystem::create_directories(log_dir, ec);
    if (::geteuid() != 0) {
      error_ = "needs root (CAP_NET_ADMIN) to create network namespaces";
      return;
    }
    for (const auto& ns : namespaces()) {
      if (!shell("ip netns add " + ns) || !shell("ip -n " + ns + " link set lo up")) {
        error_ = "cannot create network namespace " + ns;
        return;
      }
    }
    std::vector<std::string> argv{"/usr/sbin/ip",
                                  "netns",
                                  "exec",
                                  prefix_ + "-router",
                                  Bin("ethoarena-wan-router"),
                                  "--control-port",
                                  std::to_string(port_),
                                  "--seed",
                                  std::to_string(seed)};
    if (!impairment.empty()) argv.insert(argv.end(), {"--impair", impairment});
    for (const auto& lab : labs_)
      argv.insert(argv.end(), {"--link", lab.name + ":" + lab.netns + ":" + lab.address + "/24"});
    router_.emplace(argv, std::map<std::string, std::string>{}, log_dir, prefix_ + "-router");
    if (!ctl("ping")) error_ = "the router does not answer: " + router_->output();
  }
  ~LabBed() {
    if (router_) (void)router_->stop(std::chrono::seconds(2));
    teardown();
  }
  LabBed(const LabBed&) = delete;
  LabBed& operator=(const LabBed&) = delete;

  [[nodiscard]] bool ok() const { return error_.empty(); }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] const std::vector<Lab>& labs() const { return labs_; }
  [[nodiscard]] const Lab& lab(const std::string& name) const {
    for (const auto& l : labs_)
      if (l.name == name) return l;
    throw std::out_of_range("no lab " + name);
  }
  [[nodiscard]] std::string router_netns() const { return prefix_ + "-router"; }
  /// The router's output so far (its counters are printed there when it stops).
  [[nodiscard]] std::string router_output() const { return router_ ? router_->output() : ""; }

  /// Sends a control command to the router (ping, stats, cut LAB, heal LAB, set LAB|* SPEC).
  std::optional<std::string> ctl(const std::string& command) {
    std::optional<std::string> reply;
    in_netns(router_netns(),
             [&] { reply = wan::control(port_, command, std::chrono::seconds(5)); });
    return reply;
  }

 private:
  [[nodiscard]] std::vector<std::string> namespaces() const {
    std::vector<std::string> all{prefix_ + "-router"};
    for (const auto& l : labs_)
      all.push_back(l.netns);
    return all;
  }
  void teardown() const {
    for (const auto& ns : namespaces())
      shell("ip netns del " + ns);
  }

  std::string prefix_;
  int port_;
  std::vector<Lab> labs_;
  std::optional<Process> router_;
  std::string error_;
};

}  // namespace ethoarena::testing
