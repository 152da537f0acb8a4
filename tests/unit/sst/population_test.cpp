// Populations (core/sst population.hpp): the same dogs whatever the number of threads, profiles
// from a distribution or a CSV, errors naming file and line, and the factors' documented directions
// in the population means.
#include "ethoarena/sst/population.hpp"

#include <gtest/gtest.h>

#include "ethoarena/sst/population_fit.hpp"
#include "ethoarena/sst/random.hpp"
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

TEST(Population, MeanFiguresFollowTheFactorsMeanInBetaPopulations) {
  if (testing::kSanitizedBuild) GTEST_SKIP() << "54 full tests: run in the Release build";
  // docs/sst.md, "What the factors mean", for populations: a factor Beta-distributed with mean
  // 0.15, 0.5, 0.85 (a + b = 10; the other factors fixed at the typical profile's values), six
  // drawn dogs per step (the same seeds, so the same individuals, at every step): the population
  // mean of the figure moves in the documented direction at each step.
  const Profile typical = testing::options().profile;
  auto means = [&](int factor, const std::string& figure) {
    std::vector<double> m;
    for (const double mu : {0.15, 0.5, 0.85}) {
      ProfileSource src;
      src.factors = {{typical.anxiety, -1}, {typical.acceptance, -1}, {typical.attachment, -1}};
      src.factors[static_cast<std::size_t>(factor)] = {10 * mu, 10 * (1 - mu)};
      const auto dogs = run_population(testing::options(), src, 6, 11, 2);
      double sum = 0;
      for (const auto& d : dogs)
        sum += d.figures.at(figure) / static_cast<double>(dogs.size());
      m.push_back(sum);
    }
    return m;
  };
  auto expect_rising = [](const std::vector<double>& m, int sign, const std::string& what) {
    EXPECT_GT(sign * (m[1] - m[0]), 0) << what << ": " << m[0] << " " << m[1] << " " << m[2];
    EXPECT_GT(sign * (m[2] - m[1]), 0) << what << ": " << m[0] << " " << m[1] << " " << m[2];
  };
  expect_rising(means(2, "contact_owner_s"), +1, "attachment → contact_owner_s");
  expect_rising(means(0, "exploring_s"), -1, "anxiety → exploring_s");
  expect_rising(means(1, "stranger_play_and_contact_s"), +1,
                "acceptance → stranger_play_and_contact_s");
}

TEST(PopulationFit, BetaDistributionFunctionAndItsInverse) {
  // Closed forms: Beta(2, 2) has F(x) = 3x² − 2x³; Beta(1, b) has F(x) = 1 − (1 − x)^b.
  for (const double x : {0.05, 0.3, 0.5, 0.81}) {
    EXPECT_NEAR(beta_cdf(x, 2, 2), 3 * x * x - 2 * x * x * x, 1e-10);
    EXPECT_NEAR(beta_cdf(x, 1, 4.5), 1 - std::pow(1 - x, 4.5), 1e-10);
    for (const auto& [a, b] : {std::pair{2.0, 2.0}, {0.5, 3.0}, {8.0, 4.0}, {60.0, 140.0}})
      EXPECT_NEAR(beta_cdf(beta_quantile(x, a, b), a, b), x, 1e-8) << a << " " << b;
  }
  EXPECT_NEAR(beta_quantile(0.5, 3, 3), 0.5, 1e-9);  // symmetric
  EXPECT_DOUBLE_EQ(beta_cdf(0, 2, 3), 0.0);
  EXPECT_DOUBLE_EQ(beta_cdf(1, 2, 3), 1.0);
  EXPECT_TRUE(std::isnan(beta_quantile(0.5, -1, 2)));
}

/// A grid whose figures are known functions of the profile plus a per-dog offset: figure f of
/// episode e = 40 + 50·(profile · w_f) + offset(dog, f), w_f the f-th of three weightings.
ProfileGrid synthetic_grid() {
  const std::size_t levels = 5, dogs = 6;
  std::vector<FigureCell> cells;
  for (int e = 1; e <= 2; ++e) {
    for (const char* f : {"door", "contact_owner", "contact_stranger"})
      cells.push_back({e, f, e == 1 ? "owner" : "stranger", 120});
  }
  const std::array<std::array<double, 3>, 3> w = {{{{1, 0, 0.3}}, {{-0.2, 0, 1}}, {{-0.3, 1, 0}}}};
  std::vector<double> values;
  Random rng(99);
  std::vector<double> offset(dogs * 3);
  for (double& o : offset)
    o = 8 * (rng.uniform() - 0.5);
  for (std::size_t n = 0; n < levels * levels * levels; ++n) {
    const double step = 1.0 / (levels - 1);
    const std::array<double, 3> p = {static_cast<double>(n / 25) * step,
                                     static_cast<double>(n / 5 % 5) * step,
                                     static_cast<double>(n % 5) * step};
    for (std::size_t d = 0; d < dogs; ++d) {
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const auto& wf = w[c % 3];
        values.push_back(40 + 50 * (p[0] * wf[0] + p[1] * wf[1] + p[2] * wf[2]) +
                         offset[d * 3 + c % 3]);
      }
    }
  }
  return ProfileGrid(levels, dogs, std::move(cells), std::move(values));
}

