// One contract, many implementations: every optimised path must reproduce the reference path
// (five::reference, argmin alignment) on random rule bases with NaN antecedents.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "ethoarena/five/conclusion_table.hpp"
#include "ethoarena/five/q_model.hpp"
#include "ethoarena/five/reasoner.hpp"
#include "ethoarena/five/reference.hpp"
#include "random_rule_base.hpp"

namespace ethoarena::five {
namespace {

using testing::RandomSpec;

// An implementation under test, built from a rule base.
struct Engine {
  std::function<double(std::span<const double>)> conclude;
  std::function<std::vector<double>(std::span<const double>)> weights;    // may be empty
  std::function<std::vector<double>(std::span<const double>)> distances;  // may be empty
};

struct Implementation {
  std::string name;
  std::function<bool(const RandomSpec&)> supports;
  std::function<Engine(const RuleBase&)> make;
};

Implementation ReferenceWith(Alignment a, std::string name) {
  return {std::move(name),
          [a](const RandomSpec& s) { return a != Alignment::kFixedResolution || s.uniform; },
          [a](const RuleBase& rb) {
            auto p = std::make_shared<RuleBase>(rb);
            return Engine{[p, a](auto x) { return reference::conclude(*p, x, a); },
                          [p, a](auto x) { return reference::weights(*p, x, a); },
                          [p, a](auto x) { return reference::rule_distances(*p, x, a); }};
          }};
}

Implementation ReasonerWith(Kernel k, Alignment a, std::string name) {
  return {std::move(name),
          [a](const RandomSpec& s) { return a != Alignment::kFixedResolution || s.uniform; },
          [k, a](const RuleBase& rb) {
            auto p = std::make_shared<Reasoner>(rb, ReasonerOptions{a, k});
            return Engine{[p](auto x) { return p->conclude(x); },
                          [p](auto x) { return p->weights(x); },
                          [p](auto x) { return p->rule_distances(x); }};
          }};
}

// The reasoner filled rule by rule (incremental insertion, no rebuild).
Implementation IncrementalReasoner() {
  return {"ReasonerIncremental", [](const RandomSpec&) { return true; },
          [](const RuleBase& rb) {
            RuleBase empty(rb.antecedent_ves(), rb.consequent_ve());
            auto p = std::make_shared<Reasoner>(std::move(empty));
            for (std::size_t k = 0; k < rb.size(); ++k)
              p->add_rule(rb.antecedents(k), rb.consequent(k));
            return Engine{[p](auto x) { return p->conclude(x); },
                          [p](auto x) { return p->weights(x); },
                          [p](auto x) { return p->rule_distances(x); }};
          }};
}

Implementation Table() {
  return {"ConclusionTable", [](const RandomSpec& s) { return s.dims <= 2; },
          [](const RuleBase& rb) {
            auto p = std::make_shared<ConclusionTable>(Reasoner(rb));
            return Engine{[p](auto x) { return p->conclude(x); }, {}, {}};
          }};
}

// QModel: the last dimension is the action (singleton consequents, finite VEs only).
Implementation QModelWith(std::size_t cache_bytes, std::string name,
                          Kernel kernel = Kernel::kAuto) {
  return {std::move(name),
          [](const RandomSpec& s) { return !s.consequent_ve && !s.infinite && s.dims >= 2; },
          [cache_bytes, kernel](const RuleBase& rb) {
            std::vector<VagueEnvironment> states(rb.antecedent_ves().begin(),
                                                 rb.antecedent_ves().end() - 1);
            const auto& ave = rb.antecedent_ves().back();
            // A few actions on the action universe, so best_action's cache path runs too.
            std::vector<double> acts = {ave.universe().front(),
                                        ave.universe()[ave.universe().size() / 3],
                                        ave.universe().back()};
            QModelOptions o;
            o.weight_cache_bytes = cache_bytes;
            o.kernel = kernel;
            auto q = std::make_shared<QModel>(states, ave, acts, o);
            const std::size_t m = rb.dims() - 1;
            for (std::size_t k = 0; k < rb.size(); ++k) {
              const auto a = rb.antecedents(k);
              q->add_rule(a.first(m), a[m], rb.consequent(k));
            }
            return Engine{[q, m](auto x) { return q->evaluate(x.first(m), x[m]); },
                          [q, m](auto x) { return q->weights(x.first(m), x[m]); },
                          {}};
          }};
}

std::vector<Implementation> Implementations() {
  return {ReferenceWith(Alignment::kFixedResolution, "ReferenceFixedResolution"),
          ReferenceWith(Alignment::kBisect, "ReferenceBisect"),
          ReasonerWith(Kernel::kBaseline, Alignment::kAuto, "ReasonerBaseline"),
          ReasonerWith(Kernel::kAvx2, Alignment::kAuto, "ReasonerAvx2"),
          ReasonerWith(Kernel::kAvx512, Alignment::kAuto, "ReasonerAvx512"),
          ReasonerWith(Kernel::kAuto, Alignment::kArgmin, "ReasonerArgmin"),
          ReasonerWith(Kernel::kAuto, Alignment::kFixedResolution, "ReasonerFixedResolution"),
          IncrementalReasoner(),
          Table(),
          QModelWith(0, "QModelCold"),
          QModelWith(std::size_t{1} << 24, "QModelCached"),
          QModelWith(0, "QModelBaselineKernel", Kernel::kBaseline)};
}

struct Case {
  std::string name;
  RandomSpec spec;
};

std::vector<Case> Cases() {
  return {{"Uniform3d", {3, 20, true, false, false, 0.2, 101}},
          {"Arbitrary3d", {3, 20, false, false, false, 0.2, 101}},
          {"Uniform1d", {1, 7, true, false, false, 0.1, 201}},
          {"Uniform2dVe", {2, 9, true, true, false, 0.2, 41}},
          {"Arbitrary5dVe", {5, 30, false, true, false, 0.3, 101}},
          {"Infinite3d", {3, 15, true, false, true, 0.2, 101}},
          {"InfiniteVe2d", {2, 10, false, true, true, 0.2, 41}},
          {"Wide10d", {10, 11, true, false, false, 0.3, 1001}},
          {"Many4d", {4, 300, true, false, false, 0.1, 1001}}};
}

using Param = std::tuple<std::size_t, std::size_t>;  // implementation, case

class FiveEquivalence : public ::testing::TestWithParam<Param> {};

bool SameOrBothNaN(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

TEST_P(FiveEquivalence, MatchesReference) {
  const auto impl = Implementations()[std::get<0>(GetParam())];
  const auto c = Cases()[std::get<1>(GetParam())];
  if (!impl.supports(c.spec)) GTEST_SKIP() << impl.name << " does not take " << c.name;
  std::mt19937_64 rng(1234 + std::get<1>(GetParam()));
  for (int base = 0; base < 4; ++base) {
    const RuleBase rb = testing::random_rule_base(rng, c.spec);
    const Engine e = impl.make(rb);
    for (int t = 0; t < 25; ++t) {
      const auto x = testing::random_observation(rng, rb);
      const auto rd = reference::rule_distances(rb, x);
      const auto w_ref = reference::weights(rb, x);
      const double y_ref = reference::conclude(rb, x);
      if (e.distances) {
        const auto rd2 = e.distances(x);
        ASSERT_EQ(rd2.size(), rd.size());
        for (std::size_t k = 0; k < rd.size(); ++k)
          ASSERT_EQ(rd2[k], rd[k]) << "rule " << k;
      }
      if (e.weights) {
        const auto w = e.weights(x);
        ASSERT_EQ(w.size(), w_ref.size());
        for (std::size_t k = 0; k < w.size(); ++k) {
          if (std::isnan(w_ref[k])) {
            ASSERT_TRUE(std::isnan(w[k])) << "rule " << k;
          } else {
            ASSERT_NEAR(w[k], w_ref[k], 1e-12) << "rule " << k;
          }
        }
      }
      const double y = e.conclude(x);
      if (SameOrBothNaN(y, y_ref)) continue;
      ASSERT_FALSE(std::isnan(y) || std::isnan(y_ref)) << y << " vs " << y_ref;
      if (const auto& cve = rb.consequent_ve()) {
        // Quantised output: a 1e-16 difference in the vague conclusion may flip a tie between
        // two neighbouring grid points, nothing more.
        const auto& u = cve->universe();
        const auto i = static_cast<long>(u.align(y));
        const auto j = static_cast<long>(u.align(y_ref));
        ASSERT_LE(std::abs(i - j), 1) << y << " vs " << y_ref;
        continue;
      }
      double scale = std::abs(y_ref);
      if (!std::isnan(w_ref[0])) {
        double s = 0;
        double sw = 0;
        for (std::size_t k = 0; k < rb.size(); ++k) {
          s += w_ref[k] * std::abs(rb.consequent(k));
          sw += w_ref[k];
        }
        scale = std::max(scale, s / sw);
      }
      ASSERT_LE(std::abs(y - y_ref), 1e-12 * scale) << y << " vs " << y_ref;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllPaths, FiveEquivalence,
                         ::testing::Combine(::testing::Range<std::size_t>(0,
                                                                          Implementations().size()),
                                            ::testing::Range<std::size_t>(0, Cases().size())),
                         [](const ::testing::TestParamInfo<Param>& info) {
                           return Implementations()[std::get<0>(info.param)].name + "_" +
                                  Cases()[std::get<1>(info.param)].name;
                         });

TEST(FiveKernels, AllVersionsBitIdentical) {
  std::mt19937_64 rng(99);
  const RuleBase rb = testing::random_rule_base(rng, {6, 257, true, false, false, 0.2, 1001});
  const Reasoner base(rb, {Alignment::kAuto, Kernel::kBaseline});
  const Reasoner avx2(rb, {Alignment::kAuto, Kernel::kAvx2});
  const Reasoner avx512(rb, {Alignment::kAuto, Kernel::kAvx512});
  for (int t = 0; t < 200; ++t) {
    const auto x = testing::random_observation(rng, rb);
    const double y = base.conclude(x);
    EXPECT_TRUE(SameOrBothNaN(y, avx2.conclude(x)));
    EXPECT_TRUE(SameOrBothNaN(y, avx512.conclude(x)));
    EXPECT_EQ(base.weights(x), avx512.weights(x));
  }
}

}  // namespace
}  // namespace ethoarena::five
