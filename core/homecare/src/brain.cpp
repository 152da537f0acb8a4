#include "ethoarena/homecare/brain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "ethoarena/automaton/model_file.hpp"

namespace ethoarena::homecare {
namespace {

enum Obs : std::size_t { kTimeOnFloor, kTimeInZone, kInactivity, kNight, kAck, kFixAge, kObsCount };
enum St : std::size_t { kNeed, kUrgency, kGoResident, kGoCaregiver, kPatrol, kRest, kStCount };

constexpr double kNavRadius = 0.30;    ///< the robot's planning clearance [m]
constexpr double kResidentStop = 1.0;  ///< the robot stays this far from the resident [m]
constexpr double kCaregiverStop = 0.7;
constexpr double kPatrolReached = 0.5;
constexpr double kSlow = 0.8;      ///< slows down within this of a stop [m]
constexpr double kTurnGain = 2.5;  ///< ω = gain · heading error

double arrive(double dist, double stop) {
  if (!std::isfinite(dist)) return 0;
  return std::clamp((dist - stop) / kSlow, 0.0, 1.0);
}

}  // namespace

const std::vector<std::string>& observation_names() {
  static const std::vector<std::string> names = {
      "TimeOnFloor", "TimeInForbiddenZone", "UnusualInactivity", "Night", "Acknowledged", "FixAge"};
  return names;
}

const std::vector<std::string>& required_states() {
  static const std::vector<std::string> names = {
      "ResidentNeedsHelp", "AlertUrgency", "GoToResident", "GoToCaregiver", "Patrol", "Rest"};
  return names;
}

Brain::Brain(const Apartment& apartment, BrainSettings settings)
    : apt_(&apartment),
      settings_(settings),
      nav_(apartment, kNavRadius, true),
      to_caregiver_(nav_.field_to(apartment.place(apartment.caregiver_place).at)),
      to_dock_(nav_.field_to(apartment.place(apartment.dock_place).at)) {
  for (const auto& p : apartment.patrol)
    to_patrol_.push_back(nav_.field_to(apartment.place(p).at));
}

Brain Brain::load(const std::filesystem::path& model_file, const Apartment& apartment,
                  BrainSettings settings) {
  Brain b(apartment, settings);
  auto& a = b.automaton_;
  for (const auto& n : observation_names())
    b.obs_.push_back(a.add_input(n));
  automaton::install(automaton::read_model_file(model_file), a);
  for (const auto& n : required_states()) {
    const auto& names = a.state_names();
    if (std::find(names.begin(), names.end(), n) == names.end()) {
      throw Error(ErrorCategory::kValidation, SourceLocation{model_file.string(), 0, 0},
                  fmt::format("model lacks state '{}'", n));
    }
    b.states_.push_back(a.state_index(n));
  }
  a.compile();
  // ResidentNeedsHelp read per reason (Brain::need_for) needs each of its inputs as an observation.
  const auto& need = a.transition(b.states_[kNeed]);
  const auto& obs = observation_names();
  for (const auto& in : need.inputs()) {
    const auto o = std::find(obs.begin(), obs.end(), in.name);
    if (o == obs.end()) {
      throw Error(ErrorCategory::kValidation, in.where,
                  fmt::format("{} may read observations only, not '{}'", need.source(), in.name));
    }
    b.need_inputs_.push_back(static_cast<std::size_t>(o - obs.begin()));
  }
  return b;
}

void Brain::acknowledge(std::uint32_t id) {
  if (id != 0 && id == alert_.id && alert_.level != AlertLevel::kNone) alert_.acknowledged = true;
}

void Brain::evaluate_symptoms(double t, const std::optional<Fix>& fix) {
  if (fix) {
    if (recent_.size() == 5) recent_.erase(recent_.begin());
    recent_.push_back(*fix);
    // Median height of the last fixes: one bad height does not put anyone on the floor.
    std::array<double, 5> z{};
    std::size_t n = 0;
    for (const auto& f : recent_)
      if (t - f.time <= 1.0) z[n++] = f.position.z();
    std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(n / 2),
                     z.begin() + static_cast<std::ptrdiff_t>(n));
    position_ = {fix->position.x(), fix->position.y(), z[n / 2]};
    last_fix_time_ = t;
    have_position_ = true;
    // What depends on the position alone (computed once per fix, not per step).
    const Vec2 xy = position_.head<2>();
    on_rest_ = apt_->rest_furniture_at(xy) != nullptr;
    usual_ = on_rest_ || apt_->distance_to_nearest_place(xy) <= settings_.usual_radius;
  }
  const double age = t - last_fix_time_;
  double on_floor_s = 0, zone_s = 0, inactive_min = 0;
  if (have_position_ && age <= settings_.fix_hold) {
    const Vec2 xy = position_.head<2>();
    const bool on_floor = position_.z() < settings_.floor_level && !on_rest_;
    if (!on_floor)
      floor_since_ = -1;
    else if (floor_since_ < 0)
      floor_since_ = t;
    const ForbiddenZone* z = apt_->forbidden_at(xy, t);
    if (!z) {
      zone_since_ = -1;
      zone_.clear();
    } else if (zone_since_ < 0) {
      zone_since_ = t;
      zone_ = z->name;
    }
    if ((xy - still_anchor_).norm() > settings_.still_radius) {
      still_anchor_ = xy;
      still_since_ = t;
    }
    on_floor_s = floor_since_ < 0 ? 0 : t - floor_since_;
    zone_s = zone_since_ < 0 ? 0 : t - zone_since_;
    inactive_min = usual_ ? 0 : (t - still_since_) / 60;
  } else {
    floor_since_ = zone_since_ = -1;
  }
  auto& a = automaton_;
  a.set_input(obs_[kTimeOnFloor], on_floor_s);
  a.set_input(obs_[kTimeInZone], zone_s);
  a.set_input(obs_[kInactivity], inactive_min);
  a.set_input(obs_[kNight], apt_->night.contains(time_of_day(t)) ? 1 : 0);
  a.set_input(obs_[kAck], alert_.acknowledged && alert_.level != AlertLevel::kNone ? 1 : 0);
  a.set_input(obs_[kFixAge], std::min(age, 1e6));
}

