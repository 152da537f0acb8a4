// Sweeping one factor moves the observer's figures monotonically in the expected direction
// (docs/sst.md). Figures are averaged over two seeds; a step may dip by at most 5 % of the figure's
// range.
#include <gtest/gtest.h>

#include "ethoarena/sst/in_process_run.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::sst {
namespace {

std::vector<std::map<std::string, double>> sweep(const std::string& param) {
  const std::vector<double> values = {0.0, 0.5, 1.0};
  const auto profiles = sweep_profiles(testing::options().profile, {{param, values}});
  std::vector<std::map<std::string, double>> mean(values.size());
  for (const std::uint64_t seed : {1u, 2u}) {
    const auto points = run_sweep(testing::options("typical", seed), profiles, 2);
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (const auto& [k, v] : points[i].figures)
        mean[i][k] += v / 2;
    }
  }
  return mean;
}

void expect_monotone(const std::vector<std::map<std::string, double>>& s, const std::string& figure,
                     int sign) {
  double lo = 1e18, hi = -1e18;
  for (const auto& p : s) {
    lo = std::min(lo, p.at(figure));
    hi = std::max(hi, p.at(figure));
  }
  const double slack = 0.05 * (hi - lo);
  for (std::size_t i = 1; i < s.size(); ++i) {
    EXPECT_GE(sign * (s[i].at(figure) - s[i - 1].at(figure)), -slack) << figure << " step " << i;
  }
  EXPECT_GT(sign * (s.back().at(figure) - s.front().at(figure)), 0) << figure;
}

TEST(Sweep, HigherAttachmentMoreDoorFollowingAndGreetingOfOwner) {
  const auto s = sweep("attachment");
  expect_monotone(s, "door_separation_s", +1);
  expect_monotone(s, "follow_owner", +1);
}

TEST(Sweep, HigherAnxietyLessExplorationMorePassivityOrCircling) {
  const auto s = sweep("anxiety");
  expect_monotone(s, "exploring_ep1_s", -1);  // exploring the unknown room (episode 1)
  expect_monotone(s, "passive_or_circling_s", +1);
}

TEST(Sweep, LowerAcceptanceLessPlayAndContactWithStranger) {
  const auto s = sweep("acceptance");
  expect_monotone(s, "stranger_play_and_contact_s", +1);
  expect_monotone(s, "contact_stranger_s", +1);
}

TEST(Sweep, ResultsDoNotDependOnTheNumberOfThreads) {
  const auto profiles = sweep_profiles(testing::options().profile, {{"anxiety", {0.2, 0.8}}});
  const auto one = run_sweep(testing::options(), profiles, 1);
  const auto two = run_sweep(testing::options(), profiles, 2);
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one[0].figures, two[0].figures);
  EXPECT_EQ(one[1].figures, two[1].figures);
}

TEST(Sweep, ParsesParameterRanges) {
  const auto [name, values] = parse_sweep_param("Attachment=0:1:0.25");
  EXPECT_EQ(name, "attachment");
  EXPECT_EQ(values, (std::vector<double>{0, 0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(parse_sweep_param("anxiety=0.3").second, std::vector<double>{0.3});
  EXPECT_THROW((void)parse_sweep_param("fear=0:1:0.5"), Error);
  EXPECT_THROW((void)parse_sweep_param("anxiety=0:2:0.5"), Error);
  EXPECT_THROW((void)parse_sweep_param("anxiety=1:0:0.5"), Error);
  EXPECT_EQ(
      sweep_profiles(testing::options().profile, {{"anxiety", {0, 1}}, {"attachment", {0, 0.5, 1}}})
          .size(),
      6u);
}

}  // namespace
}  // namespace ethoarena::sst
