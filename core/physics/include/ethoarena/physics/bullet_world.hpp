#pragma once
/// @file
/// A Bullet rigid-body world that owns everything in it (shapes, motion states, bodies and plain
/// collision objects) and takes it all out again when it goes, plus the two pieces every scene's
/// physics shares: static axis-aligned boxes (walls, furniture, chairs) and the fixed time step.
///
/// Determinism: Bullet is deterministic on one build when the same bodies are added in the same
/// order and stepped with the same fixed step (`stepSimulation(h, 0)`: no internal sub-stepping,
/// no interpolation). `fixed_step_count` turns a caller's dt into a whole number of such steps.
///
/// Gravity is zero: the scenes move their bodies in the floor plane.

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

namespace ethoarena::physics {

/// How many fixed steps of length `step` make `dt`: round(dt / step), at least one.
[[nodiscard]] long fixed_step_count(double dt, double step);

class BulletWorld {
 public:
  BulletWorld();
  /// Removes every body and object still in the world, then frees them.
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;
  BulletWorld(BulletWorld&&) = delete;  // Bullet keeps pointers into the members
  BulletWorld& operator=(BulletWorld&&) = delete;

  [[nodiscard]] btDiscreteDynamicsWorld& world() noexcept { return world_; }
  [[nodiscard]] const btDiscreteDynamicsWorld& world() const noexcept { return world_; }

  /// A static box (mass 0) with half extents `half` centred at `centre`, no friction, the given
  /// restitution, in collision `group` colliding with `mask`. `margin`: Bullet's collision margin
  /// (its outer size stays `half`, but its edges and corners are rounded by the margin); negative
  /// keeps Bullet's default (4 cm).
  btRigidBody& add_static_box(const btVector3& centre, const btVector3& half, int group, int mask,
                              btScalar restitution = 0.3f, btScalar margin = -1);
  /// A dynamic body of `mass` (its inertia from the shape) at `at`, no friction, the given linear
  /// damping, never deactivated. The world owns the shape.
  btRigidBody& add_body(std::unique_ptr<btCollisionShape> shape, double mass, const btTransform& at,
                        int group, int mask, double linear_damping = 0);
  /// A plain collision object (no dynamics: placed and swept by its owner) with `shape` at `at`.
  /// It is added to the world at once.
  btCollisionObject& add_object(std::unique_ptr<btCollisionShape> shape, const btTransform& at,
                                int group, int mask);
  /// Keeps a shape alive as long as the world (for objects that switch shapes).
  btCollisionShape& own(std::unique_ptr<btCollisionShape> shape);

 private:
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_{&config_};
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_{&dispatcher_, &broadphase_, &solver_, &config_};
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states_;
  std::vector<std::unique_ptr<btCollisionObject>> objects_;  ///< bodies and plain objects
};

}  // namespace ethoarena::physics
