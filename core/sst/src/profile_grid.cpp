#include "ethoarena/sst/profile_grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ethoarena/common/error.hpp"
#include "ethoarena/sst/parallel.hpp"
#include "ethoarena/sst/population.hpp"
#include "ethoarena/sst/random.hpp"

namespace ethoarena::sst {

ProfileGrid::ProfileGrid(std::size_t levels, std::size_t dogs, std::vector<FigureCell> cells,
                         std::vector<double> values)
    : levels_(levels), dogs_(dogs), cells_(std::move(cells)), values_(std::move(values)) {
  if (levels_ < 2 || dogs_ == 0 || values_.size() != nodes() * dogs_ * cells_.size()) {
    throw Error(ErrorCategory::kUsage,
                fmt::format("a profile grid needs ≥ 2 levels, ≥ 1 dog and levels³ × dogs × cells "
                            "values (levels {}, dogs {}, cells {}, values {})",
                            levels_, dogs_, cells_.size(), values_.size()));
  }
  // Pooled within-node covariance across the dogs.
  const std::size_t n = cells_.size();
  cov_.assign(n * n, 0.0);
  sd_.assign(n, 0.0);
  if (dogs_ > 1) {
    std::vector<double> mean(n), dev(n);
    for (std::size_t node = 0; node < nodes(); ++node) {
      std::fill(mean.begin(), mean.end(), 0.0);
      for (std::size_t d = 0; d < dogs_; ++d) {
        for (std::size_t c = 0; c < n; ++c)
          mean[c] += values_[(node * dogs_ + d) * n + c] / static_cast<double>(dogs_);
      }
      for (std::size_t d = 0; d < dogs_; ++d) {
        for (std::size_t c = 0; c < n; ++c)
          dev[c] = values_[(node * dogs_ + d) * n + c] - mean[c];
        for (std::size_t a = 0; a < n; ++a) {
          for (std::size_t b = 0; b < n; ++b)
            cov_[a * n + b] += dev[a] * dev[b];
        }
      }
    }
    for (double& v : cov_)
      v /= static_cast<double>(nodes() * (dogs_ - 1));
    for (std::size_t c = 0; c < n; ++c)
      sd_[c] = std::sqrt(cov_[c * n + c]);
  }
}

ProfileGrid ProfileGrid::simulate(const RunOptions& base, std::size_t levels, std::size_t dogs,
                                  std::uint64_t seed, unsigned jobs, bool drawn) {
  if (levels < 2 || levels > 11 || dogs == 0 || dogs > 64) {
    throw Error(
        ErrorCategory::kUsage,
        fmt::format("a profile grid takes 2–11 levels and 1–64 dogs (got {}, {})", levels, dogs));
  }
  const std::size_t nodes = levels * levels * levels;
  std::vector<std::vector<EpisodeSummary>> runs(nodes * dogs);
  auto at = [levels](std::size_t node) {
    const double step = 1.0 / static_cast<double>(levels - 1);
    return Point{static_cast<double>(node / (levels * levels)) * step,
                 static_cast<double>(node / levels % levels) * step,
                 static_cast<double>(node % levels) * step};
  };
  parallel_for(runs.size(), jobs, [&](std::size_t i) {
    const std::size_t node = i / dogs, dog = i % dogs;
    const Point p = at(node);
    RunOptions o = base;
    o.profile.name = "grid";
    o.profile.file.clear();
    o.profile.anxiety = p[0];
    o.profile.acceptance = p[1];
    o.profile.attachment = p[2];
    o.seed = derive_seed(seed, 2000 + dog);
    o.individual = drawn ? Individual::draw(o.seed) : Individual::nominal();
    o.record = false;
    InProcessRun run(std::move(o));
    runs[i] = run.run().episodes;
  });
  // The cells: every fit figure the scenario's episodes have (a greeting figure only where a
  // person enters); the scenario is the same for every run, so every run has the same cells.
  std::vector<FigureCell> cells;
  for (const auto& e : runs.front()) {
    for (const auto& f : fit_figure_names()) {
      if (fit_figure(e, f)) cells.push_back({e.episode, f, episode_type(e), e.duration_s});
    }
  }
  std::vector<double> values;
  values.reserve(runs.size() * cells.size());
  for (const auto& r : runs) {
    const std::size_t before = values.size();
    for (const auto& e : r) {
      for (const auto& f : fit_figure_names()) {
        if (const auto v = fit_figure(e, f)) values.push_back(*v);
      }
    }
    if (values.size() - before != cells.size()) {
      throw Error(ErrorCategory::kRuntime, "grid runs differ in their episodes");
    }
  }
  return ProfileGrid(levels, dogs, std::move(cells), std::move(values));
}

std::size_t ProfileGrid::cell_index(int episode, const std::string& figure) const {
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    if (cells_[c].episode == episode && cells_[c].figure == figure) return c;
  }
  return cells_.size();
}

ProfileGrid::Point ProfileGrid::node(std::size_t n) const {
  const double step = 1.0 / static_cast<double>(levels_ - 1);
  return {static_cast<double>(n / (levels_ * levels_)) * step,
          static_cast<double>(n / levels_ % levels_) * step,
          static_cast<double>(n % levels_) * step};
}

void ProfileGrid::dog_at(const Point& p, std::size_t dog, std::span<double> out) const {
  std::array<std::size_t, 3> lo{};
  std::array<double, 3> t{};
  const double top = static_cast<double>(levels_ - 1);
  for (std::size_t k = 0; k < 3; ++k) {
    const double x = std::clamp(p[k], 0.0, 1.0) * top;
    lo[k] = std::min(static_cast<std::size_t>(x), levels_ - 2);
    t[k] = x - static_cast<double>(lo[k]);
  }
  std::fill(out.begin(), out.end(), 0.0);
  const std::size_t n = cells_.size();
  for (int corner = 0; corner < 8; ++corner) {
    double w = 1;
    std::size_t node = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const bool up = (corner >> k) & 1;
      w *= up ? t[k] : 1 - t[k];
      node = node * levels_ + lo[k] + (up ? 1 : 0);
    }
    if (w == 0) continue;
    const double* v = values_.data() + (node * dogs_ + dog) * n;
    for (std::size_t c = 0; c < n; ++c)
      out[c] += w * v[c];
  }
}

void ProfileGrid::mean_at(const Point& p, std::span<double> out) const {
  std::vector<double> one(cells_.size());
  std::fill(out.begin(), out.end(), 0.0);
  for (std::size_t d = 0; d < dogs_; ++d) {
    dog_at(p, d, one);
    for (std::size_t c = 0; c < one.size(); ++c)
      out[c] += one[c] / static_cast<double>(dogs_);
  }
}

}  // namespace ethoarena::sst
