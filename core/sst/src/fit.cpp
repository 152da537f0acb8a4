#include "ethoarena/sst/fit.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/Dense>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/sst/nelder_mead.hpp"
#include "ethoarena/sst/parallel.hpp"
#include "ethoarena/sst/population.hpp"
#include "ethoarena/sst/random.hpp"
#include "ethoarena/sst/statistics.hpp"
#include "figure_csv.hpp"

namespace ethoarena::sst {
namespace {

using detail::trim;

/// The observed cells as (grid cell index, value); cells the grid lacks are left out.
std::vector<std::pair<std::size_t, double>> observed_cells(const ProfileGrid& grid,
                                                           const ObservedDog& observed) {
  std::vector<std::pair<std::size_t, double>> out;
  for (const auto& [ep, figs] : observed.seconds) {
    for (const auto& [k, v] : figs) {
      if (const std::size_t c = grid.cell_index(ep, k); c < grid.cells().size())
        out.emplace_back(c, v);
    }
  }
  return out;
}

/// The loss's quadratic form over the observed cells: r' W r / n, r = simulated − observed.
struct Distance {
  std::vector<std::pair<std::size_t, double>> obs;
  Eigen::MatrixXd w;

  Distance(const ProfileGrid& grid, const ObservedDog& observed, const FitOptions& o)
      : obs(observed_cells(grid, observed)) {
    const auto n = static_cast<Eigen::Index>(obs.size());
    // A cell's floor (and the equal weighting's unit) in the figure's own unit.
    const auto scale = [&](Eigen::Index i) {
      return fit_figure_scale(grid.cells()[obs[static_cast<std::size_t>(i)].first].figure);
    };
    const auto floor2 = [&](Eigen::Index i) { return o.floor_s * o.floor_s * scale(i) * scale(i); };
    w = Eigen::MatrixXd::Zero(n, n);
    if (o.weighting == FitOptions::Weighting::kEqual) {
      for (Eigen::Index i = 0; i < n; ++i)
        w(i, i) = 1.0 / (15.0 * 15.0 * scale(i) * scale(i));
      return;
    }
    if (o.weighting == FitOptions::Weighting::kIndividualSd) {
      for (Eigen::Index i = 0; i < n; ++i) {
        const double sd = grid.individual_sd()[obs[static_cast<std::size_t>(i)].first];
        w(i, i) = 1.0 / (sd * sd + floor2(i));
      }
      return;
    }
    // kCovariance: the inverse of the individual covariance, shrunk 30 % towards its diagonal
    // (K dogs × the grid's nodes estimate it; shrinkage keeps it well conditioned), plus floor².
    Eigen::MatrixXd c(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        const double v = grid.individual_covariance(obs[static_cast<std::size_t>(i)].first,
                                                    obs[static_cast<std::size_t>(j)].first);
        c(i, j) = i == j ? v + floor2(i) : 0.7 * v;
      }
    }
    w = c.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  }

  [[nodiscard]] double operator()(std::span<const double> sim) const {
    if (obs.empty()) return 0.0;
    Eigen::VectorXd r(static_cast<Eigen::Index>(obs.size()));
    for (std::size_t i = 0; i < obs.size(); ++i)
      r(static_cast<Eigen::Index>(i)) = sim[obs[i].first] - obs[i].second;
    return r.dot(w * r) / static_cast<double>(obs.size());
  }
};

Profile profile_of(const ProfileGrid::Point& x) {
  Profile p;
  p.name = "fitted";
  p.anxiety = x[0];
  p.acceptance = x[1];
  p.attachment = x[2];
  return p;
}

ObservedDog surface_figures(const ProfileGrid& grid, const ProfileGrid::Point& x) {
  std::vector<double> m(grid.cells().size());
  grid.mean_at(x, m);
  ObservedDog o;
  for (std::size_t c = 0; c < m.size(); ++c)
    o.seconds[grid.cells()[c].episode][grid.cells()[c].figure] = m[c];
  return o;
}

}  // namespace

