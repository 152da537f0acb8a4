// `ethoarena sst fit`: the profile that best explains one dog's coded figures (core/sst fit.hpp);
// this file only maps the command line onto it.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli_context.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/sst/fit.hpp"
#include "ethoarena/sst/population_fit.hpp"

namespace ethoarena::cli {
namespace {

/// `ethoarena sst fit-bench`: profile recovery on synthetic dogs (docs/sst.md, "Identifiability").
void add_sst_fit_bench_command(CLI::App& sst, Context& context) {
  struct Args {
    sst::SceneInputs in;
    sst::RecoveryOptions r;
    bool nominal = false;
    bool compare = false;
    unsigned jobs = 0;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = sst.add_subcommand(
      "fit-bench",
      "Profile recovery: fit synthetic dogs of known profile and print the errors (a benchmark)");
  cmd->add_option("--dogs", args->r.dogs, "Synthetic dogs")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--seeds", args->r.fit.seeds, "Individual dogs per grid profile")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--levels", args->r.fit.levels, "Grid levels per factor")
      ->capture_default_str()
      ->check(CLI::Range(2, 11));
  cmd->add_option("--tolerance", args->r.tolerance, "Error that counts as recovered")
      ->capture_default_str();
  cmd->add_option("--seed", args->r.seed, "Seed of the synthetic dogs and the grid")
      ->capture_default_str();
  cmd->add_option("--tests", args->r.tests,
                  "Tests of each synthetic dog (other run seeds, same individual), averaged")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--noise-free", args->r.noise_free,
                "Observed figures = the grid's surface at the true profile (no run noise)");
  cmd->add_flag("--compare-weightings", args->compare,
                "Fit every dog with each distance weighting (equal, individual-sd, covariance)");
  cmd->add_flag("--information", args->r.information,
                "Also simulate a second grid and print each factor's information bound");
  cmd->add_flag("--nominal", args->nominal,
                "Every dog (and the grid) the nominal individual: no individual variation");
  cmd->add_option("--scenario", args->in.scenario, "Scenario");
  cmd->add_option("--model", args->in.model, "Dog model file");
  cmd->add_option("--jobs", args->jobs, "Threads (default: hardware concurrency)");
  cmd->callback([args, &context] {
    const sst::RunOptions base = sst::run_options(args->in);
    sst::RecoveryOptions r = args->r;
    r.drawn = !args->nominal;
    r.fit.uncertainty = false;
    r.fit.jobs = args->jobs ? args->jobs : std::max(1u, std::thread::hardware_concurrency());
    const auto t0 = std::chrono::steady_clock::now();
    if (args->compare) {
      r.weightings = {sst::FitOptions::Weighting::kEqual, sst::FitOptions::Weighting::kIndividualSd,
                      sst::FitOptions::Weighting::kCovariance};
    }
    const auto results = sst::recover_synthetic_dogs(base, r);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const char* names[3] = {"anxiety", "acceptance", "attachment"};
    std::printf(
        "%zu synthetic dogs (%s individuals, %s), grid %zu^3 x %zu dogs, %zu simulated "
        "tests, %.1f s\n",
        results.front().dogs.size(), r.drawn ? "drawn" : "nominal",
        r.noise_free ? "noise-free figures" : fmt::format("{} test(s) each", r.tests).c_str(),
        r.fit.levels, r.fit.seeds, results.front().runs, wall);
    for (const auto& res : results) {
      std::printf("weighting %s\n", sst::weighting_name(res.weighting).c_str());
      if (context.verbose()) {
        std::printf(
            "dog  true (anx acc att)   fitted              |error|             loss (at truth)\n");
        for (std::size_t i = 0; i < res.dogs.size(); ++i) {
          const auto& d = res.dogs[i];
          std::printf(
              "%3zu  %.2f %.2f %.2f     %.2f %.2f %.2f      %.2f %.2f %.2f      %.2f (%.2f)\n",
              i + 1, d.truth[0], d.truth[1], d.truth[2], d.fitted[0], d.fitted[1], d.fitted[2],
              std::abs(d.fitted[0] - d.truth[0]), std::abs(d.fitted[1] - d.truth[1]),
              std::abs(d.fitted[2] - d.truth[2]), d.loss, d.truth_loss);
        }
      }
      for (std::size_t k = 0; k < 3; ++k) {
        std::printf("  %-10s  |error| <= %.2f: %5.1f %%   median %.3f   90th percentile %.3f\n",
                    names[k], r.tolerance, 100 * res.share_within[k], res.median_error[k],
                    res.p90_error[k]);
      }
      for (std::size_t k = 0; k < 3 && r.information; ++k) {
        std::printf(
            "  %-10s  information bound at the truth: median SD %.3f; 1.645 SD <= %.2f for "
            "%5.1f %% of dogs\n",
            names[k], res.median_bound[k], r.tolerance, 100 * res.share_bound_within[k]);
      }
      std::printf(
          "  fit explains the figures at least as well as the true profile: %.0f %% of dogs\n",
          100 * res.share_fit_at_least_as_good);
    }
    context.exit_code = exit_code::kOk;
  });
}

}  // namespace

