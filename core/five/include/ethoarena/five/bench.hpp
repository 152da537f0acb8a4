#pragma once
/// @file
/// The benchmark table of `ethoarena five bench` (docs/perf.md, section FIVE): every ratio is
/// measured in the same run.

#include <string>
#include <vector>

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

[[nodiscard]] std::vector<Row> run(const Options& options = {});
/// A Markdown table of the rows.
[[nodiscard]] std::string format(const std::vector<Row>& rows);

}  // namespace ethoarena::five::bench