ObservedDog ObservedDog::parse(std::string_view text, const std::string& file) {
  ObservedDog o;
  std::vector<std::string> header;
  const int lines = detail::for_each_row(text, [&](int line_no,
                                                   const std::vector<std::string>& cells) {
    if (header.empty()) {
      header = cells;
      if (header.empty() || header[0] != "episode") {
        throw Error(ErrorCategory::kParse, SourceLocation{file, line_no, 1},
                    "the header must start with 'episode'");
      }
      for (std::size_t c = 1; c < header.size(); ++c) {
        std::string name = header[c];
        if (name.ends_with("_s")) name.resize(name.size() - 2);
        const auto& names = fit_figure_names();
        if (std::find(names.begin(), names.end(), name) == names.end()) {
          throw Error(ErrorCategory::kParse, SourceLocation{file, line_no, static_cast<int>(c + 1)},
                      fmt::format("unknown figure '{}' (expected one of: {})", printable(header[c]),
                                  fmt::join(names, ", ")));
        }
        header[c] = name;
      }
      return;
    }
    if (cells.size() != header.size()) {
      throw Error(ErrorCategory::kParse, SourceLocation{file, line_no, 0},
                  fmt::format("expected {} cells, got {}", header.size(), cells.size()));
    }
    int episode = 0;
    const auto [p, ec] =
        std::from_chars(cells[0].data(), cells[0].data() + cells[0].size(), episode);
    if (ec != std::errc() || p != cells[0].data() + cells[0].size() || episode < 1 ||
        episode > 1000) {
      throw Error(ErrorCategory::kParse, SourceLocation{file, line_no, 1},
                  fmt::format("expected an episode number, got '{}'", printable(cells[0])));
    }
    if (o.seconds.contains(episode)) {
      throw Error(ErrorCategory::kParse, SourceLocation{file, line_no, 1},
                  fmt::format("episode {} given twice", episode));
    }
    auto& row = o.seconds[episode];
    for (std::size_t c = 1; c < cells.size(); ++c) {
      if (const auto v = detail::seconds_cell(cells[c], file, line_no, static_cast<int>(c + 1)))
        row[header[c]] = *v;
    }
  });
  if (o.cells() == 0) {
    throw Error(ErrorCategory::kValidation, SourceLocation{file, std::max(lines, 1), 0},
                "no observed figures (every cell missing)");
  }
  return o;
}

ObservedDog ObservedDog::load(const std::filesystem::path& file) {
  return parse(read_file(file, kMaxObservedFileBytes), file.string());
}

ObservedDog ObservedDog::from(const std::vector<EpisodeSummary>& episodes) {
  ObservedDog o;
  for (const auto& e : episodes) {
    for (const auto& f : fit_figure_names()) {
      if (const auto v = fit_figure(e, f)) o.seconds[e.episode][f] = *v;
    }
  }
  return o;
}

std::size_t ObservedDog::cells() const {
  std::size_t n = 0;
  for (const auto& [ep, figs] : seconds)
    n += figs.size();
  return n;
}

double fit_loss(const ProfileGrid& grid, const ObservedDog& observed, const ProfileGrid::Point& p,
                const FitOptions& options) {
  std::vector<double> m(grid.cells().size());
  grid.mean_at(p, m);
  return Distance(grid, observed, options)(m);
}

