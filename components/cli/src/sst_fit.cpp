// `ethoarena sst fit`: the profile that best explains one dog's coded figures (core/sst fit.hpp);
// this file only maps the command line onto it.
#include <fmt/format.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli_context.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/sst/fit.hpp"

namespace ethoarena::cli {

void add_sst_fit_command(CLI::App& sst, Context& context) {
  struct Args {
    sst::SceneInputs in;
    std::string observed;
    std::size_t seeds = 4;
    std::size_t evaluations = 60;
    unsigned jobs = 0;
    std::string out;
    bool force = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = sst.add_subcommand(
      "fit", "Fit Anxiety/Acceptance/Attachment to one dog's coded figures (CSV, docs/sst.md)");
  cmd->add_option("--observed", args->observed,
                  "CSV: episode,<figure>,… seconds per episode; empty or NA = missing")
      ->required();
  cmd->add_option("--scenario", args->in.scenario, "Scenario the dog was tested in");
  cmd->add_option("--model", args->in.model, "Dog model file");
  cmd->add_option("--seed", args->in.seed, "Seed of the simulated dogs (common random numbers)")
      ->capture_default_str();
  cmd->add_option("--seeds", args->seeds, "Individual dogs simulated per profile")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--evaluations", args->evaluations, "Nelder–Mead budget (profiles tried)")
      ->capture_default_str()
      ->check(CLI::Range(4, 10000));
  cmd->add_option("--jobs", args->jobs, "Threads (default: hardware concurrency)");
  cmd->add_option("--out", args->out, "Output directory (fit.json, fit.csv)")->required();
  add_force_flag(*cmd, args->force);
  cmd->callback([args, &context] {
    const OutputPolicy policy = checked_output(args->out, "sst fit", args->force);
    const sst::ObservedDog observed = sst::ObservedDog::load(args->observed);
    const sst::RunOptions base = sst::run_options(args->in);
    sst::FitOptions o;
    o.seeds = args->seeds;
    o.max_evaluations = args->evaluations;
    o.seed = base.seed;
    o.jobs = args->jobs ? args->jobs : std::max(1u, std::thread::hardware_concurrency());
    const sst::FitResult fit = sst::fit_profile(base, observed, o);
    nlohmann::ordered_json j;
    j["format"] = "ethoarena.sst.fit/1";
    j["observed"] = args->observed;
    j["observed_cells"] = observed.cells();
    const char* names[3] = {"anxiety", "acceptance", "attachment"};
    const double v[3] = {fit.profile.anxiety, fit.profile.acceptance, fit.profile.attachment};
    for (int k = 0; k < 3; ++k) {
      j["profile"][names[k]] = v[k];
      j["range"][names[k]] = {fit.range[static_cast<std::size_t>(k)].first,
                              fit.range[static_cast<std::size_t>(k)].second};
    }
    j["loss"] = fit.loss;
    j["seed_noise"] = fit.noise;
    j["evaluations"] = fit.evaluations;
    j["seeds"] = o.seeds;
    StagedOutputDir out(args->out, policy);
    write_file_atomically(out.path("fit.json"), j.dump(2) + "\n");
    write_file_atomically(out.path("fit.csv"), sst::fit_csv(observed, fit));
    out.commit();
    if (!context.quiet()) {
      for (int k = 0; k < 3; ++k) {
        std::printf("%-10s %.2f  (within the seed noise: %.2f … %.2f)\n", names[k], v[k],
                    fit.range[static_cast<std::size_t>(k)].first,
                    fit.range[static_cast<std::size_t>(k)].second);
      }
      std::printf("loss %.3f (seed noise %.3f), %zu profiles tried\nwrote %s/{fit.json,fit.csv}\n",
                  fit.loss, fit.noise, fit.evaluations, args->out.c_str());
    }
    context.exit_code = exit_code::kOk;
  });
}

}  // namespace ethoarena::cli