double Brain::need_for(AlertReason reason) const {
  const auto own = [](AlertReason r) -> std::size_t {
    switch (r) {
      case AlertReason::kLyingOnFloor:
        return kTimeOnFloor;
      case AlertReason::kForbiddenZone:
        return kTimeInZone;
      case AlertReason::kInactivity:
        return kInactivity;
    }
    return kObsCount;
  };
  std::vector<double> x(need_inputs_.size());
  for (std::size_t i = 0; i < need_inputs_.size(); ++i) {
    const std::size_t o = need_inputs_[i];
    const bool other_reason = o == kTimeOnFloor || o == kTimeInZone || o == kInactivity;
    x[i] = other_reason && o != own(reason) ? 0.0 : automaton_.input(obs_[o]);
  }
  const double y = automaton_.transition(states_[kNeed]).evaluate(x);
  return std::isfinite(y) ? y : 0.0;
}

std::optional<AlertReason> Brain::most_urgent_reason() const {
  for (const auto r :
       {AlertReason::kLyingOnFloor, AlertReason::kForbiddenZone, AlertReason::kInactivity})
    if (need_for(r) >= settings_.raise_need) return r;
  return std::nullopt;
}

void Brain::update_alert(double t, bool& changed) {
  const double need = automaton_.state(states_[kNeed]);
  const double urgency = automaton_.state(states_[kUrgency]);
  const bool open = alert_.id != 0 && alert_.level != AlertLevel::kNone;
  alert_.time = t;
  if (!open) {
    if (need < settings_.raise_need) return;
    Alert a;
    a.id = next_id_++;
    a.raised = t;
    a.time = t;
    a.level = AlertLevel::kNotify;
    // The most urgent reason that alone needs help; else (only their sum does) the first present.
    const double floor_s = automaton_.input(obs_[kTimeOnFloor]);
    const double zone_s = automaton_.input(obs_[kTimeInZone]);
    a.reason = most_urgent_reason().value_or(floor_s > 0  ? AlertReason::kLyingOnFloor
                                             : zone_s > 0 ? AlertReason::kForbiddenZone
                                                          : AlertReason::kInactivity);
    a.zone = a.reason == AlertReason::kForbiddenZone ? zone_ : std::string();
    a.where = position_.head<2>();
    a.room = apt_->room_name(a.where);
    alert_ = std::move(a);
    changed = true;
    return;
  }
  if (need < settings_.clear_need) {
    alert_.level = AlertLevel::kNone;
    changed = true;
    return;
  }
  // A more urgent condition (a fall in the forbidden zone whose alert is open) supersedes the open
  // alert: it closes now, and the next think raises the new one, unacknowledged, so that it
  // escalates and calls the caregiver again.
  if (const auto r = most_urgent_reason(); r && *r < alert_.reason) {
    alert_.level = AlertLevel::kNone;
    changed = true;
    return;
  }
  AlertLevel level = AlertLevel::kNotify;
  if (urgency >= settings_.sound_urgency) level = AlertLevel::kSound;
  if (urgency >= settings_.deliver_urgency) level = AlertLevel::kDeliver;
  if (level > alert_.level) {
    alert_.level = level;
    changed = true;
  }
}

