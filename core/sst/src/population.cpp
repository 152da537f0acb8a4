#include "ethoarena/sst/population.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/common/svg.hpp"
#include "ethoarena/sst/parallel.hpp"
#include "ethoarena/sst/random.hpp"
#include "ethoarena/sst/statistics.hpp"

namespace ethoarena::sst {
namespace {

double normal(Random& rng) {
  const double u = std::max(rng.uniform(), 1e-300);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * rng.uniform());
}

/// Gamma(k, 1) by Marsaglia and Tsang (2000); k < 1 by the boost k + 1 and U^(1/k).
double gamma(Random& rng, double k) {
  if (k < 1.0) return gamma(rng, k + 1.0) * std::pow(std::max(rng.uniform(), 1e-300), 1.0 / k);
  const double d = k - 1.0 / 3.0, c = 1.0 / std::sqrt(9.0 * d);
  while (true) {
    double x = 0, v = 0;
    do {
      x = normal(rng);
      v = 1.0 + c * x;
    } while (v <= 0);
    v = v * v * v;
    const double u = rng.uniform();
    if (u < 1.0 - 0.0331 * x * x * x * x) return d * v;
    if (std::log(std::max(u, 1e-300)) < 0.5 * x * x + d * (1.0 - v + std::log(v))) return d * v;
  }
}

double beta(Random& rng, double a, double b) {
  const double x = gamma(rng, a), y = gamma(rng, b);
  return x + y > 0 ? x / (x + y) : 0.5;
}

double parse_number(std::string_view s, const SourceLocation& where) {
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) {
    throw Error(ErrorCategory::kParse, where,
                fmt::format("expected a number, got '{}'", printable(s)));
  }
  return v;
}

int factor_index(std::string_view name) {
  if (name == "anxiety") return 0;
  if (name == "acceptance") return 1;
  if (name == "attachment") return 2;
  return -1;
}

}  // namespace

ProfileSource ProfileSource::parse(std::string_view text, const std::string& file) {
  ProfileSource src;
  std::istringstream in{std::string(text)};
  int line_no = 0;
  bool csv = false;
  std::array<int, 3> column{-1, -1, -1};
  std::array<bool, 3> seen{};
  src.factors.assign(3, {});
  for (std::string raw; std::getline(in, raw);) {
    ++line_no;
    if (const auto h = raw.find('#'); h != std::string::npos) raw.resize(h);
    const SourceLocation where{file, line_no, 0};
    if (raw.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!csv && src.profiles.empty() && raw.find(',') != std::string::npos &&
        std::none_of(seen.begin(), seen.end(), [](bool b) { return b; })) {
      // A CSV of profiles: the header names the columns.
      csv = true;
      std::istringstream hs(raw);
      int c = 0;
      for (std::string cell; std::getline(hs, cell, ','); ++c) {
        cell.erase(0, cell.find_first_not_of(" \t"));
        cell.erase(cell.find_last_not_of(" \t\r") + 1);
        if (const int f = factor_index(cell); f >= 0) column[f] = c;
      }
      if (std::find(column.begin(), column.end(), -1) != column.end()) {
        throw Error(ErrorCategory::kParse, where,
                    "a profile CSV header must name anxiety, acceptance and attachment");
      }
      continue;
    }
    if (csv) {
      std::vector<std::string> cells;
      std::istringstream ls(raw);
      for (std::string cell; std::getline(ls, cell, ',');) {
        cell.erase(0, cell.find_first_not_of(" \t"));
        cell.erase(cell.find_last_not_of(" \t\r") + 1);
        cells.push_back(cell);
      }
      Profile p;
      p.name = fmt::format("row {}", line_no);
      p.file = file;
      double* f[3] = {&p.anxiety, &p.acceptance, &p.attachment};
      for (int k = 0; k < 3; ++k) {
        if (static_cast<std::size_t>(column[k]) >= cells.size()) {
          throw Error(ErrorCategory::kParse, where, "row has fewer cells than the header");
        }
        *f[k] = parse_number(cells[static_cast<std::size_t>(column[k])], where);
        if (!(*f[k] >= 0 && *f[k] <= 1)) {
          throw Error(ErrorCategory::kValidation, where,
                      fmt::format("factor value {} outside [0, 1]", *f[k]));
        }
      }
      if (src.profiles.size() >= kMaxPopulationDogs) {
        throw Error(ErrorCategory::kValidation, where,
                    fmt::format("more than {} profiles", kMaxPopulationDogs));
      }
      src.profiles.push_back(std::move(p));
      continue;
    }
    std::istringstream ws(raw);
    std::vector<std::string> w;
    for (std::string s; ws >> s;)
      w.push_back(s);
    const int f = w.empty() ? -1 : factor_index(w[0]);
    if (f < 0) {
      throw Error(ErrorCategory::kParse, where,
                  "expected 'anxiety|acceptance|attachment beta A B' or '… fixed V'");
    }
    if (seen[static_cast<std::size_t>(f)]) {
      throw Error(ErrorCategory::kParse, where, fmt::format("'{}' given twice", printable(w[0])));
    }
    seen[static_cast<std::size_t>(f)] = true;
    FactorDistribution& d = src.factors[static_cast<std::size_t>(f)];
    if (w.size() == 4 && w[1] == "beta") {
      d.a = parse_number(w[2], where);
      d.b = parse_number(w[3], where);
      if (!(d.a > 0 && d.b > 0 && d.a <= 1e4 && d.b <= 1e4)) {
        throw Error(ErrorCategory::kValidation, where, "Beta parameters must lie in (0, 1e4]");
      }
    } else if (w.size() == 3 && w[1] == "fixed") {
      d.a = parse_number(w[2], where);
      d.b = -1;
      if (!(d.a >= 0 && d.a <= 1)) {
        throw Error(ErrorCategory::kValidation, where, "a fixed factor must lie in [0, 1]");
      }
    } else {
      throw Error(ErrorCategory::kParse, where, "expected 'beta A B' or 'fixed V'");
    }
  }
  if (csv) {
    if (src.profiles.empty()) {
      throw Error(ErrorCategory::kValidation, SourceLocation{file, std::max(line_no, 1), 0},
                  "the profile CSV has no rows");
    }
    src.factors.clear();
    return src;
  }
  for (int k = 0; k < 3; ++k) {
    if (!seen[static_cast<std::size_t>(k)]) {
      throw Error(
          ErrorCategory::kValidation, SourceLocation{file, std::max(line_no, 1), 0},
          fmt::format("missing '{}'", std::array{"anxiety", "acceptance", "attachment"}[k]));
    }
  }
  return src;
}

