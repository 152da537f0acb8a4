// Fitting (core/sst fit.hpp, nelder_mead.hpp): the optimiser on functions with known minima, the
// observed-figures CSV, and recovery of a synthetic dog's profile.
#include "ethoarena/sst/fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ethoarena/sst/nelder_mead.hpp"
#include "ethoarena/sst/population.hpp"
#include "ethoarena/sst/profile_grid.hpp"
#include "ethoarena/sst/random.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::sst {
namespace {

TEST(NelderMead, FindsTheMinimumOfAQuadraticAndOfRosenbrock) {
  const auto q = [](const std::vector<double>& x) {
    return (x[0] - 0.3) * (x[0] - 0.3) + 2 * (x[1] - 0.7) * (x[1] - 0.7) +
           (x[2] - 0.1) * (x[2] - 0.1);
  };
  const auto r = nelder_mead(
      q, {0.5, 0.5, 0.5},
      {.lower = {0, 0, 0}, .upper = {1, 1, 1}, .max_evaluations = 400, .tolerance = 1e-8});
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x[0], 0.3, 1e-3);
  EXPECT_NEAR(r.x[1], 0.7, 1e-3);
  EXPECT_NEAR(r.x[2], 0.1, 1e-3);
  const auto rosen = [](const std::vector<double>& x) {
    return 100 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]) + (1 - x[0]) * (1 - x[0]);
  };
  const auto b = nelder_mead(rosen, {-1.2, 1.0},
                             {.lower = {-5, -5},
                              .upper = {5, 5},
                              .initial_step = 0.5,
                              .max_evaluations = 2000,
                              .tolerance = 1e-10});
  EXPECT_NEAR(b.x[0], 1.0, 1e-3);
  EXPECT_NEAR(b.x[1], 1.0, 1e-3);
  EXPECT_LE(b.evaluations, 2000u);
}

TEST(NelderMead, StaysInTheBoxAndRespectsTheBudget) {
  // The unconstrained minimum (2, −1) lies outside: the best point in the box is its corner.
  const auto f = [](const std::vector<double>& x) {
    EXPECT_GE(x[0], 0.0);
    EXPECT_LE(x[0], 1.0);
    EXPECT_GE(x[1], 0.0);
    EXPECT_LE(x[1], 1.0);
    return (x[0] - 2) * (x[0] - 2) + (x[1] + 1) * (x[1] + 1);
  };
  const auto r = nelder_mead(
      f, {0.5, 0.5}, {.lower = {0, 0}, .upper = {1, 1}, .max_evaluations = 300, .tolerance = 1e-9});
  EXPECT_NEAR(r.x[0], 1.0, 1e-3);
  EXPECT_NEAR(r.x[1], 0.0, 1e-3);
  const auto few =
      nelder_mead(f, {0.5, 0.5}, {.lower = {0, 0}, .upper = {1, 1}, .max_evaluations = 10});
  EXPECT_LE(few.evaluations, 10u + 2u);  // the last iteration may finish its shrink
}

TEST(ObservedDog, ReadsMissingValuesAndNamesBadCells) {
  const auto o = ObservedDog::parse(
      "episode,door_s,near_owner,contact_stranger\n1,0,30.5,\n3,61,NA,12\n", "dog.csv");
  EXPECT_EQ(o.cells(), 4u);
  EXPECT_DOUBLE_EQ(o.seconds.at(1).at("near_owner"), 30.5);
  EXPECT_FALSE(o.seconds.at(1).contains("contact_stranger"));
  EXPECT_DOUBLE_EQ(o.seconds.at(3).at("door"), 61);
  auto fails_at = [](const std::string& text, int line, int column) {
    testing::expect_error_at([](const std::string& t) { return ObservedDog::parse(t, "dog.csv"); },
                             text, line, column);
  };
  fails_at("", 1, 0);
  fails_at("ep,door\n1,3\n", 1, 1);
  fails_at("episode,door,barking\n1,3,4\n", 1, 3);
  fails_at("episode,door\n1,x\n", 2, 2);
  fails_at("episode,door\n1,-3\n", 2, 2);
  fails_at("episode,door\n0,3\n", 2, 1);
  fails_at("episode,door\n1,3\n1,4\n", 3, 1);
  fails_at("episode,door\n1,3,4\n", 2, 0);
  fails_at("episode,door\n1,\n2,NA\n", 3, 0);  // nothing observed at all
}