std::array<double, 3> fit_bound(const ProfileGrid& grid, const ProfileGrid& other,
                                const ObservedDog& observed, const ProfileGrid::Point& p,
                                const FitOptions& options) {
  if (other.cells().size() != grid.cells().size()) {
    throw Error(ErrorCategory::kUsage, "fit_bound needs two grids of the same cells");
  }
  const Distance distance(grid, observed, options);
  const auto n = static_cast<Eigen::Index>(distance.obs.size());
  auto slope = [&](const ProfileGrid& g) {
    Eigen::MatrixXd j(n, 3);
    std::vector<double> lo_m(g.cells().size()), hi_m(g.cells().size());
    for (Eigen::Index k = 0; k < 3; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      ProfileGrid::Point lo = p, hi = p;
      lo[kk] = std::max(0.0, p[kk] - 0.05);
      hi[kk] = std::min(1.0, p[kk] + 0.05);
      g.mean_at(lo, lo_m);
      g.mean_at(hi, hi_m);
      for (Eigen::Index i = 0; i < n; ++i) {
        const std::size_t c = distance.obs[static_cast<std::size_t>(i)].first;
        j(i, k) = (hi_m[c] - lo_m[c]) / (hi[kk] - lo[kk]);
      }
    }
    return j;
  };
  const Eigen::MatrixXd j1 = slope(grid), j2 = slope(other);
  const Eigen::Matrix3d cross = j1.transpose() * distance.w * j2;
  const Eigen::Matrix3d info = 0.5 * (cross + cross.transpose());
  std::array<double, 3> out{};
  // Not positive definite (up to rounding): some combination of the factors moves nothing.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(info);
  const Eigen::Vector3d ev = eig.eigenvalues();
  if (eig.info() != Eigen::Success || !(ev.minCoeff() > 1e-9 * std::max(1e-300, ev.maxCoeff()))) {
    out.fill(std::numeric_limits<double>::infinity());
    return out;
  }
  const Eigen::Matrix3d cov =
      eig.eigenvectors() * ev.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose();
  for (Eigen::Index k = 0; k < 3; ++k)
    out[static_cast<std::size_t>(k)] = std::sqrt(std::max(0.0, cov(k, k)));
  return out;
}

double simulated_loss(const RunOptions& base, const ProfileGrid& grid, const ObservedDog& observed,
                      const Profile& profile, const FitOptions& options) {
  std::vector<double> m(grid.cells().size(), 0.0);
  const std::size_t k = options.seeds;
  std::vector<std::vector<EpisodeSummary>> runs(k);
  parallel_for(k, options.jobs, [&](std::size_t j) {
    RunOptions o = base;
    o.profile = profile;
    o.seed = derive_seed(options.seed, 2000 + j);  // the grid's dog j (ProfileGrid::simulate)
    o.individual = Individual::draw(o.seed);
    o.record = false;
    InProcessRun run(std::move(o));
    runs[j] = run.run().episodes;
  });
  for (const auto& r : runs) {
    for (const auto& e : r) {
      for (const auto& f : fit_figure_names()) {
        const std::size_t c = grid.cell_index(e.episode, f);
        const auto v = fit_figure(e, f);
        if (c < m.size() && v) m[c] += *v / static_cast<double>(k);
      }
    }
  }
  return Distance(grid, observed, options)(m);
}

FitResult fit_on_grid(const ProfileGrid& grid, const ObservedDog& observed,
                      const FitOptions& options) {
  const Distance distance(grid, observed, options);
  if (distance.obs.empty()) {
    throw Error(ErrorCategory::kValidation,
                "none of the observed cells is an episode and figure of the scenario");
  }
  std::vector<double> m(grid.cells().size());
  FitResult r;
  auto loss = [&](const ProfileGrid::Point& x) {
    ++r.evaluations;
    grid.mean_at(x, m);
    return distance(m);
  };
  // Starts: the three best grid nodes (the surface is piecewise trilinear; Nelder–Mead from one
  // start can stall on a ridge of the seed-noise, three rarely all do).
  std::vector<std::pair<double, std::size_t>> nodes;
  for (std::size_t n = 0; n < grid.nodes(); ++n)
    nodes.emplace_back(loss(grid.node(n)), n);
  std::sort(nodes.begin(), nodes.end());
  ProfileGrid::Point best = grid.node(nodes.front().second);
  double best_loss = nodes.front().first;
  const double step = 0.5 / static_cast<double>(grid.levels() - 1);
  for (std::size_t s = 0; s < std::min<std::size_t>(3, nodes.size()); ++s) {
    const auto x0 = grid.node(nodes[s].second);
    const auto nm = nelder_mead(
        [&](const std::vector<double>& x) {
          return loss({x[0], x[1], x[2]});
        },
        {x0[0], x0[1], x0[2]},
        {.lower = {0, 0, 0},
         .upper = {1, 1, 1},
         .initial_step = step,
         .max_evaluations = options.max_evaluations,
         .tolerance = 1e-5});
    if (nm.value < best_loss) {
      best_loss = nm.value;
      best = {nm.x[0], nm.x[1], nm.x[2]};
    }
  }
  r.profile = profile_of(best);
  r.loss = best_loss;
  r.simulated = surface_figures(grid, best);
  for (std::size_t i = 0; i < 3; ++i)
    r.range[i] = {best[i], best[i]};
  return r;
}