ProfileSource ProfileSource::load(const std::filesystem::path& file) {
  return parse(read_file(file, kMaxPopulationFileBytes), file.string());
}

ProfileSource ProfileSource::around(const Profile& p) {
  ProfileSource s;
  for (const double m : {p.anxiety, p.acceptance, p.attachment}) {
    const double mm = std::clamp(m, 0.02, 0.98);
    s.factors.push_back({10.0 * mm, 10.0 * (1.0 - mm)});
  }
  return s;
}

Profile ProfileSource::profile_of(std::size_t index, std::uint64_t dog_seed) const {
  if (!profiles.empty()) return profiles[index % profiles.size()];
  Random rng(derive_seed(dog_seed, 21));
  Profile p;
  p.name = fmt::format("dog {}", index + 1);
  double* f[3] = {&p.anxiety, &p.acceptance, &p.attachment};
  for (std::size_t k = 0; k < 3; ++k) {
    const FactorDistribution& d = factors.at(k);
    *f[k] = d.fixed() ? d.a : beta(rng, d.a, d.b);
  }
  return p;
}

std::vector<PopulationDog> run_population(const RunOptions& base, const ProfileSource& source,
                                          std::size_t dogs, std::uint64_t seed, unsigned jobs) {
  if (dogs == 0 || dogs > kMaxPopulationDogs) {
    throw Error(ErrorCategory::kUsage,
                fmt::format("--dogs must lie in 1..{} (got {})", kMaxPopulationDogs, dogs));
  }
  std::vector<PopulationDog> out(dogs);
  parallel_for(dogs, jobs, [&](std::size_t i) {
    PopulationDog& d = out[i];
    d.index = i;
    d.seed = derive_seed(seed, 1000 + i);
    d.profile = source.profile_of(i, d.seed);
    d.individual = Individual::draw(d.seed);
    RunOptions o = base;
    o.profile = d.profile;
    o.individual = d.individual;
    o.seed = d.seed;
    o.record = false;
    InProcessRun run(std::move(o));
    d.episodes = run.run().episodes;
    d.figures = key_figures(d.episodes);
  });
  return out;
}

const std::vector<std::string>& episode_figure_names() {
  static const std::vector<std::string> names = {
      "playing",          "exploring",  "door",          "passive",   "circling", "contact_owner",
      "contact_stranger", "near_owner", "near_stranger", "near_door", "near_toy"};
  return names;
}

double episode_figure(const EpisodeSummary& e, std::string_view n) {
  if (n == "playing") return e.playing_s;
  if (n == "exploring") return e.exploring_s;
  if (n == "door") return e.door_s;
  if (n == "passive") return e.passive_s;
  if (n == "circling") return e.circling_s;
  if (n == "contact_owner") return e.contact_owner_s;
  if (n == "contact_stranger") return e.contact_stranger_s;
  if (n == "near_owner") return e.near_owner_s;
  if (n == "near_stranger") return e.near_stranger_s;
  if (n == "near_door") return e.near_door_s;
  if (n == "near_toy") return e.near_toy_s;
  throw Error(ErrorCategory::kRuntime, fmt::format("no episode figure '{}'", n));
}

