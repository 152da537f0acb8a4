// FIVE benchmarks (docs/perf.md, section FIVE). Run: build/bin/five_bench. The rows on the FRIQ
// cart-pole model (BestAction*, Conclusion182x5*) are in friq_bench (tests/bench/friq).
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include "bench_inputs.hpp"
#include "ethoarena/five/conclusion_table.hpp"
#include "ethoarena/five/linguistic.hpp"
#include "ethoarena/five/reasoner.hpp"
#include "ethoarena/five/reference.hpp"
#include "ethoarena/five/rule_table.hpp"

#ifdef ETHOARENA_HAVE_FUZZYLITE
#include <fl/Headers.h>
#endif

namespace five = ethoarena::five;

namespace {

using ethoarena::five::bench_inputs::Loop;
using ethoarena::five::bench_inputs::Observations;

five::VagueEnvironment Ruspini(std::size_t terms) {
  std::vector<five::ScalingPoint> p;
  for (std::size_t t = 0; t < terms; ++t) {
    p.push_back(five::ScalingPoint::symmetric(double(t) / double(terms - 1), double(terms - 1)));
  }
  return five::VagueEnvironment::from_points(five::Universe::linspace(0, 1, 1001), p);
}

five::RuleBase RandomRuleBase(std::size_t dims, std::size_t rules, unsigned seed) {
  std::mt19937_64 rng(seed);
  five::RuleBase rb(std::vector<five::VagueEnvironment>(dims, Ruspini(5)));
  std::uniform_real_distribution<double> x(0, 1);
  std::bernoulli_distribution nan(0.1);
  std::vector<double> a(dims);
  for (std::size_t r = 0; r < rules; ++r) {
    for (auto& v : a)
      v = nan(rng) ? std::numeric_limits<double>::quiet_NaN() : x(rng);
    rb.add_rule(a, x(rng) - 0.5);
  }
  return rb;
}

void Conclusion10x11Reference(benchmark::State& st) {
  const auto rb = RandomRuleBase(10, 11, 2);
  Loop(st, Observations(rb, 64), [&](const auto& x) { return five::reference::conclude(rb, x); });
}
BENCHMARK(Conclusion10x11Reference);
void Conclusion10x11Reasoner(benchmark::State& st) {
  const auto rb = RandomRuleBase(10, 11, 2);
  const five::Reasoner r(rb);
  Loop(st, Observations(rb, 64), [&](const auto& x) { return r.conclude(x); });
}
BENCHMARK(Conclusion10x11Reasoner);
void Conclusion1dLookUpTable(benchmark::State& st) {
  const auto rb = RandomRuleBase(1, 9, 6);
  const five::ConclusionTable t{five::Reasoner(rb)};
  Loop(st, Observations(rb, 64), [&](const auto& x) { return t.conclude(x); });
}
BENCHMARK(Conclusion1dLookUpTable);
void Conclusion1dReasoner(benchmark::State& st) {
  const auto rb = RandomRuleBase(1, 9, 6);
  const five::Reasoner r(rb);
  Loop(st, Observations(rb, 64), [&](const auto& x) { return r.conclude(x); });
}
BENCHMARK(Conclusion1dReasoner);

// Scaling: rules x dims.
void Scaling(benchmark::State& st) {
  const auto rb = RandomRuleBase(std::size_t(st.range(1)), std::size_t(st.range(0)), 7);
  const five::Reasoner r(rb);
  Loop(st, Observations(rb, 16), [&](const auto& x) { return r.conclude(x); });
  st.counters["ns_per_rule_dim"] = benchmark::Counter(
      double(st.range(0) * st.range(1)),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(Scaling)
    ->ArgsProduct({{10, 100, 1000, 10000, 100000}, {1, 2, 4, 8, 16}})
    ->ArgNames({"rules", "dims"});

// A complete Takagi-Sugeno rule base: `inputs` inputs with `terms` Ruspini triangles each and a
// constant per rule, the same FLL text for fuzzylite and for FIVE.
five::LinguisticRuleBase CompleteTs(std::size_t inputs, std::size_t terms) {
  five::LinguisticRuleBase rb;
  rb.name = "ts";
  for (std::size_t i = 0; i < inputs; ++i) {
    five::Variable v;
    v.name = "x" + std::to_string(i);
    v.min = 0;
    v.max = 1;
    for (std::size_t t = 0; t < terms; ++t) {
      const double c = double(t) / double(terms - 1);
      const double h = 1.0 / double(terms - 1);
      v.terms.push_back({"t" + std::to_string(t),
                         five::Term::Shape::kTriangle,
                         {std::max(0.0, c - h), c, std::min(1.0, c + h)}});
    }
    rb.inputs.push_back(v);
  }
  five::Variable y;
  y.name = "y";
  y.min = -1;
  y.max = 1;
  std::size_t total = 1;
  for (std::size_t i = 0; i < inputs; ++i)
    total *= terms;
  std::mt19937_64 rng(5);
  for (std::size_t k = 0; k < total; ++k) {
    y.terms.push_back({"c" + std::to_string(k),
                       five::Term::Shape::kConstant,
                       {std::uniform_real_distribution<double>(-1, 1)(rng)}});
    five::LinguisticRule r;
    std::size_t code = k;
    for (std::size_t i = 0; i < inputs; ++i) {
      r.antecedents.push_back(code % terms);
      code /= terms;
    }
    r.consequents.push_back(k);
    rb.rules.push_back(r);
  }
  rb.outputs.push_back(y);
  return rb;
}

std::vector<std::vector<double>> UnitObservations(std::size_t dims) {
  std::mt19937_64 rng(11);
  std::vector<std::vector<double>> xs(64, std::vector<double>(dims));
  for (auto& x : xs)
    for (auto& v : x)
      v = std::uniform_real_distribution<double>(0, 1)(rng);
  return xs;
}

void FiveTakagiSugeno(benchmark::State& st) {
  const auto lrb = CompleteTs(std::size_t(st.range(0)), std::size_t(st.range(1)));
  const five::Reasoner r = lrb.compile(0);
  Loop(st, UnitObservations(lrb.inputs.size()), [&](const auto& x) { return r.conclude(x); });
  st.counters["calls_per_s"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(FiveTakagiSugeno)
    ->Args({3, 5})
    ->Args({5, 3})
    ->Args({2, 11})
    ->ArgNames({"inputs", "terms"});

#ifdef ETHOARENA_HAVE_FUZZYLITE
void FuzzyliteTakagiSugeno(benchmark::State& st) {
  const auto lrb = CompleteTs(std::size_t(st.range(0)), std::size_t(st.range(1)));
  std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(five::to_fll(lrb)));
  std::string status;
  if (!engine->isReady(&status)) {
    st.SkipWithError(status.c_str());
    return;
  }
  std::vector<fl::InputVariable*> in;
  for (std::size_t i = 0; i < engine->numberOfInputVariables(); ++i)
    in.push_back(engine->getInputVariable(i));
  fl::OutputVariable* out = engine->getOutputVariable(0);
  const auto xs = UnitObservations(in.size());
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& x = xs[i++ % xs.size()];
    for (std::size_t k = 0; k < in.size(); ++k)
      in[k]->setValue(x[k]);
    engine->process();
    benchmark::DoNotOptimize(out->getValue());
  }
  st.counters["calls_per_s"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(FuzzyliteTakagiSugeno)
    ->Args({3, 5})
    ->Args({5, 3})
    ->Args({2, 11})
    ->ArgNames({"inputs", "terms"});
#endif

}  // namespace
