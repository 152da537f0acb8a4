#pragma once
/// @file
/// What a run leaves for the ethologist: `report.txt` (a table per episode), `report.json` (the
/// stable format documented in docs/sst.md, "format": "ethoarena.sst.report/1"), `timeline.csv`
/// (time, episode, class, contact, every automaton state), `plan_view.svg` (the room with the dog's
/// and the humans' tracks per episode, dissertation Figs. 30–31) and `states.svg` (states over
/// time, Fig. 32) and `time_budget.svg` (seconds per class and episode). Numbers are rounded to the
/// millisecond so equal runs give byte-identical files.

#include <filesystem>
#include <string>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/sst/in_process_run.hpp"

namespace ethoarena::sst {

[[nodiscard]] std::string report_json(const RunResult& r);
[[nodiscard]] std::string report_text(const RunResult& r);
[[nodiscard]] std::string timeline_csv(const RunResult& r);
[[nodiscard]] std::string plan_view_svg(const RunResult& r);
/// Every state of the trace over time, in panels, with the episodes as labelled bands.
[[nodiscard]] std::string states_svg(const RunResult& r);
/// The observer's coding per episode: stacked bars of the exclusive classes (playing, exploring,
/// at the door, passive) with contact and proximity per person beside them.
[[nodiscard]] std::string time_budget_svg(const RunResult& r);

/// Writes all six files into `dir` (staged: the directory appears complete or not at all).
/// `policy` says whether an existing `dir` may be replaced (ethoarena/common/staged_output.hpp).
void write_report(const RunResult& r, const std::filesystem::path& dir,
                  const OutputPolicy& policy = {});

}  // namespace ethoarena::sst
