#pragma once
// The equivalence suite shared by FIVE's optimised paths (equivalence_test.cpp) and models built on
// FIVE (tests/unit/friq); include it from one file per test binary, which defines
// Implementations(): on random rule bases (random_rule_base.hpp) an implementation must give
// the reference path's rule distances bit for bit, its weights within 1e-12 and its conclusions
// within 1e-12 relative (one grid step for quantised consequents).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "ethoarena/five/reference.hpp"
#include "random_rule_base.hpp"

namespace ethoarena::five::testing {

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

struct Case {
  std::string name;
  RandomSpec spec;
};

inline std::vector<Case> Cases() {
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

inline bool SameOrBothNaN(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

/// Random rule bases of case `case_index`, 25 random observations each, against five::reference.
inline void ExpectMatchesReference(const Implementation& impl, std::size_t case_index) {
  std::mt19937_64 rng(1234 + case_index);
  for (int base = 0; base < 4; ++base) {
    const RuleBase rb = testing::random_rule_base(rng, Cases()[case_index].spec);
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

/// The implementations under test: defined once per test binary (five_tests: FIVE's paths,
/// friq_tests: friq::QModel), run by the suite below over every case.
std::vector<Implementation> Implementations();

using EquivalenceParam = std::tuple<std::size_t, std::size_t>;  // implementation, case

class FiveEquivalence : public ::testing::TestWithParam<EquivalenceParam> {};

TEST_P(FiveEquivalence, MatchesReference) {
  const auto impl = Implementations()[std::get<0>(GetParam())];
  const std::size_t c = std::get<1>(GetParam());
  if (!impl.supports(Cases()[c].spec)) {
    GTEST_SKIP() << impl.name << " does not take " << Cases()[c].name;
  }
  ExpectMatchesReference(impl, c);
}

INSTANTIATE_TEST_SUITE_P(AllPaths, FiveEquivalence,
                         ::testing::Combine(::testing::Range<std::size_t>(0,
                                                                          Implementations().size()),
                                            ::testing::Range<std::size_t>(0, Cases().size())),
                         [](const ::testing::TestParamInfo<EquivalenceParam>& info) {
                           return Implementations()[std::get<0>(info.param)].name + "_" +
                                  Cases()[std::get<1>(info.param)].name;
                         });

}  // namespace ethoarena::five::testing
