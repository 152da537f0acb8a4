#include "ethoarena/sst/report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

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
  j["program"] = {{"name", "ethoarena"}, {"version", ETHOARENA_VERSION}};
  j["scenario"] = r.scenario_file;
  j["profile"] = {{"name", r.profile.name},
                  {"file", r.profile.file},
                  {"anxiety", r.profile.anxiety},
                  {"acceptance", r.profile.acceptance},
                  {"attachment", r.profile.attachment}};
  j["seed"] = r.seed;
  j["dt_s"] = r.dt;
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
  out += fmt::format("Strange Situation Test — ethoarena {}\n", ETHOARENA_VERSION);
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

std::string plan_view_svg(const RunResult& r, const Room& room) {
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

std::string states_svg(const RunResult& r) {
  svg::Chart chart;
  chart.title =
      fmt::format("Automaton states over time — profile {}, seed {}", r.profile.name, r.seed);
  const std::vector<std::vector<std::string>> groups = {
      {"DogExploresTheRoom", "DogGoesToOwner", "DogGoesToDoor", "DogMissTheOwner",
       "DogAnxietyLevel"},
      {"DogGreetsOwner", "DogGreetsStranger", "DogGoesToStranger", "DogAcceptsPetting"},
      {"DogPlayMoodWithOwner", "DogPlayMoodWithStranger", "DogGoesToToy", "DogRunsInCircles",
       "DogPassivity"}};
  const std::vector<std::string> titles = {"Fig. 32 states", "social", "play and stress"};
  const auto& names = r.trace.names();
  // Thin the series to at most ~2000 points per line; the picture does not need more.
  const std::size_t stride = std::max<std::size_t>(1, r.trace.size() / 2000);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    svg::Panel p;
    p.title = titles[g];
    p.x_label = "time [s]";
    p.y_label = "state";
    p.y_range = std::pair{0.0, 1.0};
    for (const auto& want : groups[g]) {
      const auto it = std::find(names.begin(), names.end(), want);
      if (it == names.end()) continue;
      const auto idx = static_cast<std::size_t>(it - names.begin());
      svg::Series s;
      s.label = want;
      for (std::size_t i = 0; i < r.trace.size(); i += stride) {
        s.x.push_back(r3(r.trace.time(i)));
        s.y.push_back(std::round(r.trace.at(i)[idx] * 1e4) / 1e4);
      }
      p.series.push_back(std::move(s));
    }
    chart.panels.push_back(std::move(p));
  }
  chart.width = 1100;
  return svg::render(chart).str();
}

void write_report(const RunResult& r, const std::filesystem::path& dir,
                  const OutputPolicy& policy) {
  StagedOutputDir out(dir, policy);
  write_file_atomically(out.path("report.json"), report_json(r));
  write_file_atomically(out.path("report.txt"), report_text(r));
  write_file_atomically(out.path("timeline.csv"), timeline_csv(r));
  write_file_atomically(out.path("plan_view.svg"), plan_view_svg(r));
  write_file_atomically(out.path("states.svg"), states_svg(r));
  out.commit();
}

}  // namespace ethoarena::sst
