// Bad input never reaches undefined behaviour: a clear ethoarena::Error or a documented NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/conclusion_table.hpp"
#include "ethoarena/five/reasoner.hpp"
#include "ethoarena/five/reference.hpp"

namespace ethoarena::five {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

RuleBase TwoDims() {
  const auto ve = VagueEnvironment::constant(Universe::colon(0, 0.1, 1), 1.0);
  RuleBase rb({ve, ve});
  rb.add_rule(std::vector<double>{0, 0}, 1);
  rb.add_rule(std::vector<double>{1, 1}, 3);
  return rb;
}

ErrorCategory CategoryOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.category();
  }
  ADD_FAILURE() << "no ethoarena::Error";
  return ErrorCategory::kRuntime;
}

TEST(FiveBadInput, ObservationsOutsideOrInfiniteAreNumericErrors) {
  const RuleBase rb = TwoDims();
  const Reasoner r(rb);
  const std::vector<std::vector<double>> bad = {{0.5, 1.5}, {kInf, 0}, {-kInf, 0}, {-0.01, 0}};
  for (const auto& x : bad) {
    EXPECT_EQ(CategoryOf([&] { (void)r.conclude(x); }), ErrorCategory::kNumeric);
    EXPECT_EQ(CategoryOf([&] { (void)r.weights(x); }), ErrorCategory::kNumeric);
    EXPECT_EQ(CategoryOf([&] { (void)reference::conclude(rb, x); }), ErrorCategory::kNumeric);
  }
}

TEST(FiveBadInput, NaNObservationIsDontCare) {
  const Reasoner r(TwoDims());
  const std::vector<double> x = {NAN, 0.5};
  EXPECT_NEAR(r.conclude(x), 2.0, 1e-12);  // both rules at the same scaled distance 0.5
  const std::vector<double> hit = {NAN, 0.0};
  EXPECT_EQ(r.conclude(hit), 1.0);  // rule (0, 0) is an exact hit once x1 is ignored
  const std::vector<double> all = {NAN, NAN};
  EXPECT_EQ(r.conclude(all), 2.0);  // every rule is an exact hit: the mean
}

TEST(FiveBadInput, MismatchedDimensionsAreValidationErrors) {
  RuleBase rb = TwoDims();
  const Reasoner r(rb);
  const std::vector<double> x = {0.5};
  EXPECT_EQ(CategoryOf([&] { (void)r.conclude(x); }), ErrorCategory::kValidation);
  EXPECT_EQ(CategoryOf([&] {
              rb.add_rule(std::vector<double>{1, 2, 3}, 0);
            }),
            ErrorCategory::kValidation);
  EXPECT_EQ(CategoryOf([&] {
              rb.add_rule(std::vector<double>{0.5, 0.5}, NAN);
            }),
            ErrorCategory::kNumeric);
  std::vector<double> out(1);
  const std::vector<double> ok = {0.5, 0.5};
  EXPECT_EQ(CategoryOf([&] { r.weights(ok, out); }), ErrorCategory::kValidation);
  const ConclusionTable t(r);
  EXPECT_EQ(CategoryOf([&] { (void)t.conclude(x); }), ErrorCategory::kValidation);
}

TEST(FiveBadInput, EmptyRuleBaseGivesNaN) {
  const auto ve = VagueEnvironment::constant(Universe::colon(0, 0.1, 1), 1.0);
  RuleBase rb({ve});
  const Reasoner r(rb);
  const std::vector<double> x = {0.5};
  EXPECT_TRUE(std::isnan(r.conclude(x)));
  EXPECT_TRUE(std::isnan(reference::conclude(rb, x)));
  EXPECT_TRUE(r.weights(x).empty());
  EXPECT_THROW(RuleBase({}), Error);
}

TEST(FiveBadInput, AllRulesInfinitelyFarUsesTheInfRank) {
  const Universe u = Universe::from_points({0, 1, 2, 3, 4});
  const VagueEnvironment ve(u, {1, 1, kInf, 1, 1});
  RuleBase rb({ve});
  rb.add_rule(std::vector<double>{0}, 10);  // two Inf segments away from 4
  rb.add_rule(std::vector<double>{3}, 20);  // none: finite
  const Reasoner r(rb);
  const std::vector<double> x = {4};
  EXPECT_EQ(r.conclude(x), 20);  // the finite rule wins, the other gets weight 0
  EXPECT_EQ(reference::conclude(rb, x), 20);
  RuleBase far({ve});
  far.add_rule(std::vector<double>{0}, 10);
  far.add_rule(std::vector<double>{1}, 30);
  const std::vector<double> y = {4};  // both behind Inf segments: |rd| = Inf count ranks them
  EXPECT_EQ(Reasoner(far).conclude(y), reference::conclude(far, y));
  EXPECT_FALSE(std::isnan(reference::conclude(far, y)));
}

TEST(FiveBadInput, NonMonotoneGridsAndBadLambda) {
  EXPECT_EQ(CategoryOf([] {
              (void)Universe::from_points({0, 1, 0.5});
            }),
            ErrorCategory::kValidation);
  RuleBase rb = TwoDims();
  EXPECT_EQ(CategoryOf([&] { rb.set_lambda(0); }), ErrorCategory::kValidation);
  EXPECT_EQ(CategoryOf([&] { rb.set_lambda(NAN); }), ErrorCategory::kValidation);
}

TEST(FiveBadInput, TinyDistancesDoNotOverflowIntoUb) {
  // Rule distances so small that 1/d^lambda overflows: the result is NaN or finite, never UB.
  const auto ve = VagueEnvironment::constant(Universe::from_points({0, 1e-300, 1}), 1.0);
  RuleBase rb({ve});
  rb.add_rule(std::vector<double>{0}, 1);
  rb.add_rule(std::vector<double>{1}, 2);
  const std::vector<double> x = {1e-300};
  const double y = Reasoner(rb).conclude(x);
  const double yr = reference::conclude(rb, x);
  EXPECT_TRUE((std::isnan(y) && std::isnan(yr)) || std::abs(y - yr) < 1e-12) << y << " " << yr;
}

}  // namespace
}  // namespace ethoarena::five
