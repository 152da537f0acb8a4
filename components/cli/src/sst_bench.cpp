#include "ethoarena/cli/sst_bench.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

#include "ethoarena/cli/sst_distributed.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/common/spawn.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/waitset.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::cli {
namespace fs = std::filesystem;
namespace {
using Clock = std::chrono::steady_clock;

struct ChildResult {
  int status = 0;  ///< as from waitpid
  double wall_s = 0;
  double user_s = 0;  ///< CPU of the child and every descendant it reaped
  double sys_s = 0;
  long wakeups = 0;  ///< voluntary context switches (a thread blocked and was woken), same tree
};

// A child process; stdout and stderr go to `log`, `env` is added to this process's environment.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const fs::path& log,
        const std::vector<std::string>& env = {})
      : started_(Clock::now()) {
    SpawnDef def{.argv = argv, .env = current_environment(), .output = log};
    for (const auto& kv : env) {
      const auto eq = kv.find('=');
      def.env[kv.substr(0, eq)] = eq == std::string::npos ? std::string() : kv.substr(eq + 1);
    }
    pid_ = spawn(def);
    pidfd_ = static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0));
  }
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      (void)wait(std::chrono::seconds(10));
    }
    if (pidfd_ >= 0) ::close(pidfd_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  void signal(int sig) const {
    if (pid_ > 0) ::kill(pid_, sig);
  }
  /// Waits for the exit (nullopt when `limit` passed first).
  std::optional<ChildResult> wait(std::chrono::milliseconds limit) {
    if (pid_ <= 0) return std::nullopt;
    if (pidfd_ >= 0) {
      pollfd p{pidfd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(limit.count())) == 0) return std::nullopt;
    }
    int status = 0;
    rusage ru{};
    if (::wait4(pid_, &status, 0, &ru) != pid_) return std::nullopt;
    pid_ = 0;
    const auto secs = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
    return ChildResult{status, std::chrono::duration<double>(Clock::now() - started_).count(),
                       secs(ru.ru_utime), secs(ru.ru_stime), ru.ru_nvcsw};
  }

 private:
  pid_t pid_ = 0;
  int pidfd_ = -1;
  Clock::time_point started_;
};

ChildResult run_to_end(const std::vector<std::string>& argv, const fs::path& log,
                       std::chrono::seconds limit, const std::vector<std::string>& env = {}) {
  Child child(argv, log, env);
  auto r = child.wait(limit);
  if (!r)
    throw Error(ErrorCategory::kRuntime,
                fmt::format("{} ran past {} s (log: {})", argv[1], limit.count(), log.string()));
  if (!WIFEXITED(r->status) || WEXITSTATUS(r->status) != 0) {
    throw Error(ErrorCategory::kRuntime,
                fmt::format("`{}` failed (status {}); log: {}", fmt::join(argv, " "), r->status,
                            log.string()));
  }
  return *r;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string load_average() {
  std::string s = slurp("/proc/loadavg");
  std::istringstream in(s);
  std::string a, b, c;
  in >> a >> b >> c;
  return fmt::format("{} {} {}", a, b, c);
}

// The files of a report directory that must be equal byte for byte (as the tests compare them).
bool same_report(const fs::path& a, const fs::path& b, std::string* which) {
  for (const char* f :
       {"report.json", "report.txt", "timeline.csv", "plan_view.svg", "states.svg"}) {
    if (slurp(a / f) != slurp(b / f) || !fs::exists(a / f)) {
      *which = f;
      return false;
    }
  }
  return true;
}

struct ArenaDone {
  long steps = 0;
  long frames = 0;
  double wall_s = 0;
};
ArenaDone arena_done(const fs::path& out) {
  const std::string log = slurp(out / "logs" / "arena.log");
  static const std::regex re(R"(done: (\d+) steps, (\d+) frames in ([0-9.]+) s wall-clock)");
  std::smatch m;
  if (!std::regex_search(log, m, re)) {
    throw Error(ErrorCategory::kRuntime,
                fmt::format("no \"done:\" line in {}", (out / "logs" / "arena.log").string()));
  }
  return {std::stol(m[1]), std::stol(m[2]), std::stod(m[3])};
}

// UDP datagrams sent in this network namespace so far (/proc/net/snmp, "Udp: … OutDatagrams"): in
// the bench's private namespace (`unshare -n`) only the run's own traffic. Nullopt where
// unreadable.
std::optional<long> udp_out_datagrams() {
  std::istringstream in(slurp("/proc/net/snmp"));
  std::vector<std::string> names, values;
  for (std::string l; std::getline(in, l);) {
    if (l.rfind("Udp: ", 0) != 0) continue;
    std::istringstream words(l.substr(5));
    std::vector<std::string>& into = names.empty() ? names : values;
    for (std::string w; words >> w;)
      into.push_back(w);
    if (!values.empty()) break;
  }
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) {
    if (names[i] == "OutDatagrams") return std::stol(values[i]);
  }
  return std::nullopt;
}

