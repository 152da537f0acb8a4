#include "ethoarena/sst/population_fit.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/sst/nelder_mead.hpp"
#include "ethoarena/sst/random.hpp"
#include "ethoarena/sst/statistics.hpp"
#include "figure_csv.hpp"

namespace ethoarena::sst {
namespace {

using detail::trim;

/// `ep<N>_<figure>[_s]` → (N, figure); N = 0 when the column is not an episode figure.
std::pair<int, std::string> episode_column(const std::string& name) {
  if (!name.starts_with("ep")) return {0, {}};
  std::size_t i = 2;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i])))
    ++i;
  if (i == 2 || i > 6 || i >= name.size() || name[i] != '_') return {0, {}};
  std::string figure = name.substr(i + 1);
  const auto& names = episode_figure_names();
  if (std::find(names.begin(), names.end(), figure) == names.end()) {
    if (!figure.ends_with("_s")) return {0, {}};
    figure.resize(figure.size() - 2);
    if (std::find(names.begin(), names.end(), figure) == names.end()) return {0, {}};
  }
  return {std::stoi(name.substr(2, i - 2)), figure};
}

/// Per (type, figure) in the grid's order, the grid's cells of that type and figure.
struct Layout {
  std::vector<std::pair<std::string, std::string>> keys;
  std::vector<std::vector<std::size_t>> cells;
  std::vector<double> half_s;
};

Layout layout_of(const ProfileGrid& grid) {
  Layout l;
  std::vector<std::string> types;
  for (const auto& c : grid.cells()) {
    if (std::find(types.begin(), types.end(), c.type) == types.end()) types.push_back(c.type);
  }
  for (const auto& t : types) {
    for (const auto& f : episode_figure_names()) {
      std::vector<std::size_t> idx;
      double duration = 0;
      for (std::size_t c = 0; c < grid.cells().size(); ++c) {
        if (grid.cells()[c].type == t && grid.cells()[c].figure == f) {
          idx.push_back(c);
          duration += grid.cells()[c].duration_s;
        }
      }
      if (idx.empty()) continue;
      l.keys.emplace_back(t, f);
      l.half_s.push_back(duration / (2.0 * static_cast<double>(idx.size())));
      l.cells.push_back(std::move(idx));
    }
  }
  return l;
}

double beta_mean(const FactorDistribution& d) {
  return d.fixed() ? d.a : d.a / (d.a + d.b);
}
double beta_sd(const FactorDistribution& d) {
  if (d.fixed()) return 0;
  const double s = d.a + d.b;
  return std::sqrt(d.a * d.b / (s * s * (s + 1)));
}

constexpr std::array<const char*, 3> kFactorNames = {"anxiety", "acceptance", "attachment"};

}  // namespace

ObservedPopulation ObservedPopulation::parse(std::string_view text, const std::string& file) {
  ObservedPopulation pop;
  std::vector<std::string> header;
  std::vector<std::pair<int, std::string>> columns;
  const int lines =
      detail::for_each_row(text, [&](int line_no, const std::vector<std::string>& cells) {
        if (header.empty()) {
          header = cells;
          bool any = false;
          for (const auto& h : header) {
            columns.push_back(episode_column(h));
            any = any || columns.back().first > 0;
          }
          if (!any) {
            throw Error(ErrorCategory::kParse, SourceLocation{file, line_no, 1},
                        fmt::format("the header names no episode figure (expected columns "
                                    "ep<N>_<figure>[_s], figures: {})",
                                    fmt::join(episode_figure_names(), ", ")));
          }
          return;
        }
        if (cells.size() != header.size()) {
          throw Error(ErrorCategory::kParse, SourceLocation{file, line_no, 0},
                      fmt::format("expected {} cells, got {}", header.size(), cells.size()));
        }
        if (pop.dogs.size() >= kMaxPopulationDogs) {
          throw Error(ErrorCategory::kValidation, SourceLocation{file, line_no, 0},
                      fmt::format("more than {} dogs", kMaxPopulationDogs));
        }
        ObservedDog dog;
        for (std::size_t c = 0; c < cells.size(); ++c) {
          if (columns[c].first == 0) continue;
          if (const auto v = detail::seconds_cell(cells[c], file, line_no, static_cast<int>(c + 1)))
            dog.seconds[columns[c].first][columns[c].second] = *v;
        }
        pop.dogs.push_back(std::move(dog));
      });
  if (pop.dogs.empty()) {
    throw Error(ErrorCategory::kValidation, SourceLocation{file, std::max(lines, 1), 0},
                "no dogs (a header and at least one row are needed)");
  }
  return pop;
}

