#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/reference.hpp"
#include "ethoarena/friq/presets.hpp"

// friq::QModel against FIVE's reference path (the test body speaks FIVE's names).
namespace ethoarena::five {
namespace {

using friq::QModel;
using friq::QModelOptions;
namespace presets = friq::presets;

std::vector<double> RandomQ(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> d(-1000, 1000);
  std::vector<double> q(n);
  for (auto& v : q)
    v = d(rng);
  return q;
}

// Quantised cart-pole states: on the rule grid, between grid points and 0 (not a grid value).
std::vector<std::vector<double>> States() {
  return {{0, -1, -0.1571, -1}, {1, 0, 0.0524, 1},  {-1, 1, 0, -1},
          {0, 0, 0, 0},         {1, -1, 0.2094, 1}, {-1, 0, -0.0786, 0}};
}

TEST(FiveQModel, DefaultsFollowFriq) {
  const QModel q = presets::cartpole_q_model();
  EXPECT_EQ(q.state_dims(), 4u);
  EXPECT_EQ(q.lambda(), 5.0);
  EXPECT_EQ(q.actions().size(), 21u);
  EXPECT_EQ(q.size(), 0u);
  const std::vector<double> s = {0, 0, 0, 0};
  EXPECT_TRUE(std::isnan(q.evaluate(s, 0.0)));
  EXPECT_EQ(q.best_action(s), 0u);  // all NaN: the first action
}

TEST(FiveQModel, ActionValuesMatchReferenceColdAndCached) {
  const auto qv = RandomQ(2268, 1);
  QModelOptions cold;
  cold.weight_cache_bytes = 0;
  const QModel a = presets::cartpole_full_grid(qv, cold);
  const QModel b = presets::cartpole_full_grid(qv);
  const RuleBase rb = presets::cartpole_full_grid_rule_base(qv);
  std::vector<double> va(21);
  std::vector<double> vb(21);
  const auto states = States();
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& s = states[i];
    a.action_values(s, va);
    b.action_values(s, vb);  // fills the cache
    b.action_values(s, vb);  // uses it
    for (std::size_t v = 0; v < 21; ++v) {
      const double x[] = {s[0], s[1], s[2], s[3], a.actions()[v]};
      const double ref = reference::conclude(rb, x);
      EXPECT_EQ(va[v], vb[v]) << "cached and cold differ";
      EXPECT_NEAR(va[v], ref, 1e-12 * 1000) << v;
      EXPECT_EQ(va[v], a.evaluate(s, a.actions()[v]));
    }
  }
}

TEST(FiveQModel, BestActionIsTheFirstMaximum) {
  QModel q = presets::cartpole_full_grid(std::vector<double>(2268, 0.0));
  const std::vector<double> s = {1, 0, 0.0524, 1};
  EXPECT_EQ(q.best_action(s), 0u);  // all zero: -1.0, the first action
  // Make actions 7 and 12 (same state) equally best: the lower index wins.
  const auto k7 = q.find_rule(s, q.actions()[7]);
  const auto k12 = q.find_rule(s, q.actions()[12]);
  ASSERT_TRUE(k7 && k12);
  q.set_q(*k7, 5);
  q.set_q(*k12, 5);
  EXPECT_EQ(q.best_action(s), 7u);
  q.set_q(*k12, 6);  // a q change must be seen through the weight cache
  EXPECT_EQ(q.best_action(s), 12u);
}

TEST(FiveQModel, ExactHitWeightsAreOnePerHit) {
  QModel q = presets::cartpole_q_model();
  const std::vector<double> s = {1, 0, 0, 1};
  q.add_rule(s, 0.5, 3);
  q.add_rule(std::vector<double>{-1, 0, 0, 1}, 0.5, 7);
  const auto w = q.weights(s, 0.5);
  EXPECT_EQ(w, (std::vector<double>{1, 0}));
  EXPECT_EQ(q.evaluate(s, 0.5), 3);
  // A duplicate rule: both get weight 1 (unnormalised), Q is their mean.
  q.add_rule(s, 0.5, 5);
  EXPECT_EQ(q.weights(s, 0.5), (std::vector<double>{1, 0, 1}));
  EXPECT_EQ(q.evaluate(s, 0.5), 4);
}

TEST(FiveQModel, InsertionInvalidatesTheWeightCache) {
  QModel q = presets::cartpole_q_model();
  const std::vector<double> s = {1, 0, 0, 1};
  q.add_rule(std::vector<double>{-1, -1, -0.2094, -1}, -1, 10);
  q.add_rule(std::vector<double>{1, 1, 0.2094, 1}, 1, 20);
  const std::size_t before = q.best_action(s);
  q.add_rule(s, q.actions()[3], 100);  // an exact hit for action 3
  EXPECT_NE(before, 3u);
  EXPECT_EQ(q.best_action(s), 3u);
  q.remove_rule(2);
  EXPECT_EQ(q.best_action(s), before);
}

TEST(FiveQModel, AppendedRulesExtendCachedRowsBitIdentically) {
  // Rules appended one by one (cached rows extended in place) against a cold model: same bits.
  QModelOptions cold_options;
  cold_options.weight_cache_bytes = 0;
  QModel cached = presets::cartpole_q_model();
  QModel cold = presets::cartpole_q_model(cold_options);
  const QModel grid = presets::cartpole_full_grid(RandomQ(2268, 7));
  std::vector<double> vc(cached.actions().size()), vu(vc.size());
  for (std::size_t k = 0; k < 300; k += 1) {
    const std::size_t r = (k * 37) % grid.size();
    cached.add_rule(grid.state_of(r), grid.action_of(r), grid.q(r));
    cold.add_rule(grid.state_of(r), grid.action_of(r), grid.q(r));
    for (const auto& s : States()) {
      cached.action_values(s, vc);
      cold.action_values(s, vu);
      for (std::size_t v = 0; v < vc.size(); ++v) {
        ASSERT_EQ(std::isnan(vc[v]), std::isnan(vu[v]));
        if (!std::isnan(vc[v])) {
          ASSERT_EQ(vc[v], vu[v]) << "rule " << k;
          ASSERT_EQ(vc[v], cached.evaluate(s, cached.actions()[v]));
          ASSERT_EQ(vc[v], cold.evaluate(s, cold.actions()[v]));
        }
      }
    }
  }
  const RuleBase rb = cached.to_rule_base();
  const auto s = States()[1];
  for (std::size_t v = 0; v < vc.size(); ++v) {
    const double x[] = {s[0], s[1], s[2], s[3], cached.actions()[v]};
    cached.action_values(s, vc);
    EXPECT_NEAR(vc[v], reference::conclude(rb, x), 1e-12 * 1000);
  }
}

// The cold path shares the weights of a state group when rules share their state antecedents
// (here: random states of the cart-pole grid, each with a random subset of the actions, some state
// antecedents don't-care): it must give the bits of the per-rule rows (cold and cached).
TEST(FiveQModel, GroupedColdPathIsBitIdenticalToPerRuleRows) {
  const QModel grid = presets::cartpole_full_grid(RandomQ(2268, 11));
  std::mt19937_64 rng(5);
  std::bernoulli_distribution keep(0.6);
  std::bernoulli_distribution dont_care(0.1);
  for (const Kernel kernel : {Kernel::kAuto, Kernel::kAvx2, Kernel::kBaseline}) {
    QModelOptions cold_options;
    cold_options.weight_cache_bytes = 0;
    cold_options.kernel = kernel;
    QModelOptions cached_options;
    cached_options.kernel = kernel;
    QModelOptions per_rule_options = cold_options;
    per_rule_options.group_weights = false;
    QModel cold = presets::cartpole_q_model(cold_options);
    QModel cached = presets::cartpole_q_model(cached_options);
    QModel per_rule = presets::cartpole_q_model(per_rule_options);
    for (std::size_t r = 0; r < grid.size(); r += 21) {
      std::vector<double> s(grid.state_of(r).begin(), grid.state_of(r).end());
      if (dont_care(rng)) s[1] = std::numeric_limits<double>::quiet_NaN();
      for (std::size_t v = 0; v < 21; ++v) {
        if (!keep(rng)) continue;
        cold.add_rule(s, grid.action_of(r + v), grid.q(r + v));
        cached.add_rule(s, grid.action_of(r + v), grid.q(r + v));
        per_rule.add_rule(s, grid.action_of(r + v), grid.q(r + v));
      }
    }
    std::vector<double> vc(21), vu(21), vp(21);
    std::uniform_real_distribution<double> u(-1, 1);
    auto states = States();
    for (int i = 0; i < 20; ++i) {
      states.push_back({u(rng) * 2, u(rng) * 2, u(rng) * 0.2, u(rng) * 2});
    }
    states.push_back({std::numeric_limits<double>::quiet_NaN(), 0.3, 0.01, -0.2});
    for (const auto& s : states) {
      cold.action_values(s, vu);
      cached.action_values(s, vc);
      per_rule.action_values(s, vp);
      for (std::size_t v = 0; v < 21; ++v) {
        ASSERT_EQ(std::isnan(vc[v]), std::isnan(vu[v]));
        if (!std::isnan(vc[v])) {
          ASSERT_EQ(vc[v], vu[v]) << "action " << v;
          ASSERT_EQ(vp[v], vu[v]) << "action " << v;
        }
      }
    }
    // After a removal the groups are rebuilt.
    cold.remove_rule(3);
    cached.remove_rule(3);
    cold.action_values(states.back(), vu);
    cached.action_values(states.back(), vc);
    for (std::size_t v = 0; v < 21; ++v)
      EXPECT_EQ(vc[v], vu[v]);
  }
}

TEST(FiveQModel, SignificantWeightsAreTheFilteredWeights) {
  QModelOptions cold_options;
  cold_options.weight_cache_bytes = 0;
  for (const bool cache : {true, false}) {
    const QModel q =
        presets::cartpole_full_grid(RandomQ(2268, 3), cache ? QModelOptions{} : cold_options);
    std::vector<std::pair<std::size_t, double>> got;
    for (const auto& s : States()) {
      for (const double a : {q.actions()[0], q.actions()[7], 0.05}) {
        const auto w = q.weights(s, a);
        std::vector<std::pair<std::size_t, double>> want;
        for (std::size_t k = 0; k < w.size(); ++k) {
          if (w[k] > 0.05) want.emplace_back(k, w[k]);
        }
        q.significant_weights(s, a, 0.05, got);
        EXPECT_EQ(got, want);
        q.significant_weights(s, a, 1e-4, got);
        std::size_t many = 0;
        for (const double x : w)
          many += x > 1e-4 ? 1 : 0;
        EXPECT_EQ(got.size(), many);
      }
    }
  }
}

TEST(FiveQModel, FindRuleIsAnExactAntecedentLookUp) {
  QModel q = presets::cartpole_q_model();
  q.add_rule(std::vector<double>{-1, 0, 0, 1}, 0.5, 1);
  q.add_rule(std::vector<double>{-1, 0, 0, 1}, -0.5, 2);
  q.add_rule(std::vector<double>{1, NAN, 0, 1}, 0.5, 3);
  EXPECT_EQ(q.find_rule(std::vector<double>{-1, 0, 0, 1}, -0.5), 1u);
  EXPECT_EQ(q.find_rule(std::vector<double>{-1, -0.0, 0, 1}, 0.5), 0u);  // -0 matches 0
  EXPECT_EQ(q.find_rule(std::vector<double>{1, NAN, 0, 1}, 0.5), 2u);
  EXPECT_FALSE(q.find_rule(std::vector<double>{-1, 0, 0, 1}, 0.4).has_value());
  q.remove_rule(0);
  EXPECT_EQ(q.find_rule(std::vector<double>{-1, 0, 0, 1}, -0.5), 0u);
  EXPECT_FALSE(q.find_rule(std::vector<double>{-1, 0, 0, 1}, 0.5).has_value());
  EXPECT_EQ(q.find_rule(std::vector<double>{1, NAN, 0, 1}, 0.5), 1u);
}

TEST(FiveQModel, NaNAntecedentsAreDontCare) {
  QModel q = presets::cartpole_q_model();
  q.add_rule(std::vector<double>{NAN, 0, 0, NAN}, 0.0, 2);
  q.add_rule(std::vector<double>{1, 1, 0.1, 1}, 1.0, 8);
  const RuleBase rb = q.to_rule_base();
  for (const auto& s : States()) {
    for (const double a : {-1.0, 0.0, 0.3}) {
      const double x[] = {s[0], s[1], s[2], s[3], a};
      EXPECT_NEAR(q.evaluate(s, a), reference::conclude(rb, x), 1e-12 * 8);
    }
  }
  EXPECT_TRUE(q.find_rule(std::vector<double>{NAN, 0, 0, NAN}, 0.0).has_value());
}

TEST(FiveQModel, BadInput) {
  QModel q = presets::cartpole_q_model();
  EXPECT_THROW(q.add_rule(std::vector<double>{0, 0, 0}, 0, 0), Error);
  EXPECT_THROW(q.add_rule(std::vector<double>{0, 0, 0, 100}, 0, 0), Error);
  EXPECT_THROW(q.add_rule(std::vector<double>{0, 0, 0, 0}, 9, 0), Error);
  EXPECT_THROW(q.add_rule(std::vector<double>{0, 0, 0, 0}, 0, NAN), Error);
  q.add_rule(std::vector<double>{0, 0, 0, 0}, 0, 1);
  EXPECT_THROW((void)q.evaluate(std::vector<double>{0, 0, INFINITY, 0}, 0), Error);
  EXPECT_THROW((void)q.best_action(std::vector<double>{0, 0}), Error);
  EXPECT_THROW(q.set_q(5, 1), Error);
  const VagueEnvironment inf(Universe::from_points({0, 1}), {1, INFINITY});
  EXPECT_THROW(QModel({inf}, presets::cartpole_action_ve(), {0.0}), Error);
}

}  // namespace
}  // namespace ethoarena::five
