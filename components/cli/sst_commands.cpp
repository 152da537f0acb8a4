// `ethoarena sst run|sweep`: the Strange Situation Test (core/sst). The run logic lives in
// core/sst (InProcessRun, run_sweep, write_report); this file only maps the command line onto it.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli_context.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/sst/in_process_run.hpp"
#include "ethoarena/sst/report.hpp"

namespace ethoarena::cli {
namespace {

void add_inputs(CLI::App& cmd, sst::SceneInputs& in) {
  cmd.add_option("--scenario", in.scenario,
                 "Scenario script (default: <scenes>/sst/standard.scenario)");
  cmd.add_option("--profile", in.profile,
                 "Dog profile (default: <scenes>/sst/profiles/typical.profile)");
  cmd.add_option("--model", in.model, "Dog model file (default: <scenes>/sst/dog.model)");
  cmd.add_option("--room", in.room,
                 "Room geometry: size, door, chairs, start places (default: "
                 "<scenes>/sst/room.scene)");
  cmd.add_option("--seed", in.seed, "Random seed (same seed = same run)")->capture_default_str();
}


// Columns of the sweep table are measured in characters, not bytes ("±" is two bytes in UTF-8).
std::size_t display_width(const std::string& s) {
  std::size_t n = 0;
  for (const char c : s)
    n += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
  return n;
}

// `--seeds FIRST:LAST` (or one seed): the seeds every sweep point runs with.
std::vector<std::uint64_t> parse_seeds(const std::string& spec, std::uint64_t fallback) {
  if (spec.empty()) return {fallback};
  const auto number = [&](std::string_view t) {
    std::uint64_t v = 0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || p != t.data() + t.size() || t.empty())
      throw Error(ErrorCategory::kUsage,
                  fmt::format("--seeds expects FIRST:LAST or a seed, got '{}'", printable(spec)));
    return v;
  };
  const auto colon = spec.find(':');
  const std::uint64_t first = number(std::string_view(spec).substr(0, colon));
  const std::uint64_t last =
      colon == std::string::npos ? first : number(std::string_view(spec).substr(colon + 1));
  if (last < first)
    throw Error(ErrorCategory::kUsage, fmt::format("--seeds {}: LAST is below FIRST", spec));
  if (last - first >= sst::kMaxSweepPoints)
    throw Error(ErrorCategory::kUsage,
                fmt::format("--seeds {}: more than {} seeds", spec, sst::kMaxSweepPoints));
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t v = first; v <= last; ++v)
    seeds.push_back(v);
  return seeds;
}

// Mean and sample standard deviation (0 for one value).
std::pair<double, double> mean_sd(const std::vector<double>& v) {
  double sum = 0;
  for (const double x : v)
    sum += x;
  const double mean = sum / static_cast<double>(v.size());
  if (v.size() < 2) return {mean, 0.0};
  double sq = 0;
  for (const double x : v)
    sq += (x - mean) * (x - mean);
  return {mean, std::sqrt(sq / static_cast<double>(v.size() - 1))};
}

}  // namespace

