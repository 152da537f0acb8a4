#include "ethoarena/five/scaling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/vague_environment.hpp"

namespace ethoarena::five {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(FiveScaling, TrimfAndTrapmfBecomeSlopes) {
  EXPECT_EQ(from_trimf(0, 0.5, 2), (ScalingPoint{0.5, 2.0, 1.0 / 1.5}));
  EXPECT_EQ(from_trimf(1, 1, 2).left, kInf);
  const auto t = from_trapmf(0.1, 0.3, 0.6, 0.85);
  EXPECT_EQ(t[0], (ScalingPoint{0.3, 1 / 0.2, 0.0}));
  EXPECT_EQ(t[1], (ScalingPoint{0.6, 0.0, 1 / (0.85 - 0.6)}));
  EXPECT_THROW((void)from_trimf(2, 1, 3), Error);
}

TEST(FiveScaling, RuspiniPartitionGivesConstantBetweenCores) {
  const Universe u = Universe::linspace(0, 4, 41);
  // Ruspini triangles with cores 0, 1, 2, 4: slopes 1/(gap).
  const std::vector<ScalingPoint> p = {from_trimf(0, 0, 1), from_trimf(0, 1, 2),
                                       from_trimf(1, 2, 4), from_trimf(2, 4, 4)};
  const auto s = scaling_function(u, p);
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double expect = u[i] < 2 ? 1.0 : 0.5;
    EXPECT_NEAR(s[i], expect, 1e-15) << u[i];
  }
}

TEST(FiveScaling, LinearBetweenDifferentSlopesAndDissertationFig20Points) {
  // Fig. 20 points [0 3; 0.5 1; 1 3] on 0:0.25:1.
  const Universe u = Universe::colon(0, 0.25, 1);
  const std::vector<ScalingPoint> p = {ScalingPoint::symmetric(0, 3),
                                       ScalingPoint::symmetric(0.5, 1),
                                       ScalingPoint::symmetric(1, 3)};
  const auto s = scaling_function(u, p);
  EXPECT_DOUBLE_EQ(s[0], 3);
  EXPECT_DOUBLE_EQ(s[1], 2);
  EXPECT_DOUBLE_EQ(s[2], 1);
  EXPECT_DOUBLE_EQ(s[3], 2);
  EXPECT_DOUBLE_EQ(s[4], 3);  // last point on the last core: its left value
}

TEST(FiveScaling, BeforeFirstAndAfterLastCore) {
  const Universe u = Universe::colon(0, 1, 10);
  const std::vector<ScalingPoint> p = {{3, 5, 6}, {7, 8, 9}};
  const auto s = scaling_function(u, p);
  EXPECT_EQ(s[0], 5);
  EXPECT_EQ(s[2], 5);
  EXPECT_EQ(s[3], 6);  // half-open interval: the core itself belongs to the segment after it
  EXPECT_EQ(s[7], 9);
  EXPECT_EQ(s[10], 9);
  const std::vector<ScalingPoint> one = {{5, 1, 2}};
  const auto s1 = scaling_function(u, one);
  EXPECT_EQ(s1[4], 1);
  EXPECT_EQ(s1[5], 2);
  EXPECT_EQ(s1[10], 2);
}

TEST(FiveScaling, UnsortedPointsAreSortedStably) {
  const Universe u = Universe::colon(0, 1, 4);
  const std::vector<ScalingPoint> a = {{3, 2, 2}, {1, 1, 1}};
  const std::vector<ScalingPoint> b = {{1, 1, 1}, {3, 2, 2}};
  EXPECT_EQ(scaling_function(u, a), scaling_function(u, b));
}

TEST(FiveScaling, NonLinearModeStaysBetweenTheSlopes) {
  const Universe u = Universe::colon(0, 0.5, 10);
  const std::vector<ScalingPoint> p = {ScalingPoint::symmetric(0, 3),
                                       ScalingPoint::symmetric(10, 1)};
  const auto lin = scaling_function(u, p);
  const auto nl = scaling_function(u, p, 1.0);
  EXPECT_DOUBLE_EQ(nl.front(), 3);
  for (std::size_t i = 1; i + 1 < u.size(); ++i) {
    EXPECT_GE(nl[i], 1 - 1e-12);
    EXPECT_LE(nl[i], 3 + 1e-12);
    EXPECT_NE(nl[i], lin[i]);
  }
  // s1 < s2 mirrors the shape.
  const std::vector<ScalingPoint> q = {ScalingPoint::symmetric(0, 1),
                                       ScalingPoint::symmetric(10, 3)};
  const auto nl2 = scaling_function(u, q, 1.0);
  for (std::size_t i = 0; i < u.size(); ++i)
    EXPECT_NEAR(nl2[i], nl[u.size() - 1 - i], 1e-9);
}

