// `ethoarena friq export` and `friq success`: thin; the work lives in core/behaviours.
#include "friq_export.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include "ethoarena/behaviours/policy_export.hpp"
#include "ethoarena/behaviours/registration.hpp"
#include "ethoarena/behaviours/success.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/friq/registry.hpp"

namespace ethoarena::cli {

namespace {

// A single output file never replaces what the user had unless forced, and never a directory.
void check_output_file(const std::string& file, bool force) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) {
    throw Error(ErrorCategory::kUsage, fmt::format("{}: {}", file, ec.message()));
  }
  if (!std::filesystem::exists(status)) return;
  if (std::filesystem::is_directory(status)) {
    throw Error(ErrorCategory::kUsage, fmt::format("{} is a directory", file));
  }
  if (!force) {
    throw Error(ErrorCategory::kUsage, fmt::format("{} exists (--force replaces it)", file));
  }
}

friq::Problem problem_of(const std::string& env, const std::string& rulebase) {
  return env.empty() ? behaviours::problem_for_columns(behaviours::first_line(rulebase))
                     : friq::make_problem(env);
}

struct ExportArgs {
  std::string rulebase;
  std::string env;
  std::string fll;
  std::string svg;
  bool force = false;
};

void run_export(const ExportArgs& args, Context& context) {
  check_output_file(args.fll, args.force);
  if (!args.svg.empty()) check_output_file(args.svg, args.force);
  const friq::Problem problem = problem_of(args.env, args.rulebase);
  const friq::RuleBase rules = friq::load_rule_base(args.rulebase, problem);
  const five::LinguisticRuleBase policy = behaviours::policy_rule_base(problem, rules);
  const std::string text = behaviours::policy_fll(
      policy, fmt::format("{} ({} rules, environment {})",
                          std::filesystem::path(args.rulebase).filename().string(), rules.size(),
                          problem.name));
  // What is written must load back as the automaton loads it.
  (void)five::parse_fll(text, args.fll);
  write_file_atomically(args.fll, text);
  if (!args.svg.empty()) write_file_atomically(args.svg, behaviours::policy_svg(policy));
  if (!context.quiet()) fmt::print("{}", behaviours::readable_rules(policy));
  fmt::print("{}: {} Q rules -> {} policy rules; wrote {}{}\n", problem.name, rules.size(),
             policy.rules.size(), args.fll, args.svg.empty() ? "" : " and " + args.svg);
}

}  // namespace

void add_friq_export_command(CLI::App& friq, Context& context) {
  behaviours::register_sst_environments();

  auto args = std::make_shared<ExportArgs>();
  CLI::App* exp = friq.add_subcommand(
      "export", "A learned rule base as an FLL behaviour component (readable rules, SVG)");
  exp->add_option("--rulebase", args->rulebase, "Rule base file (csv or text)")->required();
  exp->add_option("--env", args->env, "Environment (default: from the CSV header)");
  exp->add_option("--fll", args->fll, "FLL file to write")->required();
  exp->add_option("--svg", args->svg, "Also plot the policy into this SVG file");
  exp->add_flag("--force", args->force, "Replace existing output files");
  exp->callback([args, &context] { run_export(*args, context); });

  struct SuccessArgs {
    std::string rulebase;
    std::string env;
    std::size_t episodes = 200;
    std::uint64_t seed = behaviours::kTestSeeds;
  };
  auto sargs = std::make_shared<SuccessArgs>();
  CLI::App* success = friq.add_subcommand(
      "success", "Success rate of a rule base on seeded greedy episodes (SST environments)");
  success->add_option("--rulebase", sargs->rulebase, "Rule base file (csv or text)")->required();
  success->add_option("--env", sargs->env, "Environment (default: from the CSV header)");
  success->add_option("--episodes", sargs->episodes, "Test episodes (default 200)");
  success->add_option("--seed", sargs->seed, "First test seed (default 1000000)");
  success->callback([sargs, &context] {
    const friq::Problem problem = problem_of(sargs->env, sargs->rulebase);
    const friq::RuleBase rules = friq::load_rule_base(sargs->rulebase, problem);
    const auto r = behaviours::evaluate_success(problem, rules, sargs->episodes, sargs->seed);
    fmt::print(
        "{}: {} rules, success {}/{} ({:.1f} %), collisions {}, mean reward {:.3f}, mean "
        "steps {:.1f}\n",
        problem.name, rules.size(), r.successes, r.episodes, 100 * r.rate(), r.collisions,
        r.mean_reward, r.mean_steps);
    if (context.verbose()) fmt::print("{}", friq::format_rule_base_human(rules, problem));
  });
}

}  // namespace ethoarena::cli
