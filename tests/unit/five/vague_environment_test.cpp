#include "ethoarena/five/vague_environment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"

namespace ethoarena::five {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(FiveVagueEnvironment, CumulativeTrapezoid) {
  const Universe u = Universe::from_points({0, 1, 3, 4});
  const VagueEnvironment ve(u, {1, 3, 1, 1});
  EXPECT_FALSE(ve.is_infinite());
  EXPECT_EQ(ve.values(), (std::vector<double>{0, 2, 6, 7}));
  EXPECT_EQ(ve.distance(0, 3), 6);
  EXPECT_EQ(ve.distance(3, 0), 6);
  EXPECT_EQ(ve.distance(NAN, 3), 0);  // don't care
  EXPECT_EQ(ve.vague_position(4), 7);
}

TEST(FiveVagueEnvironment, ConstantScalingIsWeightedDistance) {
  const auto ve = VagueEnvironment::constant(Universe::colon(-8, 0.016, 8), 2.0);
  EXPECT_NEAR(ve.distance(-1.008, 0.992), 4.0, 1e-12);
}

TEST(FiveVagueEnvironment, InfiniteFlagForm) {
  const Universe u = Universe::from_points({0, 1, 2, 3, 4});
  const VagueEnvironment ve(u, {1, 1, kInf, 1, 1});
  ASSERT_TRUE(ve.is_infinite());
  EXPECT_EQ(ve.values()[0], -1);
  EXPECT_EQ(ve.values()[1], 1);
  EXPECT_EQ(ve.values()[2], kInf);
  EXPECT_EQ(ve.values()[3], kInf);
  EXPECT_EQ(ve.values()[4], 1);
  EXPECT_EQ(ve.distance(0, 1), 1);
  EXPECT_EQ(ve.distance(3, 4), 1);
  EXPECT_EQ(ve.distance(0, 4), -2);  // two Inf segments in between
  EXPECT_EQ(ve.distance(1, 3), -2);
  EXPECT_EQ(ve.distance(2, 3), -1);
}

TEST(FiveVagueEnvironment, ValueOfVaguePosition) {
  const Universe u = Universe::from_points({0, 1, 3, 4});
  const VagueEnvironment ve(u, {1, 3, 1, 1});  // VE 0 2 6 7
  EXPECT_EQ(ve.value_of(0), 0);
  EXPECT_EQ(ve.value_of(1), 0);  // tie between 0 and 2: first index
  EXPECT_EQ(ve.value_of(1.1), 1);
  EXPECT_EQ(ve.value_of(6.6), 4);
  EXPECT_THROW((void)ve.value_of(7.5), Error);
  EXPECT_THROW((void)ve.value_of(-0.1), Error);
  EXPECT_THROW((void)ve.value_of(NAN), Error);
  for (std::size_t i = 0; i < u.size(); ++i)
    EXPECT_EQ(ve.value_of(ve.values()[i]), u[i]);
}

TEST(FiveVagueEnvironment, ValueOfInInfiniteForm) {
  const Universe u = Universe::from_points({0, 1, 2, 3, 4});
  const VagueEnvironment ve(u, {1, 1, kInf, 1, 1});
  EXPECT_EQ(ve.value_of(0), 0);
  EXPECT_EQ(ve.value_of(0.9), 1);
  EXPECT_EQ(ve.value_of(-1), 2);  // one Inf segment passed
  EXPECT_EQ(ve.value_of(-2), 3);
}

TEST(FiveVagueEnvironment, MembershipReconstruction) {
  // Ruspini triangles of width 1 on 0:0.1:3: scaling 1, so mu reaches 0 one unit from the core.
  const auto ve = VagueEnvironment::constant(Universe::colon(0, 0.1, 3), 1.0);
  const auto mu = ve.membership(1.0);
  EXPECT_DOUBLE_EQ(mu[10], 1.0);
  EXPECT_NEAR(mu[5], 0.5, 1e-12);
  EXPECT_NEAR(mu[15], 0.5, 1e-12);
  EXPECT_EQ(mu[0], 0.0);
  EXPECT_EQ(mu[20], 0.0);
  const Universe u = Universe::from_points({0, 1, 2, 3, 4});
  const VagueEnvironment inf(u, {1, 1, kInf, 1, 1});
  const auto m2 = inf.membership(0);
  EXPECT_EQ(m2[4], 0.0);
}

TEST(FiveVagueEnvironment, RejectsBadScaling) {
  const Universe u = Universe::from_points({0, 1});
  EXPECT_THROW(VagueEnvironment(u, {1}), Error);
  EXPECT_THROW(VagueEnvironment(u, {1, -1}), Error);
  EXPECT_THROW(VagueEnvironment(u, {1, NAN}), Error);
  const VagueEnvironment ve(u, {1, 1});
  EXPECT_THROW((void)ve.distance(0, 2), Error);
  EXPECT_THROW((void)ve.distance(0, INFINITY), Error);
}

}  // namespace
}  // namespace ethoarena::five
