// `ethoarena sst run|sweep`: the Strange Situation Test (core/sst). The run logic lives in
// core/sst (InProcessRun, run_sweep, write_report); this file only maps the command line onto it.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli_context.hpp"
#include "ethoarena/common/error.hpp"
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
  cmd.add_option("--seed", in.seed, "Random seed (same seed = same run)")->capture_default_str();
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
  run->add_option("--frame-rate", run_args->frame_rate,
                  "Distributed: PNG frames per simulated second in DIR/frames (0: none)")
      ->capture_default_str();
  run->add_option("--out", run_args->out,
                  "Output directory (report.json, report.txt, timeline.csv, *.svg)")
      ->required();
  add_force_flag(*run, run_args->force);
  auto* max_duration =
      run->add_option("--max-scenario-duration", run_args->max_duration,
                      "Longest scenario accepted, in simulated seconds (--inprocess only)")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
  run->callback([run_args, max_duration, &context] {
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
                                               .output = policy},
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
      std::printf("\nwrote %s/{report.json,report.txt,timeline.csv,plan_view.svg,states.svg}\n",
                  run_args->out.c_str());
    }
    context.exit_code = exit_code::kOk;
  });

  struct SweepArgs {
    sst::SceneInputs in;
    std::vector<std::string> params;
    unsigned jobs = 0;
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
    const auto points = sst::run_sweep(base, profiles, jobs);
    const std::vector<std::string> columns = {
        "door_separation_s", "follow_owner",       "greeting_owner",       "greeting_stranger",
        "contact_owner_s",   "contact_stranger_s", "play_with_stranger_s", "exploring_s",
        "passive_s",         "circling_s"};
    std::string table = "anxiety,acceptance,attachment";
    for (const auto& c : columns)
      table += "," + c;
    table += "\n";
    for (const auto& p : points) {
      table += fmt::format("{:.3f},{:.3f},{:.3f}", p.profile.anxiety, p.profile.acceptance,
                           p.profile.attachment);
      for (const auto& c : columns)
        table += fmt::format(",{:.1f}", p.figures.at(c));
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
      std::printf("%-7s %-7s %-7s", "anx", "acc", "att");
      for (const auto& c : columns)
        std::printf(" %11.11s", c.c_str());
      std::printf("\n");
      for (const auto& p : points) {
        std::printf("%-7.2f %-7.2f %-7.2f", p.profile.anxiety, p.profile.acceptance,
                    p.profile.attachment);
        for (const auto& c : columns)
          std::printf(" %11.1f", p.figures.at(c));
        std::printf("\n");
      }
    }
    context.exit_code = exit_code::kOk;
  });
}

}  // namespace ethoarena::cli
