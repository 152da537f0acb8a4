// `ethoarena friq …`: FRIQ-learning (core/friq). Thin: parse options, call the library, print.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli_context.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/friq/hyperparameters.hpp"
#include "ethoarena/friq/learner.hpp"
#include "ethoarena/friq/outputs.hpp"
#include "ethoarena/friq/reduction.hpp"
#include "ethoarena/friq/registry.hpp"
#include "ethoarena/friq/sarsa.hpp"
#include "src/friq_export.hpp"

namespace ethoarena::cli {

namespace {

using namespace ethoarena::friq;

// Evaluation runs over several episodes start at this reset seed, apart from the training resets
// (seed + episode) and the reference's single evaluation run (seed 0).
constexpr std::uint64_t kEvaluationSeed = 1'000'000;

double parse_tolerance(const std::string& text) {
  if (text == "inf" || text == "infinity" || text == "lenient") {
    return std::numeric_limits<double>::infinity();
  }
  if (text == "strict") return 0.0;
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && v >= 0) return v;
  } catch (const std::exception&) {
  }
  throw Error(ErrorCategory::kUsage,
              "--tolerance must be a number >= 0, 'inf'/'lenient' or 'strict', not '" + text + "'");
}

struct TrainArgs {
  std::string env;
  std::string out;
  bool force = false;
  std::size_t episodes = 0;  // 0 = the problem's cap
  std::optional<std::uint64_t> seed;
  std::string problem_file;
  // Hyperparameters given on the command line (applied after --problem, by name).
  std::vector<std::pair<std::string, std::string>> set;
  bool no_stop = false;
  bool keep_newest = false;
  bool no_cache = false;
  std::size_t eval_episodes = 0;
};

void run_train(const TrainArgs& args, Context& context) {
  const OutputPolicy policy = checked_output(args.out, "friq train", args.force);
  Problem problem = make_problem(args.env);
  LearnerOptions options = default_learner_options(problem);
  if (!args.problem_file.empty())
    load_hyperparameters(args.problem_file, problem.parameters, options);
  for (const auto& [key, value] : args.set)
    set_hyperparameter(problem.parameters, options, key, value);
  if (args.seed) options.seed = *args.seed;
  if (args.episodes > 0) options.max_episodes = args.episodes;
  options.stop_on_convergence = !args.no_stop;
  if (args.keep_newest) options.exclude_newest_rule = false;
  options.q.cache = !args.no_cache;
  FriqLearner learner(problem, options);
  const ConstructionResult result = learner.construct([&](const EpisodeRecord& e) {
    if (!context.quiet()) {
      fmt::print("episode {:4}  steps {:5}  reward {:12.4f}  rules {:4}\n", e.episode, e.steps,
                 e.reward, e.rules);
      std::fflush(stdout);
    }
  });
  const EvaluationResult eval = evaluate_greedy(problem, result.rules, options.q);
  TrainingRecord record;
  record.problem_file = args.problem_file;
  if (args.eval_episodes > 0) {
    record.evaluation =
        evaluate_episodes(problem, result.rules, args.eval_episodes, kEvaluationSeed, options.q);
    record.evaluation_first_seed = kEvaluationSeed;
  }
  write_training_outputs(args.out, problem, options, result, eval, policy, record);
  fmt::print(
      "{}: {} episodes ({}), {} steps, {} rules in {:.3f} s; greedy evaluation {} steps, reward "
      "{:.4f}\n",
      problem.name, result.episodes.size(),
      result.converged ? fmt::format("stop criterion met at episode {}", result.converged_episode)
                       : std::string("stop criterion not met"),
      result.total_steps, result.rules.size(), result.seconds, eval.steps, eval.reward);
  if (record.evaluation) {
    fmt::print("{} evaluation episodes (seeds {}…): mean return {:.2f} ± {:.2f} (min {}, max {})\n",
               args.eval_episodes, kEvaluationSeed, record.evaluation->mean_return,
               record.evaluation->std_return, record.evaluation->min_return,
               record.evaluation->max_return);
  }
  if (context.verbose()) fmt::print("{}", format_rule_base_human(result.rules, problem));
  fmt::print("wrote {}\n", args.out);
}

struct ReduceArgs {
  std::string rulebase;
  std::string env;  // empty: the rule base's `# environment:` line
  std::string strategy = "min-q";
  std::string tolerance = "0";
  std::string out;
  bool force = false;
  std::size_t episodes = 1;
};

