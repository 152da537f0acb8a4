#include "ethoarena/homecare/home_world.hpp"

#include <algorithm>
#include <utility>

#include "ethoarena/homecare/walls.hpp"
#include "ethoarena/physics/bullet_world.hpp"

namespace ethoarena::homecare {
namespace {

enum CollisionGroup : int {
  kWall = 1,
  kFurniture = 2,
  kRobot = 4,
  kResident = 8,
  kRay = 16,
};
constexpr int kAll = -1;
constexpr double kSightSlack = 0.01;  ///< hits this close to a ray's end do not block it [m]
/// The boxes' collision margin: their corners are rounded by this much (Bullet's default 4 cm
/// would let the robot cut a corner by 1.7 cm) [m].
constexpr double kBoxMargin = 0.002;

btVector3 to_bt(const Vec3& p) {
  return {btScalar(p.x()), btScalar(p.y()), btScalar(p.z())};
}
btTransform at(double x, double y, double z, double heading = 0) {
  return btTransform(btQuaternion(btVector3(0, 0, 1), btScalar(heading)),
                     btVector3(btScalar(x), btScalar(y), btScalar(z)));
}

}  // namespace

struct HomeWorld::Impl {
  HomeWorldSettings settings;
  PioneerLimits limits;
  physics::BulletWorld physics;
  btCollisionObject* robot = nullptr;  // non-owning views into `physics`
  btCollisionObject* resident = nullptr;
  std::vector<StaticBox> statics;
  DiffDrive base;
  std::uint64_t bumps = 0;
  double resident_top = 0;

  Impl(const Apartment& apt, Pose2 start, PioneerLimits lim, HomeWorldSettings s)
      : settings(s), limits(lim), base(start, lim) {
    for (const Rect& w : wall_rects(apt, settings.wall_thickness))
      statics.push_back({w, apt.ceiling, true});
    for (const auto& f : apt.furniture)
      statics.push_back({f.footprint, f.height, false});
    for (const auto& b : statics) {
      const Rect& r = b.footprint;
      const Vec2 c = r.centre();
      physics.add_static_box(
          to_bt({c.x(), c.y(), b.height / 2}),
          btVector3(btScalar(r.width() / 2), btScalar(r.depth() / 2), btScalar(b.height / 2)),
          b.wall ? kWall : kFurniture, kAll, 0.3f, btScalar(kBoxMargin));
    }
    const double radius = bumper_radius(limits);
    const double h = settings.robot_height;
    robot = &physics.add_object(std::make_unique<btCylinderShapeZ>(
                                    btVector3(btScalar(radius), btScalar(radius), btScalar(h / 2))),
                                pose_transform(start), kRobot, kAll);
  }

  [[nodiscard]] btTransform pose_transform(const Pose2& p) const {
    return at(p.x, p.y, settings.robot_height / 2, p.theta);
  }

  void show(const Pose2& p) {
    robot->setWorldTransform(pose_transform(p));
    physics.world().updateSingleAabb(robot);
  }

  /// The robot's body swept along one step's chord: where it gets and whether it was stopped.
  std::pair<Vec2, bool> sweep(const Vec2& from, const Vec2& to) {
    const double z = settings.robot_height / 2;
    const btTransform a = at(from.x(), from.y(), z);
    const btTransform b = at(to.x(), to.y(), z);
    btCollisionWorld::ClosestConvexResultCallback hit(a.getOrigin(), b.getOrigin());
    hit.m_collisionFilterGroup = kRobot;
    hit.m_collisionFilterMask = kWall | kFurniture | kResident;
    const auto* shape = static_cast<const btConvexShape*>(robot->getCollisionShape());
    physics.world().convexSweepTest(shape, a, b, hit);
    if (!hit.hasHit()) return {to, false};
    const double len = (to - from).norm();
    const double go = std::max(0.0, hit.m_closestHitFraction * len - kBumpGap);
    return {from + (to - from) * (go / len), true};
  }

  void drive(DriveCommand command, double dt) {
    const long n = physics::fixed_step_count(dt, settings.physics_step);
    for (long k = 0; k < n; ++k) {
      const bool was = base.bumped();
      base.step_swept(command, settings.physics_step,
                      [this](const Vec2& from, const Vec2& to) { return sweep(from, to); });
      if (base.bumped() && !was) ++bumps;
      show(base.pose());
    }
  }

  void place_resident(const Vec3& tag) {
    const double top = std::max(0.05, tag.z() + settings.head_above_tag);
    if (resident == nullptr) {
      const double r = settings.resident_radius;
      resident = &physics.add_object(
          std::make_unique<btCylinderShapeZ>(btVector3(btScalar(r), btScalar(r), 0.5f)),
          at(tag.x(), tag.y(), top / 2), kResident, kAll);
    }
    resident->getCollisionShape()->setLocalScaling(btVector3(1, 1, btScalar(top)));
    resident->setWorldTransform(at(tag.x(), tag.y(), top / 2));
    physics.world().updateSingleAabb(resident);
    resident_top = top;
  }

  [[nodiscard]] bool line_of_sight(const Vec3& a, const Vec3& b) const {
    const double len = (b - a).norm();
    if (len <= kSightSlack) return true;
    const Vec3 end = a + (b - a) * ((len - kSightSlack) / len);
    btCollisionWorld::ClosestRayResultCallback hit(to_bt(a), to_bt(end));
    hit.m_collisionFilterGroup = kRay;
    hit.m_collisionFilterMask = kWall | kFurniture | kRobot;
    physics.world().rayTest(to_bt(a), to_bt(end), hit);
    return !hit.hasHit();
  }
};

HomeWorld::HomeWorld(const Apartment& apartment, Pose2 robot_start, PioneerLimits limits,
                     HomeWorldSettings settings)
    : impl_(std::make_unique<Impl>(apartment, robot_start, limits, settings)) {}
HomeWorld::~HomeWorld() = default;
HomeWorld::HomeWorld(HomeWorld&&) noexcept = default;
HomeWorld& HomeWorld::operator=(HomeWorld&&) noexcept = default;

void HomeWorld::drive(DriveCommand command, double dt) {
  impl_->drive(command, dt);
}
const DiffDrive& HomeWorld::base() const noexcept {
  return impl_->base;
}
void HomeWorld::place_robot(const Pose2& pose) {
  impl_->base = DiffDrive(pose, impl_->limits);
  impl_->show(pose);
}
std::uint64_t HomeWorld::bumps() const noexcept {
  return impl_->bumps;
}
void HomeWorld::place_resident(const Vec3& tag) {
  impl_->place_resident(tag);
}
double HomeWorld::resident_top() const noexcept {
  return impl_->resident_top;
}
bool HomeWorld::line_of_sight(const Vec3& a, const Vec3& b) const {
  return impl_->line_of_sight(a, b);
}
void HomeWorld::show_robot(const Pose2& pose) {
  impl_->show(pose);
}
const std::vector<HomeWorld::StaticBox>& HomeWorld::statics() const noexcept {
  return impl_->statics;
}
const HomeWorldSettings& HomeWorld::settings() const noexcept {
  return impl_->settings;
}

}  // namespace ethoarena::homecare
