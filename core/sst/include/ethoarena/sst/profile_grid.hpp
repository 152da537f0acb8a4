#pragma once
/// @file
/// A response surface of the simulated dog: the observer's per-episode figures of K individual
/// dogs at every profile of a regular levels³ grid over (Anxiety, Acceptance, Attachment), with
/// trilinear interpolation in between. The K dogs (their individuals and run seeds) are the same
/// at every grid profile (common random numbers), so interpolating one dog across the grid is that
/// dog with a changed profile. The fits (fit.hpp, population_fit.hpp) search this surface instead
/// of simulating at every step: one grid serves every dog of a recovery bench and every
/// population a population fit tries.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ethoarena/sst/in_process_run.hpp"

namespace ethoarena::sst {

/// One figure of one episode: what a cell of an observed-figures CSV holds.
struct FigureCell {
  int episode = 0;
  std::string figure;  ///< episode_figure_names()
  std::string type;    ///< episode_type() of the episode (who is present)
  double duration_s = 0;
};

class ProfileGrid {
 public:
  using Point = std::array<double, 3>;  ///< anxiety, acceptance, attachment in [0, 1]

  /// Simulates levels³ profiles × `dogs` individual dogs (dog j: seed derive_seed(seed, 2000 + j),
  /// its individual drawn from that seed, or the nominal individual when `drawn` is false) with
  /// base's scenario and model on `jobs` threads. Deterministic whatever `jobs`.
  [[nodiscard]] static ProfileGrid simulate(const RunOptions& base, std::size_t levels,
                                            std::size_t dogs, std::uint64_t seed, unsigned jobs,
                                            bool drawn = true);

  /// A grid from given values (tests): values[(node * dogs + dog) * cells + cell], node =
  /// (i_anxiety * levels + i_acceptance) * levels + i_attachment.
  ProfileGrid(std::size_t levels, std::size_t dogs, std::vector<FigureCell> cells,
              std::vector<double> values);

  [[nodiscard]] std::size_t levels() const noexcept { return levels_; }
  [[nodiscard]] std::size_t dogs() const noexcept { return dogs_; }
  [[nodiscard]] const std::vector<FigureCell>& cells() const noexcept { return cells_; }
  /// Index of (episode, figure) in cells(), or cells().size() when the grid has no such cell.
  [[nodiscard]] std::size_t cell_index(int episode, const std::string& figure) const;
  /// The profile of grid node `node`.
  [[nodiscard]] Point node(std::size_t node) const;
  [[nodiscard]] std::size_t nodes() const noexcept { return levels_ * levels_ * levels_; }

  /// Dog `dog`'s figures at `p` (trilinear between the surrounding nodes), into out (cells()).
  void dog_at(const Point& p, std::size_t dog, std::span<double> out) const;
  /// The mean over the grid's dogs at `p`.
  void mean_at(const Point& p, std::span<double> out) const;
  /// Per cell, the SD between individual dogs at one profile, pooled over the nodes (the noise a
  /// single dog's figure carries about its profile).
  [[nodiscard]] const std::vector<double>& individual_sd() const noexcept { return sd_; }
  /// The pooled covariance between individual dogs of cells a and b (individual_sd² on the
  /// diagonal): individuality moves figures together (more door time, less exploring).
  [[nodiscard]] double individual_covariance(std::size_t a, std::size_t b) const {
    return cov_[a * cells_.size() + b];
  }

 private:
  std::size_t levels_ = 0, dogs_ = 0;
  std::vector<FigureCell> cells_;
  std::vector<double> values_;
  std::vector<double> sd_;
  std::vector<double> cov_;
};

}  // namespace ethoarena::sst
