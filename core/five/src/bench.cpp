#include "ethoarena/five/bench.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "ethoarena/five/conclusion_table.hpp"
#include "ethoarena/five/reasoner.hpp"
#include "ethoarena/five/reference.hpp"
#include "fmt/format.h"

namespace ethoarena::five::bench {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

}  // namespace

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

std::vector<double> random_q(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> d(-1000, 1000);
  std::vector<double> q(n);
  for (auto& v : q)
    v = d(rng);
  return q;
}

Row conclusion_row(const std::string& name, const RuleBase& rb, const Options& o, double& sink) {
  const auto xs = observations(rb, 64, 5);
  std::size_t i = 0;
  const Reasoner r(rb);
  const double ref =
      time_ns([&] { return reference::conclude(rb, xs[i++ % xs.size()]); }, o.min_seconds, sink);
  const double opt = time_ns([&] { return r.conclude(xs[i++ % xs.size()]); }, o.min_seconds, sink);
  return {name, ref, opt, fmt::format("kernel {}", r.kernel_name())};
}

std::vector<Row> run(const Options& o) {
  std::vector<Row> rows;
  double sink = 0;

  rows.push_back(conclusion_row("conclusion, 10 antecedents, 11 rules",
                                random_rule_base(10, 11, 2, 0.3), o, sink));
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