void add_sst_commands(CLI::App& app, Context& context) {
  auto* sst = app.add_subcommand("sst", "Strange Situation Test: the FRI fuzzy automaton dog");
  sst->require_subcommand(1);
  add_sst_population_command(*sst, context);
  add_sst_fit_command(*sst, context);

  struct RunArgs {
    sst::SceneInputs in;
    bool inprocess = false;
    bool realtime = false;
    int domain = -1;
    double frame_rate = 1.0;
    std::string out;
    bool force = false;
    double max_duration = sst::ScenarioOptions::kDefaultMaxDuration;
    std::string console;
    std::string console_tokens;
  };
  auto run_args = std::make_shared<RunArgs>();
  auto* run = sst->add_subcommand("run", "Run the whole test and write a report directory");
  add_inputs(*run, run_args->in);
  run->add_flag("--inprocess", run_args->inprocess,
                "Run world, humans, dog and observer in this process");
  run->add_flag("--realtime", run_args->realtime,
                "Distributed run at wall-clock speed (default: lock-step, as fast as possible)");
  run->add_option("--domain", run_args->domain,
                  "Distributed: DDS domain id of the run (default: $ETHOARENA_DOMAIN, else a private "
                  "one, 200-231)");
  auto* frame_rate =
      run->add_option("--frame-rate", run_args->frame_rate,
                      "Distributed: PNG frames per simulated second in DIR/frames (0: none); "
                      "refused with --inprocess, which renders no frames")
          ->capture_default_str();
  run->add_option("--out", run_args->out,
                  "Output directory (report.json, report.txt, timeline.csv, *.svg)")
      ->required();
  add_force_flag(*run, run_args->force);
  run->add_option("--console", run_args->console,
                  "Distributed: serve the operator console on HOST:PORT, e.g. 127.0.0.1:8080 "
                  "(docs/console.md; another than a loopback address needs --console-tokens)");
  run->add_option("--console-tokens", run_args->console_tokens,
                  "Distributed: the console's token file ('TOKEN viewer|operator [NAME]' lines)");
  auto* max_duration =
      run->add_option("--max-scenario-duration", run_args->max_duration,
                      "Longest scenario accepted, in simulated seconds (--inprocess only)")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
  run->callback([run_args, max_duration, frame_rate, &context] {
    if (run_args->inprocess && frame_rate->count() > 0) {
      throw Error(ErrorCategory::kUsage,
                  "--frame-rate needs the distributed run: the in-process run renders no frames "
                  "(leave out --inprocess, or --frame-rate)");
    }
    const OutputPolicy policy = checked_output(run_args->out, "sst run", run_args->force);
    if (!run_args->inprocess) {
      if (max_duration->count() > 0) {
        throw Error(ErrorCategory::kUsage,
                    "--max-scenario-duration needs --inprocess (the distributed components read "
                    "scenarios with the default limit)");
      }
      // Distributed: the same inputs, resolved here, run as separate processes
      // (system_commands.cpp). A bad scenario fails here, before anything starts.
      const sst::SceneInputs scene = run_args->in.with_defaults();
      (void)sst::Scenario::load(scene.scenario);
      (void)sst::Profile::load(scene.profile);
      context.exit_code = run_sst_distributed({.scene = scene,
                                               .out = run_args->out,
                                               .realtime = run_args->realtime,
                                               .frame_rate = run_args->frame_rate,
                                               .domain = run_args->domain,
                                               .output = policy,
                                               .console = run_args->console,
                                               .console_tokens = run_args->console_tokens},
                                              context);
      return;
    }
    sst::RunOptions options = sst::run_options(run_args->in);
    options.scenario_options.max_duration = run_args->max_duration;
    sst::InProcessRun runner(std::move(options));
    const sst::RunResult result = runner.run();
    sst::write_report(result, run_args->out, policy);
    if (!context.quiet()) {
      std::fputs(sst::report_text(result).c_str(), stdout);
      std::printf(
          "\nwrote %s/{report.json,report.txt,timeline.csv,plan_view.svg,states.svg,"
          "time_budget.svg}\n",
          run_args->out.c_str());
    }
    context.exit_code = exit_code::kOk;
  });

  struct SweepArgs {
    sst::SceneInputs in;
    std::vector<std::string> params;
    unsigned jobs = 0;
    std::string seeds;
    std::string out;
    bool force = false;
  };
  auto sweep_args = std::make_shared<SweepArgs>();
  auto* sweep = sst->add_subcommand(
      "sweep",
      "Run profiles over a parameter grid in parallel and tabulate the observer's figures");
  add_inputs(*sweep, sweep_args->in);
  sweep
      ->add_option("--param", sweep_args->params,
                   "NAME=FROM:TO:STEP or NAME=VALUE (anxiety, acceptance, attachment); repeatable")
      ->required();
  sweep->add_option("--jobs", sweep_args->jobs, "Threads (default: hardware concurrency)");
  sweep->add_option("--seeds", sweep_args->seeds,
                    "Run every point with each seed FIRST:LAST (e.g. 1:10) and report each figure "
                    "as mean and standard deviation (replaces --seed)");
  sweep->add_option("--out", sweep_args->out, "Also write DIR/sweep.csv");
  add_force_flag(*sweep, sweep_args->force);
  sweep->footer(
      fmt::format("A sweep has at most {} points (per --param and in all).", sst::kMaxSweepPoints));
  sweep->callback([sweep_args, &context] {
    const OutputPolicy policy =
        sweep_args->out.empty() ? OutputPolicy{}
                                : checked_output(sweep_args->out, "sst sweep", sweep_args->force);
    std::vector<std::pair<std::string, std::vector<double>>> params;
    for (const auto& p : sweep_args->params)
      params.push_back(sst::parse_sweep_param(p));  // bounded: kMaxSweepPoints
    const sst::RunOptions base = sst::run_options(sweep_args->in);
    const auto profiles = sst::sweep_profiles(base.profile, params);
    const unsigned jobs =
        sweep_args->jobs ? sweep_args->jobs : std::max(1u, std::thread::hardware_concurrency());
    const auto seeds = parse_seeds(sweep_args->seeds, base.seed);
    if (seeds.size() * profiles.size() > sst::kMaxSweepPoints) {
      throw Error(ErrorCategory::kUsage,
                  fmt::format("a sweep of {} points with {} seeds is more than {} runs",
                              profiles.size(), seeds.size(), sst::kMaxSweepPoints));
    }
    // runs[seed][point]: each seed's sweep is independent of --jobs and of the other seeds.
    std::vector<std::vector<sst::SweepPoint>> runs;
    for (const auto seed : seeds) {
      sst::RunOptions o = base;
      o.seed = seed;
      runs.push_back(sst::run_sweep(o, profiles, jobs));
    }
    const bool several = seeds.size() > 1;
    const std::vector<std::string> columns = {
        "door_separation_s", "follow_owner",       "greeting_owner",       "greeting_stranger",
        "contact_owner_s",   "contact_stranger_s", "play_with_stranger_s", "exploring_s",
        "passive_s",         "circling_s"};
    // stats[point][column] = (mean, sd) over the seeds.
    std::vector<std::vector<std::pair<double, double>>> stats(profiles.size());
    for (std::size_t i = 0; i < profiles.size(); ++i) {
      for (const auto& c : columns) {
        std::vector<double> values;
        for (const auto& run : runs)
          values.push_back(run[i].figures.at(c));
        stats[i].push_back(mean_sd(values));
      }
    }
    std::string table = "anxiety,acceptance,attachment";
    if (several) table += ",seeds";
    for (const auto& c : columns)
      table += several ? "," + c + "_mean," + c + "_sd" : "," + c;
    table += "\n";
    for (std::size_t i = 0; i < profiles.size(); ++i) {
      const auto& p = profiles[i];
      table += fmt::format("{:.3f},{:.3f},{:.3f}", p.anxiety, p.acceptance, p.attachment);
      if (several) table += fmt::format(",{}:{}", seeds.front(), seeds.back());
      for (const auto& [mean, sd] : stats[i])
        table += several ? fmt::format(",{:.3f},{:.3f}", mean, sd) : fmt::format(",{:.1f}", mean);
      table += "\n";
    }
    if (!sweep_args->out.empty()) {
      StagedOutputDir out(sweep_args->out, policy);
      write_file_atomically(out.path("sweep.csv"), table);
      out.commit();
    }
    if (context.quiet()) {
      std::fputs(table.c_str(), stdout);  // -q: only the result, as CSV
    } else {
      // Every column as wide as its header (never cut) or its widest value.
      std::vector<std::string> cells_header = {"anx", "acc", "att"};
      cells_header.insert(cells_header.end(), columns.begin(), columns.end());
      std::vector<std::vector<std::string>> rows;
      for (std::size_t i = 0; i < profiles.size(); ++i) {
        const auto& p = profiles[i];
        std::vector<std::string> row = {fmt::format("{:.2f}", p.anxiety),
                                        fmt::format("{:.2f}", p.acceptance),
                                        fmt::format("{:.2f}", p.attachment)};
        for (const auto& [mean, sd] : stats[i])
          row.push_back(several ? fmt::format("{:.1f} ± {:.1f}", mean, sd)
                                : fmt::format("{:.1f}", mean));
        rows.push_back(std::move(row));
      }
      std::vector<std::size_t> width;
      for (const auto& h : cells_header)
        width.push_back(h.size());
      for (const auto& row : rows) {
        for (std::size_t k = 0; k < row.size(); ++k)
          width[k] = std::max(width[k], display_width(row[k]));
      }
      const auto print_row = [&](const std::vector<std::string>& cells) {
        std::string line;
        for (std::size_t k = 0; k < cells.size(); ++k) {
          const std::string pad(width[k] - display_width(cells[k]), ' ');
          line += (k == 0 ? "" : "  ") + (k < 3 ? cells[k] + pad : pad + cells[k]);
        }
        std::printf("%s\n", line.c_str());
      };
      if (several)
        std::printf("mean ± standard deviation over seeds %llu to %llu (%zu runs per point)\n",
                    static_cast<unsigned long long>(seeds.front()),
                    static_cast<unsigned long long>(seeds.back()), seeds.size());
      print_row(cells_header);
      for (const auto& row : rows)
        print_row(row);
    }
    context.exit_code = exit_code::kOk;
  });
}

}  // namespace ethoarena::cli
