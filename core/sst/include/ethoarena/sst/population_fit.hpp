#pragma once
/// @file
/// Fitting the profile distribution of a population to many dogs' coded figures
/// (`sst fit --observed-population`): each factor is Beta(a, b); a candidate population is N dogs
/// whose factors are the Beta quantiles of fixed uniforms and whose individuals are the dogs of a
/// ProfileGrid (common random numbers: the same N dogs move smoothly as a, b change); the distance
/// to the observed dogs is, per episode type and figure, the 1-Wasserstein distance between the
/// empirical distributions of the dogs' values, divided by the observed SD plus a floor, averaged.
/// Nelder–Mead over (mean, log10 concentration) of the three Betas minimises it.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/sst/fit.hpp"
#include "ethoarena/sst/population.hpp"
#include "ethoarena/sst/profile_grid.hpp"

namespace ethoarena::sst {

/// Largest observed-population file read.
inline constexpr std::uintmax_t kMaxObservedPopulationBytes = 64u << 20;

/// Many dogs' coded figures: a CSV with one row per dog whose header names columns
/// `ep<N>_<figure>` or `ep<N>_<figure>_s` (figures of episode_figure_names()); other columns
/// (dog, seed, profile, …) are ignored, so `sst population`'s dogs.csv reads as one. An empty cell
/// or NA is missing. Errors name file, line and column.
struct ObservedPopulation {
  std::vector<ObservedDog> dogs;

  [[nodiscard]] static ObservedPopulation parse(std::string_view text, const std::string& file);
  [[nodiscard]] static ObservedPopulation load(const std::filesystem::path& file);
};

struct PopulationFitOptions {
  std::size_t levels = 4;             ///< grid levels per factor
  std::size_t seeds = 8;              ///< individual dogs of the grid
  std::size_t simulated_dogs = 400;   ///< dogs of a candidate population (interpolated)
  std::size_t max_evaluations = 800;  ///< Nelder–Mead budget (two starts share it)
  double floor_s = 5.0;               ///< added to each figure's observed SD in the distance
  std::uint64_t seed = 1;             ///< the common random numbers
  unsigned jobs = 1;
};

struct PopulationFitResult {
  std::array<FactorDistribution, 3>
      factors{};  ///< fitted Beta(a, b) of anxiety, acceptance, attachment
  double distance = 0;
  std::vector<FigureDistribution> observed, fitted;  ///< per episode type and figure
  std::size_t evaluations = 0;
  std::size_t runs = 0;  ///< simulated 14-minute tests (the grid)
};

/// Per episode type and figure, the observed dogs' values (mean over the dog's observed episodes
/// of that type), in the grid's order of types and figures; a dog with none observed is left out.
[[nodiscard]] std::vector<FigureDistribution> observed_distributions(
    const ProfileGrid& grid, const ObservedPopulation& observed);

/// The same for the candidate population `factors` (options.simulated_dogs dogs on the grid).
[[nodiscard]] std::vector<FigureDistribution> simulated_distributions(
    const ProfileGrid& grid, const std::array<FactorDistribution, 3>& factors,
    const PopulationFitOptions& options);

/// The distance between two sets of distributions from the functions above.
[[nodiscard]] double population_distance(const std::vector<FigureDistribution>& simulated,
                                         const std::vector<FigureDistribution>& observed,
                                         double floor_s);

[[nodiscard]] PopulationFitResult fit_population(const ProfileGrid& grid,
                                                 const ObservedPopulation& observed,
                                                 const PopulationFitOptions& options);
/// Simulates the grid, then fits on it.
[[nodiscard]] PopulationFitResult fit_population(const RunOptions& base,
                                                 const ObservedPopulation& observed,
                                                 const PopulationFitOptions& options);

/// report.txt: the fitted Betas and, per type and figure, observed vs fitted mean, SD, quartiles.
[[nodiscard]] std::string population_fit_text(const PopulationFitResult& fit);
/// report.json (format ethoarena.sst.population-fit/1).
[[nodiscard]] std::string population_fit_json(const PopulationFitResult& fit,
                                              const std::string& observed_file,
                                              const PopulationFitOptions& options);

}  // namespace ethoarena::sst
