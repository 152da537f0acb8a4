// `ethoarena sst population`: N individual dogs through the same scenario (core/sst
// population.hpp); this file only maps the command line onto it.
#include <fmt/format.h>

#include <cstdio>
#include <string>
#include <thread>

#include "cli_context.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/sst/population.hpp"

namespace ethoarena::cli {

void add_sst_population_command(CLI::App& sst, Context& context) {
  struct Args {
    sst::SceneInputs in;
    std::size_t dogs = 100;
    std::string profiles;
    unsigned jobs = 0;
    std::string out;
    bool force = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = sst.add_subcommand(
      "population",
      "Run a population of individual dogs and report the distribution of every observer figure");
  cmd->add_option("--dogs", args->dogs, "Number of dogs")->capture_default_str();
  cmd->add_option("--profiles", args->profiles,
                  "Profile distribution ('anxiety beta A B' … lines) or CSV of profiles "
                  "(default: Beta around --profile's factors, a + b = 10)");
  cmd->add_option("--profile", args->in.profile,
                  "Centre of the default distribution (default: typical.profile)");
  cmd->add_option("--scenario", args->in.scenario, "Scenario script");
  cmd->add_option("--model", args->in.model, "Dog model file");
  cmd->add_option("--seed", args->in.seed, "Population seed (same seed = same dogs)")
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "Threads (default: hardware concurrency)");
  cmd->add_option("--out", args->out, "Output directory (dogs.csv, summary.csv, boxes.svg)")
      ->required();
  add_force_flag(*cmd, args->force);
  cmd->footer(
      fmt::format("At most {} dogs. Results do not depend on --jobs.", sst::kMaxPopulationDogs));
  cmd->callback([args, &context] {
    const OutputPolicy policy = checked_output(args->out, "sst population", args->force);
    const sst::RunOptions base = sst::run_options(args->in);
    const sst::ProfileSource source = args->profiles.empty()
                                          ? sst::ProfileSource::around(base.profile)
                                          : sst::ProfileSource::load(args->profiles);
    const unsigned jobs =
        args->jobs ? args->jobs : std::max(1u, std::thread::hardware_concurrency());
    const auto dogs = sst::run_population(base, source, args->dogs, base.seed, jobs);
    const auto summary = sst::summarize(dogs);
    StagedOutputDir out(args->out, policy);
    write_file_atomically(out.path("dogs.csv"), sst::population_csv(dogs));
    write_file_atomically(out.path("summary.csv"), sst::population_summary_csv(summary));
    write_file_atomically(out.path("boxes.svg"), sst::population_box_svg(summary));
    out.commit();
    if (!context.quiet()) {
      std::printf("%zu dogs; per episode type: mean ± SD [quartiles] seconds\n", dogs.size());
      for (const auto& d : summary) {
        std::printf("  %-16s %-17s %6.1f ± %5.1f  [%5.1f %5.1f %5.1f]  >half %3.0f %%\n",
                    d.type.c_str(), d.figure.c_str(), d.mean, d.sd, d.q25, d.median, d.q75,
                    100 * d.share_above_half);
      }
      std::printf("wrote %s/{dogs.csv,summary.csv,boxes.svg}\n", args->out.c_str());
    }
    context.exit_code = exit_code::kOk;
  });
}

}  // namespace ethoarena::cli
