// Registration of `ethoarena record|replay` (see cli_context.hpp), and the distributed path of
// `ethoarena sst run`: a launch of deploy/launch/sst.yaml (on components/framework/launch).
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli_context.hpp"
#include "ethoarena/cli/sst_distributed.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/recording/format.hpp"
#include "ethoarena/recording/recordable.hpp"
#include "ethoarena/recording/recorder.hpp"
#include "ethoarena/recording/replayer.hpp"
#include "ethoarena/runtime/introspection.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/signals.hpp"
#include "ethoarena/sst/scenario.hpp"

namespace ethoarena::cli {
namespace {
bool fs_exists(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::exists(p, ec) && !ec;
}
// "sst: episode 3 (dog + stranger), 245 s of 840 s simulated, about 595 s left": the simulated
// time of a real-time run is its wall-clock time since the start.
std::string progress_line(const sst::Scenario& scenario, double elapsed) {
  const double t = std::min(elapsed, scenario.duration());
  const int episode = scenario.episode_at(t);
  std::string label;
  for (const auto& e : scenario.episodes()) {
    if (e.number == episode) label = e.label;
  }
  return fmt::format("sst: episode {}{}, {:.0f} s of {:.0f} s simulated, about {:.0f} s left   ",
                     episode, label.empty() ? "" : " (" + label + ")", t, scenario.duration(),
                     scenario.duration() - t);
}
// "replay: pass 2: 12.3 s of 30.0 s recorded, 345 of 1000 samples (34 %)".
std::string replay_progress_line(std::uint64_t pass, const recording::ReplayProgress& p) {
  return fmt::format(
      "replay: pass {}: {:.1f} s of {:.1f} s recorded, {} of {} samples ({:.0f} %)", pass, p.at_s,
      p.total_s, p.done, p.total,
      p.total > 0 ? 100.0 * static_cast<double>(p.done) / static_cast<double>(p.total) : 100.0);
}
}  // namespace

int run_sst_distributed(const DistributedSstRequest& request, Context& context) {
  cli::DistributedSstOptions o;
  o.scene = request.scene;
  // The whole output (report, frames, logs) is built in a staging directory and replaces `out`
  // only when the run wrote its report (docs/safety.md, "Output directories").
  StagedOutputDir staged(request.out, request.output);
  o.out = staged.staging_dir();
  o.realtime = request.realtime;
  o.frame_rate = request.frame_rate;
  o.frames = request.frame_rate > 0;
  o.console = request.console;
  o.console_tokens = request.console_tokens;
  if (!o.console.empty() && !context.quiet()) {
    // The console logs its exact URL (logs/console.log, and with -v); this is where to point a
    // browser.
    std::fprintf(stderr, "sst: operator console at http://%s/%s\n", o.console.c_str(),
                 o.console_tokens.empty() ? "" : "?token=<your token>");
  }
  // --domain, else $ETHOARENA_DOMAIN, else a private domain per run (200–231).
  o.domain = cli::sst_run_domain(request.domain);
  o.quiet = context.quiet();
  o.verbose = context.verbose();
  // Progress of a real-time run (it lasts as long as the scenario): on a terminal, one line
  // rewritten in place; elsewhere only with -v, a line every 10 s; never with -q.
  const bool tty = ::isatty(STDERR_FILENO) == 1;
  if (request.realtime && !context.quiet() && (tty || context.verbose())) {
    o.progress = [scenario = sst::Scenario::load(request.scene.scenario), tty,
                  last = -10.0](double elapsed) mutable {
      if (!tty && elapsed - last < 10) return;
      last = elapsed;
      std::fprintf(stderr, "%s%s", progress_line(scenario, elapsed).c_str(), tty ? "\r" : "\n");
    };
  }
  if (!context.quiet()) {
    std::fprintf(stderr, "sst: distributed %s run on DDS domain %d (launch file %s)\n",
                 o.realtime ? "real-time" : "lock-step", o.domain,
                 cli::default_launch_file().c_str());
  }
  // Failures are printed as they happen (unless -q); every launcher event is in DIR/logs/.
  const auto result = cli::run_distributed_sst(o);
  if (o.progress && tty) std::fputs("\n", stderr);
  // A failed run leaves its logs in OUT/logs (and no report): committed like a report, so
  // nothing hidden is left behind and a previous output is replaced only as the policy allows.
  if (result.report || fs_exists(staged.staging_dir() / "logs")) staged.commit();
  const std::filesystem::path out = staged.final_dir();
  if (result.report && !context.quiet()) {
    std::fputs(read_file(out / "report.txt").c_str(), stdout);
    std::printf(
        "\nwrote %s/{report.json,report.txt,timeline.csv,plan_view.svg,states.svg,"
        "time_budget.svg}\n",
        out.c_str());
    if (std::filesystem::exists(out / "frames"))
      std::printf("frames %s/frames/ (PNG), ", out.c_str());
    std::printf("component logs %s/logs/\n", out.c_str());
    std::printf("distributed run took %.1f s wall-clock\n", result.wall_s);
  }
  if (!result.report && !context.quiet() && fs_exists(out / "logs"))
    std::fprintf(stderr, "sst: component logs in %s/logs/\n", out.c_str());
  if (result.exit_code == exit_code::kFailure && !context.quiet()) {
    std::fprintf(stderr, "sst: the run completed with %zu component failure(s) (exit code 1)\n",
                 result.failures.size());
  }
  return result.exit_code;
}

namespace {
// `record --all`: the recordable topics with a writer on the domain (discovery for `window_s`);
// the others seen are named, not recorded.
std::vector<std::string> recordable_topics_seen(const runtime::Participant& participant,
                                                double window_s, const Context& context) {
  const auto endpoints = runtime::summarize(
      runtime::discover_endpoints(participant, std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                   std::chrono::duration<double>(window_s))));
  const auto table = recording::recordable_topic_table();
  std::vector<std::string> topics;
  std::vector<std::string> other;
  for (const auto& t : endpoints) {
    if (t.writers == 0) continue;
    const bool known = std::any_of(table.begin(), table.end(), [&](const auto& k) {
      return t.topic == k.name && t.type == k.descriptor->m_typename;
    });
    (known ? topics : other).push_back(t.topic);
  }
  if (!other.empty() && !context.quiet())
    std::fprintf(stderr, "record: not recordable here (unknown topic or type): %s\n",
                 fmt::format("{}", fmt::join(other, ", ")).c_str());
  return topics;
}

// The recording's path is checked before anything joins DDS (and before --all's discovery), so a
// path that cannot be written fails at once (exit 74; an existing file without --force: 2).
void check_record_path(const std::filesystem::path& out, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::symlink_status(out, ec);
  if (!ec && fs::exists(status)) {
    if (fs::is_directory(status))
      throw Error(ErrorCategory::kUsage, SourceLocation{out.string()},
                  "is a directory, not a recording file");
    if (!force)
      throw Error(ErrorCategory::kUsage, SourceLocation{out.string()},
                  "exists (use --force to replace it)");
  }
  const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  if (!fs::is_directory(parent, ec))
    throw Error(ErrorCategory::kIo, SourceLocation{out.string()},
                fmt::format("cannot be written: directory '{}' does not exist", parent.string()));
  if (::access(parent.c_str(), W_OK) != 0)
    throw Error(ErrorCategory::kIo, SourceLocation{out.string()},
                fmt::format("cannot be written: directory '{}': {}", parent.string(),
                            std::strerror(errno)));
}

// `bag info FILE`: what a recording holds (as `ros2 bag info`).
void bag_info(const std::string& file, bool json) {
  const recording::Recording r = recording::read_recording(file, recording::ReadMode::kRecover);
  const auto counts = recording::topic_counts(r);
  std::int64_t first = 0, last = 0;
  for (const auto& c : counts) {
    if (c.samples == 0) continue;
    first = first == 0 ? c.first_ns : std::min(first, c.first_ns);
    last = std::max(last, c.last_ns);
  }
  const double duration = static_cast<double>(last - first) / 1e9;
  if (json) {
    nlohmann::json j{{"file", file},
                     {"complete", r.report.complete},
                     {"domain", r.domain_id},
                     {"duration_s", duration},
                     {"samples", r.samples.size()}};
    j["topics"] = nlohmann::json::array();
    for (const auto& c : counts)
      j["topics"].push_back({{"topic", c.name}, {"type", c.type_name}, {"count", c.samples}});
    if (!r.report.complete) j["problem"] = r.report.problem;
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("File:      %s%s\n", file.c_str(), r.report.complete ? "" : " (incomplete)");
  std::printf("Duration:  %.3f s\nDomain:    %d\nSamples:   %zu\nTopics:    %zu\n", duration,
              r.domain_id, r.samples.size(), counts.size());
  std::size_t w = 5;
  for (const auto& c : counts)
    w = std::max(w, c.name.size());
  for (const auto& c : counts)
    std::printf("  %-*s  %8llu  %s\n", static_cast<int>(w), c.name.c_str(),
                static_cast<unsigned long long>(c.samples), c.type_name.c_str());
  if (!r.report.complete) std::printf("Problem:   %s\n", r.report.problem.c_str());
}
}  // namespace

void add_system_commands(CLI::App& app, Context& context) {
  struct RecordArgs {
    std::vector<std::string> topics;
    bool all = false;
    double discovery_s = 1.5;
    std::string out;
    double duration = 0;
    int domain = -1;
    bool force = false;
  };
  auto rec = std::make_shared<RecordArgs>();
  auto* record =
      app.add_subcommand("record", "Record DDS topics (type, QoS, source timestamps) to a file");
  auto* topic_opt = record->add_option("--topic,-t", rec->topics, "Topic to record (repeatable)");
  auto* all_opt =
      record->add_flag("-a,--all", rec->all,
                       "Record every recordable topic seen on the domain (in --discovery seconds)");
  topic_opt->excludes(all_opt);
  record
      ->add_option("--discovery", rec->discovery_s,
                   "With --all: seconds to look for topics before recording starts")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 600.0));
  record->add_option("--out,-o", rec->out, "Recording file")->required();
  record->add_option("--duration", rec->duration, "Seconds to record (0: until SIGINT/SIGTERM)");
  record->add_option("--domain", rec->domain, "DDS domain (default: $ETHOARENA_DOMAIN)");
  record->add_flag("--force", rec->force, "Replace an existing --out file (refused otherwise)");
  record->footer(
      "The file is written as the recording goes (a chunk every 256 samples or 1 s of data, "
      "whichever comes first) and completed when it ends (after --duration, or on "
      "SIGINT/SIGTERM); a killed recorder leaves a file that replays up to its last chunk.");
  record->callback([rec, &context] {
    check_record_path(rec->out, rec->force);
    // First, before DDS starts its threads: they inherit the blocked SIGINT/SIGTERM.
    runtime::SignalWatcher signals{nullptr};
    runtime::DomainOptions d;
    if (rec->domain >= 0) d.domain_id = rec->domain;
    const runtime::Participant participant(d);
    if (rec->topics.empty() && !rec->all)
      throw Error(ErrorCategory::kUsage, "record: name --topic (repeatable) or --all");
    if (rec->all) {
      rec->topics = recordable_topics_seen(participant, rec->discovery_s, context);
      if (rec->topics.empty()) {
        std::fprintf(stderr,
                     "record --all: no recordable topic with a writer seen in %g s on "
                     "domain %u\n",
                     rec->discovery_s, participant.domain_id());
        context.exit_code = exit_code::kFailure;
        return;
      }
    }
    recording::Recorder recorder(participant, rec->topics);
    signals.set_callback([&recorder](int) { recorder.request_stop(); });
    if (signals.received() != 0) recorder.request_stop();
    if (!context.quiet()) {
      // On stderr, and only now: from here on SIGINT/SIGTERM end the recording cleanly.
      std::fprintf(stderr, "record: %zu topic(s) on domain %u to %s (%s)\n", rec->topics.size(),
                   participant.domain_id(), rec->out.c_str(),
                   rec->duration > 0 ? fmt::format("for {} s", rec->duration).c_str()
                                     : "until SIGINT/SIGTERM");
    }
    const auto deadline = rec->duration > 0
                              ? std::chrono::steady_clock::now() +
                                    std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::duration<double>(rec->duration))
                              : std::chrono::steady_clock::time_point::max();
    recording::RecordOptions options;
    options.writer.replace = rec->force;
    if (context.verbose()) {
      options.on_flush = [out = rec->out](std::uint64_t flushed) {
        std::fprintf(stderr, "record: flushed %llu samples to %s\n",
                     static_cast<unsigned long long>(flushed), out.c_str());
      };
    }
    const auto n = recorder.record(rec->out, deadline, options);
    signals.set_callback(nullptr);
    if (!context.quiet())
      std::printf("recorded %llu samples to %s\n", static_cast<unsigned long long>(n),
                  rec->out.c_str());
    context.exit_code = exit_code::kOk;
  });

  auto* bag = app.add_subcommand("bag", "Inspect recordings (`ethoarena record` files)");
  bag->require_subcommand(1);
  {
    auto* info = bag->add_subcommand("info", "Duration, topics, types and sample counts of a file");
    auto file = std::make_shared<std::string>();
    auto json = std::make_shared<bool>(false);
    info->add_option("file", *file, "Recording file")->required();
    info->add_flag("--json", *json, "Machine-readable output");
    info->callback([file, json, &context] {
      bag_info(*file, *json);
      context.exit_code = exit_code::kOk;
    });
  }

  struct ReplayArgs {
    std::vector<std::string> topics;
    bool loop = false;
    std::string file;
    recording::ReplayOptions options;
    double step_timeout = 10;
    double max_gap = 10;
    int domain = -1;
  };
  auto rep = std::make_shared<ReplayArgs>();
  auto* replay = app.add_subcommand(
      "replay", "Replay a recording at its original pace (or --rate times it), or in lock-step");
  replay->add_option("file", rep->file, "Recording file")->required();
  replay->add_option("--rate", rep->options.rate,
                     "Pace factor (2 = twice as fast, 0 = as fast as possible)");
  replay->add_flag("--lockstep", rep->options.lockstep,
                   "Be the lock-step clock: re-issue the recorded ticks, each after the replay's "
                   "clients acknowledged the previous one (needs ethoarena/clock/tick and "
                   "ethoarena/clock/ack in the recording)");
  replay->add_option("--wait-for", rep->options.wait_for,
                     "With --lockstep: a client (component name) to wait for before the first "
                     "tick (repeatable)");
  replay
      ->add_option("--step-timeout", rep->step_timeout,
                   "With --lockstep: seconds to wait for the acks of one tick")
      ->capture_default_str();
  replay
      ->add_option("--max-gap", rep->max_gap,
                   "Real time: seconds a gap between two recorded samples lasts at most in the "
                   "replay (longer ones are shortened to it, with a message)")
      ->capture_default_str();
  replay->add_option("--domain", rep->domain, "DDS domain (default: $ETHOARENA_DOMAIN)");
  replay->add_option("--topics", rep->topics, "Replay only these topics (repeatable)");
  replay->add_flag("--loop", rep->loop, "Replay again from the start when done, until Ctrl-C");
  replay->footer(
      "A recording cut short (a killed recorder) or damaged is replayed up to its last good chunk; "
      "replay says how much it recovered.");
  replay->callback([rep, &context] {
    if (!std::isfinite(rep->options.rate) || rep->options.rate < 0)
      throw Error(ErrorCategory::kUsage, "replay: --rate must be a finite number >= 0");
    if (!std::isfinite(rep->max_gap) || rep->max_gap <= 0 || rep->max_gap > 86400)
      throw Error(ErrorCategory::kUsage, "replay: --max-gap must be in (0, 86400] seconds");
    if (!std::isfinite(rep->step_timeout) || rep->step_timeout <= 0 || rep->step_timeout > 86400)
      throw Error(ErrorCategory::kUsage, "replay: --step-timeout must be in (0, 86400] seconds");
    // Checked before anything is sent; an incomplete file is replayed up to its last good chunk.
    recording::Recording recording =
        recording::read_recording(rep->file, recording::ReadMode::kRecover);
    if (!rep->topics.empty()) recording = recording::select_topics(recording, rep->topics);
    if (!recording.report.complete || context.verbose())
      std::fprintf(stderr, "replay: %s: %s\n", rep->file.c_str(),
                   recording::describe(recording).c_str());
    const auto max_gap = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(rep->max_gap));
    if (!rep->options.lockstep) {
      const auto gaps = recording::long_gaps(recording, max_gap);
      if (!gaps.empty()) {
        std::fprintf(stderr,
                     "replay: %s: %zu gap(s) between samples longer than --max-gap %g s are "
                     "replayed as %g s (the first before sample %zu, %.3g s after the one before "
                     "it)\n",
                     rep->file.c_str(), gaps.size(), rep->max_gap, rep->max_gap,
                     gaps.front().sample, static_cast<double>(gaps.front().gap_ns) / 1e9);
      }
    }
    runtime::DomainOptions d;
    if (rep->domain >= 0) d.domain_id = rep->domain;
    const runtime::Participant participant(d);
    recording::Replayer replayer(participant, recording);
    auto options = rep->options;
    options.step_timeout = std::chrono::milliseconds(static_cast<long>(rep->step_timeout * 1000));
    options.max_gap = max_gap;
    // Progress within a pass: on a terminal one line rewritten in place (at most 10 a second);
    // elsewhere only with -v, a line every 10 s; never with -q.
    const bool tty = ::isatty(STDERR_FILENO) == 1;
    std::uint64_t pass = 1;
    if (!context.quiet() && (tty || context.verbose())) {
      options.progress = [&pass, tty, period = tty ? 0.1 : 10.0,
                          last = std::chrono::steady_clock::time_point{}](
                             const recording::ReplayProgress& p) mutable {
        const auto now = std::chrono::steady_clock::now();
        if (p.done < p.total && now - last < std::chrono::duration<double>(period)) return;
        last = now;
        std::fprintf(stderr, "%s%s", replay_progress_line(pass, p).c_str(),
                     tty ? "\033[K\r" : "\n");
      };
    }
    // A line that follows the progress line replaces it.
    const char* clear = options.progress && tty ? "\r\033[K" : "";
    auto stats = replayer.run(options);
    // --loop: pass after pass (Ctrl-C ends it), each pass reported as it ends.
    while (rep->loop) {
      ++pass;
      if (!context.quiet())
        std::fprintf(stderr, "%sreplay: pass %llu done (%llu samples); starting pass %llu\n", clear,
                     static_cast<unsigned long long>(pass - 1),
                     static_cast<unsigned long long>(stats.written),
                     static_cast<unsigned long long>(pass));
      stats = replayer.run(options);
    }
    if (options.progress && tty) std::fputs(clear, stderr);
    if (!context.quiet()) {
      std::printf("replayed %llu samples, %llu disposes, %llu unregisters",
                  static_cast<unsigned long long>(stats.written),
                  static_cast<unsigned long long>(stats.disposed),
                  static_cast<unsigned long long>(stats.unregistered));
      if (options.lockstep)
        std::printf(", %llu lock-step ticks", static_cast<unsigned long long>(stats.ticks));
      std::printf(" from %s\n", rep->file.c_str());
      if (stats.skipped > 0)
        std::printf("skipped %llu state changes of instances not in the recording\n",
                    static_cast<unsigned long long>(stats.skipped));
    }
    context.exit_code = exit_code::kOk;
  });
}

}  // namespace ethoarena::cli
