#include "ethoarena/five/universe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/colon.hpp"

namespace ethoarena::five {
namespace {

TEST(FiveUniverse, ColonCountsAndEnds) {
  const Universe u = Universe::colon(-4, 0.008, 4);
  EXPECT_EQ(u.size(), 1001u);
  EXPECT_EQ(u.front(), -4.0);
  EXPECT_EQ(u.back(), 4.0);
  EXPECT_TRUE(u.is_uniform());
  EXPECT_EQ(Universe::colon(0, 1, 10).size(), 11u);
  EXPECT_EQ(Universe::colon(0, 0.3, 1).size(), 4u);  // 0, 0.3, 0.6, 0.9
  EXPECT_EQ(Universe::colon(0, 0.3, 1).back(), 0.3 * 3);
}

TEST(FiveUniverse, ColonFirstHalfForwardSecondHalfMirrored) {
  const double pi = std::acos(-1.0);
  const Universe u = Universe::colon(-pi / 2, pi / 1000, pi / 2);
  ASSERT_EQ(u.size(), 1001u);
  EXPECT_EQ(u[10], -pi / 2 + 10 * (pi / 1000));
  EXPECT_EQ(u[990], pi / 2 - 10 * (pi / 1000));
  EXPECT_EQ(u[500], 0.0);
}

TEST(FiveColon, BuildsSymmetricallyLikeMatlab) {
  // The FRIQ action list -1:0.1:1 contains these exact doubles in MATLAB (docs/five.md).
  const auto a = colon(-1.0, 0.1, 1.0);
  ASSERT_EQ(a.size(), 21U);
  EXPECT_EQ(a[6], -0.3999999999999999);
  EXPECT_EQ(a[11], 0.09999999999999998);
  EXPECT_EQ(a[10], 0.0);
  EXPECT_EQ(a.front(), -1.0);
  EXPECT_EQ(a.back(), 1.0);
  EXPECT_EQ(colon(-8.0, 0.016, 8.0).size(), 1001U);
  EXPECT_TRUE(colon(1.0, 0.1, 0.0).empty());  // MATLAB: an empty range
  EXPECT_EQ(linspace(0.0, 1.0, 3), (std::vector<double>{0.0, 0.5, 1.0}));
}

TEST(FiveUniverse, FixedResolutionEndsAndRange) {
  const Universe u = Universe::colon(-8.0, 0.016, 8.0);
  EXPECT_EQ(u.align(8.0, Alignment::kFixedResolution), 1000U);
  EXPECT_EQ(u.align(-8.0, Alignment::kFixedResolution), 0U);
  EXPECT_THROW((void)u.align(8.5, Alignment::kFixedResolution), Error);
  EXPECT_THROW((void)u.align(std::nan(""), Alignment::kFixedResolution), Error);
}

TEST(FiveUniverse, TiesGoToTheLowerIndex) {
  const Universe u = Universe::from_points({0, 1, 2, 3});
  for (const Alignment a : {Alignment::kArgmin, Alignment::kBisect, Alignment::kFixedResolution}) {
    EXPECT_EQ(u.align(0.5, a), 0u);
    EXPECT_EQ(u.align(1.5, a), 1u);
    EXPECT_EQ(u.align(2.5, a), 2u);
    EXPECT_EQ(u.align(3.0, a), 3u);
    EXPECT_EQ(u.align(0.0, a), 0u);
  }
}

TEST(FiveUniverse, FixedResolutionEqualsArgminEverywhere) {
  std::mt19937_64 rng(7);
  for (int g = 0; g < 30; ++g) {
    std::uniform_real_distribution<double> a(-100, 100);
    std::uniform_real_distribution<double> d(1e-3, 1);
    const double first = a(rng);
    const double step = d(rng);
    const Universe u = Universe::colon(first, step, first + step * double(10 + g * 37));
    std::uniform_real_distribution<double> x(u.front(), u.back());
    for (int t = 0; t < 500; ++t) {
      double v = x(rng);
      if (t % 3 == 0) {  // midpoints and the points themselves
        const std::size_t i = static_cast<std::size_t>(t) % (u.size() - 1);
        v = t % 2 ? (u[i] + u[i + 1]) / 2 : u[i];
      }
      const auto ref = u.align(v, Alignment::kArgmin);
      ASSERT_EQ(u.align(v, Alignment::kFixedResolution), ref) << v;
      ASSERT_EQ(u.align(v, Alignment::kBisect), ref) << v;
    }
  }
}

TEST(FiveUniverse, BisectEqualsArgminOnArbitraryGrids) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> gap(1e-3, 2);
  std::vector<double> p{-3};
  for (int i = 0; i < 400; ++i)
    p.push_back(p.back() + gap(rng));
  const Universe u = Universe::from_points(p);
  EXPECT_FALSE(u.is_uniform());
  std::uniform_real_distribution<double> x(u.front(), u.back());
  for (int t = 0; t < 2000; ++t) {
    const double v = t % 4 ? x(rng) : (p[t % 400] + p[t % 400 + 1]) / 2;
    ASSERT_EQ(u.align(v, Alignment::kBisect), u.align(v, Alignment::kArgmin));
    ASSERT_EQ(u.align(v, Alignment::kAuto), u.align(v, Alignment::kArgmin));
  }
  EXPECT_THROW((void)u.align(0.1, Alignment::kFixedResolution), Error);
}

TEST(FiveUniverse, RejectsBadGridsAndValues) {
  EXPECT_THROW((void)Universe::from_points({0, 2, 1}), Error);
  EXPECT_THROW((void)Universe::from_points({0, 1, 1}), Error);
  EXPECT_THROW((void)Universe::from_points({}), Error);
  EXPECT_THROW((void)Universe::from_points({0, NAN}), Error);
  EXPECT_THROW((void)Universe::colon(0, 0, 1), Error);
  EXPECT_THROW((void)Universe::colon(0, -1, 1), Error);
  EXPECT_THROW((void)Universe::colon(1, 0.1, 0), Error);
  const Universe u = Universe::colon(0, 0.5, 2);
  EXPECT_THROW((void)u.align(NAN), Error);
  EXPECT_THROW((void)u.align(INFINITY), Error);
  EXPECT_THROW((void)u.align(2.0001), Error);
  try {
    (void)u.align(-1);
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kNumeric);
    EXPECT_NE(std::string(e.what()).find("outside the universe"), std::string::npos);
  }
}

