// Populations (core/sst population.hpp): the same dogs whatever the number of threads, profiles
// from a distribution or a CSV, errors naming file and line, and the factors' documented directions
// in the population means.
#include "ethoarena/sst/population.hpp"

#include <gtest/gtest.h>

#include "ethoarena/sst/statistics.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::sst {
namespace {

TEST(Population, DeterministicWhateverTheNumberOfThreads) {
  const auto source = ProfileSource::around(testing::options().profile);
  const auto one = run_population(testing::options(), source, 4, 7, 1);
  const auto two = run_population(testing::options(), source, 4, 7, 2);
  EXPECT_EQ(population_csv(one), population_csv(two));
  // Different dogs: different profiles and individuals.
  EXPECT_NE(one[0].profile.anxiety, one[1].profile.anxiety);
  EXPECT_NE(one[0].individual.reaction, one[1].individual.reaction);
  const auto s = summarize(one);
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(s.front().type, "owner");
  EXPECT_EQ(s.front().values.size(), 4u);
  EXPECT_LE(s.front().q25, s.front().median);
  EXPECT_LE(s.front().median, s.front().q75);
  const std::string csv = population_csv(one);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // header + one row per dog
  EXPECT_NE(population_box_svg(s).find("<svg"), std::string::npos);
}

TEST(Population, ProfileDistributionAndCsvFiles) {
  const auto d = ProfileSource::parse(
      "# comment\nanxiety beta 2 5\nacceptance fixed 0.4\nattachment beta 50 50\n", "d.txt");
  double sum = 0;
  for (std::size_t i = 0; i < 200; ++i) {
    const Profile p = d.profile_of(i, 1000 + i);
    EXPECT_DOUBLE_EQ(p.acceptance, 0.4);
    EXPECT_GE(p.anxiety, 0.0);
    EXPECT_LE(p.anxiety, 1.0);
    sum += p.anxiety;
  }
  EXPECT_NEAR(sum / 200, 2.0 / 7.0, 0.04);  // Beta(2, 5) has mean 2/7
  const auto c =
      ProfileSource::parse("attachment,anxiety,acceptance\n0.9,0.1,0.5\n0.2,0.8,0.3\n", "p.csv");
  ASSERT_EQ(c.profiles.size(), 2u);
  EXPECT_DOUBLE_EQ(c.profile_of(3, 0).anxiety, 0.8);  // dogs cycle through the rows
  EXPECT_DOUBLE_EQ(c.profile_of(0, 0).attachment, 0.9);
  auto fails_at = [](const std::string& text, int line) {
    try {
      (void)ProfileSource::parse(text, "f");
      ADD_FAILURE() << "no error for: " << text;
    } catch (const Error& e) {
      ASSERT_TRUE(e.where().has_value()) << e.what();
      EXPECT_EQ(e.where()->line, line) << e.what();
    }
  };
  fails_at("", 1);  // empty: every factor missing, reported at line 1
  fails_at("anxiety beta 2\n", 1);
  fails_at("anxiety beta 2 5\nfear beta 1 1\n", 2);
  fails_at("anxiety beta 2 5\nanxiety beta 1 1\n", 2);
  fails_at("anxiety beta -1 5\n", 1);
  fails_at("anxiety fixed 1.5\n", 1);
  fails_at("anxiety beta 2 5\nacceptance fixed 0.4\n", 2);  // attachment missing
  fails_at("anxiety,acceptance,attachment\n0.1,0.2\n", 2);
  fails_at("anxiety,acceptance,attachment\n0.1,x,0.3\n", 2);
  fails_at("anxiety,acceptance,attachment\n0.1,0.2,1.3\n", 2);
  EXPECT_THROW((void)run_population(testing::options(), d, 0, 1, 1), Error);
}

}  // namespace
}  // namespace ethoarena::sst
