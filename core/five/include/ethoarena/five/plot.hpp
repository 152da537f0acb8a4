#pragma once
/// @file
/// FIVEDrawPart (dissertation Fig. 20): per variable, the fuzzy partition, its scaling function
/// and the partition reconstructed from the vague environment, as one stacked SVG chart.

#include <filesystem>
#include <vector>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/common/svg.hpp"
#include "ethoarena/five/linguistic.hpp"

namespace ethoarena::five {

/// The three-panel chart of one variable.
[[nodiscard]] svg::Chart partition_chart(const Variable& variable);
/// Writes `<variable>.svg` for every input and output into `dir` (complete or absent, via
/// StagedOutputDir). Returns the files written (final paths).
/// `policy` says whether an existing `dir` may be replaced (ethoarena/common/staged_output.hpp).
std::vector<std::filesystem::path> write_partition_plots(const LinguisticRuleBase& rb,
                                                         const std::filesystem::path& dir,
                                                         const OutputPolicy& policy = {});

}  // namespace ethoarena::five
