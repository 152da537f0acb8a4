#include "ethoarena/sst/fit.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/sst/nelder_mead.hpp"
#include "ethoarena/sst/population.hpp"
#include "ethoarena/sst/statistics.hpp"

namespace ethoarena::sst {
namespace {

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t\r") + 1);
  return s;
}

ObservedDog mean_of(const std::vector<PopulationDog>& dogs) {
  ObservedDog m;
  for (const auto& d : dogs) {
    const ObservedDog one = ObservedDog::from(d.episodes);
    for (const auto& [ep, figs] : one.seconds) {
      for (const auto& [k, v] : figs)
        m.seconds[ep][k] += v / static_cast<double>(dogs.size());
    }
  }
  return m;
}

}  // namespace

ObservedDog ObservedDog::parse(std::string_view text, const std::string& file) {
  ObservedDog o;
  std::istringstream in{std::string(text)};
  std::vector<std::string> header;
  int line_no = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++line_no;
    if (const auto h = raw.find('#'); h != std::string::npos) raw.resize(h);
    if (trim(raw).empty()) continue;
    std::vector<std::string> cells;
    std::istringstream ls(raw);
    for (std::string c; std::getline(ls, c, ',');)
      cells.push_back(trim(c));
    if (raw.back() == ',') cells.emplace_back();
    if (header.empty()) {
      header = cells;
      if (header.empty() || header[0] != "episode") {
        throw Error(ErrorCategory::kParse, SourceLocation{file, line_no, 1},
                    "the header must start with 'episode'");
      }
      for (std::size_t c = 1; c < header.size(); ++c) {
        std::string name = header[c];
        if (name.ends_with("_s")) name.resize(name.size() - 2);
        const auto& names = episode_figure_names();
        if (std::find(names.begin(), names.end(), name) == names.end()) {
          throw Error(ErrorCategory::kParse, SourceLocation{file, line_no, static_cast<int>(c + 1)},
                      fmt::format("unknown figure '{}' (expected one of: {})", printable(header[c]),
                                  fmt::join(names, ", ")));
        }
        header[c] = name;
      }
      continue;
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
      if (cells[c].empty() || cells[c] == "NA") continue;
      double v = 0;
      const auto [q, e2] = std::from_chars(cells[c].data(), cells[c].data() + cells[c].size(), v);
      if (e2 != std::errc() || q != cells[c].data() + cells[c].size() || !(v >= 0 && v <= 1e5)) {
        throw Error(ErrorCategory::kParse, SourceLocation{file, line_no, static_cast<int>(c + 1)},
                    fmt::format("expected seconds (a number ≥ 0), empty or NA, got '{}'",
                                printable(cells[c])));
      }
      row[header[c]] = v;
    }
  }
  if (o.cells() == 0) {
    throw Error(ErrorCategory::kValidation, SourceLocation{file, std::max(line_no, 1), 0},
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
    for (const auto& f : episode_figure_names())
      o.seconds[e.episode][f] = episode_figure(e, f);
  }
  return o;
}

std::size_t ObservedDog::cells() const {
  std::size_t n = 0;
  for (const auto& [ep, figs] : seconds)
    n += figs.size();
  return n;
}

double fit_loss(const RunOptions& base, const ObservedDog& observed, const Profile& profile,
                const FitOptions& options, ObservedDog* simulated) {
  ProfileSource one;
  one.profiles = {profile};
  const auto dogs = run_population(base, one, options.seeds, options.seed, options.jobs);
  const ObservedDog sim = mean_of(dogs);
  double loss = 0;
  std::size_t n = 0;
  for (const auto& [ep, figs] : observed.seconds) {
    const auto it = sim.seconds.find(ep);
    for (const auto& [k, v] : figs) {
      const double s = it == sim.seconds.end() ? 0.0 : it->second.at(k);
      loss += (s - v) * (s - v) / (options.scale_s * options.scale_s);
      ++n;
    }
  }
  if (simulated) *simulated = sim;
  return n ? loss / static_cast<double>(n) : 0.0;
}

FitResult fit_profile(const RunOptions& base, const ObservedDog& observed,
                      const FitOptions& options) {
  auto profile_at = [&](const std::vector<double>& x) {
    Profile p = base.profile;
    p.name = "fitted";
    p.file.clear();
    p.anxiety = x[0];
    p.acceptance = x[1];
    p.attachment = x[2];
    return p;
  };
  const auto f = [&](const std::vector<double>& x) {
    return fit_loss(base, observed, profile_at(x), options);
  };
  const auto nm = nelder_mead(f, {options.start[0], options.start[1], options.start[2]},
                              {.lower = {0, 0, 0},
                               .upper = {1, 1, 1},
                               .initial_step = 0.3,
                               .max_evaluations = options.max_evaluations,
                               .tolerance = 0.01});
  FitResult r;
  r.profile = profile_at(nm.x);
  r.evaluations = nm.evaluations;
  r.loss = fit_loss(base, observed, r.profile, options, &r.simulated);
  // Seed noise: the loss of the fitted profile with three other sets of individual dogs.
  std::vector<double> others;
  for (std::uint64_t k = 1; k <= 3; ++k) {
    FitOptions o = options;
    o.seed = derive_seed(options.seed, 77 + k);
    others.push_back(fit_loss(base, observed, r.profile, o));
  }
  others.push_back(r.loss);
  r.noise = standard_deviation(others);
  // Range per factor: a scan along each axis through the fit.
  const double limit = r.loss + 2 * r.noise;
  for (std::size_t i = 0; i < 3; ++i) {
    double lo = nm.x[i], hi = nm.x[i];
    for (const double d : {0.1, 0.25}) {
      for (const int side : {-1, +1}) {
        std::vector<double> x = nm.x;
        x[i] = std::clamp(x[i] + side * d, 0.0, 1.0);
        if (f(x) <= limit)
          (side < 0 ? lo : hi) = side < 0 ? std::min(lo, x[i]) : std::max(hi, x[i]);
      }
    }
    r.range[i] = {lo, hi};
  }
  r.evaluations += 1 + 3 + 12;
  return r;
}

std::string fit_csv(const ObservedDog& observed, const FitResult& fit) {
  std::string out = "episode,figure,observed_s,fitted_s\n";
  for (const auto& [ep, figs] : fit.simulated.seconds) {
    const auto oe = observed.seconds.find(ep);
    for (const auto& k : episode_figure_names()) {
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