ObservedPopulation ObservedPopulation::load(const std::filesystem::path& file) {
  return parse(read_file(file, kMaxObservedPopulationBytes), file.string());
}

std::vector<FigureDistribution> observed_distributions(const ProfileGrid& grid,
                                                       const ObservedPopulation& observed) {
  const Layout l = layout_of(grid);
  std::vector<FigureDistribution> out;
  for (std::size_t k = 0; k < l.keys.size(); ++k) {
    std::vector<double> values;
    for (const auto& dog : observed.dogs) {
      double sum = 0;
      int n = 0;
      for (const std::size_t c : l.cells[k]) {
        const auto e = dog.seconds.find(grid.cells()[c].episode);
        if (e == dog.seconds.end()) continue;
        if (const auto v = e->second.find(grid.cells()[c].figure); v != e->second.end()) {
          sum += v->second;
          ++n;
        }
      }
      if (n > 0) values.push_back(sum / n);
    }
    out.push_back(
        describe_figure(l.keys[k].first, l.keys[k].second, std::move(values), l.half_s[k]));
  }
  return out;
}

std::vector<FigureDistribution> simulated_distributions(
    const ProfileGrid& grid, const std::array<FactorDistribution, 3>& factors,
    const PopulationFitOptions& options) {
  const Layout l = layout_of(grid);
  std::vector<std::vector<double>> values(l.keys.size());
  std::vector<double> cells(grid.cells().size());
  for (std::size_t i = 0; i < options.simulated_dogs; ++i) {
    Random rng(derive_seed(options.seed, 7000 + i));
    ProfileGrid::Point p{};
    for (std::size_t k = 0; k < 3; ++k) {
      const double u = rng.uniform();
      p[k] = factors[k].fixed() ? factors[k].a : beta_quantile(u, factors[k].a, factors[k].b);
    }
    grid.dog_at(p, i % grid.dogs(), cells);
    for (std::size_t k = 0; k < l.keys.size(); ++k) {
      double sum = 0;
      for (const std::size_t c : l.cells[k])
        sum += cells[c];
      values[k].push_back(sum / static_cast<double>(l.cells[k].size()));
    }
  }
  std::vector<FigureDistribution> out;
  for (std::size_t k = 0; k < l.keys.size(); ++k)
    out.push_back(
        describe_figure(l.keys[k].first, l.keys[k].second, std::move(values[k]), l.half_s[k]));
  return out;
}

