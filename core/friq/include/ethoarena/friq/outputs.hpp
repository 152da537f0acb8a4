#pragma once
/// @file
/// Result files of the `ethoarena friq` verbs, written into a StagedOutputDir (complete or absent):
/// - training: episodes.csv (episode,steps,reward,rules), rulebase.csv (antecedents then q, full
///   precision), rulebase.txt (linguistic labels), summary.json, learning.svg (steps, reward and
///   rule count per episode, as dissertation Figs. 12-14);
/// - reduction: rulebase.csv / .txt of the reduced base, evaluations.csv, summary.json,
///   reduction.svg (Figs. 16-18);
/// - baseline: episodes.csv, summary.json, learning.svg.
/// Every number is formatted deterministically (%.17g or fixed decimals), so the same run gives the
/// same bytes.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/friq/learner.hpp"
#include "ethoarena/friq/reduction.hpp"
#include "ethoarena/friq/sarsa.hpp"

namespace ethoarena::friq {

[[nodiscard]] std::string format_episodes_csv(const std::vector<EpisodeRecord>& episodes);
[[nodiscard]] std::string format_evaluations_csv(
    const std::vector<ReductionEvaluation>& evaluations);

/// What a training run records beyond the run itself (summary.json).
struct TrainingRecord {
  std::string problem_file;                     ///< --problem, empty if none
  std::optional<EvaluationSummary> evaluation;  ///< --eval-episodes
  std::uint64_t evaluation_first_seed = 0;
};

/// The y-axis wording of steps per episode: "steps survived" for balancing tasks, "steps to the
/// goal" (a time-out at max_steps) for goal tasks (Problem::success).
[[nodiscard]] std::string steps_axis_label(const Problem& problem);

/// Writes a training run into `dir` (staged; replaces an existing directory on success where
/// `policy` allows it: ethoarena/common/staged_output.hpp).
void write_training_outputs(const std::filesystem::path& dir, const Problem& problem,
                            const LearnerOptions& options, const ConstructionResult& result,
                            const EvaluationResult& evaluation, const OutputPolicy& policy = {},
                            const TrainingRecord& record = {});
void write_reduction_outputs(const std::filesystem::path& dir, const Problem& problem,
                             const std::string& strategy, const ReductionOptions& options,
                             const ReductionResult& result, const OutputPolicy& policy = {});
void write_baseline_outputs(const std::filesystem::path& dir, const Problem& problem,
                            const SarsaOptions& options, const SarsaResult& result,
                            const OutputPolicy& policy = {});

}  // namespace ethoarena::friq