FitResult fit_profile(const RunOptions& base, const ObservedDog& observed,
                      const FitOptions& options) {
  const ProfileGrid grid =
      ProfileGrid::simulate(base, options.levels, options.seeds, options.seed, options.jobs);
  FitResult r = fit_profile(base, grid, observed, options);
  r.runs += grid.nodes() * grid.dogs();
  return r;
}

FitResult fit_profile(const RunOptions& base, const ProfileGrid& grid, const ObservedDog& observed,
                      const FitOptions& options) {
  FitResult r = fit_on_grid(grid, observed, options);
  r.profile.name = "fitted";
  if (!options.uncertainty) return r;
  // Seed noise: the simulated loss of the fitted profile with the grid's dogs and three other
  // sets of dogs.
  std::vector<double> losses;
  for (std::uint64_t k = 0; k <= 3; ++k) {
    FitOptions o = options;
    if (k > 0) o.seed = derive_seed(options.seed, 77 + k);
    losses.push_back(simulated_loss(base, grid, observed, r.profile, o));
  }
  r.runs += 4 * options.seeds;
  r.noise = standard_deviation(losses);
  // Range per factor: a scan of the surface along each axis through the fit.
  const double limit = r.loss + 2 * r.noise;
  const Distance distance(grid, observed, options);
  std::vector<double> m(grid.cells().size());
  const ProfileGrid::Point at = {r.profile.anxiety, r.profile.acceptance, r.profile.attachment};
  for (std::size_t i = 0; i < 3; ++i) {
    auto within = [&](double v) {
      ProfileGrid::Point x = at;
      x[i] = v;
      ++r.evaluations;
      grid.mean_at(x, m);
      return distance(m) <= limit;
    };
    double lo = at[i], hi = at[i];
    while (lo > 0 && within(std::max(0.0, lo - 0.01)))
      lo = std::max(0.0, lo - 0.01);
    while (hi < 1 && within(std::min(1.0, hi + 0.01)))
      hi = std::min(1.0, hi + 0.01);
    r.range[i] = {lo, hi};
  }
  return r;
}

