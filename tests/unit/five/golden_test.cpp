// Golden values (tests/data/five/golden.txt): the worked alignment asymmetry on -8:0.016:8
// (docs/five.md). The dissertation's Table 2 weights on the cart-pole grid are checked in
// tests/unit/friq/cartpole_model_test.cpp (the cart-pole model is core/friq's).
#include <gtest/gtest.h>

#include "ethoarena/five/universe.hpp"
#include "ethoarena/five/vague_environment.hpp"
#include "golden_values.hpp"

namespace ethoarena::five {
namespace {

using testing::golden;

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
}

}  // namespace
}  // namespace ethoarena::five
