#include "ethoarena/sst/in_process_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "ethoarena/sst/parallel.hpp"

#include "ethoarena/common/sha256.hpp"

namespace ethoarena::sst {

InProcessRun::InProcessRun(RunOptions options)
    : options_(std::move(options)),
      scenario_(std::make_unique<Scenario>(
          Scenario::load(options_.scenario, options_.room, options_.scenario_options))),
      world_(WorldSettings{.room = options_.room}, options_.seed),
      dog_(DogModel::load(options_.model, options_.profile, options_.seed, options_.room,
                          options_.individual)),
      player_(*scenario_, world_.settings().room, options_.seed),
      observer_(world_.settings().room, scenario_->episodes(), scenario_->duration()) {
  if (!(options_.dt > 0) || options_.dt > 1.0) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("control period {} s must lie in (0, 1]", options_.dt));
  }
  dog_.automaton().enable_trace(options_.record);
  if (options_.record) {
    inputs_ = input_files(scenario_->file(), options_.profile.file, options_.model.string(),
                          dog_.rule_base_files(), options_.room_file);
  }
}

bool InProcessRun::step() {
  const double dt = options_.dt;
  if (world_.time() >= scenario_->duration() - 1e-9) return false;
  const Snapshot before = world_.snapshot();
  player_.update(before, dt, world_);
  world_.apply_dog(dog_.step(world_.snapshot(), dt));
  world_.step(dt);
  const Snapshot after = world_.snapshot();
  observer_.observe(after, dt);
  if (options_.record) {
    tracks_.time.push_back(after.time);
    tracks_.dog.push_back(after.dog.position);
    for (int h = 0; h < kHumanCount; ++h) {
      tracks_.humans[h].push_back(after.humans[h].position);
      tracks_.in_room[h].push_back(after.humans[h].in_room ? 1 : 0);
    }
    tracks_.toy.push_back(after.toy.position);
  }
  ++steps_;
  return true;
}

std::vector<InputFile> input_files(const std::string& scenario, const std::string& profile_file,
                                   const std::string& model_file,
                                   const std::vector<std::string>& rule_bases,
                                   const std::string& room_file) {
  std::vector<InputFile> out;
  const auto add = [&out](const char* role, const std::string& file) {
    if (!file.empty()) out.push_back({role, file, sha256_file(file)});
  };
  add("scenario", scenario);
  add("room", room_file);
  add("profile", profile_file);
  add("model", model_file);
  for (const auto& f : rule_bases)
    add("rule_base", f);
  return out;
}

RunResult InProcessRun::run() {
  while (step()) {
  }
  return result();
}

RunResult InProcessRun::result() const {
  RunResult r;
  r.inputs = inputs_;
  r.scenario_file = scenario_->file();
  r.room_file = options_.room_file;
  r.room = options_.room;
  r.profile = dog_.profile();
  r.individual = dog_.individual();
  r.seed = options_.seed;
  r.dt = options_.dt;
  r.episodes_marks = scenario_->episodes();
  r.episodes = observer_.summary();
  if (options_.record) {
    r.frames = observer_.frames();
    r.trace = dog_.automaton().trace();
    r.tracks = tracks_;
  }
  r.secondary_names = dog_.secondary_names();
  r.secondary_values = dog_.secondary_values();
  r.steps = steps_;
  return r;
}

RunOptions run_options(const SceneInputs& scene) {
  const SceneInputs in = scene.with_defaults();
  RunOptions o;
  o.scenario = in.scenario;
  o.model = in.model;
  o.profile = Profile::load(in.profile);
  o.room = Room::load(in.room);
  o.room_file = in.room;
  o.seed = in.seed;
  return o;
}