std::vector<RecoveryResult> recover_synthetic_dogs(const RunOptions& base,
                                                   const RecoveryOptions& options) {
  FitOptions fo = options.fit;
  fo.seed = derive_seed(options.seed, 1);
  const ProfileGrid grid =
      ProfileGrid::simulate(base, fo.levels, fo.seeds, fo.seed, fo.jobs, options.drawn);
  std::optional<ProfileGrid> other;
  if (options.information) {
    other = ProfileGrid::simulate(base, fo.levels, fo.seeds, derive_seed(options.seed, 2), fo.jobs,
                                  options.drawn);
  }
  RecoveryResult r;
  r.dogs.resize(options.dogs);
  std::vector<ObservedDog> observed(options.dogs);
  for (std::size_t i = 0; i < options.dogs; ++i) {
    RecoveredDog& d = r.dogs[i];
    d.seed = derive_seed(options.seed, 5000 + i);
    Random rng(derive_seed(d.seed, 31));
    for (double& t : d.truth)
      t = rng.uniform();
    if (options.noise_free) observed[i] = surface_figures(grid, d.truth);
  }
  const std::size_t tests = options.noise_free ? 0 : std::max<std::size_t>(1, options.tests);
  std::vector<std::vector<EpisodeSummary>> runs(options.dogs * tests);
  parallel_for(runs.size(), fo.jobs, [&](std::size_t k) {
    const RecoveredDog& d = r.dogs[k / tests];
    RunOptions o = base;
    o.profile = profile_of(d.truth);
    o.profile.name = "synthetic";
    o.seed = k % tests == 0 ? d.seed : derive_seed(d.seed, 40 + k % tests);
    o.individual = options.drawn ? Individual::draw(d.seed) : Individual::nominal();
    o.record = false;
    InProcessRun run(std::move(o));
    runs[k] = run.run().episodes;
  });
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const ObservedDog one = ObservedDog::from(runs[k]);
    for (const auto& [ep, figs] : one.seconds) {
      for (const auto& [f, v] : figs)
        observed[k / tests].seconds[ep][f] += v / static_cast<double>(tests);
    }
  }
  std::vector<RecoveryResult> out;
  const std::vector<FitOptions::Weighting> weightings =
      options.weightings.empty() ? std::vector{fo.weighting} : options.weightings;
  for (const auto weighting : weightings) {
    RecoveryResult w = r;
    w.weighting = weighting;
    FitOptions wo = fo;
    wo.weighting = weighting;
    parallel_for(options.dogs, fo.jobs, [&](std::size_t i) {
      const FitResult f = fit_on_grid(grid, observed[i], wo);
      w.dogs[i].fitted = {f.profile.anxiety, f.profile.acceptance, f.profile.attachment};
      w.dogs[i].loss = f.loss;
      w.dogs[i].truth_loss = fit_loss(grid, observed[i], w.dogs[i].truth, wo);
      if (other) w.dogs[i].bound = fit_bound(grid, *other, observed[i], w.dogs[i].truth, wo);
    });
    w.runs = grid.nodes() * grid.dogs() * (other ? 2 : 1) + runs.size();
    w.share_fit_at_least_as_good =
        static_cast<double>(
            std::count_if(w.dogs.begin(), w.dogs.end(),
                          [](const RecoveredDog& d) { return d.loss <= d.truth_loss; })) /
        static_cast<double>(std::max<std::size_t>(1, w.dogs.size()));
    for (std::size_t k = 0; k < 3; ++k) {
      std::vector<double> err;
      double within = 0;
      for (const auto& d : w.dogs) {
        err.push_back(std::abs(d.fitted[k] - d.truth[k]));
        if (err.back() <= options.tolerance) within += 1;
      }
      w.share_within[k] = err.empty() ? 0 : within / static_cast<double>(err.size());
      std::vector<double> bounds;
      for (const auto& d : w.dogs)
        bounds.push_back(d.bound[k]);
      w.median_bound[k] = quantile(bounds, 0.5);
      w.share_bound_within[k] = static_cast<double>(std::count_if(
                                    bounds.begin(), bounds.end(),
                                    [&](double b) { return 1.645 * b <= options.tolerance; })) /
                                static_cast<double>(std::max<std::size_t>(1, bounds.size()));
      w.median_error[k] = quantile(err, 0.5);
      w.p90_error[k] = quantile(err, 0.9);
    }
    out.push_back(std::move(w));
  }
  return out;
}

std::string weighting_name(FitOptions::Weighting w) {
  switch (w) {
    case FitOptions::Weighting::kEqual:
      return "equal";
    case FitOptions::Weighting::kIndividualSd:
      return "individual-sd";
    case FitOptions::Weighting::kCovariance:
      return "covariance";
  }
  return "?";
}

std::string fit_csv(const ObservedDog& observed, const FitResult& fit) {
  std::string out = "episode,figure,observed_s,fitted_s\n";
  for (const auto& [ep, figs] : fit.simulated.seconds) {
    const auto oe = observed.seconds.find(ep);
    for (const auto& k : fit_figure_names()) {
      const auto it = figs.find(k);
      if (it == figs.end()) continue;
      std::string obs;
      if (oe != observed.seconds.end()) {
        if (const auto o = oe->second.find(k); o != oe->second.end())
          obs = fmt::format("{:.1f}", o->second);
      }
      out += fmt::format("{},{},{},{:.1f}\n", ep, k, obs, it->second);
    }
  }
  return out;
}

}  // namespace ethoarena::sst
