#include "ethoarena/friq/outputs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "ethoarena/common/build_info.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/common/svg.hpp"

namespace ethoarena::friq {

namespace {

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json parameters_json(const LearningParameters& p) {
  nlohmann::ordered_json j;
  j["alpha"] = p.alpha;
  j["gamma"] = p.gamma;
  j["epsilon_decay"] = p.epsilon_decay;
  j["epsilon_min"] = p.epsilon_min;
  j["qdiff_pos_boundary"] = p.qdiff_pos_boundary;
  j["qdiff_neg_boundary"] = p.qdiff_neg_boundary;
  j["qdiff_final_tolerance"] = p.qdiff_final_tolerance;
  j["reward_good_above"] = p.reward_good_above;
  j["max_steps"] = p.max_steps;
  j["max_episodes"] = p.max_episodes;
  j["bootstrap_terminal"] = p.bootstrap_terminal;
  j["initial_q"] = p.initial_q;
  return j;
}

// Legends sit in a fixed right margin of the chart (about 20 characters at 11 px), so series
// labels are short; the panel titles say the rest.
constexpr std::size_t kLegendChars = 20;

std::string legend(std::string label) {
  if (label.size() > kLegendChars) label.resize(kLegendChars);
  return label;
}

svg::Panel panel(std::string title, std::string y_label, std::vector<double> x,
                 std::vector<double> y, std::string color, bool step = false) {
  svg::Panel p;
  p.title = std::move(title);
  p.x_label = "episode";
  p.y_label = std::move(y_label);
  svg::Series s;
  s.label = legend(p.y_label);
  s.x = std::move(x);
  s.y = std::move(y);
  s.color = std::move(color);
  s.step = step;
  p.series.push_back(std::move(s));
  return p;
}

}  // namespace

std::string steps_axis_label(const Problem& problem) {
  return problem.success == Success::kReachGoal ? "steps to the goal" : "steps survived";
}

namespace {

svg::Chart learning_chart(const std::string& title, const Problem& problem,
                          const std::vector<EpisodeRecord>& episodes, bool with_rules) {
  std::vector<double> x, steps, reward, rules, added;
  std::size_t prev = episodes.empty() ? 0 : episodes.front().rules;
  for (const auto& e : episodes) {
    x.push_back(static_cast<double>(e.episode));
    steps.push_back(static_cast<double>(e.steps));
    reward.push_back(e.reward);
    rules.push_back(static_cast<double>(e.rules));
    added.push_back(static_cast<double>(e.rules) - static_cast<double>(prev));
    prev = e.rules;
  }
  svg::Chart chart;
  chart.title = title;
  const std::string steps_title =
      problem.success == Success::kReachGoal
          ? fmt::format("steps to reach the goal per episode ({} = time-out, goal not reached)",
                        problem.parameters.max_steps)
          : fmt::format("steps survived per episode (time limit {})", problem.parameters.max_steps);
  chart.panels.push_back(panel(steps_title, steps_axis_label(problem), x, steps, "#2ca02c"));
  chart.panels.push_back(panel("cumulative reward per episode", "reward", x, reward, "#d62728"));
  if (with_rules) {
    svg::Panel p = panel("number of rules, and rules added in each episode", "rules", x, rules,
                         "#1f77b4", true);
    svg::Series s;
    s.label = "rules added";
    s.x = x;
    s.y = added;
    s.color = "magenta";
    s.step = true;
    p.series.push_back(std::move(s));
    chart.panels.push_back(std::move(p));
  }
  return chart;
}

}  // namespace

std::string format_episodes_csv(const std::vector<EpisodeRecord>& episodes) {
  std::string out = "episode,steps,reward,rules\n";
  for (const auto& e : episodes)
    out += fmt::format("{},{},{:.17g},{}\n", e.episode, e.steps, e.reward, e.rules);
  return out;
}

std::string format_evaluations_csv(const std::vector<ReductionEvaluation>& evaluations) {
  std::string out = "evaluation,rules,steps,reward,removed,removed_q,accepted\n";
  for (const auto& e : evaluations) {
    out += fmt::format("{},{},{},{:.17g},{},{:.17g},{}\n", e.evaluation, e.rules, e.steps, e.reward,
                       e.removed, e.removed_q, e.accepted ? 1 : 0);
  }
  return out;
}

namespace {
// summary.json with the program that wrote it (version and commit: provenance, as report.json).
void write_summary(const StagedOutputDir& out, nlohmann::ordered_json j) {
  j["program"] = {{"name", "ethoarena"},
                  {"version", std::string(program_version())},
                  {"commit", std::string(program_commit())}};
  write_file_atomically(out.path("summary.json"), j.dump(2) + "\n");
}
}  // namespace

void write_training_outputs(const std::filesystem::path& dir, const Problem& problem,
                            const LearnerOptions& options, const ConstructionResult& result,
                            const EvaluationResult& evaluation, const OutputPolicy& policy,
                            const TrainingRecord& record) {
  StagedOutputDir out(dir, policy);
  write_file_atomically(out.path("episodes.csv"), format_episodes_csv(result.episodes));
  write_file_atomically(out.path("rulebase.csv"), format_rule_base_csv(result.rules, problem));
  write_file_atomically(out.path("rulebase.txt"), format_rule_base_human(result.rules, problem));
  nlohmann::ordered_json j;
  j["environment"] = problem.name;
  j["title"] = problem.title;
  j["episodes"] = result.episodes.size();
  j["converged"] = result.converged;
  j["converged_episode"] = result.converged_episode;
  j["total_steps"] = result.total_steps;
  j["rules"] = result.rules.size();
  if (!result.episodes.empty()) {
    j["final_steps"] = result.episodes.back().steps;
    j["final_reward"] = number_or_null(result.episodes.back().reward);
  }
  j["greedy_evaluation"] = {{"steps", evaluation.steps},
                            {"reward", number_or_null(evaluation.reward)},
                            {"terminated", evaluation.terminated},
                            {"truncated", evaluation.truncated}};
  j["seed"] = options.seed;
  j["epsilon"] = options.epsilon;
  j["update"] = options.update == UpdateForm::kReference ? "reference" : "gradient";
  j["weight_threshold"] = options.weight_threshold;
  j["exclude_newest_rule"] = options.exclude_newest_rule;
  j["max_episodes"] = options.max_episodes.value_or(problem.parameters.max_episodes);
  j["stop_on_convergence"] = options.stop_on_convergence;
  j["parameters"] = parameters_json(problem.parameters);
  j["problem_file"] = record.problem_file.empty() ? nlohmann::ordered_json(nullptr)
                                                  : nlohmann::ordered_json(record.problem_file);
  if (record.evaluation) {
    const EvaluationSummary& e = *record.evaluation;
    j["evaluation"] = {{"episodes", e.episodes.size()},
                       {"first_seed", record.evaluation_first_seed},
                       {"mean_return", number_or_null(e.mean_return)},
                       {"std_return", number_or_null(e.std_return)},
                       {"min_return", number_or_null(e.min_return)},
                       {"max_return", number_or_null(e.max_return)}};
  }
  write_summary(out, std::move(j));
  svg::write_chart(
      learning_chart("FRIQ-learning: " + problem.title, problem, result.episodes, true),
      out.path("learning.svg"));
  out.commit();
}

void write_reduction_outputs(const std::filesystem::path& dir, const Problem& problem,
                             const std::string& strategy, const ReductionOptions& options,
                             const ReductionResult& result, const OutputPolicy& policy) {
  StagedOutputDir out(dir, policy);
  write_file_atomically(out.path("rulebase.csv"), format_rule_base_csv(result.rules, problem));
  write_file_atomically(out.path("rulebase.txt"), format_rule_base_human(result.rules, problem));
  write_file_atomically(out.path("evaluations.csv"), format_evaluations_csv(result.evaluations));
  nlohmann::ordered_json j;
  j["environment"] = problem.name;
  j["strategy"] = strategy;
  j["tolerance"] = number_or_null(options.tolerance);
  j["lenient"] = std::isinf(options.tolerance);
  j["evaluations"] = result.evaluations.size();
  j["initial_rules"] = result.evaluations.empty() ? 0 : result.evaluations.front().rules;
  j["rules"] = result.rules.size();
  j["steps"] = result.steps;
  j["reward"] = number_or_null(result.reward);
  write_summary(out, std::move(j));
  std::vector<double> x, steps, reward, rules, kept;
  std::size_t current = result.evaluations.empty() ? 0 : result.evaluations.front().rules;
  for (const auto& e : result.evaluations) {
    x.push_back(static_cast<double>(e.evaluation));
    steps.push_back(static_cast<double>(e.steps));
    reward.push_back(e.reward);
    if (e.accepted) current = e.rules;
    rules.push_back(static_cast<double>(current));
  }
  svg::Chart chart;
  chart.title = "Decremental reduction (" + strategy + "): " + problem.title;
  chart.panels.push_back(panel(steps_axis_label(problem) + " per evaluation",
                               steps_axis_label(problem), x, steps, "#2ca02c"));
  chart.panels.push_back(panel("cumulative reward per evaluation", "reward", x, reward, "#d62728"));
  chart.panels.push_back(panel("rules kept", "rules", x, rules, "#1f77b4", true));
  for (auto& p : chart.panels)
    p.x_label = "evaluation";
  svg::write_chart(chart, out.path("reduction.svg"));
  out.commit();
}

void write_baseline_outputs(const std::filesystem::path& dir, const Problem& problem,
                            const SarsaOptions& options, const SarsaResult& result,
                            const OutputPolicy& policy) {
  StagedOutputDir out(dir, policy);
  write_file_atomically(out.path("episodes.csv"), format_episodes_csv(result.episodes));
  nlohmann::ordered_json j;
  j["environment"] = problem.name;
  j["method"] = "discrete SARSA (Martin's table method)";
  j["states"] = result.states;
  j["actions"] = result.actions;
  j["episodes"] = result.episodes.size();
  j["first_success"] = result.first_success ? nlohmann::ordered_json(*result.first_success)
                                            : nlohmann::ordered_json(nullptr);
  j["success"] = problem.success == Success::kReachGoal
                     ? "goal reached (an episode that lasts max_steps timed out)"
                     : "lasted max_steps";
  j["alpha"] = options.alpha;
  j["gamma"] = options.gamma;
  j["epsilon"] = options.epsilon;
  j["seed"] = options.seed;
  write_summary(out, std::move(j));
  svg::write_chart(
      learning_chart("Discrete SARSA: " + problem.title, problem, result.episodes, false),
      out.path("learning.svg"));
  out.commit();
}

}  // namespace ethoarena::friq
