#include "ethoarena/sst/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "ethoarena/common/build_info.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/common/svg.hpp"

namespace ethoarena::sst {
namespace {

double r3(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

nlohmann::ordered_json episode_json(const EpisodeSummary& e) {
  using J = nlohmann::ordered_json;
  J j;
  j["episode"] = e.episode;
  j["label"] = e.label;
  j["start_s"] = r3(e.start_s);
  j["duration_s"] = r3(e.duration_s);
  j["present"] = e.present;
  j["seconds"] = {{"playing", r3(e.playing_s)},
                  {"exploring", r3(e.exploring_s)},
                  {"door", r3(e.door_s)},
                  {"passive", r3(e.passive_s)},
                  {"circling", r3(e.circling_s)}};
  j["contact_s"] = {{"owner", r3(e.contact_owner_s)}, {"stranger", r3(e.contact_stranger_s)}};
  j["near_s"] = {{"owner", r3(e.near_owner_s)},
                 {"stranger", r3(e.near_stranger_s)},
                 {"door", r3(e.near_door_s)},
                 {"toy", r3(e.near_toy_s)}};
  j["circling_s"] = r3(e.circling_s);
  j["play_with_s"] = {{"owner", r3(e.play_with_owner_s)}, {"stranger", r3(e.play_with_stranger_s)}};
  j["tail_s"] = {
      {"low", r3(e.tail_low_s)}, {"high", r3(e.tail_high_s)}, {"wagging", r3(e.wagging_s)}};
  j["tail_position"] = r3(e.duration_s > 0 ? e.tail_position_s / e.duration_s : 3.0);
  j["approaches"] = {{"owner", e.approaches_owner}, {"stranger", e.approaches_stranger}};
  J greetings = J::array();
  for (const auto& g : e.greetings) {
    greetings.push_back({{"who", to_string(g.who)},
                         {"entry_s", r3(g.entry_s)},
                         {"approach", g.approach},
                         {"enthusiasm", g.enthusiasm},
                         {"tail", g.tail},
                         {"total", r3(g.total())},
                         {"latency_s", r3(g.latency_s)},
                         {"contact_reached", g.contact_reached},
                         {"contact_s", r3(g.contact_s)}});
  }
  J separations = J::array();
  for (const auto& s : e.separations) {
    separations.push_back({{"who", to_string(s.who)},
                           {"exit_s", r3(s.exit_s)},
                           {"follows", s.follows},
                           {"follow_latency_s", r3(s.follow_latency_s)},
                           {"door_s", r3(s.door_s)},
                           {"passive_s", r3(s.passive_s)},
                           {"circling_s", r3(s.circling_s)}});
  }
  j["scores"] = {{"greetings", greetings}, {"separations", separations}};
  return j;
}

nlohmann::ordered_json instant_json(const RunInstant& t) {
  return {{"sim_s", r3(t.sim_s)}, {"wall_utc", t.wall_utc}};
}

// Only a run that lost a component has this section, so complete runs stay byte-identical.
nlohmann::ordered_json degraded_json(const std::vector<ComponentLoss>& lost) {
  using J = nlohmann::ordered_json;
  J components = J::array();
  for (const auto& l : lost) {
    components.push_back({{"component", l.component},
                          {"reason", l.reason},
                          {"from", instant_json(l.from)},
                          {"to", instant_json(l.to)},
                          {"until", l.back ? "back" : "end of run"}});
  }
  return {{"note", "components were lost during the run: the figures after `from` lack their part"},
          {"components", components}};
}

std::string degraded_text(const std::vector<ComponentLoss>& lost) {
  std::string out =
      "DEGRADED RUN: components were lost; the figures after `from` lack their part\n";
  for (const auto& l : lost) {
    out += fmt::format("  {:<10} lost from {:.1f} s ({}) to {} {:.1f} s ({}): {}\n", l.component,
                       l.from.sim_s, l.from.wall_utc, l.back ? "its return at" : "the end,",
                       l.to.sim_s, l.to.wall_utc, l.reason);
  }
  return out + "\n";
}

}  // namespace

std::string report_json(const RunResult& r) {
  using J = nlohmann::ordered_json;
  J j;
  j["format"] = "ethoarena.sst.report/1";
  j["program"] = {{"name", "ethoarena"},
                  {"version", std::string(program_version())},
                  {"commit", std::string(program_commit())}};
  j["scenario"] = r.scenario_file;
  j["room"] = {{"file", r.room_file},
               {"width_m", r.room.width},
               {"depth_m", r.room.depth},
               {"door_x_m", r.room.door_x}};
  j["profile"] = {{"name", r.profile.name},
                  {"file", r.profile.file},
                  {"anxiety", r.profile.anxiety},
                  {"acceptance", r.profile.acceptance},
                  {"attachment", r.profile.attachment}};
  j["seed"] = r.seed;
  j["dt_s"] = r.dt;
  // Provenance: every file the run read with its content hash (an edited rule base shows here).
  if (!r.inputs.empty()) {
    J inputs = J::array();
    for (const auto& f : r.inputs)
      inputs.push_back({{"role", f.role}, {"file", f.file}, {"sha256", f.sha256}});
    j["inputs"] = inputs;
  }
  J sec = J::object();
  for (std::size_t i = 0; i < r.secondary_names.size(); ++i)
    sec[r.secondary_names[i]] = r3(r.secondary_values[i]);
  j["secondary_parameters"] = sec;
  J ind = {{"drawn", r.individual.drawn}, {"seed", r.individual.seed}};
  for (const auto& [k, v] : r.individual.values())
    ind[k] = r3(v);
  j["individual"] = ind;
  J eps = J::array();
  for (const auto& e : r.episodes)
    eps.push_back(episode_json(e));
  j["episodes"] = eps;
  J fig = J::object();
  for (const auto& [k, v] : key_figures(r.episodes))
    fig[k] = r3(v);
  j["figures"] = fig;
  if (!r.lost.empty()) j["degraded"] = degraded_json(r.lost);
  return j.dump(2) + "\n";
}

std::string report_text(const RunResult& r) {
  std::string out;
  out += fmt::format("Strange Situation Test — ethoarena {} (commit {})\n", program_version(),
                     program_commit().substr(0, 12));
  out += fmt::format(
      "scenario {}\nprofile  {} (anxiety {:.2f}, acceptance {:.2f}, attachment {:.2f})\nseed     "
      "{}\n\n",
      r.scenario_file, r.profile.name, r.profile.anxiety, r.profile.acceptance,
      r.profile.attachment, r.seed);
  if (!r.lost.empty()) out += degraded_text(r.lost);
  out += "Seconds per episode (activity classes are exclusive; contact and proximity overlap)\n";
  out += fmt::format(
      "{:>2} {:<16} {:>6} {:>7} {:>7} {:>6} {:>7} | {:>6} {:>6} | {:>6} {:>6} {:>6} {:>6} | "
      "{:>6}\n",
      "ep", "present", "start", "playing", "explore", "door", "passive", "cont.O", "cont.S",
      "near O", "near S", "door", "toy", "circle");
  for (const auto& e : r.episodes) {
    std::string present;
    for (const auto& p : e.present)
      present += (present.empty() ? "" : "+") + p;
    if (present.empty()) present = "(alone)";
    out += fmt::format(
        "{:>2} {:<16} {:>6.0f} {:>7.1f} {:>7.1f} {:>6.1f} {:>7.1f} | {:>6.1f} {:>6.1f} | {:>6.1f} "
        "{:>6.1f} {:>6.1f} {:>6.1f} | {:>6.1f}\n",
        e.episode, present, e.start_s, e.playing_s, e.exploring_s, e.door_s, e.passive_s,
        e.contact_owner_s, e.contact_stranger_s, e.near_owner_s, e.near_stranger_s, e.near_door_s,
        e.near_toy_s, e.circling_s);
  }
  out += "\nGreetings (first 25 s after an entry): approach 0-3, enthusiasm 0-3, tail 0/1.5/3\n";
  for (const auto& e : r.episodes) {
    for (const auto& g : e.greetings) {
      out += fmt::format(
          "  ep {} {:<8} at {:>5.0f} s  approach {}  enthusiasm {}  tail {:.1f}  total {:.1f}  "
          "latency {}  contact {:.1f} s\n",
          e.episode, to_string(g.who), g.entry_s, g.approach, g.enthusiasm, g.tail, g.total(),
          g.latency_s < 0 ? std::string("-") : fmt::format("{:.1f} s", g.latency_s), g.contact_s);
    }
  }
  out += "\nSeparations (from the exit to the end of the episode)\n";
  for (const auto& e : r.episodes) {
    for (const auto& s : e.separations) {
      out += fmt::format(
          "  ep {} {:<8} at {:>5.0f} s  follows {}  door {:.1f} s  passive {:.1f} s  circling "
          "{:.1f} s\n",
          e.episode, to_string(s.who), s.exit_s, s.follows, s.door_s, s.passive_s, s.circling_s);
    }
  }
  return out;
}

std::string timeline_csv(const RunResult& r) {
  std::string out = "time_s,episode,class,contact,circling,dog_x,dog_y";
  for (const auto& n : r.trace.names())
    out += "," + n;
  out += "\n";
  const std::size_t n = std::min(r.frames.size(), r.trace.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Frame& f = r.frames[i];
    const char* contact = f.contact_owner && f.contact_stranger ? "both"
                          : f.contact_owner                     ? "owner"
                          : f.contact_stranger                  ? "stranger"
                                                                : "none";
    const Vec2 p = i < r.tracks.dog.size() ? r.tracks.dog[i] : Vec2::Zero();
    out += fmt::format("{:.3f},{},{},{},{},{:.3f},{:.3f}", f.time, f.episode, to_string(f.activity),
                       contact, f.circling ? 1 : 0, p.x(), p.y());
    for (const double v : r.trace.at(i))
      out += fmt::format(",{:.4f}", v);
    out += "\n";
  }
  return out;
}

std::string plan_view_svg(const RunResult& r) {
  const Room& room = r.room;
  constexpr double kScale = 40;  // px per metre
  constexpr double kPad = 30;
  const double pw = room.width * kScale + 2 * kPad;
  const double ph = (room.depth + 2.2) * kScale + 2 * kPad;
  const std::size_t n = std::max<std::size_t>(1, r.episodes.size());
  const std::size_t cols = std::min<std::size_t>(4, n);
  const std::size_t rows = (n + cols - 1) / cols;
  svg::Canvas c(pw * static_cast<double>(cols), ph * static_cast<double>(rows) + 30);
  c.text(
      10, 20,
      fmt::format("Plan view: dog (black), owner (blue), stranger (magenta) — profile {}, seed {}",
                  r.profile.name, r.seed),
      14);
  for (std::size_t k = 0; k < n; ++k) {
    const double ox = pw * static_cast<double>(k % cols) + kPad;
    const double oy = ph * static_cast<double>(k / cols) + kPad + 30;
    auto px = [&](const Vec2& p) {
      return std::pair{ox + p.x() * kScale, oy + (room.depth + 2.2 - p.y()) * kScale};
    };
    const auto [x0, y0] = px({0, room.depth});
    c.rect(x0, y0, room.width * kScale, room.depth * kScale, {.stroke = "#444", .stroke_width = 3});
    const auto [d0, dy] = px({room.door_x - room.door_width / 2, room.depth});
    c.line(d0, dy, d0 + room.door_width * kScale, dy, {.stroke = "white", .stroke_width = 4});
    for (const Vec2& ch : {room.owner_chair, room.stranger_chair}) {
      const auto [cx, cy] = px(ch + Vec2(-room.chair_size / 2, room.chair_size / 2));
      c.rect(cx, cy, room.chair_size * kScale, room.chair_size * kScale,
             {.stroke = "#888", .fill = "#ddd"});
    }
    if (k < r.episodes.size()) {
      const auto& e = r.episodes[k];
      c.text(ox, oy - 8, fmt::format("episode {}: {}", e.episode, e.label), 12);
      const double t0 = e.start_s, t1 = e.start_s + e.duration_s;
      auto track = [&](const std::vector<Vec2>& pts, const std::vector<char>* in,
                       const svg::Style& st) {
        std::vector<std::pair<double, double>> line;
        for (std::size_t i = 0; i < pts.size() && i < r.tracks.time.size(); ++i) {
          const double t = r.tracks.time[i];
          const bool inside = !in || (*in)[i];
          if (t > t0 && t <= t1 + 1e-9 && inside) {
            // Skip points within half a pixel of the last one: standing still adds nothing.
            const auto p = px(pts[i]);
            if (line.empty() ||
                std::abs(p.first - line.back().first) + std::abs(p.second - line.back().second) >
                    0.5) {
              line.push_back(p);
            }
          } else if (line.size() > 1) {
            c.polyline(line, st);
            line.clear();
          } else {
            line.clear();
          }
        }
        if (line.size() > 1) c.polyline(line, st);
      };
      track(r.tracks.humans[0], &r.tracks.in_room[0],
            {.stroke = "#1f77b4", .stroke_width = 1.5, .dash = "5,3"});
      track(r.tracks.humans[1], &r.tracks.in_room[1],
            {.stroke = "#d62ad6", .stroke_width = 1.5, .dash = "5,3"});
      track(r.tracks.dog, nullptr, {.stroke = "black", .stroke_width = 1.2});
      // Where the dog ends the episode.
      for (std::size_t i = 0; i < r.tracks.time.size(); ++i) {
        if (r.tracks.time[i] <= t1 + 1e-9 &&
            (i + 1 == r.tracks.time.size() || r.tracks.time[i + 1] > t1 + 1e-9)) {
          const auto [ex, ey] = px(r.tracks.dog[i]);
          c.circle(ex, ey, room.dog_radius * kScale, {.stroke = "black", .fill = "#f4a460"});
          break;
        }
      }
    }
  }
  return c.str();
}

namespace {

// Text widths for layout: sans-serif averages about 0.6 em per character; the pictures reserve at
// least that much so that no label runs past the picture (tests check it with the same rule).
double text_width(std::string_view text, double size) {
  return static_cast<double>(text.size()) * size * 0.6;
}

// The state panels of states.svg: the groups of the dissertation's Fig. 32 first; every other state
// of the trace joins the panel it names, or the last one, so that no state is left out.
std::vector<std::pair<std::string, std::vector<std::string>>> state_panels(
    const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, std::vector<std::string>>> panels = {
      {"Fig. 32 states",
       {"DogExploresTheRoom", "DogGoesToOwner", "DogGoesToDoor", "DogMissTheOwner",
        "DogAnxietyLevel"}},
      {"social",
       {"DogGreetsOwner", "DogGreetsStranger", "DogGoesToStranger", "DogFollowsStranger",
        "DogAcceptsPetting"}},
      {"play and stress",
       {"DogPlayMoodWithOwner", "DogPlayMoodWithStranger", "DogGoesToToy", "DogRunsInCircles",
        "DogPassivity"}}};
  std::vector<std::string> listed;
  for (auto& [title, states] : panels) {
    std::erase_if(states, [&](const std::string& n) {
      return std::find(names.begin(), names.end(), n) == names.end();
    });
    listed.insert(listed.end(), states.begin(), states.end());
  }
  std::vector<std::string> other;
  for (const auto& n : names) {
    if (std::find(listed.begin(), listed.end(), n) == listed.end()) other.push_back(n);
  }
  if (!other.empty()) panels.emplace_back("other states", other);
  std::erase_if(panels, [](const auto& p) { return p.second.empty(); });
  return panels;
}

// Episode bands behind a plot: alternating shades, the episode's number and label on top.
void episode_bands(svg::Canvas& c, const RunResult& r, double x0, double y0, double w, double h,
                   double t_end, bool labels) {
  for (std::size_t k = 0; k < r.episodes.size(); ++k) {
    const auto& e = r.episodes[k];
    const double a = x0 + e.start_s / t_end * w;
    const double b = x0 + std::min(e.start_s + e.duration_s, t_end) / t_end * w;
    c.rect(a, y0, b - a, h,
           {.stroke = "none", .fill = k % 2 == 0 ? "#f2f2f2" : "#e4e4ea", .stroke_width = 0});
    if (!labels) continue;
    // The label only where it fits in the band; the number always.
    const std::string full = fmt::format("{} {}", e.episode, e.label);
    const std::string text = text_width(full, 9) <= b - a - 4 ? full : std::to_string(e.episode);
    c.text((a + b) / 2, y0 - 4, text, 9, "middle", "#333");
  }
}

}  // namespace

std::string states_svg(const RunResult& r) {
  const auto& names = r.trace.names();
  const auto panels = state_panels(names);
  constexpr double kLeft = 60, kTop = 58, kPanelH = 170, kGap = 46, kLegendLine = 16;
  constexpr double kPlotW = 900, kLegendFont = 11, kBottom = 40;
  double legend_w = 0;
  for (const auto& [title, states] : panels) {
    for (const auto& n : states)
      legend_w = std::max(legend_w, text_width(n, kLegendFont));
  }
  const double width = kLeft + kPlotW + 12 + 24 + legend_w + 16;
  const double height = kTop + static_cast<double>(panels.size()) * (kPanelH + kGap) + kBottom;
  svg::Canvas c(width, height);
  const std::string title =
      fmt::format("Automaton states over time — profile {}, seed {}", r.profile.name, r.seed);
  c.text(std::max(width / 2, text_width(title, 15) / 2 + 4), 20, title, 15, "middle");
  const double t_end =
      r.trace.size() > 0
          ? std::max(r.trace.time(r.trace.size() - 1), 1e-9)
          : (r.episodes.empty() ? 1.0 : r.episodes.back().start_s + r.episodes.back().duration_s);
  // Thin the series to at most ~2000 points per line; the picture does not need more.
  const std::size_t stride = std::max<std::size_t>(1, r.trace.size() / 2000);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const auto& [panel_title, states] = panels[p];
    const double y0 = kTop + static_cast<double>(p) * (kPanelH + kGap);
    c.text(kLeft, y0 - 18, panel_title, 13);
    episode_bands(c, r, kLeft, y0, kPlotW, kPanelH, t_end, true);
    const svg::Style grid{.stroke = "#cccccc", .stroke_width = 0.6};
    for (const double v : {0.0, 0.5, 1.0}) {
      const double y = y0 + kPanelH * (1 - v);
      c.line(kLeft, y, kLeft + kPlotW, y, grid);
      c.text(kLeft - 6, y + 4, fmt::format("{}", v), 10, "end");
    }
    for (const double t : svg::nice_ticks(0, t_end, 8)) {
      const double x = kLeft + t / t_end * kPlotW;
      c.text(x, y0 + kPanelH + 14, fmt::format("{:g}", t), 10, "middle");
    }
    c.rect(kLeft, y0, kPlotW, kPanelH, {.stroke = "#444444"});
    c.text(kLeft + kPlotW / 2, y0 + kPanelH + 30, "time [s]", 11, "middle");
    c.text(18, y0 + kPanelH / 2, "state", 11, "middle", "black", -90);
    for (std::size_t si = 0; si < states.size(); ++si) {
      const auto idx = static_cast<std::size_t>(std::find(names.begin(), names.end(), states[si]) -
                                                names.begin());
      const std::string& colour = svg::palette(si);
      std::vector<std::pair<double, double>> line;
      for (std::size_t i = 0; i < r.trace.size(); i += stride) {
        const double v = std::clamp(std::round(r.trace.at(i)[idx] * 1e4) / 1e4, 0.0, 1.0);
        line.emplace_back(kLeft + r3(r.trace.time(i)) / t_end * kPlotW, y0 + kPanelH * (1 - v));
      }
      c.polyline(line, {.stroke = colour, .stroke_width = 1.4});
      const double ly = y0 + 12 + kLegendLine * static_cast<double>(si);
      c.line(kLeft + kPlotW + 12, ly - 4, kLeft + kPlotW + 30, ly - 4,
             {.stroke = colour, .stroke_width = 2});
      c.text(kLeft + kPlotW + 36, ly, states[si], kLegendFont);
    }
  }
  return c.str();
}

std::string time_budget_svg(const RunResult& r) {
  // Per episode: a stacked bar of the observer's exclusive classes (they sum to the episode) and,
  // beside it, the overlapping measures — contact with and proximity to each person.
  struct Part {
    const char* label;
    const char* colour;
    double EpisodeSummary::*seconds;
  };
  static const std::vector<Part> classes = {{"playing", "#2ca02c", &EpisodeSummary::playing_s},
                                            {"exploring", "#1f77b4", &EpisodeSummary::exploring_s},
                                            {"at the door", "#ff7f0e", &EpisodeSummary::door_s},
                                            {"passive", "#7f7f7f", &EpisodeSummary::passive_s},
                                            {"circling", "#9467bd", &EpisodeSummary::circling_s}};
  static const std::vector<Part> beside = {
      {"contact owner", "#08519c", &EpisodeSummary::contact_owner_s},
      {"contact stranger", "#a50f15", &EpisodeSummary::contact_stranger_s},
      {"near owner", "#6baed6", &EpisodeSummary::near_owner_s},
      {"near stranger", "#fb6a4a", &EpisodeSummary::near_stranger_s}};
  constexpr double kLeft = 60, kTop = 50, kPlotH = 300, kBar = 34, kThin = 8, kGroupGap = 30;
  const double group_w = kBar + 4 + static_cast<double>(beside.size()) * (kThin + 2) + kGroupGap;
  const double plot_w = std::max(1.0, static_cast<double>(r.episodes.size())) * group_w + 10;
  double legend_w = 0;
  for (const auto* parts : {&classes, &beside}) {
    for (const auto& part : *parts)
      legend_w = std::max(legend_w, 18 + text_width(part.label, 11));
  }
  for (const auto& e : r.episodes)
    legend_w = std::max(legend_w, text_width(fmt::format("{} {}", e.episode, e.label), 10));
  const double width = kLeft + plot_w + 20 + legend_w + 16;
  const double legend_h = 8 + 16 * 9 + 48 + 14 * static_cast<double>(r.episodes.size());
  const double height = std::max(kTop + kPlotH + 40, kTop + legend_h + 10);
  double y_max = 1;
  for (const auto& e : r.episodes)
    y_max = std::max(y_max, e.duration_s);
  const auto ticks = svg::nice_ticks(0, y_max, 6);
  if (!ticks.empty()) y_max = std::max(y_max, ticks.back());
  svg::Canvas c(width, height);
  const std::string title =
      fmt::format("Time budget per episode — profile {}, seed {}", r.profile.name, r.seed);
  c.text(std::max(width / 2, text_width(title, 15) / 2 + 4), 22, title, 15, "middle");
  const auto sy = [&](double s) { return kTop + kPlotH * (1 - s / y_max); };
  for (const double t : ticks) {
    c.line(kLeft, sy(t), kLeft + plot_w, sy(t), {.stroke = "#dddddd", .stroke_width = 0.6});
    c.text(kLeft - 6, sy(t) + 4, fmt::format("{:g}", t), 10, "end");
  }
  c.text(18, kTop + kPlotH / 2, "seconds", 11, "middle", "black", -90);
  for (std::size_t k = 0; k < r.episodes.size(); ++k) {
    const auto& e = r.episodes[k];
    const double x = kLeft + 10 + static_cast<double>(k) * group_w;
    double bottom = 0;
    for (const auto& part : classes) {
      const double v = e.*part.seconds;
      c.rect(x, sy(bottom + v), kBar, sy(bottom) - sy(bottom + v),
             {.stroke = "white", .fill = part.colour, .stroke_width = 0.5});
      bottom += v;
    }
    for (std::size_t b = 0; b < beside.size(); ++b) {
      const double v = e.*beside[b].seconds;
      const double bx = x + kBar + 4 + static_cast<double>(b) * (kThin + 2);
      c.rect(bx, sy(v), kThin, sy(0) - sy(v),
             {.stroke = "none", .fill = beside[b].colour, .stroke_width = 0});
    }
    c.text(x + (group_w - kGroupGap) / 2, kTop + kPlotH + 16, fmt::format("ep {}", e.episode), 10,
           "middle");
  }
  c.rect(kLeft, kTop, plot_w, kPlotH, {.stroke = "#444444"});
  double ly = kTop + 8;
  const double lx = kLeft + plot_w + 20;
  c.text(lx, ly, "classes (stacked):", 11);
  for (const auto* parts : {&classes, &beside}) {
    if (parts == &beside) c.text(lx, ly += 24, "beside (overlap):", 11);
    for (const auto& part : *parts) {
      ly += 16;
      c.rect(lx, ly - 9, 12, 10, {.stroke = "none", .fill = part.colour, .stroke_width = 0});
      c.text(lx + 18, ly, part.label, 11);
    }
  }
  // The episodes' labels (longer than a bar group is wide).
  c.text(lx, ly += 24, "episodes:", 11);
  for (const auto& e : r.episodes)
    c.text(lx, ly += 14, fmt::format("{} {}", e.episode, e.label), 10);
  return c.str();
}

void write_report(const RunResult& r, const std::filesystem::path& dir,
                  const OutputPolicy& policy) {
  StagedOutputDir out(dir, policy);
  write_file_atomically(out.path("report.json"), report_json(r));
  write_file_atomically(out.path("report.txt"), report_text(r));
  write_file_atomically(out.path("timeline.csv"), timeline_csv(r));
  write_file_atomically(out.path("plan_view.svg"), plan_view_svg(r));
  write_file_atomically(out.path("states.svg"), states_svg(r));
  write_file_atomically(out.path("time_budget.svg"), time_budget_svg(r));
  out.commit();
}

}  // namespace ethoarena::sst