const std::vector<std::string>& fit_figure_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = episode_figure_names();
    for (const char* f : {"tail_position", "wagging", "approaches_owner", "approaches_stranger",
                          "greet_owner_latency", "greet_owner_score", "greet_stranger_latency",
                          "greet_stranger_score", "follow_owner_door", "follow_stranger_door"})
      n.emplace_back(f);
    return n;
  }();
  return names;
}

std::optional<double> fit_figure(const EpisodeSummary& e, std::string_view n) {
  if (n == "tail_position") return e.duration_s > 0 ? e.tail_position_s / e.duration_s : 3.0;
  if (n == "wagging") return e.wagging_s;
  if (n == "approaches_owner") return e.approaches_owner;
  if (n == "approaches_stranger") return e.approaches_stranger;
  const auto greeting = [&](Role who) -> const GreetingScore* {
    for (const auto& g : e.greetings) {
      if (g.who == who) return &g;
    }
    return nullptr;
  };
  const auto separation = [&](Role who) -> const SeparationScore* {
    for (const auto& s : e.separations) {
      if (s.who == who) return &s;
    }
    return nullptr;
  };
  const double window = ObserverSettings{}.greeting_window_s;
  for (const Role who : {Role::kOwner, Role::kStranger}) {
    const std::string person = who == Role::kOwner ? "owner" : "stranger";
    if (n == "greet_" + person + "_latency" || n == "greet_" + person + "_score") {
      const GreetingScore* g = greeting(who);
      if (g == nullptr) return std::nullopt;
      if (n.ends_with("_score")) return g->total();
      return g->latency_s < 0 ? window : g->latency_s;
    }
    if (n == "follow_" + person + "_door") {
      const SeparationScore* s = separation(who);
      if (s == nullptr) return std::nullopt;
      return s->near_door_window_s;
    }
  }
  return episode_figure(e, n);
}

double fit_figure_scale(std::string_view n) {
  if (n.ends_with("_latency")) return 0.4;  // 2 s of latency weigh as 5 s of an episode
  if (n.ends_with("_score") || n.starts_with("approaches_")) return 0.1;  // half a point
  if (n == "tail_position") return 0.04;     // a fifth of a step of the 1–5 scale
  if (n.starts_with("follow_")) return 0.2;  // 1 s of 6
  return 1.0;
}

std::string episode_type(const EpisodeSummary& e) {
  std::string t;
  for (const auto& p : e.present)
    t += (t.empty() ? "" : "+") + p;
  return t.empty() ? "alone" : t;
}

std::vector<FigureDistribution> summarize(const std::vector<PopulationDog>& dogs) {
  std::vector<FigureDistribution> out;
  if (dogs.empty()) return out;
  std::vector<std::string> types;
  for (const auto& e : dogs.front().episodes) {
    const std::string t = episode_type(e);
    if (std::find(types.begin(), types.end(), t) == types.end()) types.push_back(t);
  }
  for (const auto& t : types) {
    for (const auto& f : episode_figure_names()) {
      std::vector<double> values;
      double half = 0;  // half the mean episode of this type (the same episodes for every dog)
      for (const auto& dog : dogs) {
        double sum = 0, duration = 0;
        int n = 0;
        for (const auto& e : dog.episodes) {
          if (episode_type(e) != t) continue;
          sum += episode_figure(e, f);
          duration += e.duration_s;
          ++n;
        }
        if (n == 0) continue;
        values.push_back(sum / n);
        half = duration / (2.0 * n);
      }
      out.push_back(describe_figure(t, f, std::move(values), half));
    }
  }
  return out;
}

FigureDistribution describe_figure(std::string type, std::string figure, std::vector<double> values,
                                   double half_episode_s) {
  FigureDistribution d;
  d.type = std::move(type);
  d.figure = std::move(figure);
  d.values = std::move(values);
  d.mean = mean(d.values);
  d.sd = standard_deviation(d.values);
  d.q25 = quantile(d.values, 0.25);
  d.median = quantile(d.values, 0.5);
  d.q75 = quantile(d.values, 0.75);
  const auto above =
      std::count_if(d.values.begin(), d.values.end(), [&](double v) { return v > half_episode_s; });
  d.share_above_half =
      d.values.empty() ? 0 : static_cast<double>(above) / static_cast<double>(d.values.size());
  return d;
}

