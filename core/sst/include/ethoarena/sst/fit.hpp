#pragma once
/// @file
/// Fitting a profile to one real dog: find Anxiety / Acceptance / Attachment whose simulated
/// figures match the dog's coded figures best. The simulated figures come from a ProfileGrid (K
/// individual dogs at every profile of a grid, the same dogs everywhere: common random numbers)
/// interpolated between its nodes; the loss weighs each observed cell by the individual noise it
/// carries (docs/sst.md, "Fitting a profile to a dog"). The uncertainty is the set of profiles
/// whose loss is within the seed noise of the best one.

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/sst/in_process_run.hpp"
#include "ethoarena/sst/profile_grid.hpp"

namespace ethoarena::sst {

/// Largest observed-figures file read.
inline constexpr std::uintmax_t kMaxObservedFileBytes = 1u << 20;

/// One dog's coded figures: seconds per episode and figure (episode_figure_names()); cells may be
/// missing. CSV: header `episode,<figure>,…` (any subset of the figure names, any order), one row
/// per episode; an empty cell or NA is missing. Errors name file, line and column.
struct ObservedDog {
  std::map<int, std::map<std::string, double>> seconds;  ///< episode → figure → seconds

  [[nodiscard]] static ObservedDog parse(std::string_view text, const std::string& file);
  [[nodiscard]] static ObservedDog load(const std::filesystem::path& file);
  /// The figures of a run, as if coded from it (every cell present).
  [[nodiscard]] static ObservedDog from(const std::vector<EpisodeSummary>& episodes);
  [[nodiscard]] std::size_t cells() const;
};

struct FitOptions {
  /// How the observed cells are weighed (docs/sst.md, "The distance").
  enum class Weighting {
    kEqual,         ///< every cell alike, 15 s = one unit (the first fit's distance)
    kIndividualSd,  ///< 1 / (individual SD² + floor²) per cell
    kCovariance,    ///< the inverse of the (shrunk) individual covariance + floor²: Mahalanobis
  };
  Weighting weighting = Weighting::kCovariance;
  std::size_t seeds = 4;              ///< individual dogs simulated per grid profile
  std::size_t levels = 5;             ///< grid levels per factor (levels³ profiles)
  std::size_t max_evaluations = 400;  ///< Nelder–Mead budget per start, on the grid's surface
  double floor_s = 5.0;               ///< added (in quadrature) to a cell's individual SD
  std::uint64_t seed = 1;             ///< the common random numbers (the grid's dogs)
  unsigned jobs = 1;
  bool uncertainty = true;  ///< estimate the seed noise and the ranges (4 × seeds more runs)
};

struct FitResult {
  Profile profile;   ///< the fitted factors
  double loss = 0;   ///< on the grid's surface (≈ 1 + 1/seeds when only individuality differs)
  double noise = 0;  ///< SD of the simulated loss at the fit over four sets of dogs (seed noise)
  /// Per factor, the range of values (others fixed at the fit) whose loss is within 2 × noise.
  std::array<std::pair<double, double>, 3> range{};
  std::size_t evaluations = 0;  ///< loss evaluations on the surface
  std::size_t runs = 0;         ///< simulated 14-minute tests
  ObservedDog simulated;        ///< seed-mean figures at the fit (the surface)
};

/// The loss of profile `p` on the grid's surface: r'Wr / n over the n observed cells, r = grid
/// mean − observed, W as options.weighting says (kIndividualSd: the mean over the cells of
/// ((simulated − observed) / √(sd² + floor²))²).
[[nodiscard]] double fit_loss(const ProfileGrid& grid, const ObservedDog& observed,
                              const ProfileGrid::Point& p, const FitOptions& options);

/// How precisely the observed cells can fix each factor at profile `p` (docs/sst.md,
/// "Identifiability"): the square roots of the diagonal of I⁻¹, I = ½(J₁ᵀWJ₂ + J₂ᵀWJ₁) the
/// information of the observed cells, J₁ and J₂ the slopes of the two grids' surfaces in the
/// factors (central differences of 0.05), W the distance's weight on `grid` (the inverse individual
/// covariance for kCovariance). The grids must have the same cells and different dogs: the slope
/// of one K-dog surface carries its seed noise, which JᵀWJ of one grid would count as information;
/// the cross product of two independent surfaces does not. Infinite where I is not positive
/// definite. A factor moves the figures beyond the individual spread where this is small; ±0.1 for
/// 90 % of dogs needs about ≤ 0.1 / 1.645 = 0.061.
[[nodiscard]] std::array<double, 3> fit_bound(const ProfileGrid& grid, const ProfileGrid& other,
                                              const ObservedDog& observed,
                                              const ProfileGrid::Point& p,
                                              const FitOptions& options);

/// The same loss with the grid's dogs (or, with another options.seed, other dogs) simulated at
/// `profile` instead of interpolated.
[[nodiscard]] double simulated_loss(const RunOptions& base, const ProfileGrid& grid,
                                    const ObservedDog& observed, const Profile& profile,
                                    const FitOptions& options);

/// The best profile on the surface: Nelder–Mead from the three best grid nodes.
[[nodiscard]] FitResult fit_on_grid(const ProfileGrid& grid, const ObservedDog& observed,
                                    const FitOptions& options);

/// Simulates the grid (options.levels, options.seeds), fits on it and, with options.uncertainty,
/// estimates the seed noise by simulation and the ranges on the surface.
[[nodiscard]] FitResult fit_profile(const RunOptions& base, const ObservedDog& observed,
                                    const FitOptions& options);
/// The same on a grid already simulated with options.seed and options.seeds (runs counts only
/// the 4 × seeds tests of the seed noise).
[[nodiscard]] FitResult fit_profile(const RunOptions& base, const ProfileGrid& grid,
                                    const ObservedDog& observed, const FitOptions& options);

/// Profile recovery on synthetic dogs (the fit bench): dog i has a profile uniform in [0, 1]³ and
/// its own individual (seed derive_seed(seed, 5000 + i), never a grid dog), is run once and coded;
/// its figures are fitted on one shared grid.
struct RecoveryOptions {
  std::size_t dogs = 50;
  std::uint64_t seed = 1;
  bool drawn = true;      ///< false: every dog (and the grid) is the nominal individual
  std::size_t tests = 1;  ///< tests of each synthetic dog (run seeds differ), figures averaged
  /// The dog's figures are the grid's own surface at its profile (no simulation, no noise): what
  /// the fit recovers when only the optimiser and the surface's shape limit it.
  bool noise_free = false;
  double tolerance = 0.1;
  FitOptions fit;
  /// Simulate a second grid (other dogs) and give each dog its fit_bound (doubles the grid's cost).
  bool information = false;
  /// Fit every dog with each of these weightings (empty: fit.weighting only).
  std::vector<FitOptions::Weighting> weightings;
};
struct RecoveredDog {
  std::uint64_t seed = 0;
  ProfileGrid::Point truth{}, fitted{};
  double loss = 0;                ///< at the fit
  double truth_loss = 0;          ///< at the true profile (on the same surface)
  std::array<double, 3> bound{};  ///< fit_bound at the true profile (with information)
};
struct RecoveryResult {
  FitOptions::Weighting weighting{};
  std::vector<RecoveredDog> dogs;
  std::array<double, 3> share_within{};  ///< per factor: share of dogs with |error| ≤ tolerance
  std::array<double, 3> median_error{}, p90_error{};  ///< of |error|
  /// Share of dogs whose fitted loss is at most the loss at their true profile: the figures are
  /// explained as well by the fit as by the truth (no fit could find the truth from them).
  double share_fit_at_least_as_good = 0;
  /// Per factor: the median fit_bound over the dogs, and the share of dogs whose bound allows the
  /// tolerance at 90 % (1.645 × bound ≤ tolerance): the factor is identifiable to the tolerance.
  std::array<double, 3> median_bound{}, share_bound_within{};
  std::size_t runs = 0;
};
/// One result per weighting (the same dogs and grid for each).
[[nodiscard]] std::vector<RecoveryResult> recover_synthetic_dogs(const RunOptions& base,
                                                                 const RecoveryOptions& options);
[[nodiscard]] std::string weighting_name(FitOptions::Weighting w);

/// fit.csv: episode, figure, observed, fitted (seconds).
[[nodiscard]] std::string fit_csv(const ObservedDog& observed, const FitResult& fit);

}  // namespace ethoarena::sst
