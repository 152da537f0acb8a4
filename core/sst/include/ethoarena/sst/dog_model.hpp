#pragma once
/// @file
/// The SST dog: symptom evaluation (outside view → observations), the FRI fuzzy automaton (one
/// FLL rule base per state variable, files in scenes/sst/rulebases/), the 12 secondary parameters
/// computed from Anxiety/Acceptance/Attachment by their own rule bases, and behaviour fusion into
/// a DogCommand. Nothing is half-configured: `load` either returns a complete model or throws.
///
/// The model file (scenes/sst/dog.model) lists, one per line (`#` comments):
///     secondary <Name> <rule base file>                       # inputs: Anxiety Acceptance
///     Attachment state <Name> <rule base file> level|rate <speed> [initial <v>] alias <name used
///     in a rule base> <automaton variable>   # e.g. alias dgtd DogGoesToDoor
/// Paths are relative to the model file. docs/sst.md lists the observations and states.

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/automaton/automaton.hpp"
#include "ethoarena/sst/individual.hpp"
#include "ethoarena/sst/profile.hpp"
#include "ethoarena/sst/random.hpp"
#include "ethoarena/sst/world.hpp"

namespace ethoarena::sst {

/// Observation names computed by the symptom evaluation, in automaton input order.
[[nodiscard]] const std::vector<std::string>& observation_names();
/// The three customisation factors (inputs of the secondary rule bases).
[[nodiscard]] const std::vector<std::string>& factor_names();
/// Behaviour components the fusion stage drives; a model file must define all of them.
[[nodiscard]] const std::vector<std::string>& required_states();

class DogModel {
 public:
  /// `individual` scales the model's speeds, distances and interests (Individual; the nominal dog
  /// runs the model file as written).
  [[nodiscard]] static DogModel load(const std::filesystem::path& model_file,
                                     const Profile& profile, std::uint64_t seed,
                                     const Room& room = {},
                                     const Individual& individual = Individual::nominal());

  /// Symptom evaluation, one automaton step and behaviour fusion.
  [[nodiscard]] DogCommand step(const Snapshot& view, double dt);
  /// Switches the dog type while running: recomputes the 12 secondary parameters.
  void set_profile(const Profile& profile);
  [[nodiscard]] const Profile& profile() const noexcept { return profile_; }
  [[nodiscard]] const Individual& individual() const noexcept { return individual_; }

  [[nodiscard]] const automaton::Automaton& automaton() const noexcept { return automaton_; }
  [[nodiscard]] automaton::Automaton& automaton() noexcept { return automaton_; }
  [[nodiscard]] const std::vector<std::string>& secondary_names() const noexcept {
    return secondary_names_;
  }
  [[nodiscard]] std::vector<double> secondary_values() const;
  /// Every rule-base file the model loaded (secondary parameters, then states, as listed in the
  /// model file), as named there relative to it: what a report's provenance hashes.
  [[nodiscard]] std::vector<std::string> rule_base_files() const;
  /// Value of a named observation or secondary parameter from the last step.
  [[nodiscard]] double input(std::string_view name) const {
    return automaton_.input(automaton_.input_index(name));
  }
  [[nodiscard]] double state(std::string_view name) const {
    return automaton_.state(automaton_.state_index(name));
  }

 private:
  DogModel(Room room, std::uint64_t seed) : room_(std::move(room)), rng_(derive_seed(seed, 3)) {}
  void evaluate_symptoms(const Snapshot& view, double dt);
  [[nodiscard]] DogCommand fuse(const Snapshot& view, double dt);
  /// The exploration target; sets door_visit_ when it is a visit to the door.
  [[nodiscard]] Vec2 wander_target(const Snapshot& view, double dt);

  Room room_;
  Random rng_;
  Profile profile_;
  Individual individual_;
  automaton::Automaton automaton_;
  std::vector<std::string> secondary_names_;
  std::vector<std::shared_ptr<const automaton::TransitionFunction>> secondary_rules_;
  std::vector<std::size_t> secondary_inputs_;
  std::vector<std::size_t> obs_;     ///< automaton input index per observation_names()
  std::vector<std::size_t> states_;  ///< automaton state index per required_states()

  // Symptom-evaluation memory (what the dog remembers of what it saw).
  std::vector<bool> visited_;
  std::array<bool, kHumanCount> was_in_{};
  std::array<double, kHumanCount> entered_at_{-1e9, -1e9};
  std::array<double, kHumanCount> threw_at_{-1e9, -1e9};
  ToyHolder last_holder_ = ToyHolder::kNone;
  Vec2 wander_ = Vec2::Zero();
  double wander_age_ = 1e9;
  bool door_visit_ = false;  ///< the exploration target is the door
  double door_dwell_ = 0.0;  ///< seconds spent at the door on this visit
  Vec2 circle_centre_ = Vec2::Zero();
  bool circling_ = false;
  double gaze_ = -1.5707963267948966;
  double time_ = 0.0;
  bool first_look_ = true;
  double drop_cooldown_ = 0.0;
};

}  // namespace ethoarena::sst