std::string per_tick(std::optional<long> before, std::optional<long> after, double ticks) {
  if (!before || !after) return "n/a";
  return fmt::format("{:.1f}", double(*after - *before) / ticks);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * double(v.size())))];
}

struct Run {
  ChildResult child;
  ArenaDone arena;
};

std::vector<std::string> sst_run(const std::string& self, const SstBenchOptions& o,
                                 const fs::path& out, std::vector<std::string> extra) {
  std::vector<std::string> a = {
      self, "-q", "sst", "run", "--seed", std::to_string(o.seed), "--out", out.string(), "--force"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

int lockstep_part(const std::string& self, const SstBenchOptions& o, const fs::path& dir) {
  int failures = 0;
  std::vector<double> in_wall, dist_wall, ratios;
  std::printf(
      "\nLock-step, 14-minute standard test, frames off: `ethoarena sst run --inprocess --seed "
      "%llu` vs `ethoarena sst run --seed %llu --frame-rate 0 --domain %d`, alternating\n",
      static_cast<unsigned long long>(o.seed), static_cast<unsigned long long>(o.seed), o.domain);
  std::printf(
      "| pair | in-process wall | distributed wall | ratio | ticks | arena us/tick | "
      "CPU/tick user | CPU/tick sys | wake-ups/tick | datagrams/tick | reports "
      "|\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (int i = 1; i <= o.pairs; ++i) {
    const fs::path in = dir / fmt::format("inprocess-{}", i);
    const fs::path dist = dir / fmt::format("lockstep-{}", i);
    const ChildResult a =
        run_to_end(sst_run(self, o, in, {"--inprocess"}), dir / fmt::format("inprocess-{}.log", i),
                   std::chrono::seconds(120));
    const auto sent_before = udp_out_datagrams();
    const ChildResult b = run_to_end(
        sst_run(self, o, dist, {"--frame-rate", "0", "--domain", std::to_string(o.domain)}),
        dir / fmt::format("lockstep-{}.log", i), std::chrono::seconds(600));
    const auto sent_after = udp_out_datagrams();
    const ArenaDone done = arena_done(dist);
    std::string which;
    const bool same = same_report(in, dist, &which);
    if (!same) ++failures;
    const double ticks = std::max<double>(1, double(done.steps));
    in_wall.push_back(a.wall_s);
    dist_wall.push_back(b.wall_s);
    ratios.push_back(b.wall_s / a.wall_s);
    std::printf(
        "| %d | %.3f s | %.3f s | %.1fx | %ld | %.0f | %.0f us | %.0f us | %.1f | %s | %s |\n", i,
        a.wall_s, b.wall_s, b.wall_s / a.wall_s, done.steps, 1e6 * done.wall_s / ticks,
        1e6 * b.user_s / ticks, 1e6 * b.sys_s / ticks, double(b.wakeups) / ticks,
        per_tick(sent_before, sent_after, ticks).c_str(),
        same ? "identical" : ("DIFFER: " + which).c_str());
    std::fflush(stdout);
  }
  std::printf(
      "median: in-process %.3f s, distributed %.3f s, ratio %.1fx (target: distributed <= "
      "1.0 s and <= 6x)\n",
      median(in_wall), median(dist_wall), median(ratios));
  if (o.frame_pairs > 0) {
    std::printf("\nLock-step with one PNG frame per simulated second (`--frame-rate 1`)\n");
    std::printf(
        "| run | distributed wall | frames | arena us/tick | CPU/tick user | CPU/tick sys | "
        "report |\n|---:|---:|---:|---:|---:|---:|---|\n");
    for (int i = 1; i <= o.frame_pairs; ++i) {
      const fs::path dist = dir / fmt::format("frames-{}", i);
      const ChildResult b = run_to_end(
          sst_run(self, o, dist, {"--frame-rate", "1", "--domain", std::to_string(o.domain)}),
          dir / fmt::format("frames-{}.log", i), std::chrono::seconds(600));
      const ArenaDone done = arena_done(dist);
      std::string which;
      const bool same = same_report(dir / "inprocess-1", dist, &which);
      if (!same) ++failures;
      const double ticks = std::max<double>(1, double(done.steps));
      std::printf("| %d | %.3f s | %ld | %.0f | %.0f us | %.0f us | %s |\n", i, b.wall_s,
                  done.frames, 1e6 * done.wall_s / ticks, 1e6 * b.user_s / ticks,
                  1e6 * b.sys_s / ticks, same ? "identical" : ("DIFFER: " + which).c_str());
      std::fflush(stdout);
    }
    std::printf("(target: <= 1.5 s)\n");
  }
  return failures;
}

struct Latencies {
  std::vector<double> total;  // decision view written → command here, us
  std::vector<double> view_hop;
};

// Listens to a real-time run as one more participant for `seconds` after its first decision view.
Latencies probe_realtime(int domain, double seconds, Child& run) {
  runtime::DomainOptions d;
  d.domain_id = domain;
  const runtime::Participant participant(d);
  const runtime::Reader<sst_dds::WorldUpdate> world(participant, sst_dds::topics::world);
  const runtime::Reader<sst_dds::DogCommand> command(participant, sst_dds::topics::dog_command);
  runtime::WaitSet waitset(participant);
  waitset.attach_reader(world.handle(), 1);
  waitset.attach_reader(command.handle(), 2);
  std::map<std::uint64_t, dds_time_t> written;  // decision step → the arena's write
  Latencies out;
  auto end = Clock::now() + std::chrono::seconds(90);  // start-up: every component must be up
  bool started = false;
  while (Clock::now() < end) {
    (void)waitset.wait(std::chrono::milliseconds(200));
    for (const auto& s : world.take(16)) {
      if (!s.valid() || !s->has_decision) continue;
      if (!started) {
        started = true;
        end = Clock::now() +
              std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
      }
      written[s->decision.step] = s.info().source_timestamp;
      out.view_hop.push_back(double(dds_time() - s.info().source_timestamp) / 1000.0);
    }
    for (const auto& s : command.take(16)) {
      if (!s.valid()) continue;
      const dds_time_t now = dds_time();
      const auto it = written.find(s->step);
      if (it == written.end()) continue;
      out.total.push_back(double(now - it->second) / 1000.0);
      written.erase(written.begin(), std::next(it));
    }
    if (auto r = run.wait(std::chrono::milliseconds(0))) {
      throw Error(ErrorCategory::kRuntime,
                  fmt::format("the real-time run ended early (status {})", r->status));
    }
  }
  if (!started)
    throw Error(ErrorCategory::kRuntime, "the real-time run sent no decision view in 90 s");
  return out;
}

// ddsperf's per-second "50%" and "99%" columns, doubled: ddsperf prints half the round trip.
std::pair<std::vector<double>, std::vector<double>> ddsperf_round_trips(const SstBenchOptions& o,
                                                                        const fs::path& dir) {
  const std::string uri =
      "CYCLONEDDS_URI=" + runtime::effective_dds_config(runtime::DomainOptions{}).value_or("");
  const std::string domain = std::to_string(o.domain + 2);
  const int secs = std::max(3, static_cast<int>(o.realtime_seconds));  // one line per second
  Child pong({"/usr/bin/ddsperf", "-i", domain, "-D", std::to_string(secs + 10), "pong", "waitset"},
             dir / "ddsperf-pong.log", {uri});
  const ChildResult ping =
      run_to_end({"/usr/bin/ddsperf", "-i", domain, "-D", std::to_string(secs), "ping", "10Hz",
                  "size", "400", "waitset"},
                 dir / "ddsperf-ping.log", std::chrono::seconds(secs + 60), {uri});
  (void)ping;
  pong.signal(SIGTERM);
  (void)pong.wait(std::chrono::seconds(5));
  static const std::regex re(R"(size 400 .* 50% ([0-9.]+)us .* 99% ([0-9.]+)us)");
  std::vector<double> med, p99;
  std::ifstream in(dir / "ddsperf-ping.log");
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_search(l, m, re)) {
      med.push_back(2 * std::stod(m[1]));
      p99.push_back(2 * std::stod(m[2]));
    }
  }
  return {med, p99};
}

