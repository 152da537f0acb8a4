#pragma once
/// @file
/// `ethoarena sst bench --distributed`: the distributed Strange Situation Test next to its
/// baselines, all measured in one run of one process tree, so the ratios hold on a loaded machine
/// too.
///
/// - Lock-step: `sst run --inprocess` and `sst run --frame-rate 0` (distributed, lock-step) as
/// child
///   processes of this one, in alternation, `pairs` times; wall time of each and the CPU time of
///   the distributed one's whole tree (the launcher and the six components it reaps), per tick; the
///   two report directories compared byte for byte. Then `frame_pairs` distributed runs with one
///   PNG frame per simulated second.
/// - Real time: a distributed `sst run --realtime` on its own domain; this process listens as one
///   more participant and times sense → decide → act (the arena's write of the decision view of
///   step k → the dog brain's command for step k here), then `ddsperf ping` ↔ `ddsperf pong` at the
///   same 10 Hz and 400-byte samples on the same DDS configuration (waitset, as our components
///   take data). ddsperf prints half the round trip; the table shows the full round trip.

#include <filesystem>
#include <string>

namespace ethoarena::cli {

struct SstBenchOptions {
  int pairs = 3;                 ///< lock-step in-process / distributed pairs (frames off)
  int frame_pairs = 1;           ///< distributed lock-step runs at 1 frame per simulated second
  double realtime_seconds = 20;  ///< real-time window (0: skip the real-time part)
  std::uint64_t seed = 3;
  int domain = 220;  ///< lock-step runs; real time uses domain + 1, ddsperf domain + 2
  std::filesystem::path work_dir;  ///< empty: a fresh directory under the system temp dir
  bool keep = false;               ///< keep work_dir (reports, logs) afterwards
};

/// Runs the benchmark and prints its tables on stdout; returns 0, or 1 when a run failed or a
/// distributed report differs from the in-process one.
int run_sst_bench(const SstBenchOptions& options);

}  // namespace ethoarena::cli
