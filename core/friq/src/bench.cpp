#include "ethoarena/friq/bench.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "ethoarena/five/reference.hpp"
#include "ethoarena/friq/presets.hpp"
#include "fmt/format.h"

namespace ethoarena::friq::bench {

using five::bench::random_q;
using five::bench::Row;
using five::bench::time_ns;

std::vector<Row> run(const five::bench::Options& o) {
  std::vector<Row> rows;
  double sink = 0;

  // FRIQ best action over 21 actions on the full 2268-rule cart-pole grid.
  {
    const auto q = random_q(2268, 1);
    const five::RuleBase rb = presets::cartpole_full_grid_rule_base(q);
    QModelOptions cold_opt;
    cold_opt.weight_cache_bytes = 0;
    const QModel cold = presets::cartpole_full_grid(q, cold_opt);
    QModelOptions per_rule_opt = cold_opt;
    per_rule_opt.group_weights = false;
    const QModel per_rule = presets::cartpole_full_grid(q, per_rule_opt);
    const QModel cached = presets::cartpole_full_grid(q);
    const std::vector<double> s = {0, -1, -0.1571, -1};
    const auto& acts = cold.actions();
    const double ref = time_ns(
        [&] {
          std::size_t best = 0;
          double bq = -std::numeric_limits<double>::infinity();
          for (std::size_t v = 0; v < acts.size(); ++v) {
            const double x[] = {s[0], s[1], s[2], s[3], acts[v]};
            const double y = five::reference::conclude(rb, x);
            if (y > bq) {
              bq = y;
              best = v;
            }
          }
          return double(best);
        },
        o.min_seconds, sink);
    const double c = time_ns([&] { return double(cold.best_action(s)); }, o.min_seconds, sink);
    const double pr = time_ns([&] { return double(per_rule.best_action(s)); }, o.min_seconds, sink);
    const double w = time_ns([&] { return double(cached.best_action(s)); }, o.min_seconds, sink);
    QModel learning = presets::cartpole_full_grid(q);
    double dq = 0;
    const double wq = time_ns(
        [&] {
          learning.set_q(17, dq += 1e-3);
          return double(learning.best_action(s));
        },
        o.min_seconds, sink);
    rows.push_back({"best action, 21 actions, 2268 rules (cold)", ref, c,
                    fmt::format("QModel, no weight cache, weights shared per state group ({:.1f}x "
                                "the per-rule rows, {:.1f} us)",
                                pr / c, pr / 1000)});
    rows.push_back({"best action, 21 actions, 2268 rules (repeated state, q changed)", ref, wq,
                    "QModel, cached weights, 21 weighted sums"});
    rows.push_back({"best action, 21 actions, 2268 rules (repeated state, q unchanged)", ref, w,
                    "QModel, cached action values"});
  }
  {
    // 182 rules of the cart-pole grid (the size of the reference FRIQ base), 5 antecedents.
    std::vector<std::size_t> idx(2268);
    std::iota(idx.begin(), idx.end(), 0);
    std::shuffle(idx.begin(), idx.end(), std::mt19937_64(3));
    const five::RuleBase full = presets::cartpole_full_grid_rule_base(random_q(2268, 4));
    auto ves = full.antecedent_ves();
    five::RuleBase rb(ves);
    for (std::size_t k = 0; k < 182; ++k)
      rb.add_rule(full.antecedents(idx[k]), full.consequent(idx[k]));
    rows.push_back(
        five::bench::conclusion_row("conclusion, 5 antecedents, 182 rules", rb, o, sink));
  }
  if (std::isnan(sink)) rows.push_back({"(sink)", std::nan(""), sink, ""});
  return rows;
}

}  // namespace ethoarena::friq::bench