// The environment of a rule base: --env, else the file's `# environment:` line, else a usage
// error; both given and different is bad input (the base was learned on another problem).
std::string environment_of(const ReduceArgs& args, std::string_view verb) {
  const auto recorded = rule_base_environment_of(args.rulebase);
  if (args.env.empty()) {
    if (!recorded) {
      throw Error(ErrorCategory::kUsage,
                  fmt::format("friq {}: {} records no environment (no '# environment:' line); "
                              "name it with --env",
                              verb, args.rulebase));
    }
    return *recorded;
  }
  if (recorded && *recorded != args.env) {
    throw Error(ErrorCategory::kValidation, SourceLocation{args.rulebase, 1, 1},
                fmt::format("the rule base records environment '{}', --env says '{}'", *recorded,
                            args.env));
  }
  return args.env;
}

void run_reduce(const ReduceArgs& args, Context& context) {
  const OutputPolicy policy = checked_output(args.out, "friq reduce", args.force);
  const Problem problem = make_problem(environment_of(args, "reduce"));
  const RuleBase rules = load_rule_base(args.rulebase, problem);
  auto strategy = make_reduction_strategy(args.strategy);
  ReductionOptions options;
  options.tolerance = parse_tolerance(args.tolerance);
  options.episodes = std::max<std::size_t>(1, args.episodes);
  const ReductionResult result =
      reduce_rule_base(problem, rules, *strategy, options, [&](const ReductionEvaluation& e) {
        if (context.verbose()) {
          fmt::print("evaluation {:4}  rules {:4}  steps {:5}  reward {:12.4f}  {}\n", e.evaluation,
                     e.rules, e.steps, e.reward, e.accepted ? "kept" : "restored");
        }
      });
  write_reduction_outputs(args.out, problem, strategy->name(), options, result, policy);
  if (!context.quiet()) fmt::print("{}", format_rule_base_human(result.rules, problem));
  fmt::print("{}: {} -> {} rules in {} evaluations, reward {:.4f}, steps {}\nwrote {}\n",
             strategy->name(), rules.size(), result.rules.size(), result.evaluations.size(),
             result.reward, result.steps, args.out);
}

}  // namespace

