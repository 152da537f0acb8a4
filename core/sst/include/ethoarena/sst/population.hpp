#pragma once
/// @file
/// A population of dogs: N dogs, each a profile (drawn from a ProfileDistribution or taken from a
/// list) plus an Individual drawn by its own seed, run through the same scenario on parallel
/// threads. Dog i's seed is derive_seed(seed, 1000 + i), so the result does not depend on the
/// number of threads. The summary gives, per episode type (who is present) and observer figure,
/// the distribution over the dogs (mean, SD, quartiles, share above half the episode).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/sst/in_process_run.hpp"

namespace ethoarena::sst {

/// Largest profile distribution / profile list file read.
inline constexpr std::uintmax_t kMaxPopulationFileBytes = 1u << 20;
/// Most dogs one population may have.
inline constexpr std::size_t kMaxPopulationDogs = 100000;

/// How one factor is distributed: Beta(a, b) on [0, 1], or a fixed value (a, with b < 0).
struct FactorDistribution {
  double a = 1.0;
  double b = 1.0;
  [[nodiscard]] bool fixed() const noexcept { return b < 0; }
};

/// File format (`#` comments, one `factor kind values` per line; all three factors required):
///     anxiety    beta  2 4      # Beta(2, 4)
///     acceptance beta  5 2
///     attachment fixed 0.8
/// or a CSV of profiles with the header `anxiety,acceptance,attachment` (dogs cycle through the
/// rows). Errors name file and line.
struct ProfileSource {
  std::vector<FactorDistribution> factors;  ///< anxiety, acceptance, attachment (distribution)
  std::vector<Profile> profiles;            ///< a list instead (CSV)

  [[nodiscard]] static ProfileSource parse(std::string_view text, const std::string& file);
  [[nodiscard]] static ProfileSource load(const std::filesystem::path& file);
  /// The typical profile's factors as Beta distributions of mean = the factor, a + b = 10.
  [[nodiscard]] static ProfileSource around(const Profile& p);
  /// Profile of dog `index` with seed `dog_seed`.
  [[nodiscard]] Profile profile_of(std::size_t index, std::uint64_t dog_seed) const;
};

struct PopulationDog {
  std::size_t index = 0;
  std::uint64_t seed = 0;
  Profile profile;
  Individual individual;
  std::vector<EpisodeSummary> episodes;
  std::map<std::string, double> figures;  ///< key_figures
};

/// Runs `dogs` dogs with base's scenario, model and dt on up to `jobs` threads.
[[nodiscard]] std::vector<PopulationDog> run_population(const RunOptions& base,
                                                        const ProfileSource& source,
                                                        std::size_t dogs, std::uint64_t seed,
                                                        unsigned jobs);

/// The observer's per-episode figures, by name (seconds): playing, exploring, door, passive,
/// circling, contact_owner, contact_stranger, near_owner, near_stranger, near_door, near_toy.
[[nodiscard]] const std::vector<std::string>& episode_figure_names();
[[nodiscard]] double episode_figure(const EpisodeSummary& e, std::string_view name);
/// The figures a profile fit reads (docs/sst.md, "Fitting a profile to a dog"): the seconds of
/// episode_figure_names() and, per episode, the tail figures (tail_position: the mean 1–5 score;
/// wagging: seconds), approaches_owner / approaches_stranger (counts), the greeting of a person who
/// entered in the episode (greet_owner_latency / greet_stranger_latency: seconds to the approach,
/// the greeting window when none; greet_owner_score / greet_stranger_score: the total 0–9) and
/// following a person who left in it (follow_owner_door / follow_stranger_door: seconds near the
/// door in the follow window).
[[nodiscard]] const std::vector<std::string>& fit_figure_names();
/// Figure `name` of the episode; nullopt where the episode has no such event (no entry of that
/// person: no greeting figure).
[[nodiscard]] std::optional<double> fit_figure(const EpisodeSummary& e, std::string_view name);
/// The figure's unit relative to the time-budget seconds, for the fit's distance: 1 for the
/// seconds of an episode, smaller for latencies, scores and counts.
[[nodiscard]] double fit_figure_scale(std::string_view name);
/// "owner", "owner+stranger", "stranger", "alone": who is present for most of the episode.
[[nodiscard]] std::string episode_type(const EpisodeSummary& e);

struct FigureDistribution {
  std::string type;            ///< episode type
  std::string figure;          ///< episode_figure_names()
  std::vector<double> values;  ///< one per dog: mean over the dog's episodes of that type
  double mean = 0, sd = 0, q25 = 0, median = 0, q75 = 0;
  double share_above_half = 0;  ///< share of dogs with the figure above half the episode
};

/// The distribution of one figure over dogs (values: one per dog; half_episode_s: half the
/// episode, for share_above_half).
[[nodiscard]] FigureDistribution describe_figure(std::string type, std::string figure,
                                                 std::vector<double> values, double half_episode_s);

/// Per episode type (in order of first appearance) and figure.
[[nodiscard]] std::vector<FigureDistribution> summarize(const std::vector<PopulationDog>& dogs);

/// dogs.csv: one row per dog (seed, profile, individual, key figures, per-episode figures).
[[nodiscard]] std::string population_csv(const std::vector<PopulationDog>& dogs);
/// summary.csv: one row per episode type and figure.
[[nodiscard]] std::string population_summary_csv(const std::vector<FigureDistribution>& s);
/// One box plot per episode type over the figures (SVG). With `beside` (same types and figures),
/// each figure gets a second box beside the first (e.g. observed in blue, fitted in orange), and
/// the legend names both.
[[nodiscard]] std::string population_box_svg(
    const std::vector<FigureDistribution>& s,
    const std::vector<FigureDistribution>* beside = nullptr, const std::string& first_name = {},
    const std::string& beside_name = {});

}  // namespace ethoarena::sst