// tests/data/five/matlab_linspace.txt holds MATLAB's linspace computed by an independent Python
// script (tests/data/five/matlab_linspace.py, linspace.m operation for operation, no ethoarena
// code); five::linspace and Universe::linspace must reproduce every value bit for bit.
TEST(FiveLinspace, MatchesMatlabBitForBit) {
  std::ifstream in(std::string(ETHOARENA_TEST_DATA_DIR) + "/five/matlab_linspace.txt");
  ASSERT_TRUE(in) << "tests/data/five/matlab_linspace.txt missing";
  std::string line;
  int grids = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string name, d1s, d2s;
    std::size_t n = 0;
    ASSERT_TRUE(row >> name >> d1s >> d2s >> n) << line.substr(0, 60);
    const double d1 = std::strtod(d1s.c_str(), nullptr);
    const double d2 = std::strtod(d2s.c_str(), nullptr);
    const auto got = linspace(d1, d2, n);
    ASSERT_EQ(got.size(), n) << name;
    std::size_t mismatches = 0;
    for (std::size_t k = 0; k < n; ++k) {
      std::string hex;
      ASSERT_TRUE(row >> hex) << name << " value " << k;
      const double want = std::strtod(hex.c_str(), nullptr);
      if (got[k] != want) {
        ++mismatches;
        ADD_FAILURE() << name << "[" << k << "] = " << got[k] << ", MATLAB " << hex;
      }
    }
    EXPECT_EQ(mismatches, 0U) << name;
    if (std::isfinite(d2 - d1) && d1 < d2) {  // the Universe is the same grid
      const Universe u = Universe::linspace(d1, d2, n);
      for (std::size_t k = 0; k < n; ++k)
        EXPECT_EQ(u[k], got[k]) << name << "[" << k << "]";
    }
    ++grids;
  }
  EXPECT_EQ(grids, 11);
}

// The naive step formula first + k*((last-first)/(n-1)) differs from MATLAB by one ulp at
// 3.32 = linspace(0, 10, 501)(167): MATLAB's 3.32 is exact, so 3.33 (exactly halfway in decimal)
// is nearer 3.34 in doubles.
TEST(FiveLinspace, UsesTheProductBeforeTheDivision) {
  const auto v = linspace(0.0, 10.0, 501);
  EXPECT_EQ(v[166], 3.32);
  EXPECT_NE(v[166], 0.0 + 166.0 * (10.0 / 500.0));
  EXPECT_EQ(v[167], 3.34);
  EXPECT_EQ(linspace(2.0, 5.0, 1), std::vector<double>{5.0});
  EXPECT_EQ(linspace(1.5, 1.5, 3), (std::vector<double>{1.5, 1.5, 1.5}));
}

}  // namespace
}  // namespace ethoarena::five