std::string population_csv(const std::vector<PopulationDog>& dogs) {
  std::string out = "dog,seed,anxiety,acceptance,attachment";
  if (dogs.empty()) return out + "\n";
  for (const auto& [k, v] : dogs.front().individual.values())
    out += "," + k;
  for (const auto& [k, v] : dogs.front().figures)
    out += "," + k;
  for (const auto& e : dogs.front().episodes) {
    for (const auto& f : episode_figure_names())
      out += fmt::format(",ep{}_{}_s", e.episode, f);
  }
  out += "\n";
  for (const auto& d : dogs) {
    out += fmt::format("{},{},{:.4f},{:.4f},{:.4f}", d.index + 1, d.seed, d.profile.anxiety,
                       d.profile.acceptance, d.profile.attachment);
    for (const auto& [k, v] : d.individual.values())
      out += fmt::format(",{:.4f}", v);
    for (const auto& [k, v] : d.figures)
      out += fmt::format(",{:.3f}", v);
    for (const auto& e : d.episodes) {
      for (const auto& f : episode_figure_names())
        out += fmt::format(",{:.3f}", episode_figure(e, f));
    }
    out += "\n";
  }
  return out;
}

std::string population_summary_csv(const std::vector<FigureDistribution>& s) {
  std::string out = "episode_type,figure,dogs,mean_s,sd_s,q25_s,median_s,q75_s,share_above_half\n";
  for (const auto& d : s) {
    out += fmt::format("{},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.4f}\n", d.type, d.figure,
                       d.values.size(), d.mean, d.sd, d.q25, d.median, d.q75, d.share_above_half);
  }
  return out;
}

std::string population_box_svg(const std::vector<FigureDistribution>& s,
                               const std::vector<FigureDistribution>* beside,
                               const std::string& first_name, const std::string& beside_name) {
  std::vector<std::string> types;
  for (const auto& d : s) {
    if (std::find(types.begin(), types.end(), d.type) == types.end()) types.push_back(d.type);
  }
  const auto& figs = episode_figure_names();
  const double slot = beside ? 70.0 : 60.0;
  const double panel_w = slot * static_cast<double>(figs.size()) + 80, panel_h = 260;
  const double legend = beside ? 20 : 0;
  svg::Canvas c(panel_w, panel_h * static_cast<double>(types.size()) + 20 + legend);
  const char* fills[2] = {"#9ecae1", "#fdae6b"};
  if (beside) {
    c.rect(10, 8, 12, 10, {.stroke = "black", .fill = fills[0]});
    c.text(26, 17, first_name, 11);
    c.rect(160, 8, 12, 10, {.stroke = "black", .fill = fills[1]});
    c.text(176, 17, beside_name, 11);
  }
  auto find = [](const std::vector<FigureDistribution>& in, const std::string& type,
                 const std::string& fig) {
    return std::find_if(in.begin(), in.end(), [&](const FigureDistribution& d) {
      return d.type == type && d.figure == fig;
    });
  };
  for (std::size_t t = 0; t < types.size(); ++t) {
    const double top = legend + 20 + panel_h * static_cast<double>(t), plot_h = 170, y0 = top + 20;
    c.text(10, top + 8,
           fmt::format("episodes with {} (seconds per episode; box: quartiles, "
                       "line: median, whiskers: 5–95 %)",
                       types[t]),
           12);
    const double vmax = 120;  // an episode lasts two minutes in the standard protocol
    auto y = [&](double v) { return y0 + plot_h * (1 - std::clamp(v, 0.0, vmax) / vmax); };
    for (double v = 0; v <= vmax; v += 30) {
      c.line(60, y(v), panel_w - 10, y(v), {.stroke = "#ddd"});
      c.text(55, y(v) + 4, fmt::format("{:.0f}", v), 10, "end");
    }
    for (std::size_t f = 0; f < figs.size(); ++f) {
      const double x0 = 80 + slot * static_cast<double>(f);
      c.text(x0 + 15, y0 + plot_h + 14, figs[f], 9, "end", "black", -35);
      for (int set = 0; set < (beside ? 2 : 1); ++set) {
        const auto& in = set == 0 ? s : *beside;
        const auto it = find(in, types[t], figs[f]);
        if (it == in.end() || it->values.empty()) continue;
        const double w = beside ? 22 : 30, x = x0 + (set == 0 ? 0 : 24);
        const double lo = quantile(it->values, 0.05), hi = quantile(it->values, 0.95);
        c.line(x + w / 2, y(lo), x + w / 2, y(hi));
        c.rect(x, y(it->q75), w, std::max(0.5, y(it->q25) - y(it->q75)),
               {.stroke = "black", .fill = fills[set]});
        c.line(x, y(it->median), x + w, y(it->median), {.stroke = "black", .stroke_width = 2});
      }
    }
  }
  return c.str();
}

}  // namespace ethoarena::sst
