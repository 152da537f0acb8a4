#pragma once
/// @file
/// core/friq's rows of `ethoarena five bench` (docs/perf.md, section FIVE): greedy best action of
/// friq::QModel on the full 2268-rule cart-pole grid (cold, cached weights, cached values) against
/// the reference path, and FIVE's Reasoner on 182 cart-pole rules. Same timing and Row type as
/// five::bench.

#include <vector>

#include "ethoarena/five/bench.hpp"

namespace ethoarena::friq::bench {

[[nodiscard]] std::vector<five::bench::Row> run(const five::bench::Options& options = {});

}  // namespace ethoarena::friq::bench
