// Golden values (tests/data/five/golden.txt): the dissertation's Table 2 weights and the worked
// alignment asymmetry on -8:0.016:8 (docs/five.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "ethoarena/five/presets.hpp"
#include "ethoarena/five/reasoner.hpp"
#include "ethoarena/five/reference.hpp"

namespace ethoarena::five {
namespace {

std::map<std::string, double> golden() {
  std::ifstream in(std::string(ETHOARENA_TEST_DATA_DIR) + "/five/golden.txt");
  EXPECT_TRUE(in) << "tests/data/five/golden.txt missing";
  std::map<std::string, double> g;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    double v = 0;
    ls >> key >> v;
    g[key] = v;
  }
  return g;
}

// Both values rounded to 5 significant digits must be equal.
double Round5(double v) {
  const double scale = std::pow(10.0, 4 - std::floor(std::log10(std::abs(v))));
  return std::round(v * scale) / scale;
}
void ExpectSignificant(double actual, double expected) {
  EXPECT_DOUBLE_EQ(Round5(actual), Round5(expected)) << "actual " << actual;
}

TEST(FiveGolden, AlignmentAsymmetryOnMinus8To8) {
  const auto g = golden();
  const Universe u = Universe::colon(-8, 0.016, 8);
  ASSERT_EQ(u.size(), 1001u);
  for (const Alignment a : {Alignment::kArgmin, Alignment::kBisect, Alignment::kFixedResolution}) {
    EXPECT_NEAR(u.snap(1.0, a), g.at("align_plus_one"), 1e-12);
    EXPECT_NEAR(u.snap(-1.0, a), g.at("align_minus_one"), 1e-12);
  }
  const auto ve = VagueEnvironment::constant(u, 1.0);
  EXPECT_NEAR(ve.distance(0, -1), 1.008, 1e-12);
  EXPECT_NEAR(ve.distance(0, 1), 0.992, 1e-12);
}

TEST(FiveGolden, ColonOperatorIsSymmetric) {
  const Universe u = Universe::colon(-8, 0.016, 8);
  for (std::size_t i = 0; i < u.size(); ++i)
    EXPECT_EQ(u[i], -u[u.size() - 1 - i]) << i;
  EXPECT_EQ(u[500], 0.0);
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

}  // namespace
}  // namespace ethoarena::five
