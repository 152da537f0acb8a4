#pragma once
/// @file
/// The home-care run's report: report.json (format `ethoarena.homecare.report/1`, keys in a fixed
/// order, numbers rounded to 1 ms / 0.1 mm, byte-identical for equal runs), report.txt (the same
/// as a table), and SVG plots: latency.svg (detection and delivery latency per incident against the
/// targets), positioning.svg (error distribution), day1.svg (tag height, observations, automaton
/// states and alert level over day 1), plan.svg (the apartment with zones, beacons, day 1's tracks
/// and the incidents), timeline.csv (day 1 every 10 s). The directory appears complete or not at
/// all (StagedOutputDir).

#include <filesystem>
#include <string>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/homecare/monitoring_run.hpp"

namespace ethoarena::homecare {

/// report.json's text.
[[nodiscard]] std::string report_json(const RunResult& result);
/// timeline.csv's text: day 1 every 10 s (truth, fix, observations, states, alert level, robot).
[[nodiscard]] std::string timeline_csv(const RunResult& result);
/// report.txt's text.
[[nodiscard]] std::string report_text(const RunResult& result);
/// Writes the report directory under `policy` (check_output_dir rules).
void write_report(const RunResult& result, const std::filesystem::path& dir,
                  const OutputPolicy& policy);

}  // namespace ethoarena::homecare
