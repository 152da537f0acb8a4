#pragma once
/// @file
/// The whole Strange Situation Test in one process: World + scripted humans + DogModel + Observer,
/// stepped with a fixed control period. Everything is loaded and checked in the constructor, so a
/// bad scenario, profile or rule base fails before anything runs. Deterministic for a seed.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ethoarena/automaton/trace.hpp"
#include "ethoarena/sst/component_loss.hpp"
#include "ethoarena/sst/dog_model.hpp"
#include "ethoarena/sst/humans.hpp"
#include "ethoarena/sst/observer.hpp"
#include "ethoarena/sst/profile.hpp"
#include "ethoarena/sst/scene_inputs.hpp"
#include "ethoarena/sst/scenario.hpp"
#include "ethoarena/sst/world.hpp"

namespace ethoarena::sst {

struct RunOptions {
  std::filesystem::path scenario;    ///< scenario file
  std::filesystem::path model;       ///< dog model file (scenes/sst/dog.model)
  std::string room_file;             ///< where `room` was loaded from (reports name it)
  Profile profile;                   ///< already loaded (Profile::load) or built in code
  Room room;                         ///< already loaded (Room::load); the default is the standard room
  Individual individual;             ///< the dog's individual variation (default: nominal)
  ScenarioOptions scenario_options;  ///< limits the scenario must keep (max_duration, …)
  std::uint64_t seed = 1;
  double dt = 0.1;     ///< control period [s] (one automaton step)
  bool record = true;  ///< keep tracks, frames and the state trace
};

/// The options of an in-process run of `scene` (defaults filled in, the profile and room loaded).
[[nodiscard]] RunOptions run_options(const SceneInputs& scene);

/// Positions over time (one entry per control step), for the plan view.
struct Tracks {
  std::vector<double> time;
  std::vector<Vec2> dog;
  std::array<std::vector<Vec2>, kHumanCount> humans;
  std::array<std::vector<char>, kHumanCount> in_room;
  std::vector<Vec2> toy;
};

/// One file a run read, with its content hash (the report's `inputs`: what reproduces the run).
struct InputFile {
  std::string role;    ///< scenario, profile, model, rule_base
  std::string file;    ///< as the run named it
  std::string sha256;  ///< of its content when the run was set up
};

/// The files of a run, hashed now: the scenario, the room (when it came from a file), the profile
/// (when it came from a file), the dog model and its rule bases (DogModel::rule_base_files).
/// Throws ethoarena::Error (kIo) for a file that cannot be read.
[[nodiscard]] std::vector<InputFile> input_files(const std::string& scenario,
                                                 const std::string& profile_file,
                                                 const std::string& model_file,
                                                 const std::vector<std::string>& rule_bases,
                                                 const std::string& room_file = {});

struct RunResult {
  std::vector<InputFile> inputs;  ///< provenance (empty: not recorded, e.g. sweep points)
  std::string scenario_file;
  std::string room_file;  ///< where the room came from (empty: the built-in standard room)
  Room room;
  Profile profile;
  Individual individual;
  std::uint64_t seed = 0;
  double dt = 0.1;
  std::vector<EpisodeMark> episodes_marks;
  std::vector<EpisodeSummary> episodes;
  std::vector<Frame> frames;
  automaton::Trace trace;
  Tracks tracks;
  std::vector<std::string> secondary_names;
  std::vector<double> secondary_values;
  std::uint64_t steps = 0;
  /// Distributed runs only: components lost during the run (empty: complete).
  std::vector<ComponentLoss> lost;
};

class InProcessRun {
 public:
  explicit InProcessRun(RunOptions options);
  /// One control step; false once the scenario has ended.
  bool step();
  /// Runs to the end of the scenario and returns the result.
  [[nodiscard]] RunResult run();
  /// The result so far.
  [[nodiscard]] RunResult result() const;

  [[nodiscard]] DogModel& dog() noexcept { return dog_; }
  [[nodiscard]] const World& world() const noexcept { return world_; }
  [[nodiscard]] const Scenario& scenario() const noexcept { return *scenario_; }

 private:
  RunOptions options_;
  std::unique_ptr<Scenario> scenario_;  // stable address for the player
  World world_;
  DogModel dog_;
  ScenarioPlayer player_;
  Observer observer_;
  Tracks tracks_;
  std::uint64_t steps_ = 0;
  std::vector<InputFile> inputs_;  ///< hashed when the run is set up (record only)
};


/// One point of a parameter sweep.
struct SweepPoint {
  Profile profile;
  std::map<std::string, double> figures;
};

/// The observer's headline figures of a run, by name (docs/sst.md lists them): these are what the
/// sweep tabulates and the findings tests compare.
[[nodiscard]] std::map<std::string, double> key_figures(
    const std::vector<EpisodeSummary>& episodes);

/// Runs `profiles` (each with `base`'s scenario, model, seed and dt) on up to `jobs` threads.
/// Results are in the order of `profiles` and do not depend on `jobs`.
[[nodiscard]] std::vector<SweepPoint> run_sweep(const RunOptions& base,
                                                const std::vector<Profile>& profiles,
                                                unsigned jobs);

/// Most points a sweep may have, per parameter and in all (docs/safety.md, "Input limits").
inline constexpr std::size_t kMaxSweepPoints = 10000;

/// Parses `name=from:to:step` (name: anxiety, acceptance or attachment) into values; kUsage errors,
/// also for more than kMaxSweepPoints values (refused before anything is allocated).
[[nodiscard]] std::pair<std::string, std::vector<double>> parse_sweep_param(
    const std::string& spec);
/// The Cartesian product of the swept values applied to `base`; kUsage error (before allocating)
/// when it has more than kMaxSweepPoints points.
[[nodiscard]] std::vector<Profile> sweep_profiles(
    const Profile& base, const std::vector<std::pair<std::string, std::vector<double>>>& params);

}  // namespace ethoarena::sst
