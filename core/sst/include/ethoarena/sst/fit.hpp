#pragma once
/// @file
/// Fitting a profile to one real dog: find Anxiety / Acceptance / Attachment whose simulated
/// figures match the dog's coded figures best. The objective simulates the profile with `seeds`
/// individual dogs (the same seeds and individuals at every profile: common random numbers, so
/// the objective is smooth enough for Nelder–Mead) and compares the seed-mean per-episode figures
/// with the observed ones: mean over the observed cells of ((simulated − observed) / scale)².
/// The uncertainty is the set of profiles whose loss is within the seed noise of the best one.

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/sst/in_process_run.hpp"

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
  std::size_t seeds = 4;             ///< individual dogs simulated per profile
  std::size_t max_evaluations = 60;  ///< Nelder–Mead budget
  double scale_s = 15.0;             ///< seconds that count as one unit of misfit
  std::uint64_t seed = 1;            ///< the common random numbers
  std::array<double, 3> start = {0.5, 0.5, 0.5};
  unsigned jobs = 1;
};

struct FitResult {
  Profile profile;  ///< the fitted factors
  double loss = 0;
  double noise = 0;  ///< SD of the loss at the fit over other seed sets (the seed noise)
  /// Per factor, the range of values (others fixed at the fit) whose loss is within 2 × noise.
  std::array<std::pair<double, double>, 3> range{};
  std::size_t evaluations = 0;
  ObservedDog simulated;  ///< seed-mean figures at the fit
};

/// The loss of `profile` against `observed` (what the fit minimises).
[[nodiscard]] double fit_loss(const RunOptions& base, const ObservedDog& observed,
                              const Profile& profile, const FitOptions& options,
                              ObservedDog* simulated = nullptr);

[[nodiscard]] FitResult fit_profile(const RunOptions& base, const ObservedDog& observed,
                                    const FitOptions& options);

/// fit.csv: episode, figure, observed, fitted (seconds).
[[nodiscard]] std::string fit_csv(const ObservedDog& observed, const FitResult& fit);

}  // namespace ethoarena::sst
