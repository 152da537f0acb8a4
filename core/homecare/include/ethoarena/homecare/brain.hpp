#pragma once
/// @file
/// The monitoring robot's brain: the FRI fuzzy automaton of core/automaton, reused as it is, with
/// the home-care rule bases (scenes/homecare/rulebases/*.fll, listed in
/// scenes/homecare/robot.model).
///
/// Each step: the symptom evaluation turns the positioning fixes into observations (how long the
/// tag has been at floor level, in a forbidden zone, still at a place where nobody stays, whether
/// it is night, whether the caregiver has acknowledged); the automaton concludes its states; the
/// alert logic turns ResidentNeedsHelp and AlertUrgency into an escalating alert; the behaviour
/// fusion (automaton::Fusion) merges GoToResident, GoToCaregiver, Patrol and Rest into one drive
/// command for the differential-drive base. It never sees the ground truth — only fixes.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/automaton/automaton.hpp"
#include "ethoarena/automaton/fusion.hpp"
#include "ethoarena/homecare/alert.hpp"
#include "ethoarena/homecare/alert_device.hpp"
#include "ethoarena/homecare/apartment.hpp"
#include "ethoarena/homecare/floor_plan.hpp"
#include "ethoarena/homecare/pioneer.hpp"
#include "ethoarena/homecare/trilateration.hpp"

namespace ethoarena::homecare {

/// Observation names (automaton inputs), in order.
[[nodiscard]] const std::vector<std::string>& observation_names();
/// States the alert logic and the fusion read; a model file must define them all.
[[nodiscard]] const std::vector<std::string>& required_states();

struct BrainSettings {
  double floor_level = 0.45;     ///< tag below this (and not over a bed or sofa) = on the floor [m]
  double still_radius = 0.4;     ///< moving less than this from where it stopped = still [m]
  double usual_radius = 1.0;     ///< within this of a named place = a usual place [m]
  double raise_need = 0.5;       ///< ResidentNeedsHelp ≥ this raises an alert (notify)
  double clear_need = 0.25;      ///< … below this closes it
  double sound_urgency = 0.35;   ///< AlertUrgency ≥ this: the robot speaks
  double deliver_urgency = 0.7;  ///< … ≥ this: the robot goes to the caregiver
  double fix_hold = 10;          ///< without fixes, observations hold this long [s]
  double think_hz = 2;           ///< automaton steps per second (the drive control runs every step)
};

struct BrainOutput {
  DriveCommand drive;
  Alert alert;                 ///< the current alert (id 0: none yet; level kNone: closed)
  bool alert_changed = false;  ///< raised, escalated, acknowledged or closed in this step
  AlertDeviceState device;
};

class Brain {
 public:
  [[nodiscard]] static Brain load(const std::filesystem::path& model_file,
                                  const Apartment& apartment, BrainSettings settings = {});

  /// One step at time t: `fix` is the newest fix if one arrived since the last step. The symptom
  /// evaluation and the drive control run every step; the automaton and the alert logic every
  /// 1/think_hz seconds (its states change over seconds; the rule bases are the costly part).
  [[nodiscard]] BrainOutput step(double t, const std::optional<Fix>& fix, const Pose2& robot,
                                 double dt);
  /// The caregiver acknowledged alert `id` (ignored unless it is the current one).
  void acknowledge(std::uint32_t id);

  [[nodiscard]] const automaton::Automaton& automaton() const noexcept { return automaton_; }
  [[nodiscard]] double input(std::string_view name) const {
    return automaton_.input(automaton_.input_index(name));
  }
  [[nodiscard]] double state(std::string_view name) const {
    return automaton_.state(automaton_.state_index(name));
  }
  [[nodiscard]] const Alert& alert() const noexcept { return alert_; }

 private:
  Brain(const Apartment& apartment, BrainSettings settings);
  void evaluate_symptoms(double t, const std::optional<Fix>& fix);
  void update_alert(double t, bool& changed);
  /// ResidentNeedsHelp's conclusion from `reason`'s observation alone (the other reasons' at 0).
  [[nodiscard]] double need_for(AlertReason reason) const;
  /// The most urgent reason (AlertReason's order) that alone needs help (need_for ≥ raise_need).
  [[nodiscard]] std::optional<AlertReason> most_urgent_reason() const;
  [[nodiscard]] DriveCommand fuse(double t, const Pose2& robot);

  const Apartment* apt_;
  BrainSettings settings_;
  automaton::Automaton automaton_;
  automaton::Fusion fusion_;
  std::vector<std::size_t> obs_;
  std::vector<std::size_t> states_;
  std::vector<std::size_t> need_inputs_;  ///< ResidentNeedsHelp's inputs, as observation indices
  FloorPlan nav_;
  FloorPlan::Field to_caregiver_;
  FloorPlan::Field to_dock_;
  std::vector<FloorPlan::Field> to_patrol_;
  std::optional<FloorPlan::Field> to_resident_;
  double resident_field_time_ = -1e9;
  std::size_t patrol_next_ = 0;

  // Symptom memory.
  std::vector<Fix> recent_;  ///< the last few fixes (median height)
  double last_fix_time_ = -1e9;
  Vec3 position_ = Vec3::Zero();
  double floor_since_ = -1;
  double zone_since_ = -1;
  std::string zone_;
  Vec2 still_anchor_ = Vec2::Zero();
  double still_since_ = 0;
  bool have_position_ = false;
  bool on_rest_ = false;  ///< the last position is over rest furniture
  bool usual_ = false;    ///< … or near a usual place of the resident

  Alert alert_;
  std::uint32_t next_id_ = 1;
  double next_think_ = 0;
};

}  // namespace ethoarena::homecare