TEST(ProfileGrid, InterpolatesTrilinearlyAndPoolsTheIndividualSd) {
  // A surface linear in the profile is reproduced exactly between the nodes; two dogs differing
  // by ±3 s everywhere have an individual SD of √18 ≈ 4.24 s (n − 1 = 1 per node) and the same
  // covariance between cells.
  const std::size_t levels = 3;
  std::vector<FigureCell> cells = {{1, "door", "owner", 120}, {1, "near_owner", "owner", 120}};
  std::vector<double> values;
  for (std::size_t n = 0; n < levels * levels * levels; ++n) {
    const double a = static_cast<double>(n / 9) / 2, b = static_cast<double>(n / 3 % 3) / 2,
                 c = static_cast<double>(n % 3) / 2;
    for (const double offset : {-3.0, 3.0}) {
      values.push_back(10 + 20 * a - 5 * b + 7 * c + offset);
      values.push_back(60 * c + offset);
    }
  }
  const ProfileGrid grid(levels, 2, cells, values);
  std::vector<double> out(2);
  grid.mean_at({0.3, 0.8, 0.45}, out);
  EXPECT_NEAR(out[0], 10 + 20 * 0.3 - 5 * 0.8 + 7 * 0.45, 1e-12);
  EXPECT_NEAR(out[1], 60 * 0.45, 1e-12);
  grid.dog_at({1, 1, 1}, 1, out);  // the upper corner, dog 2
  EXPECT_NEAR(out[0], 10 + 20 - 5 + 7 + 3, 1e-12);
  EXPECT_NEAR(grid.individual_sd()[0], std::sqrt(18.0), 1e-12);
  EXPECT_NEAR(grid.individual_covariance(0, 1), 18.0, 1e-12);  // both cells move with the dog
  EXPECT_EQ(grid.cell_index(1, "near_owner"), 1u);
  EXPECT_EQ(grid.cell_index(2, "door"), 2u);  // not in the grid
  EXPECT_THROW(ProfileGrid(levels, 2, cells, {1.0, 2.0}), Error);
}

TEST(ObservedDog, ReadsTheFiguresBeyondTheTimeBudget) {
  // Greeting, following, approach and tail figures are read like seconds; an old file (seconds
  // only) still reads (above).
  const auto o = ObservedDog::parse(
      "episode,greet_owner_latency,greet_owner_score,follow_owner_door,approaches_owner,"
      "tail_position,wagging\n4,2.5,7.5,NA,3,3.8,40\n",
      "dog.csv");
  EXPECT_DOUBLE_EQ(o.seconds.at(4).at("greet_owner_latency"), 2.5);
  EXPECT_DOUBLE_EQ(o.seconds.at(4).at("greet_owner_score"), 7.5);
  EXPECT_FALSE(o.seconds.at(4).contains("follow_owner_door"));
  EXPECT_DOUBLE_EQ(o.seconds.at(4).at("tail_position"), 3.8);
  // A greeting figure exists only where the person entered; no approach is the whole window.
  EpisodeSummary e;
  e.duration_s = 100;
  e.tail_position_s = 380;
  EXPECT_FALSE(fit_figure(e, "greet_owner_latency").has_value());
  EXPECT_FALSE(fit_figure(e, "follow_stranger_door").has_value());
  GreetingScore g;
  g.who = Role::kStranger;
  g.approach = 1;
  g.enthusiasm = 2;
  e.greetings.push_back(g);
  EXPECT_DOUBLE_EQ(*fit_figure(e, "greet_stranger_latency"), ObserverSettings{}.greeting_window_s);
  EXPECT_DOUBLE_EQ(*fit_figure(e, "greet_stranger_score"), 3.0);
  EXPECT_DOUBLE_EQ(*fit_figure(e, "tail_position"), 3.8);
  EXPECT_FALSE(fit_figure(e, "greet_owner_score").has_value());
}

TEST(Fit, InformationBoundOfALinearSurface) {
  // Three cells, each moved by one factor (20, 10 and 40 s over the scale), two dogs ±3 s apart
  // (individual variance 18 s²), weights 1 / (18 + 5²): the bound is √43 / slope per factor. A
  // cell that no factor moves adds nothing; a factor that moves nothing is not identifiable.
  const std::size_t levels = 3;
  auto grid_of = [&](double sign, double acceptance_slope) {
    std::vector<FigureCell> cells = {{1, "door", "owner", 120},
                                     {1, "near_owner", "owner", 120},
                                     {1, "playing", "owner", 120},
                                     {1, "near_toy", "owner", 120}};
    std::vector<double> values;
    for (std::size_t n = 0; n < levels * levels * levels; ++n) {
      const double a = static_cast<double>(n / 9) / 2, b = static_cast<double>(n / 3 % 3) / 2,
                   c = static_cast<double>(n % 3) / 2;
      for (const double offset : {-3.0, 3.0}) {
        values.push_back(20 * a + sign * offset);
        values.push_back(acceptance_slope * b + offset);
        values.push_back(40 * c + offset);
        values.push_back(7 + offset);
      }
    }
    return ProfileGrid(levels, 2, cells, values);
  };
  FitOptions o;
  o.weighting = FitOptions::Weighting::kIndividualSd;
  ObservedDog observed;
  for (const char* f : {"door", "near_owner", "playing", "near_toy"})
    observed.seconds[1][f] = 10;
  const auto b = fit_bound(grid_of(1, 10), grid_of(-1, 10), observed, {0.3, 0.6, 0.5}, o);
  EXPECT_NEAR(b[0], std::sqrt(43.0) / 20, 1e-9);
  EXPECT_NEAR(b[1], std::sqrt(43.0) / 10, 1e-9);
  EXPECT_NEAR(b[2], std::sqrt(43.0) / 40, 1e-9);
  const auto flat = fit_bound(grid_of(1, 0), grid_of(-1, 0), observed, {0.3, 0.6, 0.5}, o);
  EXPECT_TRUE(std::isinf(flat[1]));
}

