#pragma once
/// @file
/// The benchmark table of `ethoarena five bench` (docs/perf.md, section FIVE): every ratio is
/// measured in the same run. FIVE's own rows come from run(); models built on FIVE (core/friq's
/// Q model) add theirs with the same timing helpers and Row type (friq/bench.hpp).

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "ethoarena/five/rule_base.hpp"

namespace ethoarena::five::bench {

struct Row {
  std::string name;     ///< what was measured
  double reference_ns;  ///< reference path, ns per call (NaN if not measured)
  double optimised_ns;  ///< optimised path, ns per call
  std::string note;
};

struct Options {
  double min_seconds = 0.2;  ///< per measurement
  bool scaling = true;       ///< include the rules x dims scaling table
};

/// Seconds of CPU time of this thread: on a shared machine wall time mostly measures the others.
[[nodiscard]] double thread_seconds();

/// CPU ns per call of f, repeated until min_seconds have passed (at least one call). The results
/// are summed into `sink` so the calls cannot be optimised away.
template <class F>
[[nodiscard]] double time_ns(F&& f, double min_seconds, double& sink) {
  sink += f();  // warm-up
  std::size_t calls = 0;
  const double start = thread_seconds();
  double elapsed = 0;
  std::size_t batch = 1;
  while (elapsed < min_seconds) {
    for (std::size_t i = 0; i < batch; ++i)
      sink += f();
    calls += batch;
    elapsed = thread_seconds() - start;
    batch = std::min<std::size_t>(batch * 2, 1 << 16);
  }
  return elapsed * 1e9 / double(calls);
}

/// n consequents uniform in [-1000, 1000) from mt19937_64(seed).
[[nodiscard]] std::vector<double> random_q(std::size_t n, unsigned seed);
/// reference::conclude against Reasoner::conclude on 64 random observations of `rb`.
[[nodiscard]] Row conclusion_row(const std::string& name, const RuleBase& rb, const Options& o,
                                 double& sink);

/// FIVE's rows (rule bases of its own; the cart-pole rows are core/friq's).
[[nodiscard]] std::vector<Row> run(const Options& options = {});
/// A Markdown table of the rows.
[[nodiscard]] std::string format(const std::vector<Row>& rows);

}  // namespace ethoarena::five::bench
