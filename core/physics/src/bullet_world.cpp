#include "ethoarena/physics/bullet_world.hpp"

#include <algorithm>
#include <cmath>

namespace ethoarena::physics {

long fixed_step_count(double dt, double step) {
  return std::max(1L, std::lround(dt / step));
}

BulletWorld::BulletWorld() {
  world_.setGravity(btVector3(0, 0, 0));
}

BulletWorld::~BulletWorld() {
  for (auto& o : objects_) {
    if (o->getBroadphaseHandle() == nullptr) continue;  // not in the world (taken out by its user)
    if (auto* body = btRigidBody::upcast(o.get())) {
      world_.removeRigidBody(body);
    } else {
      world_.removeCollisionObject(o.get());
    }
  }
}

btRigidBody& BulletWorld::add_static_box(const btVector3& centre, const btVector3& half, int group,
                                         int mask, btScalar restitution, btScalar margin) {
  auto& shape = shapes_.emplace_back(std::make_unique<btBoxShape>(half));
  if (margin >= 0) shape->setMargin(margin);
  auto& ms = motion_states_.emplace_back(
      std::make_unique<btDefaultMotionState>(btTransform(btQuaternion::getIdentity(), centre)));
  btRigidBody::btRigidBodyConstructionInfo info(0, ms.get(), shape.get());
  auto body = std::make_unique<btRigidBody>(info);
  body->setFriction(0);
  body->setRestitution(restitution);
  world_.addRigidBody(body.get(), group, mask);
  auto& out = *body;
  objects_.push_back(std::move(body));
  return out;
}

btRigidBody& BulletWorld::add_body(std::unique_ptr<btCollisionShape> owned_shape, double mass,
                                   const btTransform& at, int group, int mask,
                                   double linear_damping) {
  auto& shape = shapes_.emplace_back(std::move(owned_shape));
  auto& ms = motion_states_.emplace_back(std::make_unique<btDefaultMotionState>(at));
  btVector3 inertia(0, 0, 0);
  shape->calculateLocalInertia(btScalar(mass), inertia);
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass), ms.get(), shape.get(), inertia);
  info.m_friction = 0;
  info.m_linearDamping = btScalar(linear_damping);
  auto body = std::make_unique<btRigidBody>(info);
  body->setActivationState(DISABLE_DEACTIVATION);
  world_.addRigidBody(body.get(), group, mask);
  auto& out = *body;
  objects_.push_back(std::move(body));
  return out;
}

btCollisionObject& BulletWorld::add_object(std::unique_ptr<btCollisionShape> shape,
                                           const btTransform& at, int group, int mask) {
  auto object = std::make_unique<btCollisionObject>();
  object->setCollisionShape(&own(std::move(shape)));
  object->setWorldTransform(at);
  world_.addCollisionObject(object.get(), group, mask);
  auto& out = *object;
  objects_.push_back(std::move(object));
  return out;
}

btCollisionShape& BulletWorld::own(std::unique_ptr<btCollisionShape> shape) {
  return *shapes_.emplace_back(std::move(shape));
}

}  // namespace ethoarena::physics