DriveCommand Brain::fuse(double t, const Pose2& robot) {
  (void)t;
  const Vec2 at = robot.position();
  std::vector<automaton::MovementProposal> props;
  auto propose = [&](const FloorPlan::Field& field, double stop, double weight) {
    if (weight < fusion_.settings().min_weight) return;
    const double f = arrive(field.distance(at), stop);
    // Arrived: a "stay here" proposal (direction 0) that damps the others.
    props.push_back({f > 0 ? Vec2(field.direction(at) * f) : Vec2::Zero(), weight, 0});
  };
  const double go_res = automaton_.state(states_[kGoResident]);
  if (have_position_ && go_res >= fusion_.settings().min_weight) {
    const Vec2 r = position_.head<2>();
    if (!to_resident_ ||
        ((to_resident_->goal() - r).norm() > 0.5 && t - resident_field_time_ >= 2)) {
      to_resident_ = nav_.field_to(r);
      resident_field_time_ = t;
    }
    propose(*to_resident_, kResidentStop, go_res);
  }
  propose(to_caregiver_, kCaregiverStop, automaton_.state(states_[kGoCaregiver]));
  if (!to_patrol_.empty()) {
    const double patrol = automaton_.state(states_[kPatrol]);
    if (patrol >= fusion_.settings().min_weight &&
        to_patrol_[patrol_next_].distance(at) < kPatrolReached)
      patrol_next_ = (patrol_next_ + 1) % to_patrol_.size();
    propose(to_patrol_[patrol_next_], 0.2, patrol);
  }
  propose(to_dock_, 0.05, automaton_.state(states_[kRest]));
  const Vec2 d = fusion_.fuse_movement(props);
  if (d.norm() < 0.03) return {};
  const double heading = std::atan2(d.y(), d.x());
  const double err = DiffDrive::wrap(heading - robot.theta);
  const PioneerLimits lim;
  return {d.norm() * lim.max_speed * std::max(0.0, std::cos(err)), kTurnGain * err};
}

BrainOutput Brain::step(double t, const std::optional<Fix>& fix, const Pose2& robot, double dt) {
  evaluate_symptoms(t, fix);
  BrainOutput out;
  const double period = 1.0 / settings_.think_hz;
  if (t >= next_think_ - 1e-6) {
    automaton_.step(std::max(dt, period));
    update_alert(t, out.alert_changed);
    next_think_ = std::max(next_think_ + period, t + period * 0.5);
  }
  out.alert = alert_;
  out.drive = fuse(t, robot);
  out.device = express(alert_, t, automaton_.input(obs_[kNight]) > 0.5);
  return out;
}

}  // namespace ethoarena::homecare