int realtime_part(const std::string& self, const SstBenchOptions& o, const fs::path& dir) {
  std::printf(
      "\nReal time (10 Hz), %.0f s: sense -> decide -> act = the arena's write of decision "
      "view k -> the dog brain's command for step k, taken by a probe participant in this "
      "process; ddsperf ping/pong 10 Hz, 400 B, waitset, same DDS config, right after\n",
      o.realtime_seconds);
  Latencies lat;
  {
    Child run(
        sst_run(self, o, dir / "realtime",
                {"--realtime", "--frame-rate", "0", "--domain", std::to_string(o.domain + 1)}),
        dir / "realtime.log");
    lat = probe_realtime(o.domain + 1, o.realtime_seconds, run);
    run.signal(SIGINT);  // the launcher stops every component
    (void)run.wait(std::chrono::seconds(30));
  }
  const auto [rt_med, rt_p99] = ddsperf_round_trips(o, dir);
  if (lat.total.empty() || rt_med.empty()) {
    std::printf("no samples (logs in %s)\n", dir.string().c_str());
    return 1;
  }
  const double m = quantile(lat.total, 0.5), p = quantile(lat.total, 0.99);
  const double dm = median(rt_med), dp = quantile(rt_p99, 0.99);
  std::printf("| path | samples | median | p99 |\n|---|---:|---:|---:|\n");
  std::printf("| sense -> decide -> act | %zu | %.0f us | %.0f us |\n", lat.total.size(), m, p);
  std::printf("| of which the view hop (arena -> probe) | %zu | %.0f us | %.0f us |\n",
              lat.view_hop.size(), quantile(lat.view_hop, 0.5), quantile(lat.view_hop, 0.99));
  std::printf(
      "| ddsperf round trip (2 x its one-way figure; per-second medians / 99%%) | %zu s | "
      "%.0f us | %.0f us |\n",
      rt_med.size(), dm, dp);
  std::printf(
      "ratio sense->act / ddsperf round trip: median %.2f (target <= 1.5), p99 %.2f (target "
      "<= 3)\n",
      m / dm, p / dp);
  return 0;
}

}  // namespace