void add_friq_commands(CLI::App& app, Context& context) {
  CLI::App* friq =
      app.add_subcommand("friq", "FRIQ-learning: construct, reduce and evaluate rule bases");
  friq->require_subcommand(1);
  add_friq_export_command(*friq, context);  // also registers the SST environments
  std::string known;
  for (const auto& n : problem_names())
    known += (known.empty() ? "" : ", ") + n;

  auto train_args = std::make_shared<TrainArgs>();
  CLI::App* train =
      friq->add_subcommand("train", "Incremental rule-base construction (FRIQ-learning)");
  train->add_option("env", train_args->env, "Environment: " + known)->required();
  train->add_option("--out", train_args->out, "Output directory (written atomically)")->required();
  add_force_flag(*train, train_args->force);
  train->add_option("--episodes", train_args->episodes, "Episode cap (default: the problem's)");
  train->add_option("--seed", train_args->seed, "Seed of exploration and resets");
  train->add_option("--problem", train_args->problem_file,
                    "Problem file of hyperparameters, one 'key value' per line (docs/friq.md)");
  // One flag per hyperparameter (the keys of a problem file, '_' written '-'); applied after
  // --problem.
  struct Flag {
    const char* key;
    const char* help;
  };
  static constexpr Flag kFlags[] = {
      {"alpha", "Learning rate"},
      {"gamma", "Discount factor"},
      {"epsilon", "Exploration probability at the start (0 = greedy, the reference)"},
      {"epsilon_decay", "Factor applied to epsilon after each episode"},
      {"epsilon_min", "Floor of the epsilon decay"},
      {"pos_boundary", "Insert a rule when Qdiff exceeds this"},
      {"neg_boundary", "Insert a rule when Qdiff is below this"},
      {"final_tolerance", "Stop criterion: max |q change| in an episode below this"},
      {"reward_threshold", "Stop criterion: episode reward above this"},
      {"max_steps", "Episode limit (time limit) in steps"},
      {"bootstrap_terminal", "true: gamma*Q(s',a') also on termination (the reference); false: r"},
      {"update", "reference (q = Q + Qdiff*w) or gradient (eq. 18)"},
      {"weight_threshold", "Rules with a weight above this are updated"},
  };
  for (const Flag& f : kFlags) {
    std::string name = std::string("--") + f.key;
    std::replace(name.begin(), name.end(), '_', '-');
    const std::string key = f.key;
    train->add_option_function<std::string>(
        name, [train_args, key](const std::string& v) { train_args->set.emplace_back(key, v); },
        f.help);
  }
  train->add_flag("--no-stop", train_args->no_stop,
                  "Run all --episodes, ignoring the stop criterion");
  train->add_flag("--keep-newest", train_args->keep_newest,
                  "Update the newest rule too (drops the reference numofrules quirk)");
  train->add_flag("--no-cache", train_args->no_cache,
                  "Disable the FIVE QModel weight cache (results are bit-identical)");
  train->add_option("--eval-episodes", train_args->eval_episodes,
                    "Also evaluate the final base greedily on this many seeded episodes "
                    "(summary.json 'evaluation')");
  train->callback([train_args, &context] { run_train(*train_args, context); });

  auto reduce_args = std::make_shared<ReduceArgs>();
  CLI::App* reduce = friq->add_subcommand("reduce", "Decremental rule-base reduction");
  reduce->add_option("--rulebase", reduce_args->rulebase, "Rule base file (csv or text)")
      ->required();
  reduce->add_option("--env", reduce_args->env,
                     "Environment (default: the rule base's '# environment:' line): " + known);
  reduce->add_option("--strategy", reduce_args->strategy, "min-q, max-q, group or cell");
  reduce->add_option("--episodes", reduce_args->episodes,
                     "Greedy episodes per evaluation (seeds 0, 1, ...; mean reward; default 1)");
  reduce->add_option("--tolerance", reduce_args->tolerance,
                     "Reward tolerance: 0 = strict (exact match), inf = lenient");
  reduce->add_option("--out", reduce_args->out, "Output directory (written atomically)")
      ->required();
  add_force_flag(*reduce, reduce_args->force);
  reduce->callback([reduce_args, &context] { run_reduce(*reduce_args, context); });

  auto eval_args = std::make_shared<ReduceArgs>();
  CLI::App* eval = friq->add_subcommand("eval", "One greedy episode with a rule base");
  eval->add_option("--rulebase", eval_args->rulebase, "Rule base file (csv or text)")->required();
  eval->add_option("--env", eval_args->env,
                   "Environment (default: the rule base's '# environment:' line): " + known);
  auto eval_episodes = std::make_shared<std::size_t>(1);
  auto eval_seed = std::make_shared<std::optional<std::uint64_t>>();
  eval->add_option(
      "--episodes", *eval_episodes,
      "Greedy episodes with seeds --seed, --seed+1, … (default 1: the reference's run)");
  eval->add_option(
      "--seed", *eval_seed,
      "First reset seed (default 0; with --episodes > 1: " + std::to_string(kEvaluationSeed) + ")");
  eval->callback([eval_args, eval_episodes, eval_seed, &context] {
    const Problem problem = make_problem(environment_of(*eval_args, "eval"));
    const RuleBase rules = load_rule_base(eval_args->rulebase, problem);
    if (context.verbose()) fmt::print("{}", format_rule_base_human(rules, problem));
    if (*eval_episodes == 0) throw Error(ErrorCategory::kUsage, "--episodes must be at least 1");
    if (*eval_episodes == 1) {
      const EvaluationResult r = evaluate_greedy(problem, rules, {}, eval_seed->value_or(0));
      fmt::print("{}: {} rules, {} steps, reward {:.4f}, {}\n", problem.name, rules.size(), r.steps,
                 r.reward,
                 r.terminated
                     ? (problem.success == Success::kReachGoal ? "goal reached" : "terminated")
                     : (r.truncated ? "time limit reached" : "running"));
      return;
    }
    const std::uint64_t first = eval_seed->value_or(kEvaluationSeed);
    const EvaluationSummary e = evaluate_episodes(problem, rules, *eval_episodes, first);
    fmt::print(
        "{}: {} rules, {} episodes (seeds {}…{}): mean return {:.2f} ± {:.2f}, min {}, max {}\n",
        problem.name, rules.size(), *eval_episodes, first, first + *eval_episodes - 1,
        e.mean_return, e.std_return, e.min_return, e.max_return);
  });

  auto show_args = std::make_shared<ReduceArgs>();
  CLI::App* show = friq->add_subcommand("show", "Print a rule base with linguistic labels");
  show->add_option("--rulebase", show_args->rulebase, "Rule base file (csv or text)")->required();
  show->add_option("--env", show_args->env,
                   "Environment (default: the rule base's '# environment:' line): " + known);
  show->callback([show_args] {
    const Problem problem = make_problem(environment_of(*show_args, "show"));
    fmt::print("{}", format_rule_base_human(load_rule_base(show_args->rulebase, problem), problem));
  });

  CLI::App* envs = friq->add_subcommand("envs", "List the registered environments");
  envs->callback([] {
    fmt::print("{:<18} {:<14} {:<12} {:>9} {:>9}  {}\n", "id", "action_space", "observation",
               "max_steps", "threshold", "title");
    for (const EnvSpec& spec : registered_envs()) {
      const auto env = spec.entry_point();
      const Discrete a = env->action_space();
      fmt::print(
          "{:<18} {:<14} {:<12} {:>9} {:>9}  {}\n", spec.id, fmt::format("Discrete({})", a.n),
          fmt::format("Box({})", env->observation_space().size()),
          spec.max_episode_steps ? fmt::format("{}", *spec.max_episode_steps) : "-",
          spec.reward_threshold ? fmt::format("{:g}", *spec.reward_threshold) : "-", spec.title);
    }
  });

  CLI::App* baseline = friq->add_subcommand("baseline", "Baselines on the same environments");
  baseline->require_subcommand(1);
  struct SarsaArgs {
    std::string env;
    std::string out;
    bool force = false;
    std::size_t episodes = 2000;
    double epsilon = 0.0;
    std::uint64_t seed = 0;
    bool friq_start = false;
  };
  auto sarsa_args = std::make_shared<SarsaArgs>();
  CLI::App* sarsa = baseline->add_subcommand("sarsa", "Martin's discrete SARSA (table method)");
  sarsa->add_option("env", sarsa_args->env, "Environment: " + known)->required();
  sarsa->add_option("--out", sarsa_args->out, "Output directory (optional)");
  add_force_flag(*sarsa, sarsa_args->force);
  sarsa->add_option("--episodes", sarsa_args->episodes, "Episode cap");
  sarsa->add_option("--epsilon", sarsa_args->epsilon, "Exploration probability (0 = greedy)");
  sarsa->add_option("--seed", sarsa_args->seed, "Seed of exploration");
  sarsa->add_flag("--friq-start", sarsa_args->friq_start,
                  "Cart-pole: start at [1,0,0,0] instead of [0,0,0,0.01]");
  sarsa->callback([sarsa_args, &context] {
    const OutputPolicy policy =
        sarsa_args->out.empty()
            ? OutputPolicy{}
            : checked_output(sarsa_args->out, "friq baseline sarsa", sarsa_args->force);
    const Problem problem = make_problem(sarsa_args->env);
    SarsaOptions options;
    options.max_episodes = sarsa_args->episodes;
    options.epsilon = sarsa_args->epsilon;
    options.seed = sarsa_args->seed;
    options.martin_start = !sarsa_args->friq_start;
    const SarsaResult r = run_discrete_sarsa(problem, options);
    if (context.verbose()) {
      for (const auto& e : r.episodes)
        fmt::print("episode {:4}  steps {:5}  reward {:12.4f}\n", e.episode, e.steps, e.reward);
    }
    if (!sarsa_args->out.empty())
      write_baseline_outputs(sarsa_args->out, problem, options, r, policy);
    const bool goal = problem.success == Success::kReachGoal;
    if (r.first_success) {
      const std::size_t steps = r.episodes[*r.first_success - 1].steps;
      if (goal) {
        fmt::print(
            "{}: discrete SARSA ({} x {} table) first reached the goal at episode {} "
            "(in {} steps)\n",
            problem.name, r.states, r.actions, *r.first_success, steps);
      } else {
        fmt::print(
            "{}: discrete SARSA ({} x {} table) first lasted the full {} steps at episode "
            "{}\n",
            problem.name, r.states, r.actions, problem.parameters.max_steps, *r.first_success);
      }
    } else if (goal) {
      fmt::print(
          "{}: discrete SARSA ({} x {} table) never reached the goal in {} episodes "
          "(episodes without the goal time out at {} steps)\n",
          problem.name, r.states, r.actions, r.episodes.size(), problem.parameters.max_steps);
      context.exit_code = exit_code::kFailure;
    } else {
      fmt::print("{}: discrete SARSA ({} x {} table) never lasted {} steps in {} episodes\n",
                 problem.name, r.states, r.actions, problem.parameters.max_steps,
                 r.episodes.size());
      context.exit_code = exit_code::kFailure;
    }
  });
}

}  // namespace ethoarena::cli