std::map<std::string, double> key_figures(const std::vector<EpisodeSummary>& episodes) {
  std::map<std::string, double> f;
  auto ep = [&](int n) -> const EpisodeSummary* {
    for (const auto& e : episodes) {
      if (e.episode == n) return &e;
    }
    return nullptr;
  };
  double contact_o = 0, contact_s = 0, near_o = 0, near_s = 0, explore = 0, passive = 0, circ = 0;
  for (const auto& e : episodes) {
    contact_o += e.contact_owner_s;
    contact_s += e.contact_stranger_s;
    near_o += e.near_owner_s;
    near_s += e.near_stranger_s;
    explore += e.exploring_s;
    passive += e.passive_s;
    circ += e.circling_s;
  }
  f["contact_owner_s"] = contact_o;
  f["contact_stranger_s"] = contact_s;
  f["near_owner_s"] = near_o;
  f["near_stranger_s"] = near_s;
  f["exploring_s"] = explore;
  f["passive_s"] = passive;
  f["circling_s"] = circ;
  f["passive_or_circling_s"] = passive + circ;
  for (int n = 1; n <= 7; ++n) {
    if (const auto* e = ep(n)) {
      f[fmt::format("door_ep{}_s", n)] = e->door_s;
      f[fmt::format("playing_ep{}_s", n)] = e->playing_s;
      f[fmt::format("exploring_ep{}_s", n)] = e->exploring_s;
    }
  }
  double follow_o = 0, follow_s = 0, follow_window_o = 0, greet_o = 0, greet_s = 0,
         greet_contact_o = 0, greet_contact_s = 0;
  int n_go = 0, n_gs = 0;
  double play_s = 0;
  for (const auto& e : episodes) {
    for (const auto& s : e.separations) {
      (s.who == Role::kOwner ? follow_o : follow_s) += s.follows;
      if (s.who == Role::kOwner) follow_window_o += s.near_door_window_s;
    }
    for (const auto& g : e.greetings) {
      if (g.who == Role::kOwner) {
        greet_o += g.total();
        greet_contact_o += g.contact_s;
        ++n_go;
      } else {
        greet_s += g.total();
        greet_contact_s += g.contact_s;
        ++n_gs;
      }
    }
    play_s += e.play_with_stranger_s;
  }
  f["follow_owner"] = follow_o;
  f["follow_stranger"] = follow_s;
  f["follow_owner_door_s"] = follow_window_o;
  f["greeting_owner"] = n_go ? greet_o / n_go : 0;
  f["greeting_stranger"] = n_gs ? greet_s / n_gs : 0;
  f["greeting_contact_owner_s"] = n_go ? greet_contact_o / n_go : 0;
  f["greeting_contact_stranger_s"] = n_gs ? greet_contact_s / n_gs : 0;
  f["play_with_stranger_s"] = play_s;
  f["stranger_play_and_contact_s"] = play_s + contact_s;
  double door_sep = 0;
  for (int n : {3, 5}) {
    if (const auto* e = ep(n)) door_sep += e->door_s;
  }
  f["door_separation_s"] = door_sep;
  return f;
}

std::vector<SweepPoint> run_sweep(const RunOptions& base, const std::vector<Profile>& profiles,
                                  unsigned jobs) {
  std::vector<SweepPoint> out(profiles.size());
  parallel_for(profiles.size(), jobs, [&](std::size_t i) {
    RunOptions o = base;
    o.profile = profiles[i];
    o.record = false;
    InProcessRun run(std::move(o));
    out[i] = {profiles[i], key_figures(run.run().episodes)};
  });
  return out;
}

std::pair<std::string, std::vector<double>> parse_sweep_param(const std::string& spec) {
  auto fail = [&] {
    return Error(
        ErrorCategory::kUsage,
        fmt::format("bad --param '{}': expected anxiety|acceptance|attachment=FROM:TO:STEP", spec));
  };
  const auto eq = spec.find('=');
  if (eq == std::string::npos) throw fail();
  std::string name = spec.substr(0, eq);
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (name != "anxiety" && name != "acceptance" && name != "attachment") throw fail();
  std::vector<double> parts;
  std::string_view rest = std::string_view(spec).substr(eq + 1);
  while (true) {
    const auto colon = rest.find(':');
    const auto piece = rest.substr(0, colon);
    double v = 0;
    const auto [p, ec] = std::from_chars(piece.data(), piece.data() + piece.size(), v);
    if (ec != std::errc() || p != piece.data() + piece.size()) throw fail();
    parts.push_back(v);
    if (colon == std::string_view::npos) break;
    rest = rest.substr(colon + 1);
  }
  std::vector<double> values;
  if (parts.size() == 1) {
    values = parts;
  } else if (parts.size() == 3 && parts[2] > 0 && parts[1] >= parts[0]) {
    const double count = std::floor((parts[1] - parts[0]) / parts[2] + 1e-9) + 1;
    if (!(count <= static_cast<double>(kMaxSweepPoints))) {
      throw Error(ErrorCategory::kUsage,
                  fmt::format("--param '{}' has {:.0f} points, more than the limit of {}: use a "
                              "larger step",
                              spec, count, kMaxSweepPoints));
    }
    const auto n = static_cast<long>(count) - 1;
    values.reserve(static_cast<std::size_t>(n) + 1);
    for (long k = 0; k <= n; ++k)
      values.push_back(parts[0] + static_cast<double>(k) * parts[2]);
  } else {
    throw fail();
  }
  for (const double v : values) {
    if (!(v >= 0 && v <= 1)) {
      throw Error(ErrorCategory::kUsage,
                  fmt::format("--param {}: value {} outside [0, 1]", name, v));
    }
  }
  return {name, values};
}

std::vector<Profile> sweep_profiles(
    const Profile& base, const std::vector<std::pair<std::string, std::vector<double>>>& params) {
  double total = 1;
  for (const auto& [name, values] : params)
    total *= static_cast<double>(values.size());
  if (total > static_cast<double>(kMaxSweepPoints)) {
    throw Error(ErrorCategory::kUsage,
                fmt::format("the sweep has {:.0f} points in all, more than the limit of {}: use "
                            "fewer values or larger steps",
                            total, kMaxSweepPoints));
  }
  std::vector<Profile> out{base};
  for (const auto& [name, values] : params) {
    std::vector<Profile> next;
    for (const auto& p : out) {
      for (const double v : values) {
        Profile q = p;
        (name == "anxiety" ? q.anxiety : name == "acceptance" ? q.acceptance : q.attachment) = v;
        q.name = fmt::format("{} {}={}", p.name, name, v);
        next.push_back(q);
      }
    }
    out = std::move(next);
  }
  return out;
}

}  // namespace ethoarena::sst
