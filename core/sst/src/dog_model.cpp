#include "ethoarena/sst/dog_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include "ethoarena/automaton/five_transition.hpp"
#include "ethoarena/automaton/fusion.hpp"
#include "ethoarena/automaton/model_file.hpp"
#include "ethoarena/common/staged_output.hpp"

namespace ethoarena::sst {
namespace {

// Observation indices (order of observation_names()).
enum Obs : std::size_t {
  kOir,
  kSir,
  kDdo,
  kDds,
  kDdd,
  kDdt,
  kOgo,
  kSgo,
  kOen,
  kSen,
  kOsg,
  kSsg,
  kOpt,
  kSpt,
  kHold,
  kTmv,
  kUnk,
  kAlone,
  kObsCount
};
// State indices (order of required_states()).
enum St : std::size_t {
  kMiss,
  kAnx,
  kExplore,
  kDoor,
  kGreetO,
  kGoO,
  kGreetS,
  kGoS,
  kFollowS,
  kPlayO,
  kPlayS,
  kToy,
  kCircles,
  kPassive,
  kPetting,
  kStCount
};

constexpr double kFar = 8.0;           ///< distance reported for a person who is not in the room
constexpr double kEnteredWindow = 30;  ///< "just entered" fades out over this many seconds
constexpr double kCell = 0.5;          ///< exploration memory grid [m]

double angle_of(const Vec2& v) {
  return std::atan2(v.y(), v.x());
}

/// Arrive behaviour: full speed far away, slowing within `slow` metres, zero within `stop`.
Vec2 arrive(const Vec2& from, const Vec2& to, double stop, double slow = 1.0) {
  const Vec2 d = to - from;
  const double n = d.norm();
  if (n <= stop || n < 1e-9) return Vec2::Zero();
  return d / n * std::min(1.0, (n - stop) / slow);
}

}  // namespace

const std::vector<std::string>& observation_names() {
  static const std::vector<std::string> names = {
      "OwnerInTheRoom",    "StrangerInTheRoom",   "OwnerToDogDistance", "StrangerToDogDistance",
      "DogToDoorDistance", "DogToToyDistance",    "OwnerGoingOutside",  "StrangerGoingOutside",
      "OwnerJustEntered",  "StrangerJustEntered", "OwnerStartsGame",    "StrangerStartsGame",
      "OwnerPetting",      "StrangerPetting",     "DogHoldsToy",        "ToyMoving",
      "ThePlaceIsUnknown", "DogIsAlone"};
  return names;
}

const std::vector<std::string>& factor_names() {
  static const std::vector<std::string> names = {"Anxiety", "Acceptance", "Attachment"};
  return names;
}

const std::vector<std::string>& required_states() {
  static const std::vector<std::string> names = {
      "DogMissTheOwner",    "DogAnxietyLevel",      "DogExploresTheRoom",      "DogGoesToDoor",
      "DogGreetsOwner",     "DogGoesToOwner",       "DogGreetsStranger",       "DogGoesToStranger",
      "DogFollowsStranger", "DogPlayMoodWithOwner", "DogPlayMoodWithStranger", "DogGoesToToy",
      "DogRunsInCircles",   "DogPassivity",         "DogAcceptsPetting"};
  return names;
}

DogModel DogModel::load(const std::filesystem::path& model_file, const Profile& profile,
                        std::uint64_t seed, const Room& room, const Individual& individual) {
  profile.validate();
  DogModel m(room, seed);
  m.profile_ = profile;
  m.individual_ = individual;
  const std::string file = model_file.string();
  const auto dir = model_file.parent_path();
  auto& a = m.automaton_;
  for (const auto& n : observation_names())
    m.obs_.push_back(a.add_input(n));
  std::vector<std::size_t> factor_inputs;
  for (const auto& n : factor_names())
    factor_inputs.push_back(a.add_input(n));

  automaton::ModelFile model = automaton::read_model_file(model_file, {"secondary"});
  for (const auto& st : model.extra) {
    const auto& w = st.words;
    if (w.size() != 3)
      throw Error(ErrorCategory::kParse, st.where, "expected 'secondary <Name> <rule base file>'");
    auto rule = automaton::load_five_transition(dir / w[2]);
    for (const auto& ref : rule->inputs()) {
      if (std::find(factor_names().begin(), factor_names().end(), ref.name) ==
          factor_names().end()) {
        throw Error(ErrorCategory::kValidation, ref.where,
                    fmt::format("secondary rule base refers to unknown variable '{}' (expected "
                                "Anxiety, Acceptance or Attachment)",
                                ref.name));
      }
    }
    m.secondary_names_.push_back(w[1]);
    m.secondary_rules_.push_back(std::move(rule));
    m.secondary_inputs_.push_back(a.add_input(w[1]));
  }
  for (auto& s : model.states) {
    // The individual: satiety states (DogSatedWith…) fill more slowly for a longer interest span;
    // every behaviour component reacts faster or slower; the hidden moods keep the model's pace.
    if (s.spec.name.starts_with("DogSatedWith")) {
      s.spec.speed /= individual.interest_span;
    } else if (s.spec.name != "DogMissTheOwner" && s.spec.name != "DogAnxietyLevel") {
      s.spec.speed *= individual.reaction;
    }
  }
  automaton::install(std::move(model), a);
  for (const auto& n : required_states()) {
    const auto& names = a.state_names();
    if (std::find(names.begin(), names.end(), n) == names.end()) {
      throw Error(ErrorCategory::kValidation, SourceLocation{file, 0, 0},
                  fmt::format("model lacks behaviour component '{}'", n));
    }
    m.states_.push_back(a.state_index(n));
  }
  a.compile();
  const int cols = static_cast<int>(std::ceil(room.width / kCell));
  const int rows = static_cast<int>(std::ceil(room.depth / kCell));
  m.visited_.assign(static_cast<std::size_t>(cols * rows), false);
  m.set_profile(profile);
  return m;
}

void DogModel::set_profile(const Profile& profile) {
  profile.validate();
  profile_ = profile;
  const std::array<double, 3> f = {profile.anxiety, profile.acceptance, profile.attachment};
  for (std::size_t i = 0; i < 3; ++i)
    automaton_.set_input(automaton_.input_index(factor_names()[i]), f[i]);
  for (std::size_t k = 0; k < secondary_rules_.size(); ++k) {
    const auto& rule = *secondary_rules_[k];
    std::vector<double> x;
    for (const auto& ref : rule.inputs()) {
      x.push_back(ref.name == "Anxiety" ? f[0] : ref.name == "Acceptance" ? f[1] : f[2]);
    }
    const double y = rule.evaluate(x);
    const double v = std::isfinite(y) ? y * individual_.base_rate_of(k) : 0.0;
    automaton_.set_input(secondary_inputs_[k], std::clamp(v, 0.0, 1.0));
  }
}

std::vector<double> DogModel::secondary_values() const {
  std::vector<double> v;
  for (const auto i : secondary_inputs_)
    v.push_back(automaton_.input(i));
  return v;
}

void DogModel::evaluate_symptoms(const Snapshot& view, double dt) {
  (void)dt;
  auto set = [&](Obs o, double v) { automaton_.set_input(obs_[o], v); };
  const Vec2 dog = view.dog.position;
  const double t = view.time;
  for (int h = 0; h < kHumanCount; ++h) {
    const HumanView& hv = view.humans[h];
    // Whoever is already in the room at the first look has not just entered.
    if (hv.in_room && !was_in_[h] && !first_look_) entered_at_[h] = t;
    was_in_[h] = hv.in_room;
  }
  first_look_ = false;
  // A throw is seen as the toy leaving a person's hand at speed.
  if (view.toy.holder == ToyHolder::kNone && last_holder_ != ToyHolder::kNone &&
      last_holder_ != ToyHolder::kDog) {
    threw_at_[last_holder_ == ToyHolder::kOwner ? 0 : 1] = t;
  }
  last_holder_ = view.toy.holder;

  const std::array<Obs, 2> in_obs{kOir, kSir}, dist_obs{kDdo, kDds}, going_obs{kOgo, kSgo},
      entered_obs{kOen, kSen}, game_obs{kOsg, kSsg}, pet_obs{kOpt, kSpt};
  for (int h = 0; h < kHumanCount; ++h) {
    const HumanView& hv = view.humans[h];
    set(in_obs[h], hv.in_room ? 1.0 : 0.0);
    set(dist_obs[h], hv.in_room ? (hv.position - dog).norm() : kFar);
    const Vec2 to_door = room_.door_outside() - hv.position;
    const bool going = hv.in_room && hv.velocity.norm() > 0.3 && to_door.norm() < 3.5 &&
                       hv.velocity.normalized().dot(to_door.normalized()) > 0.7;
    set(going_obs[h], going ? 1.0 : 0.0);
    set(entered_obs[h],
        hv.in_room ? std::max(0.0, 1.0 - (t - entered_at_[h]) / kEnteredWindow) : 0.0);
    const bool game =
        hv.in_room && (hv.activity == HumanActivity::kInvitePlay || t - threw_at_[h] < 5.0);
    set(game_obs[h], game ? 1.0 : 0.0);
    set(pet_obs[h], hv.in_room && hv.activity == HumanActivity::kPetting ? 1.0 : 0.0);
  }
  set(kDdd, (room_.door_inside() - dog).norm());
  set(kDdt, (view.toy.position - dog).norm());
  set(kHold, view.toy.holder == ToyHolder::kDog ? 1.0 : 0.0);
  set(kTmv, view.toy.holder == ToyHolder::kNone && view.toy.velocity.norm() > 0.3 ? 1.0 : 0.0);
  set(kAlone, !view.humans[0].in_room && !view.humans[1].in_room ? 1.0 : 0.0);
  // Familiarity: the share of the room the dog has been in (cells of kCell), saturating at 60 %.
  const int cols = static_cast<int>(std::ceil(room_.width / kCell));
  const int cx = std::clamp(static_cast<int>(dog.x() / kCell), 0, cols - 1);
  const int cy = std::clamp(static_cast<int>(dog.y() / kCell), 0,
                            static_cast<int>(visited_.size()) / cols - 1);
  visited_[static_cast<std::size_t>(cy * cols + cx)] = true;
  const double seen = static_cast<double>(std::count(visited_.begin(), visited_.end(), true));
  set(kUnk, std::clamp(1.0 - seen / (0.6 * static_cast<double>(visited_.size())), 0.0, 1.0));
}

Vec2 DogModel::wander_target(const Snapshot& view, double dt) {
  wander_age_ += dt;
  const Vec2 dog = view.dog.position;
  const bool arrived = (wander_ - dog).norm() < 0.4;
  if (door_visit_ && arrived) door_dwell_ += dt;
  const bool done = door_visit_ ? door_dwell_ >= individual_.door_dwell_s ||
                                      wander_age_ > individual_.door_dwell_s + 12.0
                                : wander_age_ > individual_.wander_s || arrived;
  if (done) {
    wander_age_ = 0;
    door_dwell_ = 0;
    // Now and then the dog checks the door, where people come and go (sounds and smells from
    // outside), the more often the more uneasy it is (the door is the way out); else it prefers
    // places not yet visited: best of a few random candidates.
    const double uneasy = automaton_.state(states_[kAnx]);
    door_visit_ = !door_visit_ && rng_.uniform() < individual_.door_interest * (0.4 + 2.0 * uneasy);
    if (door_visit_) {
      wander_ = room_.door_inside();
      return wander_;
    }
    const int cols = static_cast<int>(std::ceil(room_.width / kCell));
    double best = -1;
    for (int k = 0; k < 6; ++k) {
      const Vec2 c{rng_.uniform(0.5, room_.width - 0.5), rng_.uniform(0.5, room_.depth - 0.5)};
      const int cx = std::clamp(static_cast<int>(c.x() / kCell), 0, cols - 1);
      const int cy = std::clamp(static_cast<int>(c.y() / kCell), 0,
                                static_cast<int>(visited_.size()) / cols - 1);
      const double score = (visited_[static_cast<std::size_t>(cy * cols + cx)] ? 0.0 : 2.0) +
                           std::min(2.0, (c - dog).norm()) + rng_.uniform();
      if (score > best) {
        best = score;
        wander_ = c;
      }
    }
  }
  return wander_;
}

DogCommand DogModel::fuse(const Snapshot& view, double dt) {
  const auto s = [&](St k) { return automaton_.state(states_[k]); };
  const Vec2 dog = view.dog.position;
  const HumanView& owner = view.human(Role::kOwner);
  const HumanView& stranger = view.human(Role::kStranger);
  const bool holding = view.toy.holder == ToyHolder::kDog;
  const bool toy_free = view.toy.holder == ToyHolder::kNone;
  const double contact = individual_.personal_distance;  // where the dog stops before a person

  struct Named {
    automaton::MovementProposal p;
    std::optional<Vec2> look_at;
  };
  std::vector<Named> props;
  auto propose = [&](Vec2 dir, double w, int group, std::optional<Vec2> look) {
    props.push_back({{dir, w, group}, look});
  };
  // A door visit belongs to exploring: when something else takes over (a game, a person), it ends.
  if (door_visit_ && s(kExplore) < 0.1) {
    door_visit_ = false;
    door_dwell_ = 0;
    wander_age_ = 1e9;
  }
  const Vec2 wander = wander_target(view, dt);
  propose(0.6 * arrive(dog, wander, 0.0, 0.5), s(kExplore), 0,
          door_visit_ && (wander - dog).norm() < 0.8 ? std::optional(room_.door_outside())
                                                     : std::nullopt);
  propose(arrive(dog, room_.door_inside(), 0.1, 0.8), s(kDoor), 0, room_.door_outside());
  if (owner.in_room) {
    propose(arrive(dog, owner.position, contact, 0.6), s(kGoO), 0, owner.position);
  }
  if (stranger.in_room) {
    propose(arrive(dog, stranger.position, contact, 0.6), std::max(s(kGoS), s(kFollowS)), 0,
            stranger.position);
  }
  if (toy_free && !holding) {
    propose(arrive(dog, view.toy.position, 0.0, 0.3), s(kToy), 0, view.toy.position);
  }
  // Bring the toy to the preferred play partner.
  const bool to_owner = owner.in_room && (s(kPlayO) >= s(kPlayS) || !stranger.in_room);
  const HumanView& partner = to_owner ? owner : stranger;
  if (holding) {
    if (partner.in_room) {
      propose(arrive(dog, partner.position, contact + 0.1, 0.6), to_owner ? s(kPlayO) : s(kPlayS),
              0, partner.position);
    }
  }
  // Running in circles around a point fixed when the behaviour starts.
  if (s(kCircles) > 0.2 && !circling_) {
    circling_ = true;
    circle_centre_ =
        dog + 0.7 * Vec2(std::cos(view.dog.heading + 1.5708), std::sin(view.dog.heading + 1.5708));
    circle_centre_.x() = std::clamp(circle_centre_.x(), 1.0, room_.width - 1.0);
    circle_centre_.y() = std::clamp(circle_centre_.y(), 1.0, room_.depth - 1.0);
  } else if (s(kCircles) < 0.1) {
    circling_ = false;
  }
  if (circling_) {
    const Vec2 r = dog - circle_centre_;
    const Vec2 tangent = Vec2(-r.y(), r.x()).normalized();
    const Vec2 radial = (0.7 - r.norm()) * r.normalized();
    // Own group: circling near the door or a person is not a competing goal, it is how the dog
    // moves.
    propose((tangent + radial).normalized(), s(kCircles), 1, std::nullopt);
  }
  // Accepting petting: approach the person who offers it, then stay still.
  for (const HumanView* h : {&owner, &stranger}) {
    if (h->in_room && h->activity == HumanActivity::kPetting) {
      const double d = (h->position - dog).norm();
      const bool reached = d <= contact + 0.15;
      propose(reached ? Vec2::Zero() : arrive(dog, h->position, contact, 0.6), s(kPetting),
              reached ? -1 : 0, h->position);
    }
  }
  // Running in circles and lying still exclude each other: agitation wins over withdrawal.
  propose(Vec2::Zero(), s(kPassive) * (1.0 - s(kCircles)), -1, std::nullopt);

  // Running in circles overrides the goal-directed components (an agitated dog does not settle at a
  // goal) the same way it overrides lying still.
  std::vector<automaton::MovementProposal> plain;
  for (auto& n : props) {
    if (n.p.group == 0) n.p.weight *= 1.0 - 0.8 * s(kCircles);
    plain.push_back(n.p);
  }
  const automaton::Fusion fusion({.sharpness = 2.0, .min_weight = 0.03, .max_speed = 1.0});
  const Vec2 v = fusion.fuse_movement(plain);
  const auto w = fusion.resolved_weights(plain);

  DogCommand cmd;
  constexpr double kMaxSpeed = 1.8;
  cmd.velocity = kMaxSpeed * individual_.speed * v;
  // Head: towards the target of the strongest component that has one, else along the motion.
  double best = 0.05;
  std::optional<Vec2> look;
  for (std::size_t i = 0; i < props.size(); ++i) {
    if (props[i].look_at && w[i] > best) {
      best = w[i];
      look = props[i].look_at;
    }
  }
  if (look)
    gaze_ = angle_of(*look - dog);
  else if (v.norm() > 0.1)
    gaze_ = angle_of(v);
  else if (owner.in_room)
    gaze_ = angle_of(owner.position - dog);  // idle: a dog keeps an eye on its owner
  else if (stranger.in_room)
    gaze_ = angle_of(stranger.position - dog);
  cmd.gaze = gaze_;
  // Tail: wagging with greeting, play and being petted; tucked with anxiety.
  const double wag =
      std::max({s(kGreetO), s(kGreetS), 0.7 * s(kPlayO), 0.7 * s(kPlayS), 0.45 * s(kPetting)});
  cmd.tail_rate = 3.5 * wag;
  cmd.tail_length = std::clamp(0.9 - 0.7 * s(kAnx) + individual_.tail_carriage, 0.1, 1.0);
  // Toy: pick up when going for it and within reach, drop when with the partner or bored.
  // After dropping the toy the dog leaves it for the person to throw (no pick-up for a while).
  drop_cooldown_ = std::max(0.0, drop_cooldown_ - dt);
  if (!holding && toy_free && drop_cooldown_ <= 0.0 && s(kToy) > 0.35 &&
      (view.toy.position - dog).norm() < 0.6) {
    cmd.toy = ToyAction::kPick;
  } else if (holding) {
    const double play = std::max(s(kPlayO), s(kPlayS));
    // Dropped at the partner it was brought to (not at whoever happens to be close: a dog playing
    // with the stranger does not hand the toy to the owner it passes).
    const bool at_partner = partner.in_room && (partner.position - dog).norm() < contact + 0.35;
    if (at_partner || play < 0.2) {
      cmd.toy = ToyAction::kDrop;
      drop_cooldown_ = 4.0;
    }
  }
  return cmd;
}

DogCommand DogModel::step(const Snapshot& view, double dt) {
  evaluate_symptoms(view, dt);
  automaton_.step(dt);
  time_ += dt;
  return fuse(view, dt);
}

std::vector<std::string> DogModel::rule_base_files() const {
  std::vector<std::string> files;
  for (const auto& rule : secondary_rules_)
    files.push_back(rule->source());
  for (std::size_t i = 0; i < automaton_.state_names().size(); ++i)
    files.push_back(automaton_.transition(i).source());
  return files;
}

}  // namespace ethoarena::sst