TEST(ProfileGrid, SimulatedNodesAreTheRunsThemselvesWhateverTheThreads) {
  if (testing::kSanitizedBuild) GTEST_SKIP() << "17 full tests: run in the Release build";
  const auto one = ProfileGrid::simulate(testing::options(), 2, 1, 9, 1);
  const auto two = ProfileGrid::simulate(testing::options(), 2, 1, 9, 2);
  std::vector<double> a(one.cells().size()), b(two.cells().size());
  one.dog_at({1, 0, 1}, 0, a);
  two.dog_at({1, 0, 1}, 0, b);
  EXPECT_EQ(a, b);
  // Node (1, 0, 1) is grid dog 0 run at that profile: the same run done by hand.
  RunOptions o = testing::options();
  o.profile.anxiety = 1;
  o.profile.acceptance = 0;
  o.profile.attachment = 1;
  o.seed = derive_seed(9, 2000);
  o.individual = Individual::draw(o.seed);
  o.record = false;
  InProcessRun run(o);
  const ObservedDog by_hand = ObservedDog::from(run.run().episodes);
  const std::size_t c = one.cell_index(5, "door");
  ASSERT_LT(c, one.cells().size());
  EXPECT_DOUBLE_EQ(a[c], by_hand.seconds.at(5).at("door"));
  EXPECT_EQ(one.cells()[c].type, "alone");
}

TEST(Fit, RecoversProfilesFromTheSurfaceAndFitsASimulatedDog) {
  if (testing::kSanitizedBuild) GTEST_SKIP() << "63 full tests: run in the Release build";
  // Kept lean for CI (a 3³ grid of 2 dogs); the 50-dog recovery is `sst fit-bench` (docs/sst.md,
  // "Identifiability"). (1) Figures that are the grid's own surface at a profile between the
  // nodes: the weighted loss and the optimiser find that profile again (only the surface's shape
  // limits them).
  FitOptions o;
  o.seeds = 2;
  o.levels = 3;
  o.jobs = 2;
  const ProfileGrid grid = ProfileGrid::simulate(testing::options(), o.levels, o.seeds, o.seed, 2);
  for (const ProfileGrid::Point truth : {ProfileGrid::Point{0.2, 0.8, 0.7}, {0.7, 0.3, 0.35}}) {
    std::vector<double> m(grid.cells().size());
    grid.mean_at(truth, m);
    ObservedDog observed;
    for (std::size_t c = 0; c < m.size(); ++c)
      observed.seconds[grid.cells()[c].episode][grid.cells()[c].figure] = m[c];
    const FitResult fit = fit_on_grid(grid, observed, o);
    EXPECT_NEAR(fit.profile.anxiety, truth[0], 0.05);
    EXPECT_NEAR(fit.profile.acceptance, truth[1], 0.05);
    EXPECT_NEAR(fit.profile.attachment, truth[2], 0.05);
    EXPECT_LT(fit.loss, 1e-3);
  }
  // (2) A simulated dog (its own individual, a seed the grid does not use), coded from one run:
  // the fit explains it better than the opposite corner of the profile cube, within the range it
  // reports, and the seed noise is estimated.
  RunOptions dog = testing::options();
  dog.profile.anxiety = 0.2;
  dog.profile.acceptance = 0.8;
  dog.profile.attachment = 0.9;
  dog.seed = 4242;
  dog.individual = Individual::draw(4242);
  dog.record = false;
  InProcessRun run(dog);
  const ObservedDog observed = ObservedDog::from(run.run().episodes);
  const FitResult fit = fit_profile(testing::options(), grid, observed, o);
  EXPECT_EQ(fit.runs, 4u * 2u);  // the seed noise; the grid was simulated above
  EXPECT_LT(fit.loss, fit_loss(grid, observed, {0.9, 0.1, 0.1}, o) / 2);
  EXPECT_GT(fit.profile.attachment, 0.5);
  EXPECT_LE(fit.range[2].first, fit.profile.attachment);
  EXPECT_GE(fit.range[2].second, fit.profile.attachment);
  EXPECT_GT(fit.noise, 0.0);
}

}  // namespace
}  // namespace ethoarena::sst
