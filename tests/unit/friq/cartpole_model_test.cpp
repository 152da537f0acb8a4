// The FRIQ cart-pole model (friq::presets) read by FIVE: the dissertation's Table 2 weights on the
// full 2268-rule grid (tests/data/five/golden.txt) on the reference path, Reasoner and QModel; the
// action list by the colon operator; the rule-table format round trip and the reference 182-rule
// base on this model.
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

#include "../five/golden_values.hpp"
#include "ethoarena/five/reasoner.hpp"
#include "ethoarena/five/reference.hpp"
#include "ethoarena/five/rule_table.hpp"
#include "ethoarena/friq/presets.hpp"

// The test bodies speak FIVE's names (they moved here from tests/unit/five with the model).
namespace ethoarena::five {
namespace {

using friq::QModel;
using testing::ExpectSignificant;
using testing::golden;
namespace presets = friq::presets;

TEST(FiveGolden, CartPoleActionsByTheColonOperator) {
  const auto acts = presets::cartpole_actions();
  ASSERT_EQ(acts.size(), 21u);
  EXPECT_EQ(acts[6], -0.3999999999999999);  // docs/five.md, colon operator
  EXPECT_EQ(acts[11], 0.09999999999999998);
}

class FiveTable2 : public ::testing::Test {
 protected:
  static constexpr double kObs[] = {0, -1, -0.1571, -1, 0.2};
  void Check(const std::vector<double>& w) {
    const auto g = golden();
    ASSERT_EQ(w.size(), 2268u);
    ExpectSignificant(w[13 - 1], g.at("table2_rule_0013"));
    ExpectSignificant(w[55 - 1], g.at("table2_rule_0055"));
    ExpectSignificant(w[1189 - 1], g.at("table2_rule_1189"));
    ExpectSignificant(w[1566 - 1], g.at("table2_rule_1566"));
  }
};

TEST_F(FiveTable2, ReferencePath) {
  RuleBase rb = presets::cartpole_full_grid_rule_base(std::vector<double>(2268, 0.0));
  EXPECT_EQ(rb.lambda(), 5.0);
  Check(reference::weights(rb, kObs));
}

TEST_F(FiveTable2, Reasoner) {
  const Reasoner r(presets::cartpole_full_grid_rule_base(std::vector<double>(2268, 0.0)));
  Check(r.weights(kObs));
}

TEST_F(FiveTable2, QModel) {
  const QModel q = presets::cartpole_full_grid(std::vector<double>(2268, 0.0));
  Check(q.weights(std::span<const double>(kObs, 4), kObs[4]));
}

TEST_F(FiveTable2, OtherLambdasDoNotMatch) {
  RuleBase rb = presets::cartpole_full_grid_rule_base(std::vector<double>(2268, 0.0));
  const auto g = golden();
  for (const double l : {4.0, 6.0}) {
    rb.set_lambda(l);
    const auto w = reference::weights(rb, kObs);
    EXPECT_GT(std::abs(w[55 - 1] - g.at("table2_rule_0055")), 1e-4) << "lambda " << l;
  }
}

TEST(FiveRuleTable, RoundTripsBitExactly) {
  std::vector<double> q(2268);
  for (std::size_t i = 0; i < q.size(); ++i)
    q[i] = std::sin(double(i)) * 1e3 / 7.0;
  const RuleBase rb = presets::cartpole_full_grid_rule_base(q);
  const auto t = to_rule_table(rb, {"s1", "s2", "s3", "s4", "a", "q"});
  const auto back = parse_rule_table(to_csv(t), "rt.csv");
  EXPECT_EQ(back.names, t.names);
  ASSERT_EQ(back.values.size(), t.values.size());
  for (std::size_t i = 0; i < t.values.size(); ++i)
    EXPECT_EQ(back.values[i], t.values[i]);
  auto ves = presets::cartpole_state_ves();
  ves.push_back(presets::cartpole_action_ve());
  RuleBase rb2(ves);
  add_rules(rb2, back);
  const double x[] = {0, -1, -0.1571, -1, 0.2};
  EXPECT_EQ(reference::conclude(rb2, x), reference::conclude(rb, x));
}

// The reference 182-rule FRIQ base (tests/data/five): it loads, and the
// QModel and the reference path agree on it.
TEST(FiveRuleTable, LoadsTheReferenceFriqRuleBase) {
  const auto t =
      load_rule_table(std::string(ETHOARENA_TEST_DATA_DIR) + "/five/cartpole_58ep_rulebase.txt");
  ASSERT_EQ(t.rows(), 182u);
  ASSERT_EQ(t.columns, 6u);
  QModel q = presets::cartpole_q_model();
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double s[] = {t.at(r, 0), t.at(r, 1), t.at(r, 2), t.at(r, 3)};
    q.add_rule(s, t.at(r, 4), t.at(r, 5));
  }
  const RuleBase rb = q.to_rule_base();
  const std::vector<double> s = {1, 0, 0, 0};  // the FRIQ start state, quantised
  std::vector<double> qv(21);
  q.action_values(s, qv);
  double scale = 0;
  for (std::size_t k = 0; k < rb.size(); ++k)
    scale = std::max(scale, std::abs(rb.consequent(k)));
  for (std::size_t v = 0; v < 21; v += 5) {
    const double x[] = {s[0], s[1], s[2], s[3], q.actions()[v]};
    EXPECT_NEAR(qv[v], reference::conclude(rb, x), 1e-12 * scale);
  }
}

}  // namespace
}  // namespace ethoarena::five