void add_sst_fit_command(CLI::App& sst, Context& context) {
  struct Args {
    sst::SceneInputs in;
    std::string observed;
    std::string observed_population;
    std::size_t seeds = 0;   // 0: 4 for one dog, 8 for a population
    std::size_t levels = 0;  // 0: 5 for one dog, 4 for a population
    std::size_t evaluations = 0;
    std::size_t simulated_dogs = 400;
    unsigned jobs = 0;
    std::string out;
    bool force = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = sst.add_subcommand(
      "fit",
      "Fit Anxiety/Acceptance/Attachment to one dog's coded figures, or their Beta distributions "
      "to many dogs' (CSV, docs/sst.md)");
  auto* one = cmd->add_option("--observed", args->observed,
                              "CSV: episode,<figure>,… seconds per episode; empty or NA = missing");
  auto* many = cmd->add_option("--observed-population", args->observed_population,
                               "CSV: one row per dog, columns ep<N>_<figure>[_s] (sst population's "
                               "dogs.csv reads as one); fits each factor's Beta distribution");
  one->excludes(many);
  many->excludes(one);
  cmd->add_option("--simulated-dogs", args->simulated_dogs,
                  "Population fit: dogs of each candidate population")
      ->capture_default_str()
      ->check(CLI::Range(10, 100000));
  cmd->add_option("--scenario", args->in.scenario, "Scenario the dog was tested in");
  cmd->add_option("--model", args->in.model, "Dog model file");
  cmd->add_option("--seed", args->in.seed, "Seed of the simulated dogs (common random numbers)")
      ->capture_default_str();
  cmd->add_option("--seeds", args->seeds,
                  "Individual dogs simulated per grid profile (default 4; population: 8)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--levels", args->levels,
                  "Grid levels per factor, levels³ profiles simulated (default 5; population: 4)")
      ->check(CLI::Range(2, 11));
  cmd->add_option("--evaluations", args->evaluations,
                  "Nelder–Mead budget (default 400 per start; population: 800 in all)")
      ->check(CLI::Range(4, 100000));
  cmd->add_option("--jobs", args->jobs, "Threads (default: hardware concurrency)");
  cmd->add_option("--out", args->out,
                  "Output directory (fit.json, fit.csv; population: report.txt, report.json, "
                  "distributions.svg)")
      ->required();
  add_force_flag(*cmd, args->force);
  cmd->footer("Results do not depend on --jobs. One of --observed, --observed-population.");
  cmd->callback([args, &context] {
    if (args->observed.empty() && args->observed_population.empty()) {
      throw Error(ErrorCategory::kUsage, "sst fit: give --observed or --observed-population");
    }
    const OutputPolicy policy = checked_output(args->out, "sst fit", args->force);
    const unsigned jobs =
        args->jobs ? args->jobs : std::max(1u, std::thread::hardware_concurrency());
    if (!args->observed_population.empty()) {
      const auto observed = sst::ObservedPopulation::load(args->observed_population);
      const sst::RunOptions base = sst::run_options(args->in);
      sst::PopulationFitOptions o;
      if (args->seeds) o.seeds = args->seeds;
      if (args->levels) o.levels = args->levels;
      if (args->evaluations) o.max_evaluations = args->evaluations;
      o.simulated_dogs = args->simulated_dogs;
      o.seed = base.seed;
      o.jobs = jobs;
      const sst::PopulationFitResult fit = sst::fit_population(base, observed, o);
      const std::string text = sst::population_fit_text(fit);
      StagedOutputDir out(args->out, policy);
      write_file_atomically(out.path("report.txt"), text);
      write_file_atomically(out.path("report.json"),
                            sst::population_fit_json(fit, args->observed_population, o));
      write_file_atomically(
          out.path("distributions.svg"),
          sst::population_box_svg(fit.observed, &fit.fitted, "observed dogs", "fitted population"));
      out.commit();
      if (!context.quiet()) {
        std::fputs(text.c_str(), stdout);
        std::printf("wrote %s/{report.txt,report.json,distributions.svg}\n", args->out.c_str());
      }
      context.exit_code = exit_code::kOk;
      return;
    }
    const sst::ObservedDog observed = sst::ObservedDog::load(args->observed);
    const sst::RunOptions base = sst::run_options(args->in);
    sst::FitOptions o;
    if (args->seeds) o.seeds = args->seeds;
    if (args->levels) o.levels = args->levels;
    if (args->evaluations) o.max_evaluations = args->evaluations;
    o.seed = base.seed;
    o.jobs = jobs;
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
    j["runs"] = fit.runs;
    j["seeds"] = o.seeds;
    j["levels"] = o.levels;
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
      std::printf("loss %.3f (seed noise %.3f), %zu simulated tests\nwrote %s/{fit.json,fit.csv}\n",
                  fit.loss, fit.noise, fit.runs, args->out.c_str());
    }
    context.exit_code = exit_code::kOk;
  });
  add_sst_fit_bench_command(sst, context);
}

}  // namespace ethoarena::cli
