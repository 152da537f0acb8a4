#include "ethoarena/sst/world.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "ethoarena/physics/bullet_world.hpp"
#include "ethoarena/sst/random.hpp"

namespace ethoarena::sst {
namespace {

enum CollisionGroup : int {
  kWall = 1,
  kBarrier = 2,
  kChair = 4,
  kDog = 8,
  kHuman = 16,
  kToy = 32,
};
constexpr int kDogMask = kWall | kBarrier | kChair | kHuman;
constexpr int kHumanMask = kWall | kDog | kHuman;
constexpr int kToyMask = kWall | kBarrier | kChair;

btVector3 to_bt(const Vec2& p, double height = 0.5) {
  return {btScalar(p.x()), btScalar(height), btScalar(p.y())};
}
Vec2 from_bt(const btVector3& v) {
  return {v.x(), v.z()};
}

double wrap_angle(double a) {
  a = std::fmod(a + std::numbers::pi, 2 * std::numbers::pi);
  if (a < 0) a += 2 * std::numbers::pi;
  return a - std::numbers::pi;
}
double turn_towards(double from, double to, double max_step) {
  const double d = wrap_angle(to - from);
  return wrap_angle(from + std::clamp(d, -max_step, max_step));
}
Vec2 limit_change(const Vec2& current, const Vec2& target, double max_delta) {
  Vec2 d = target - current;
  const double n = d.norm();
  if (n > max_delta) d *= max_delta / n;
  return current + d;
}
Vec2 clamp_norm(Vec2 v, double max) {
  const double n = v.norm();
  if (n > max) v *= max / n;
  return v;
}

}  // namespace

const char* to_string(HumanActivity a) noexcept {
  switch (a) {
    case HumanActivity::kNone:
      return "none";
    case HumanActivity::kPassive:
      return "passive";
    case HumanActivity::kInvitePlay:
      return "invite_play";
    case HumanActivity::kPetting:
      return "petting";
  }
  return "?";
}

const char* to_string(Body b) noexcept {
  switch (b) {
    case Body::kDog:
      return "dog";
    case Body::kOwner:
      return "owner";
    case Body::kStranger:
      return "stranger";
    case Body::kToy:
      return "toy";
  }
  return "?";
}

const char* to_string(ToyHolder h) noexcept {
  switch (h) {
    case ToyHolder::kNone:
      return "none";
    case ToyHolder::kDog:
      return "dog";
    case ToyHolder::kOwner:
      return "owner";
    case ToyHolder::kStranger:
      return "stranger";
  }
  return "?";
}

struct World::Impl {
  WorldSettings settings;
  physics::BulletWorld physics;  ///< owns the bodies
  btDiscreteDynamicsWorld& world = physics.world();

  btRigidBody* dog = nullptr;  // non-owning views into `physics`
  std::array<btRigidBody*, kHumanCount> humans{};
  btRigidBody* toy = nullptr;

  DogCommand dog_command;
  std::array<HumanCommand, kHumanCount> human_commands{};
  double dog_heading = -std::numbers::pi / 2;
  double dog_gaze = -std::numbers::pi / 2;
  std::array<double, kHumanCount> human_heading{};
  std::array<bool, kHumanCount> sitting{};
  ToyHolder holder = ToyHolder::kNone;
  ToyHolder last_thrower = ToyHolder::kNone;
  bool toy_in_world = true;
  double time = 0.0;
  std::uint64_t steps = 0;

  // Tracked bodies (Intelligent Space): where each one goes during the current step.
  struct Track {
    bool on = false;
    int mask = 0;  ///< collision mask while simulated
    Vec2 from = Vec2::Zero();
    double from_heading = 0.0;
    Vec2 to = Vec2::Zero();
    double to_heading = 0.0;
    Vec2 velocity = Vec2::Zero();
  };
  std::array<Track, kBodyCount> tracks{};
  std::array<double, kBodyCount> masses{};