int run_sst_bench(const SstBenchOptions& options) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error(ErrorCategory::kIo, "cannot read /proc/self/exe");
  const fs::path dir =
      options.work_dir.empty()
          ? fs::temp_directory_path() / fmt::format("ethoarena-sst-bench-{}", ::getpid())
          : options.work_dir;
  fs::create_directories(dir);
  std::printf(
      "sst bench: %u cores, load average %s (1/5/15 min) at the start, seed %llu, "
      "work dir %s\n",
      std::thread::hardware_concurrency(), load_average().c_str(),
      static_cast<unsigned long long>(options.seed), dir.string().c_str());
  std::printf(
      "wall = whole process, start to exit (the in-process run includes loading the rule "
      "bases); CPU/tick = user and system time of the distributed run's whole process tree "
      "(launcher + 6 components) / ticks; wake-ups/tick = its voluntary context switches / ticks; "
      "datagrams/tick = UDP datagrams sent in this network namespace during the run (start-up "
      "and discovery included) / ticks\n");
  int failures = 0;
  try {
    if (options.pairs > 0) failures += lockstep_part(self.string(), options, dir);
    if (options.realtime_seconds > 0) failures += realtime_part(self.string(), options, dir);
  } catch (const Error& e) {
    std::printf("bench failed: %s\n", e.what());
    ++failures;
  }
  std::printf("\nload average %s at the end\n", load_average().c_str());
  if (!options.keep && failures == 0) fs::remove_all(dir, ec);
  return failures == 0 ? 0 : 1;
}

}  // namespace ethoarena::cli