TEST(PopulationFit, RecoversKnownBetaMeansOnAKnownSurface) {
  // 200 observed dogs from Beta(2, 6), Beta(6, 2), Beta(8, 4) on a surface with known figures;
  // the fit (its own uniforms: another seed) finds the means within 0.05 (docs/sst.md).
  const ProfileGrid grid = synthetic_grid();
  const std::array<std::pair<double, double>, 3> truth = {{{2, 6}, {6, 2}, {8, 4}}};
  ObservedPopulation pop;
  std::vector<double> cells(grid.cells().size());
  for (std::size_t i = 0; i < 200; ++i) {
    Random rng(derive_seed(4711, i));
    ProfileGrid::Point p{};
    for (std::size_t k = 0; k < 3; ++k)
      p[k] = beta_quantile(rng.uniform(), truth[k].first, truth[k].second);
    grid.dog_at(p, i % grid.dogs(), cells);
    ObservedDog dog;
    for (std::size_t c = 0; c < cells.size(); ++c)
      dog.seconds[grid.cells()[c].episode][grid.cells()[c].figure] = cells[c];
    pop.dogs.push_back(std::move(dog));
  }
  PopulationFitOptions o;
  o.simulated_dogs = 200;
  o.max_evaluations = 500;
  o.seed = 3;
  const auto fit = fit_population(grid, pop, o);
  for (std::size_t k = 0; k < 3; ++k) {
    const double mean = fit.factors[k].a / (fit.factors[k].a + fit.factors[k].b);
    EXPECT_NEAR(mean, truth[k].first / (truth[k].first + truth[k].second), 0.05) << k;
  }
  EXPECT_LT(fit.distance, 0.1);
  ASSERT_EQ(fit.observed.size(), fit.fitted.size());
  // The report sets observed and fitted side by side.
  const std::string text = population_fit_text(fit);
  EXPECT_NE(text.find("observed mean"), std::string::npos);
  EXPECT_NE(text.find("fitted mean"), std::string::npos);
  const std::string json = population_fit_json(fit, "pop.csv", o);
  EXPECT_NE(json.find("\"format\": \"ethoarena.sst.population-fit/1\""), std::string::npos);
  const std::string svg = population_box_svg(fit.observed, &fit.fitted, "observed", "fitted");
  EXPECT_NE(svg.find("fitted"), std::string::npos);
  // A wrong distribution is farther.
  const std::array<FactorDistribution, 3> wrong = {{{6, 2}, {2, 6}, {4, 8}}};
  EXPECT_GT(population_distance(simulated_distributions(grid, wrong, o), fit.observed, o.floor_s),
            3 * fit.distance);
}

TEST(PopulationFit, ReadsADogsCsvAndNamesBadCells) {
  const auto pop = ObservedPopulation::parse(
      "dog,seed,anxiety,ep1_door_s,ep1_near_owner,door_ep1_s,ep3_contact_stranger_s\n"
      "1,7,0.3,4.5,30,4.5,\n2,8,0.4,NA,12,0,3\n",
      "dogs.csv");
  ASSERT_EQ(pop.dogs.size(), 2u);
  EXPECT_DOUBLE_EQ(pop.dogs[0].seconds.at(1).at("door"), 4.5);
  EXPECT_DOUBLE_EQ(pop.dogs[0].seconds.at(1).at("near_owner"), 30);
  EXPECT_FALSE(pop.dogs[0].seconds.contains(3));             // empty cell
  EXPECT_FALSE(pop.dogs[1].seconds.at(1).contains("door"));  // NA
  EXPECT_DOUBLE_EQ(pop.dogs[1].seconds.at(3).at("contact_stranger"), 3);
  auto fails_at = [](const std::string& text, int line, int column) {
    testing::expect_error_at(
        [](const std::string& t) { return ObservedPopulation::parse(t, "dogs.csv"); }, text, line,
        column);
  };
  fails_at("", 1, 0);
  fails_at("dog,seed,ep1_barking\n1,2,3\n", 1, 1);  // no episode figure column
  fails_at("dog,ep1_door\n1,x\n", 2, 2);
  fails_at("dog,ep1_door\n1,-2\n", 2, 2);
  fails_at("dog,ep1_door\n1\n", 2, 0);
  fails_at("dog,ep1_door\n", 1, 0);  // no rows
}

}  // namespace
}  // namespace ethoarena::sst