  explicit Impl(WorldSettings s, std::uint64_t seed) : settings(std::move(s)) {
    const Room& r = settings.room;
    const double w = r.wall;
    // Walls: bottom, left, right, and the top wall in two pieces around the door.
    const double left_piece = r.door_x - r.door_width / 2;
    const double right_piece = r.width - (r.door_x + r.door_width / 2);
    add_box({r.width / 2, -w / 2}, {r.width / 2 + w, w / 2}, kWall, -1);
    add_box({-w / 2, r.depth / 2}, {w / 2, r.depth / 2 + w}, kWall, -1);
    add_box({r.width + w / 2, r.depth / 2}, {w / 2, r.depth / 2 + w}, kWall, -1);
    add_box({left_piece / 2 - w / 2, r.depth + w / 2}, {left_piece / 2 + w / 2, w / 2}, kWall, -1);
    add_box({r.width - right_piece / 2 + w / 2, r.depth + w / 2}, {right_piece / 2 + w / 2, w / 2},
            kWall, -1);
    add_box({r.door_x, r.depth + w / 2}, {r.door_width / 2, w / 2}, kBarrier, kDog | kToy);
    add_box(r.owner_chair, {r.chair_size / 2, r.chair_size / 2}, kChair, kDog | kToy);
    add_box(r.stranger_chair, {r.chair_size / 2, r.chair_size / 2}, kChair, kDog | kToy);

    Random rng(derive_seed(seed, 1));
    const Vec2 jitter_dog{rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)};
    const Vec2 jitter_toy{rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)};
    masses = {20.0, 70.0, 70.0, 0.2};
    dog = add_body(std::make_unique<btCylinderShape>(
                       btVector3(btScalar(r.dog_radius), 0.3f, btScalar(r.dog_radius))),
                   masses[0], r.dog_start + jitter_dog, kDog, kDogMask, 0.0);
    for (int h = 0; h < kHumanCount; ++h) {
      humans[h] =
          add_body(std::make_unique<btCylinderShape>(
                       btVector3(btScalar(r.human_radius), 0.9f, btScalar(r.human_radius))),
                   masses[1 + h], r.outside_rest(static_cast<Role>(h)), kHuman, kHumanMask, 0.0);
    }
    toy = add_body(std::make_unique<btSphereShape>(btScalar(r.toy_radius)), masses[3],
                   r.toy_start + jitter_toy, kToy, kToyMask, settings.toy_damping);
    toy->setRestitution(0.5);
    human_heading = {-std::numbers::pi / 2, -std::numbers::pi / 2};
  }

  void add_box(const Vec2& centre, const Vec2& half, int group, int mask) {
    physics.add_static_box(to_bt(centre), btVector3(btScalar(half.x()), 0.5f, btScalar(half.y())),
                           group, mask == -1 ? 0xFFFF : mask);
  }

  btRigidBody* add_body(std::unique_ptr<btCollisionShape> owned_shape, double mass, const Vec2& at,
                        int group, int mask, double damping) {
    btRigidBody& body =
        physics.add_body(std::move(owned_shape), mass,
                         btTransform(btQuaternion::getIdentity(), to_bt(at)), group, mask, damping);
    body.setLinearFactor(btVector3(1, 0, 1));  // planar
    body.setAngularFactor(btVector3(0, 0, 0));
    return &body;
  }

  static Vec2 position(const btRigidBody* b) { return from_bt(b->getWorldTransform().getOrigin()); }
  static Vec2 velocity(const btRigidBody* b) { return from_bt(b->getLinearVelocity()); }
  static void teleport(btRigidBody* b, const Vec2& p) {
    btTransform t(btQuaternion::getIdentity(), to_bt(p));
    b->setWorldTransform(t);
    b->getMotionState()->setWorldTransform(t);
    b->setLinearVelocity(btVector3(0, 0, 0));
    b->clearForces();
  }

  [[nodiscard]] btRigidBody* body(Body b) const {
    switch (b) {
      case Body::kDog:
        return dog;
      case Body::kOwner:
        return humans[0];
      case Body::kStranger:
        return humans[1];
      case Body::kToy:
        return toy;
    }
    return nullptr;
  }
  [[nodiscard]] double heading(Body b) const {
    if (b == Body::kDog) return dog_heading;
    if (b == Body::kOwner) return human_heading[0];
    if (b == Body::kStranger) return human_heading[1];
    return 0.0;
  }
  [[nodiscard]] bool is_tracked(Body b) const { return tracks[static_cast<int>(b)].on; }
  /// A held toy is in its holder's mouth or hand, not in the physics world.
  [[nodiscard]] bool in_physics(Body b) const { return b != Body::kToy || toy_in_world; }

  void set_tracked(Body b, bool on) {
    Track& t = tracks[static_cast<int>(b)];
    if (t.on == on) return;
    btRigidBody* r = body(b);
    // Bullet caches a body's kind when it is added: take it out, change it, put it back.
    const bool in_world = in_physics(b);
    int group = 0;
    int mask = 0;
    if (in_world) {
      group = r->getBroadphaseHandle()->m_collisionFilterGroup;
      mask = r->getBroadphaseHandle()->m_collisionFilterMask;
      world.removeRigidBody(r);
    } else {
      group = kToy;
      mask = kToyMask;
    }
    const int simulated_mask = on ? mask : t.mask;
    if (on) {
      r->setCollisionFlags(r->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      r->setMassProps(0, btVector3(0, 0, 0));
    } else {
      r->setCollisionFlags(r->getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
      const btScalar mass = btScalar(masses[static_cast<int>(b)]);
      btVector3 inertia(0, 0, 0);
      r->getCollisionShape()->calculateLocalInertia(mass, inertia);
      r->setMassProps(mass, inertia);
      r->updateInertiaTensor();
    }
    r->setLinearVelocity(btVector3(0, 0, 0));
    // The scripted people cannot walk around what they cannot push (a real person would): they
    // pass through tracked bodies instead of getting stuck on them. A tracked person still pushes
    // the simulated dog.
    const int tracked_mask = simulated_mask & ~kHuman;
    if (in_world) world.addRigidBody(r, group, on ? tracked_mask : simulated_mask);
    t = Track{.on = on, .mask = simulated_mask, .to = position(r), .to_heading = heading(b)};
  }

  // Each physics step of a World step moves every tracked body a further share of the way.
  void begin_tracked_step() {
    for (int i = 0; i < kBodyCount; ++i) {
      Track& t = tracks[i];
      if (!t.on) continue;
      t.from = position(body(static_cast<Body>(i)));
      t.from_heading = heading(static_cast<Body>(i));
    }
  }
  void place_tracked(double share) {
    for (int i = 0; i < kBodyCount; ++i) {
      const Track& t = tracks[i];
      const auto b = static_cast<Body>(i);
      if (!t.on || !in_physics(b)) continue;
      const Vec2 p = t.from + share * (t.to - t.from);
      // Kinematic bodies are read from their motion state at each Bullet step.
      body(b)->getMotionState()->setWorldTransform(
          btTransform(btQuaternion::getIdentity(), to_bt(p)));
      const double h =
          wrap_angle(t.from_heading + share * wrap_angle(t.to_heading - t.from_heading));
      if (b == Body::kDog) dog_heading = h;
      if (b == Body::kOwner) human_heading[0] = h;
      if (b == Body::kStranger) human_heading[1] = h;
    }
  }
  void end_tracked_step() {
    for (int i = 0; i < kBodyCount; ++i) {
      const Track& t = tracks[i];
      const auto b = static_cast<Body>(i);
      // Bullet derived the velocity from the last physics step's displacement; report the
      // observer's (smoothed) one instead.
      if (t.on && in_physics(b)) body(b)->setLinearVelocity(to_bt(t.velocity, 0));
    }
  }

  [[nodiscard]] btRigidBody* holder_body() const {
    switch (holder) {
      case ToyHolder::kDog:
        return dog;
      case ToyHolder::kOwner:
        return humans[0];
      case ToyHolder::kStranger:
        return humans[1];
      case ToyHolder::kNone:
        break;
    }
    return nullptr;
  }
  [[nodiscard]] Vec2 mouth() const {
    const double reach = settings.room.dog_radius + 0.05;
    return position(dog) + reach * Vec2(std::cos(dog_gaze), std::sin(dog_gaze));
  }
  [[nodiscard]] Vec2 hand(int h) const {
    return position(humans[h]) +
           0.35 * Vec2(std::cos(human_heading[h]), std::sin(human_heading[h]));
  }
  [[nodiscard]] Vec2 toy_position() const {
    if (holder == ToyHolder::kDog) return mouth();
    if (holder == ToyHolder::kOwner) return hand(0);
    if (holder == ToyHolder::kStranger) return hand(1);
    return position(toy);
  }

  void take_toy(ToyHolder by) {
    if (toy_in_world) world.removeRigidBody(toy);
    toy_in_world = false;
    holder = by;
  }
  void release_toy(const Vec2& at, const Vec2& v) {
    // Keep the toy inside the room even when released at a wall.
    const Room& r = settings.room;
    const Vec2 p{std::clamp(at.x(), r.toy_radius, r.width - r.toy_radius),
                 std::clamp(at.y(), r.toy_radius, r.depth - r.toy_radius)};
    teleport(toy, p);
    toy->setLinearVelocity(to_bt(v, 0));
    world.addRigidBody(toy, kToy, kToyMask);
    toy_in_world = true;
    holder = ToyHolder::kNone;
  }

  void physics_step(double h) {
    const WorldSettings& s = settings;
    // Dog: acceleration-limited velocity tracking, body turns towards its motion, head towards
    // gaze.
    if (!is_tracked(Body::kDog)) {
      const Vec2 target = clamp_norm(dog_command.velocity, s.dog_max_speed);
      const Vec2 v = limit_change(velocity(dog), target, s.dog_accel * h);
      dog->setLinearVelocity(to_bt(v, 0));
      if (v.norm() > 0.05) {
        dog_heading = turn_towards(dog_heading, std::atan2(v.y(), v.x()), s.dog_turn_rate * h);
      } else if (std::abs(wrap_angle(dog_command.gaze - dog_heading)) > 0.8 * s.head_range) {
        // Standing still and wanting to look behind: the dog turns on the spot.
        dog_heading = turn_towards(dog_heading, dog_command.gaze, s.dog_turn_rate * h);
      }
    }
    const double rel =
        std::clamp(wrap_angle(dog_command.gaze - dog_heading), -s.head_range, s.head_range);
    dog_gaze = turn_towards(dog_gaze, wrap_angle(dog_heading + rel), s.head_turn_rate * h);
    dog_gaze = wrap_angle(
        dog_heading + std::clamp(wrap_angle(dog_gaze - dog_heading), -s.head_range, s.head_range));
    for (int i = 0; i < kHumanCount; ++i) {
      if (tracks[1 + i].on) continue;  // moved by place_tracked
      const HumanCommand& c = human_commands[i];
      btRigidBody* b = humans[i];
      if (sitting[i]) {
        b->setLinearVelocity(btVector3(0, 0, 0));
      } else {
        const Vec2 hv =
            limit_change(velocity(b), clamp_norm(c.velocity, s.human_max_speed), 3.0 * h);
        b->setLinearVelocity(to_bt(hv, 0));
      }
      human_heading[i] = turn_towards(human_heading[i], c.heading, 6.0 * h);
    }
    world.stepSimulation(btScalar(h), 0);
    time += h;
  }
};

World::World(WorldSettings settings, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(std::move(settings), seed)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::apply_dog(const DogCommand& command) {
  impl_->dog_command = command;
  if (command.toy == ToyAction::kPick && impl_->holder == ToyHolder::kNone &&
      (impl_->mouth() - Impl::position(impl_->toy)).norm() <= impl_->settings.pick_reach) {
    impl_->take_toy(ToyHolder::kDog);
  } else if (command.toy == ToyAction::kDrop && impl_->holder == ToyHolder::kDog) {
    impl_->release_toy(impl_->mouth(), 0.3 * Impl::velocity(impl_->dog));
  }
}

void World::apply_human(Role role, const HumanCommand& command) {
  const int i = static_cast<int>(role);
  impl_->human_commands[i] = command;
  btRigidBody* b = impl_->humans[i];
  const Room& r = impl_->settings.room;
  if (command.sit && !impl_->sitting[i]) {
    const Vec2 chair =
        (Impl::position(b) - r.owner_chair).norm() < (Impl::position(b) - r.stranger_chair).norm()
            ? r.owner_chair
            : r.stranger_chair;
    if ((Impl::position(b) - chair).norm() < 0.8) {
      if (!impl_->tracks[1 + i].on) Impl::teleport(b, chair);
      impl_->sitting[i] = true;
    }
  } else if (!command.sit && impl_->sitting[i]) {
    impl_->sitting[i] = false;
    // Stand up in front of the chair (towards the room centre).
    const Vec2 p = Impl::position(b);
    if (!impl_->tracks[1 + i].on) Impl::teleport(b, p + 0.45 * (r.centre() - p).normalized());
  }
}

void World::place_human(Role role, const Vec2& position, double heading) {
  const int i = static_cast<int>(role);
  impl_->sitting[i] = false;
  if (impl_->tracks[1 + i].on) return;  // the observed pose is where the person is
  Impl::teleport(impl_->humans[i], position);
  impl_->human_heading[i] = heading;
}

bool World::human_pick_toy(Role role) {
  const int i = static_cast<int>(role);
  if (impl_->holder != ToyHolder::kNone) return false;
  if ((Impl::position(impl_->humans[i]) - Impl::position(impl_->toy)).norm() >
      impl_->settings.human_reach) {
    return false;
  }
  impl_->take_toy(role == Role::kOwner ? ToyHolder::kOwner : ToyHolder::kStranger);
  return true;
}

bool World::human_throw_toy(Role role, double direction, double speed) {
  const ToyHolder me = role == Role::kOwner ? ToyHolder::kOwner : ToyHolder::kStranger;
  if (impl_->holder != me) return false;
  const Vec2 dir{std::cos(direction), std::sin(direction)};
  impl_->release_toy(impl_->hand(static_cast<int>(role)), speed * dir);
  impl_->last_thrower = me;
  return true;
}

bool World::human_drop_toy(Role role) {
  const ToyHolder me = role == Role::kOwner ? ToyHolder::kOwner : ToyHolder::kStranger;
  if (impl_->holder != me) return false;
  impl_->release_toy(impl_->hand(static_cast<int>(role)), Vec2::Zero());
  return true;
}

void World::step(double dt) {
  const double h = impl_->settings.physics_step;
  const long n = physics::fixed_step_count(dt, h);
  impl_->begin_tracked_step();
  for (long k = 0; k < n; ++k) {
    impl_->place_tracked(static_cast<double>(k + 1) / static_cast<double>(n));
    impl_->physics_step(h);
  }
  impl_->end_tracked_step();
  ++impl_->steps;
}

void World::set_tracked(Body body, bool tracked) {
  impl_->set_tracked(body, tracked);
}

bool World::tracked(Body body) const noexcept {
  return impl_->is_tracked(body);
}

void World::move_tracked(Body body, const Vec2& position, double heading, const Vec2& velocity) {
  Impl::Track& t = impl_->tracks[static_cast<int>(body)];
  if (!t.on) return;
  t.to = position;
  t.to_heading = wrap_angle(heading);
  t.velocity = velocity;
}

Snapshot World::snapshot() const {
  const Impl& m = *impl_;
  Snapshot s;
  s.time = m.time;
  s.step = m.steps;
  s.dog.position = Impl::position(m.dog);
  s.dog.velocity = Impl::velocity(m.dog);
  s.dog.heading = m.dog_heading;
  s.dog.gaze = m.dog_gaze;
  s.dog.tail_rate = m.dog_command.tail_rate;
  s.dog.tail_length = m.dog_command.tail_length;
  for (int i = 0; i < kHumanCount; ++i) {
    HumanView& h = s.humans[i];
    h.role = static_cast<Role>(i);
    h.position = Impl::position(m.humans[i]);
    h.velocity = Impl::velocity(m.humans[i]);
    h.heading = m.human_heading[i];
    h.in_room = m.settings.room.inside(h.position);
    h.sitting = m.sitting[i];
    h.activity = m.human_commands[i].activity;
  }
  s.toy.position = m.toy_position();
  const btRigidBody* hb = m.holder_body();
  s.toy.velocity = hb ? Impl::velocity(hb) : Impl::velocity(m.toy);
  s.toy.holder = m.holder;
  s.toy.last_thrower = m.last_thrower;
  return s;
}

double World::time() const noexcept {
  return impl_->time;
}
const WorldSettings& World::settings() const noexcept {
  return impl_->settings;
}

}  // namespace ethoarena::sst
