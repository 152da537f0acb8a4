#include "ethoarena/five/bench.hpp"

#include <cmath>

#include "fmt/format.h"

namespace ethoarena::five::bench {

std::vector<Row> run(const Options&) { return {}; }

std::string format(const std::vector<Row>& rows) {
  std::string out = "| benchmark | reference ns/call | optimised ns/call | speed-up | note |\n"
                    "|---|---:|---:|---:|---|\n";
  for (const auto& r : rows) {
    const bool ref = !std::isnan(r.reference_ns);
    out += fmt::format("| {} | {} | {:.1f} | {} | {} |\n", r.name,
                       ref ? fmt::format("{:.1f}", r.reference_ns) : "-", r.optimised_ns,
                       ref ? fmt::format("{:.0f}x", r.reference_ns / r.optimised_ns) : "-", r.note);
  }
  return out;
}

}  // namespace ethoarena::five::bench
