// `ethoarena sst bench --distributed`: the distributed run next to the in-process one and to raw
// Cyclone DDS, measured in one run (components/cli/src/sst_bench.cpp; docs/perf.md).
#include "cli_context.hpp"
#include "ethoarena/cli/sst_bench.hpp"
#include "ethoarena/common/error.hpp"

namespace ethoarena::cli {

void add_sst_bench_command(CLI::App& app, Context& context) {
  CLI::App* sst = app.get_subcommand("sst");
  auto options = std::make_shared<SstBenchOptions>();
  auto distributed = std::make_shared<bool>(false);
  auto* bench = sst->add_subcommand(
      "bench", "Benchmark the distributed run against the in-process one and raw DDS, in one run");
  bench
      ->add_flag("--distributed", *distributed,
                 "Lock-step and real-time distributed runs next to their baselines (required)")
      ->required();
  bench
      ->add_option("--pairs", options->pairs,
                   "In-process / distributed lock-step pairs, frames off (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  bench
      ->add_option("--frame-runs", options->frame_pairs,
                   "Distributed lock-step runs with 1 frame per simulated second (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  bench
      ->add_option("--realtime-seconds", options->realtime_seconds,
                   "Real-time window for sense -> decide -> act and ddsperf (0: skip)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  bench->add_option("--seed", options->seed, "Seed of every run")->capture_default_str();
  bench
      ->add_option("--domain", options->domain,
                   "DDS domain of the lock-step runs; real time uses +1, ddsperf +2")
      ->capture_default_str()
      ->check(CLI::Range(0, 230));
  bench->add_option("--work-dir", options->work_dir,
                    "Where the runs write (default: a fresh directory in $TMPDIR)");
  bench->add_flag("--keep", options->keep, "Keep the work directory (reports, logs)");
  bench->footer(
      "Prints tables for docs/perf.md: wall time of each in-process / distributed pair and their "
      "ratio, CPU per tick (user/sys) of the distributed process tree, whether the reports are "
      "byte-identical, and the real-time sense -> decide -> act median/p99 next to a ddsperf round "
      "trip measured in the same run. Exit 1 when a run failed or a report differs.");
  bench->callback([options, &context] { context.exit_code = run_sst_bench(*options); });
}

}  // namespace ethoarena::cli
