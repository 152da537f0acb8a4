// `ethoarena homecare run`: the home-care monitoring system (core/homecare) in process, faster
// than real time, or with --distributed as separate processes in lock-step (deploy/launch/
// homecare.yaml, homecare_distributed.hpp). The run and the report live in core/homecare; this
// file maps the command line.
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_context.hpp"
#include "ethoarena/cli/homecare_distributed.hpp"
#include "ethoarena/cli/sst_distributed.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare/incident.hpp"
#include "ethoarena/homecare/monitoring_run.hpp"
#include "ethoarena/homecare/report.hpp"
#include "ethoarena/runtime/participant.hpp"

namespace ethoarena::cli {

void add_homecare_commands(CLI::App& app, Context& context) {
  auto* hc = app.add_subcommand(
      "homecare", "Home-care monitoring: resident, ultrasonic positioning, robot, caregiver");
  hc->require_subcommand(1);
  struct Args {
    std::string scene, model, out;
    std::uint64_t seed = 1;
    int days = 1;
    int timeline_day = 1;
    double duration = 0;
    bool distributed = false;
    int domain = -1;
    std::vector<std::string> incidents;
    bool no_script = false;
    std::vector<std::string> failed;
    double outliers = -1;
    bool force = false;
    bool realtime = false;
    double speed = 1.0;
    std::string console, console_tokens;
  };
  auto args = std::make_shared<Args>();
  auto* run = hc->add_subcommand(
      "run", "Run N simulated days (in process, or --distributed) and write a report directory");
  run->add_option("--scene", args->scene, "Scene file (default: <scenes>/homecare/apartment.home)");
  run->add_option("--model", args->model,
                  "Robot model file (default: <scenes>/homecare/robot.model)");
  run->add_option("--days", args->days, "Simulated days")
      ->capture_default_str()
      ->check(CLI::Range(1, homecare::kMaxDays));
  run->add_option("--duration", args->duration,
                  "Stop after this many simulated seconds (default: the whole days)")
      ->check(CLI::Range(0.0, homecare::kMaxDays * 86400.0));
  run->add_flag("--distributed", args->distributed,
                "Run as separate processes in lock-step (deploy/launch/homecare.yaml); the same "
                "report as in process");
  run->add_flag("--realtime", args->realtime,
                "Distributed: pace the run by the wall clock (times --speed); live incidents "
                "(`homecare incident`) are taken when they arrive");
  run->add_option("--speed", args->speed,
                  "Real time: simulated seconds per wall-clock second, e.g. 60 (a morning in "
                  "four minutes)")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 10000.0));
  run->add_option("--console", args->console,
                  "Distributed: serve the operator console's home-care page on HOST:PORT, e.g. "
                  "127.0.0.1:8080 (docs/console.md; another than a loopback address needs "
                  "--console-tokens)");
  run->add_option("--console-tokens", args->console_tokens,
                  "Distributed: the console's token file ('TOKEN viewer|operator [NAME]' lines)");
  run->add_option("--domain", args->domain,
                  "Distributed: DDS domain id (default: $ETHOARENA_DOMAIN, else a private one)")
      ->check(CLI::Range(0, 232));
  run->add_option("--seed", args->seed, "Random seed (same seed = same run)")
      ->capture_default_str();
  run->add_option("--incident", args->incidents,
                  "Add an incident KIND@DAY:HH:MM[:SS][/ZONE], KIND fall|wander|inactive "
                  "(repeatable), e.g. fall@1:10:30");
  run->add_flag("--no-scripted-incidents", args->no_script,
                "Only the --incident ones (default: also one scripted incident per day)");
  run->add_option("--timeline-day", args->timeline_day,
                  "The day that timeline.csv and dayN.svg show (default 1), e.g. the day of an "
                  "incident to look into")
      ->check(CLI::Range(1, 366));
  run->add_option("--fail-beacon", args->failed, "A beacon id that is silent all run (repeatable)");
  run->add_option("--outliers", args->outliers, "Share of multipath outlier ranges (default 0.05)")
      ->check(CLI::Range(0.0, 0.5));
  run->add_option("--out", args->out, "Output directory (report.json, report.txt, *.svg)")
      ->required();
  add_force_flag(*run, args->force);
  run->callback([args, &context, run] {
    const OutputPolicy policy = checked_output(args->out, "homecare run", args->force);
    homecare::RunOptions o;
    o.scene_file = args->scene;
    o.model_file = args->model;
    o.seed = args->seed;
    o.days = args->days;
    o.duration_s = args->duration;
    o.scripted = !args->no_script;
    o.trace_day = args->timeline_day;
    for (const auto& s : args->incidents)
      o.incidents.push_back(homecare::parse_incident(s));
    o.ultrasonic.failed = args->failed;
    if (args->outliers >= 0) o.ultrasonic.outlier = args->outliers;
    if (args->realtime && !args->distributed)
      throw Error(ErrorCategory::kUsage, "homecare run: --realtime needs --distributed");
    if (run->count("--speed") > 0 && !args->realtime)
      throw Error(ErrorCategory::kUsage, "homecare run: --speed needs --realtime");
    if ((!args->console.empty() || !args->console_tokens.empty()) && !args->distributed)
      throw Error(ErrorCategory::kUsage, "homecare run: --console needs --distributed");
    if (args->distributed) {
      // Bad options fail here, before any process starts (as in process).
      (void)homecare::prepare_run(homecare::checked_options(o));
      const int domain = sst_run_domain(args->domain);
      const std::string mode =
          args->realtime ? fmt::format("real-time ({} x)", args->speed) : "lock-step";
      if (!context.quiet())
        std::fprintf(stderr, "homecare: distributed %s run on DDS domain %d\n", mode.c_str(),
                     domain);
      if (!args->console.empty() && !context.quiet())
        std::fprintf(stderr, "homecare: operator console at http://%s/%s\n", args->console.c_str(),
                     args->console_tokens.empty() ? "" : "?token=<your token>");
      const auto r = run_distributed_homecare({.run = o,
                                               .out = args->out,
                                               .force = args->force,
                                               .domain = domain,
                                               .speed = args->realtime ? args->speed : 0.0,
                                               .console = args->console,
                                               .console_tokens = args->console_tokens,
                                               .quiet = context.quiet(),
                                               .verbose = context.verbose()});
      if (r.report && !context.quiet())
        std::printf("wrote %s (report.json, report.txt, *.svg, timeline.csv, logs/) in %.1f s\n",
                    args->out.c_str(), r.wall_s);
      context.exit_code = r.exit_code;
      return;
    }
    homecare::MonitoringRun runner(std::move(o));
    const homecare::RunResult result = runner.run();
    homecare::write_report(result, args->out, policy);
    if (!context.quiet()) {
      std::fputs(homecare::report_text(result).c_str(), stdout);
      std::printf(
          "\nwrote %s/{report.json,report.txt,latency.svg,positioning.svg,day%d.svg,"
          "plan.svg,timeline.csv}\n",
          args->out.c_str(), result.options.trace_day);
    }
    context.exit_code = exit_code::kOk;
  });

  struct IncidentArgs {
    std::string kind, zone;
    double duration = 0;
    int domain = -1;
    double wait = 10;
  };
  auto inc = std::make_shared<IncidentArgs>();
  auto* incident = hc->add_subcommand(
      "incident",
      "Trigger an incident now in a running distributed home-care run (the resident takes it at "
      "its next step)");
  incident->add_option("KIND", inc->kind, "fall | wander | inactive")->required();
  incident->add_option("--zone", inc->zone,
                       "wander: the forbidden zone (default: the scene's first zone)");
  incident->add_option("--duration", inc->duration,
                       "wander: seconds in the zone; inactive: seconds standing still (0: the "
                       "default)");
  incident
      ->add_option("--domain", inc->domain,
                   "The run's DDS domain id (default: $ETHOARENA_DOMAIN; `homecare run` "
                   "prints it)")
      ->check(CLI::Range(0, 232));
  incident->add_option("--wait", inc->wait, "Seconds to wait for the resident")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  incident->callback([inc, &context] {
    const auto kind = homecare::parse_incident_kind(inc->kind);
    if (!kind)
      throw Error(
          ErrorCategory::kUsage,
          fmt::format("homecare incident: unknown kind '{}' (fall, wander, inactive)", inc->kind));
    int domain = inc->domain;
    if (domain < 0) {
      const auto env = runtime::domain_from_environment();
      if (!env)
        throw Error(ErrorCategory::kUsage,
                    "homecare incident: name the run's DDS domain (--domain or $ETHOARENA_DOMAIN)");
      domain = *env;
    }
    context.exit_code = send_incident({.kind = *kind,
                                       .target = inc->zone,
                                       .duration = inc->duration,
                                       .domain = domain,
                                       .wait_s = inc->wait},
                                      context.quiet());
  });
}

}  // namespace ethoarena::cli
