#pragma once
/// @file
/// The simulated resident: lives the day routine (scene file) with the seed's variation, walks
/// between places along the floor plan, sits, lies in bed, gets up at night for the bathroom,
/// bends down now and then (a short, normal dip of the neck tag) — and has the scripted incidents.
/// It is the ground truth: where the neck tag really is and which incident is going on. The
/// monitoring system never reads it; it sees only the ultrasonic ranges to the tag.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/common/random.hpp"
#include "ethoarena/homecare/apartment.hpp"
#include "ethoarena/homecare/floor_plan.hpp"
#include "ethoarena/homecare/incident.hpp"
#include "ethoarena/homecare/routine.hpp"

namespace ethoarena::homecare {

/// Neck-tag heights above the floor [m] per posture (furniture tops are added for sit / lie).
struct TagHeights {
  double stand = 1.42;
  double sit = 0.58;   ///< above the seat
  double lie = 0.12;   ///< above the surface lain on
  double bend = 0.72;  ///< bending down to pick something up (absolute)
};

/// What happened to one scripted incident (ground truth).
struct IncidentRecord {
  IncidentSpec spec;
  double start =
      -1;  ///< when the condition began (the fall, the zone entry, standing still); -1 = never
  double end =
      -1;  ///< when it was over (helped, or it ended by itself); -1 = still going at the end
  bool helped = false;
  std::string room;
  std::string zone;  ///< kWander: the zone entered
  Vec2 at = Vec2::Zero();
};

struct ResidentState {
  Vec3 tag = Vec3::Zero();  ///< true neck-tag position
  bool walking = false;
  Posture posture = Posture::kStand;
  int incident = -1;  ///< index into incidents() while one is going on
  std::string doing;  ///< a short label ("sofa sit", "walk", "fall", …)
};

class Resident {
 public:
  Resident(const Apartment& apartment, const Routine& routine, std::vector<IncidentSpec> incidents,
           std::uint64_t seed);

  /// Advances to `t + dt`.
  void step(double t, double dt);
  [[nodiscard]] const ResidentState& state() const noexcept { return state_; }
  [[nodiscard]] const std::vector<IncidentRecord>& incidents() const noexcept { return records_; }
  /// A live incident (an operator's command): joins the script at `spec.time` (not before the
  /// current time), after the incidents already due; begins when the one going on is over.
  void add_incident(IncidentSpec spec);
  /// The caregiver has arrived: the incident going on (if any) is over; the resident recovers.
  void help(double t);
  /// The resident's floor position.
  [[nodiscard]] Vec2 position() const { return pos_; }

 private:
  struct Task {
    Vec2 goal = Vec2::Zero();
    Posture posture = Posture::kStand;
    double surface = 0;  ///< furniture height under the goal (for sit / lie)
    std::string label;
    long id = -1;  ///< identity: a new id starts a new walk
  };
  void plan_day(int day);
  [[nodiscard]] Task desired(double t);
  /// The identity of desired(t), cheaply (no strings): the task only changes when it does.
  [[nodiscard]] long desired_id(double t) const;
  void start_walk(const Vec2& goal);
  void move(double dt);
  [[nodiscard]] Task at_place(const std::string& place, Posture p, std::string label,
                              long id) const;
  [[nodiscard]] Vec2 unusual_spot();
  [[nodiscard]] Vec2 random_place();

  const Apartment& apt_;
  const Routine& routine_;
  FloorPlan plan_;
  Random rng_;
  TagHeights heights_;
  double speed_ = 0.6;
  struct Planned {
    double start, end;
    std::string place;
    Posture posture;
    long id;
  };
  std::vector<Planned> day_;     ///< today's activities (end = next start) and events
  std::vector<Planned> events_;  ///< today's occasional events
  int planned_day_ = -1;
  std::vector<IncidentRecord> records_;
  std::size_t next_incident_ = 0;
  int active_ = -1;
  double incident_phase_start_ = 0;
  Vec2 incident_spot_ = Vec2::Zero();
  double recover_until_ = -1;

  Task task_;
  std::vector<Vec2> path_;
  std::size_t waypoint_ = 0;
  Vec2 pos_ = Vec2::Zero();
  double z_ = 1.42;
  double bend_until_ = -1;
  double next_bend_check_ = 0;
  Vec2 fidget_ = Vec2::Zero();
  double wander_pause_until_ = -1;
  Vec2 walk_goal_ = Vec2::Zero();
  ResidentState state_;
  double time_ = 0;
};

}  // namespace ethoarena::homecare
