// Every documented factor → figure pair (docs/sst.md, "What the factors mean"): a 5-step sweep of
// one factor (0, 0.25, …, 1; the others at the typical profile's values) moves the figure, averaged
// over eight individual dogs (Individual::draw(seed) for seeds 1–8, the same dogs at every step:
// common random numbers), in the documented direction with Spearman's ρ ≥ 0.9 (one adjacent swap at
// most).
#include <gtest/gtest.h>

#include "ethoarena/sst/in_process_run.hpp"
#include "ethoarena/sst/statistics.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::sst {
namespace {

constexpr int kDogs = 8;
const std::vector<double> kLevels = {0.0, 0.25, 0.5, 0.75, 1.0};

/// Seed-mean figures at each level of `factor`.
std::vector<std::map<std::string, double>> sweep(const std::string& factor) {
  const auto profiles = sweep_profiles(testing::options().profile, {{factor, kLevels}});
  std::vector<std::map<std::string, double>> mean(kLevels.size());
  for (int dog = 1; dog <= kDogs; ++dog) {
    RunOptions o = testing::options("typical", static_cast<std::uint64_t>(dog));
    o.individual = Individual::draw(static_cast<std::uint64_t>(dog));
    const auto points = run_sweep(o, profiles, 2);
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (const auto& [k, v] : points[i].figures)
        mean[i][k] += v / kDogs;
    }
  }
  return mean;
}

void expect_monotone(const std::vector<std::map<std::string, double>>& s, const std::string& figure,
                     int sign) {
  std::vector<double> y;
  std::string shown;
  for (const auto& p : s) {
    y.push_back(p.at(figure));
    shown += " " + std::to_string(p.at(figure));
  }
  EXPECT_GE(sign * spearman(kLevels, y), 0.9) << figure << ":" << shown;
  EXPECT_GT(sign * (y.back() - y.front()), 0) << figure << ":" << shown;
}

TEST(MonotoneFactors, HigherAttachmentMoreOwnerContactGreetingFollowingAndDoorTime) {
  if (testing::kSanitizedBuild) GTEST_SKIP() << "40 full tests: run in the Release build";
  const auto s = sweep("attachment");
  expect_monotone(s, "contact_owner_s", +1);
  expect_monotone(s, "greeting_owner", +1);
  // Following the leaving owner to the door: Table 10's rule 5 sends every dog after the owner, so
  // Attachment adds only staying on; the 0/1 scores and the seconds at the door in the 6 s after
  // the exit are coarse, and only their ends are required in order (docs/sst.md).
  EXPECT_GT(s.back().at("follow_owner"), s.front().at("follow_owner"));
  EXPECT_GT(s.back().at("follow_owner_door_s"), s.front().at("follow_owner_door_s"));
  expect_monotone(s, "door_separation_s", +1);
}

TEST(MonotoneFactors, HigherAnxietyLessExplorationMorePassivityOrCircling) {
  if (testing::kSanitizedBuild) GTEST_SKIP() << "40 full tests: run in the Release build";
  const auto s = sweep("anxiety");
  expect_monotone(s, "exploring_s", -1);
  expect_monotone(s, "exploring_ep1_s", -1);
  expect_monotone(s, "passive_or_circling_s", +1);
}

TEST(MonotoneFactors, LowerAcceptanceLessPlayAndContactWithStranger) {
  if (testing::kSanitizedBuild) GTEST_SKIP() << "40 full tests: run in the Release build";
  const auto s = sweep("acceptance");
  expect_monotone(s, "contact_stranger_s", +1);
  expect_monotone(s, "stranger_play_and_contact_s", +1);
}

TEST(Statistics, SpearmanRanksWithTiesQuantilesAndWasserstein) {
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4, 5}, {10, 20, 30, 40, 50}), 1.0);
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4, 5}, {5, 4, 3, 2, 1}), -1.0);
  // One adjacent swap of five: ρ = 1 − 6·2/(5·24) = 0.9.
  EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {1, 3, 2, 4, 5}), 0.9, 1e-12);
  // Ties take average ranks: ranks of y are 1, 2.5, 2.5, 4, 5.
  EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {0, 1, 1, 2, 3}), 0.9746794344808963, 1e-12);
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3}, {7, 7, 7}), 0.0);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.25), 1.75);  // R type 7
  EXPECT_DOUBLE_EQ(mean({1, 2, 3, 6}), 3.0);
  EXPECT_NEAR(standard_deviation({2, 4, 4, 4, 5, 5, 7, 9}), 2.138089935299395, 1e-12);
  // W1 of two point masses is their distance; of shifted samples, the shift.
  EXPECT_DOUBLE_EQ(wasserstein1({0}, {3}), 3.0);
  EXPECT_NEAR(wasserstein1({0, 1, 2}, {0.5, 1.5, 2.5}), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(wasserstein1({1, 2, 3}, {3, 2, 1}), 0.0);
}

}  // namespace
}  // namespace ethoarena::sst