double population_distance(const std::vector<FigureDistribution>& simulated,
                           const std::vector<FigureDistribution>& observed, double floor_s) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < std::min(simulated.size(), observed.size()); ++k) {
    if (simulated[k].values.empty() || observed[k].values.size() < 2) continue;
    sum += wasserstein1(simulated[k].values, observed[k].values) / (observed[k].sd + floor_s);
    ++n;
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

PopulationFitResult fit_population(const ProfileGrid& grid, const ObservedPopulation& observed,
                                   const PopulationFitOptions& options) {
  PopulationFitResult r;
  r.observed = observed_distributions(grid, observed);
  if (std::none_of(r.observed.begin(), r.observed.end(),
                   [](const FigureDistribution& d) { return d.values.size() >= 2; })) {
    throw Error(ErrorCategory::kValidation,
                "no episode figure of the scenario is observed for at least two dogs");
  }
  // x = (mean of each factor, log10(a + b) / 2 of each): both of order 1 for one simplex step.
  auto factors_at = [](const std::vector<double>& x) {
    std::array<FactorDistribution, 3> f{};
    for (std::size_t k = 0; k < 3; ++k) {
      const double kappa = std::pow(10.0, 2.0 * x[3 + k]);
      f[k] = {x[k] * kappa, (1 - x[k]) * kappa};
    }
    return f;
  };
  auto distance = [&](const std::vector<double>& x) {
    return population_distance(simulated_distributions(grid, factors_at(x), options), r.observed,
                               options.floor_s);
  };
  const double lo_k = std::log10(2.0) / 2, hi_k = std::log10(200.0) / 2;
  const NelderMeadOptions nm{.lower = {0.02, 0.02, 0.02, lo_k, lo_k, lo_k},
                             .upper = {0.98, 0.98, 0.98, hi_k, hi_k, hi_k},
                             .initial_step = 0.2,
                             .max_evaluations = options.max_evaluations / 2,
                             .tolerance = 1e-4};
  // Two starts: the middle of the box, then a restart from the first result (Nelder–Mead's
  // simplex can collapse before the minimum; a fresh simplex there repairs that).
  auto first = nelder_mead(distance, {0.5, 0.5, 0.5, 0.5, 0.5, 0.5}, nm);
  auto second = nelder_mead(distance, first.x, nm);
  const auto& best = second.value <= first.value ? second : first;
  r.factors = factors_at(best.x);
  r.distance = best.value;
  r.evaluations = first.evaluations + second.evaluations;
  r.fitted = simulated_distributions(grid, r.factors, options);
  return r;
}

PopulationFitResult fit_population(const RunOptions& base, const ObservedPopulation& observed,
                                   const PopulationFitOptions& options) {
  const ProfileGrid grid =
      ProfileGrid::simulate(base, options.levels, options.seeds, options.seed, options.jobs);
  PopulationFitResult r = fit_population(grid, observed, options);
  r.runs = grid.nodes() * grid.dogs();
  return r;
}

std::string population_fit_text(const PopulationFitResult& fit) {
  std::string out = "fitted profile distribution (Beta(a, b) per factor)\n";
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& d = fit.factors[k];
    out += fmt::format("  {:<10} Beta({:.2f}, {:.2f})  mean {:.3f}  SD {:.3f}\n", kFactorNames[k],
                       d.a, d.b, beta_mean(d), beta_sd(d));
  }
  out += fmt::format(
      "distance {:.4f} (mean over episode type × figure of W1 / (observed SD + floor)); "
      "{} evaluations, {} simulated tests\n\n",
      fit.distance, fit.evaluations, fit.runs);
  out += fmt::format("{:<16} {:<17} {:>5} | {:>21} {:>19} | {:>21} {:>19}\n", "episode type",
                     "figure", "dogs", "observed mean ± SD", "[q25 median q75]", "fitted mean ± SD",
                     "[q25 median q75]");
  for (std::size_t k = 0; k < fit.observed.size() && k < fit.fitted.size(); ++k) {
    const auto& o = fit.observed[k];
    const auto& f = fit.fitted[k];
    if (o.values.empty()) continue;
    out += fmt::format(
        "{:<16} {:<17} {:>5} | {:>13.1f} ± {:>5.1f} [{:>5.1f} {:>5.1f} {:>5.1f}] | {:>13.1f} ± "
        "{:>5.1f} [{:>5.1f} {:>5.1f} {:>5.1f}]\n",
        o.type, o.figure, o.values.size(), o.mean, o.sd, o.q25, o.median, o.q75, f.mean, f.sd,
        f.q25, f.median, f.q75);
  }
  return out;
}

std::string population_fit_json(const PopulationFitResult& fit, const std::string& observed_file,
                                const PopulationFitOptions& options) {
  nlohmann::ordered_json j;
  auto r3 = [](double v) { return std::round(v * 1000.0) / 1000.0; };
  j["format"] = "ethoarena.sst.population-fit/1";
  j["observed"] = observed_file;
  j["options"] = {{"levels", options.levels},
                  {"seeds", options.seeds},
                  {"simulated_dogs", options.simulated_dogs},
                  {"max_evaluations", options.max_evaluations},
                  {"floor_s", options.floor_s},
                  {"seed", options.seed}};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& d = fit.factors[k];
    j["factors"][kFactorNames[k]] = {{"distribution", "beta"},
                                     {"a", r3(d.a)},
                                     {"b", r3(d.b)},
                                     {"mean", r3(beta_mean(d))},
                                     {"sd", r3(beta_sd(d))}};
  }
  j["distance"] = r3(fit.distance);
  j["evaluations"] = fit.evaluations;
  j["runs"] = fit.runs;
  auto describe = [&](const FigureDistribution& d) {
    return nlohmann::ordered_json{{"dogs", d.values.size()},
                                  {"mean", r3(d.mean)},
                                  {"sd", r3(d.sd)},
                                  {"q25", r3(d.q25)},
                                  {"median", r3(d.median)},
                                  {"q75", r3(d.q75)},
                                  {"share_above_half", r3(d.share_above_half)}};
  };
  j["distributions"] = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < fit.observed.size() && k < fit.fitted.size(); ++k) {
    if (fit.observed[k].values.empty()) continue;
    j["distributions"].push_back({{"type", fit.observed[k].type},
                                  {"figure", fit.observed[k].figure},
                                  {"observed", describe(fit.observed[k])},
                                  {"fitted", describe(fit.fitted[k])}});
  }
  return j.dump(2) + "\n";
}

}  // namespace ethoarena::sst