TEST(FiveScaling, MergeFollowsFiveMergeScF) {
  const std::vector<double> a = {1, kInf, 0, NAN, 2, 0};
  const std::vector<double> b = {1, 3, 0, 4, kInf, 5};
  const auto m = merge_scaling(a, b);
  EXPECT_DOUBLE_EQ(m[0], 0.5);
  EXPECT_EQ(m[1], 3);
  EXPECT_EQ(m[2], 0);
  EXPECT_EQ(m[3], 4);
  EXPECT_EQ(m[4], 2);
  EXPECT_EQ(m[5], 0);
  const std::vector<double> neg = {-1};
  const std::vector<double> one = {1};
  EXPECT_THROW((void)merge_scaling(neg, one), Error);
  EXPECT_THROW((void)merge_scaling(a, one), Error);
}

TEST(FiveScaling, RejectsBadPoints) {
  const Universe u = Universe::colon(0, 1, 4);
  EXPECT_THROW((void)scaling_function(u, {}), Error);
  const std::vector<ScalingPoint> neg = {{1, -1, 1}};
  EXPECT_THROW((void)scaling_function(u, neg), Error);
  const std::vector<ScalingPoint> nan = {{NAN, 1, 1}};
  EXPECT_THROW((void)scaling_function(u, nan), Error);
}

// A vertical flank between two cores, in both orientations (docs/five.md, "Vertical flanks").
// The reference evaluates s1 + (s2 - s1)*(u - P1)/(P2 - P1) literally; matlab_linear() is that
// expression, so the EXPECT_TRUE(isnan(...)) lines record what MATLAB yields where this code
// deliberately does not follow it.
double matlab_linear(double u, double p1, double p2, double s1, double s2) {
  return s1 + (s2 - s1) * (u - p1) / (p2 - p1);
}

TEST(FiveScaling, VerticalLeftFlankOfTheRightCoreIsInfOnTheOpenInterval) {
  // s1 = 0.5 (right slope at core 2), s2 = Inf (vertical left flank at core 6).
  const Universe u = Universe::colon(0, 1, 8);
  const std::vector<ScalingPoint> psc{{2, 0.5, 0.5}, {6, kInf, 0.25}};
  const auto s = scaling_function(u, psc);
  const std::vector<double> want{0.5, 0.5, 0.5, kInf, kInf, kInf, 0.25, 0.25, 0.25};
  EXPECT_EQ(s, want);
  // MATLAB: NaN at the finite core (Inf * 0), Inf on the open interval as here.
  EXPECT_TRUE(std::isnan(matlab_linear(2, 2, 6, 0.5, kInf)));
  EXPECT_EQ(matlab_linear(3, 2, 6, 0.5, kInf), kInf);
  const VagueEnvironment ve(u, s);
  ASSERT_TRUE(ve.is_infinite());
  EXPECT_EQ(ve.distance(0.0, 2.0), 1.0);  // finite left of the flank
  EXPECT_EQ(ve.distance(6.0, 8.0), 0.5);  // and right of it
  EXPECT_LT(ve.distance(2.0, 6.0), 0.0);  // infinitely far across it
}

TEST(FiveScaling, VerticalRightFlankOfTheLeftCoreIsInfOnlyAtItsCore) {
  // s1 = Inf (vertical right flank at core 2), s2 = 0.25 (left slope at core 6).
  const Universe u = Universe::colon(0, 1, 8);
  const std::vector<ScalingPoint> psc{{2, 0.5, kInf}, {6, 0.25, 0.25}};
  const auto s = scaling_function(u, psc);
  const std::vector<double> want{0.5, 0.5, kInf, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25};
  EXPECT_EQ(s, want);
  // MATLAB: Inf + (-Inf)*t is NaN on the whole half-open interval [2, 6).
  for (const double x : {2.0, 3.0, 4.0, 5.0})
    EXPECT_TRUE(std::isnan(matlab_linear(x, 2, 6, kInf, 0.25))) << x;
  const VagueEnvironment ve(u, s);
  ASSERT_TRUE(ve.is_infinite());
  EXPECT_EQ(ve.distance(0.0, 1.0), 0.5);
  EXPECT_EQ(ve.distance(3.0, 8.0), 1.25);  // finite right of the flank
  EXPECT_LT(ve.distance(1.0, 3.0), 0.0);   // infinitely far across it
  // Non-linear mode treats both orientations as this one: Inf only at the Inf core.
  const auto nls = scaling_function(u, psc, 2.0);
  EXPECT_EQ(nls, want);
}

}  // namespace
}  // namespace ethoarena::five
