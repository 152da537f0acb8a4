#include "ethoarena/five/bench.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "ethoarena/five/conclusion_table.hpp"
#include "ethoarena/five/presets.hpp"
#include "ethoarena/five/reasoner.hpp"
#include "ethoarena/five/reference.hpp"
#include "fmt/format.h"

namespace ethoarena::five::bench {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Seconds of CPU time of this thread: on a shared machine wall time mostly measures the others.
double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// CPU ns per call of f, repeated until min_seconds have passed (at least one call). The results
// are summed into `sink` so the calls cannot be optimised away.
template <class F>
double time_ns(F&& f, double min_seconds, double& sink) {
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

std::vector<double> random_q(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> d(-1000, 1000);
  std::vector<double> q(n);
  for (auto& v : q)
    v = d(rng);
  return q;
}

// Triangle partitions with `terms` Ruspini sets on a 1001-point universe [0, 1].
VagueEnvironment ruspini_ve(std::size_t terms) {
  std::vector<ScalingPoint> p;
  for (std::size_t t = 0; t < terms; ++t) {
    p.push_back(ScalingPoint::symmetric(double(t) / double(terms - 1), double(terms - 1)));
  }
  return VagueEnvironment::from_points(Universe::linspace(0, 1, 1001), p);
}

RuleBase random_rule_base(std::size_t dims, std::size_t rules, unsigned seed, double nan_rate) {
  std::mt19937_64 rng(seed);
  std::vector<VagueEnvironment> ves(dims, ruspini_ve(5));
  RuleBase rb(std::move(ves));
  std::uniform_real_distribution<double> x(0, 1);
  std::uniform_real_distribution<double> q(-1, 1);
  std::bernoulli_distribution nan(nan_rate);
  std::vector<double> a(dims);
  for (std::size_t r = 0; r < rules; ++r) {
    for (auto& v : a)
      v = nan(rng) ? kNaN : x(rng);
    rb.add_rule(a, q(rng));
  }
  return rb;
}

std::vector<std::vector<double>> observations(const RuleBase& rb, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> xs(n, std::vector<double>(rb.dims()));
  for (auto& x : xs) {
    for (std::size_t i = 0; i < rb.dims(); ++i) {
      const auto& u = rb.antecedent_ve(i).universe();
      std::uniform_real_distribution<double> d(u.front(), u.back());
      x[i] = d(rng);
    }
  }
  return xs;
}

void conclusion_rows(std::vector<Row>& rows, const std::string& name, const RuleBase& rb,
                     const Options& o, double& sink) {
  const auto xs = observations(rb, 64, 5);
  std::size_t i = 0;
  const Reasoner r(rb);
  const double ref =
      time_ns([&] { return reference::conclude(rb, xs[i++ % xs.size()]); }, o.min_seconds, sink);
  const double opt = time_ns([&] { return r.conclude(xs[i++ % xs.size()]); }, o.min_seconds, sink);
  rows.push_back({name, ref, opt, fmt::format("kernel {}", r.kernel_name())});
}

}  // namespace

std::vector<Row> run(const Options& o) {
  std::vector<Row> rows;
  double sink = 0;

  // FRIQ best action over 21 actions on the full 2268-rule cart-pole grid.
  {
    const auto q = random_q(2268, 1);
    const RuleBase rb = presets::cartpole_full_grid_rule_base(q);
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
            const double y = reference::conclude(rb, x);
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

  conclusion_rows(rows, "conclusion, 10 antecedents, 11 rules", random_rule_base(10, 11, 2, 0.3), o,
                  sink);
  {
    // 182 rules of the cart-pole grid (the size of the reference FRIQ base), 5 antecedents.
    std::vector<std::size_t> idx(2268);
    std::iota(idx.begin(), idx.end(), 0);
    std::shuffle(idx.begin(), idx.end(), std::mt19937_64(3));
    const RuleBase full = presets::cartpole_full_grid_rule_base(random_q(2268, 4));
    auto ves = full.antecedent_ves();
    RuleBase rb(ves);
    for (std::size_t k = 0; k < 182; ++k)
      rb.add_rule(full.antecedents(idx[k]), full.consequent(idx[k]));
    conclusion_rows(rows, "conclusion, 5 antecedents, 182 rules", rb, o, sink);
  }
  {
    const RuleBase rb = random_rule_base(1, 9, 6, 0.0);
    const Reasoner r(rb);
    const ConclusionTable t(r);
    const auto xs = observations(rb, 64, 7);
    std::size_t i = 0;
    const double ref =
        time_ns([&] { return reference::conclude(rb, xs[i++ % 64]); }, o.min_seconds, sink);
    const double opt = time_ns([&] { return t.conclude(xs[i++ % 64]); }, o.min_seconds, sink);
    rows.push_back({"conclusion, 1 antecedent, 9 rules, look-up table", ref, opt,
                    fmt::format("{} entries", t.entries())});
  }
  if (o.scaling) {
    for (const std::size_t dims : {1, 2, 4, 8, 16}) {
      for (const std::size_t rules : {10, 100, 1000, 10000, 100000}) {
        const RuleBase rb = random_rule_base(dims, rules, unsigned(dims * 1000 + rules), 0.1);
        const Reasoner r(rb);
        const auto xs = observations(rb, 16, 9);
        std::size_t i = 0;
        const double opt =
            time_ns([&] { return r.conclude(xs[i++ % 16]); }, o.min_seconds / 4, sink);
        rows.push_back({fmt::format("scaling: {} dims x {} rules", dims, rules), kNaN, opt,
                        fmt::format("{:.3f} ns per rule x dim", opt / double(dims * rules))});
      }
    }
  }
  if (std::isnan(sink)) rows.push_back({"(sink)", kNaN, sink, ""});
  return rows;
}

std::string format(const std::vector<Row>& rows) {
  std::string out =
      "| benchmark (thread CPU time) | reference ns/call | optimised ns/call | speed-up | note |\n"
      "|---|---:|---:|---:|---|\n";
  for (const auto& r : rows) {
    const bool ref = !std::isnan(r.reference_ns);
    out += fmt::format("| {} | {} | {:.1f} | {} | {} |\n", r.name,
                       ref ? fmt::format("{:.0f}", r.reference_ns) : "-", r.optimised_ns,
                       ref ? fmt::format("{:.0f}x", r.reference_ns / r.optimised_ns) : "-", r.note);
  }
  return out;
}

}  // namespace ethoarena::five::bench
