#include "ethoarena/wire/robot_control.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ethoarena/wire/robot_sim.hpp"

namespace ethoarena::wire {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(RobotControl, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrap_angle(-2 * kPi - 0.25), -0.25, 1e-12);
}

TEST(RobotControl, RoomToRobotAndBack) {
  const BaseVelocity body =
      room_to_robot(1.0, 0.0, 0.2, kPi / 2);  // facing +y, moving +x → to its right
  EXPECT_NEAR(body.vx, 0.0, 1e-12);
  EXPECT_NEAR(body.vy, -1.0, 1e-12);
  const BaseVelocity room = robot_to_room(body, kPi / 2);
  EXPECT_NEAR(room.vx, 1.0, 1e-12);
  EXPECT_NEAR(room.vy, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(room.omega, 0.2);
}

TEST(RobotControl, LimitsSpeedOmegaAndAcceleration) {
  const MotionLimits limits{.max_speed = 0.5, .max_omega = 1.0, .max_accel = 1.0, .max_alpha = 2.0};
  BaseVelocity v = limit_velocity({.vx = 3.0, .vy = 4.0, .omega = 5.0}, {}, limits, 10.0);
  EXPECT_NEAR(std::hypot(v.vx, v.vy), 0.5, 1e-12);
  EXPECT_NEAR(v.vx / v.vy, 0.75, 1e-12);  // direction kept
  EXPECT_DOUBLE_EQ(v.omega, 1.0);
  v = limit_velocity({.vx = 0.5, .vy = 0.0, .omega = -1.0}, {}, limits, 0.1);
  EXPECT_NEAR(v.vx, 0.1, 1e-12);
  EXPECT_NEAR(v.omega, -0.2, 1e-12);
  v = limit_velocity({.vx = std::nan(""), .vy = 0.0, .omega = 0.0}, {.vx = 0.3}, limits, 0.1);
  EXPECT_EQ(v, BaseVelocity{});
}

TEST(RobotControl, WatchdogExpires) {
  CommandWatchdog watchdog(0.5);
  EXPECT_TRUE(watchdog.expired(0.0));
  watchdog.feed(1.0);
  EXPECT_FALSE(watchdog.expired(1.4));
  EXPECT_TRUE(watchdog.expired(1.6));
}

TEST(RobotControl, PoseEstimatorFallsBackToOdometryWithTheMeasuredOffset) {
  PoseEstimator estimator(0.3);
  EXPECT_EQ(estimator.estimate(0.0).source, PoseSource::kNone);
  // Odometry frame is the room frame rotated by 90° and shifted by (1, 2).
  estimator.on_odometry({.x = 1.0, .y = 0.0, .heading = 0.0}, 0.0);
  estimator.on_vision({.x = 1.0, .y = 3.0, .heading = kPi / 2}, 0.0);
  EXPECT_EQ(estimator.estimate(0.1).source, PoseSource::kVision);
  estimator.on_odometry({.x = 2.0, .y = 0.0, .heading = 0.0}, 1.0);  // vision lost
  const auto estimate = estimator.estimate(1.0);
  EXPECT_EQ(estimate.source, PoseSource::kOdometry);
  EXPECT_NEAR(estimate.pose.x, 1.0, 1e-9);
  EXPECT_NEAR(estimate.pose.y, 4.0, 1e-9);
  EXPECT_NEAR(estimate.pose.heading, kPi / 2, 1e-9);
}

/// The bridge's controller closing the loop over the simulated robot, vision perfect at 20 Hz.
struct Loop {
  explicit Loop(RobotSimConfig sim_config = {}, ControllerConfig config = {})
      : sim(sim_config), controller(config) {}

  void run(double seconds, const DogIntent& intent, bool vision = true, bool brain_alive = true) {
    const double end = now + seconds;
    while (now < end) {
      sim.advance(now);
      if (brain_alive) controller.on_intent(intent, now);
      if (vision) {
        controller.on_vision_robot(sim.pose(), now);
        controller.on_vision_toy(sim.toy(), now);
      }
      controller.on_status(sim.status(), now);
      sim.apply(controller.tick(now), now);
      now += 0.05;
    }
  }

  RobotSimulator sim;
  RobotController controller;
  double now = 0.0;
};

TEST(RobotControl, MovementVectorDrivesTheRobotAndTurnsItToFaceTheMotion) {
  Loop loop;
  loop.run(3.0, {.move_x = 0.0, .move_y = 0.3});
  EXPECT_GT(loop.sim.pose().y, 0.5);
  EXPECT_NEAR(loop.sim.pose().x, 0.0, 0.05);
  EXPECT_NEAR(loop.sim.pose().heading, kPi / 2, 0.05);
  EXPECT_NEAR(std::hypot(loop.sim.velocity().vx, loop.sim.velocity().vy), 0.3, 0.02);
}

TEST(RobotControl, GripSequenceEndsWithTheToyHeld) {
  Loop loop(
      RobotSimConfig{.start = {.x = 0.0, .y = 0.0, .heading = 2.0}, .toy = {.x = 1.2, .y = -0.7}});
  loop.run(15.0, {.action = DogIntent::Action::kFetchToy});
  EXPECT_EQ(loop.controller.state().grip_phase, GripPhase::kHolding);
  EXPECT_TRUE(loop.sim.holding());
  // Carry it, then release: the gripper opens and the robot backs off, leaving the toy behind.
  loop.run(2.0, {.move_x = 0.2, .move_y = 0.0});
  EXPECT_TRUE(loop.sim.holding());
  const Pose2 toy_at_release = loop.sim.toy();
  loop.run(5.0, {.action = DogIntent::Action::kReleaseToy});
  EXPECT_EQ(loop.controller.state().grip_phase, GripPhase::kIdle);
  EXPECT_EQ(loop.sim.gripper(), GripperState::kOpen);
  EXPECT_NEAR(loop.sim.toy().x, toy_at_release.x, 0.05);
  EXPECT_GT(std::hypot(loop.sim.pose().x - loop.sim.toy().x, loop.sim.pose().y - loop.sim.toy().y),
            0.45);
}

TEST(RobotControl, GripGivesUpWhenTheToyIsNotThere) {
  // The toy the vision sees is not where the real one is: closes on nothing, retries, fails.
  Loop loop(RobotSimConfig{.toy = {.x = 5.0, .y = 5.0}});
  ControllerConfig config;
  RobotController& controller = loop.controller;
  double& now = loop.now;
  for (int i = 0; i < 600 && controller.state().grip_phase != GripPhase::kFailed; ++i) {
    loop.sim.advance(now);
    controller.on_intent({.action = DogIntent::Action::kFetchToy}, now);
    controller.on_vision_robot(loop.sim.pose(), now);
    controller.on_vision_toy({.x = 1.0, .y = 0.0}, now);
    controller.on_status(loop.sim.status(), now);
    loop.sim.apply(controller.tick(now), now);
    now += 0.05;
  }
  EXPECT_EQ(controller.state().grip_phase, GripPhase::kFailed);
  EXPECT_FALSE(loop.sim.holding());
  (void)config;
}

TEST(RobotControl, StopsWhenCommandsStop) {
  Loop loop;
  loop.run(2.0, {.move_x = 0.4});
  EXPECT_GT(loop.sim.velocity().vx, 0.3);
  const double killed_at = loop.now;
  const DogIntent none;
  bool stopped = false;
  while (!stopped && loop.now < killed_at + 2.0) {
    loop.run(0.05, none, true, /*brain_alive=*/false);
    stopped = std::hypot(loop.sim.velocity().vx, loop.sim.velocity().vy) < 1e-6;
  }
  EXPECT_TRUE(stopped);
  // Stop command goes out after the 0.5 s timeout; the robot decelerates at its own limit after
  // that.
  EXPECT_LT(loop.now - killed_at, 0.5 + 0.4 / 2.0 + 0.15);
  EXPECT_TRUE(loop.controller.state().timed_out);
}

TEST(RobotControl, KeepsDrivingOnOdometryWhenVisionIsLostAndStopsWithoutAnyPose) {
  Loop loop;
  loop.run(1.0, {.move_x = 0.3});
  loop.run(1.0, {.move_x = 0.3}, /*vision=*/false);
  EXPECT_EQ(loop.controller.state().pose_source, PoseSource::kOdometry);
  EXPECT_GT(loop.sim.velocity().vx, 0.25);
  // The odometry estimate over-reads by 2 %, so it stays close to the truth over a short outage.
  EXPECT_NEAR(loop.controller.state().pose.x, loop.sim.pose().x, 0.05);

  Loop blind;
  blind.run(0.5, {.move_x = 0.3}, /*vision=*/false);
  EXPECT_EQ(blind.controller.state().pose_source, PoseSource::kNone);
  EXPECT_LT(std::abs(blind.sim.velocity().vx), 1e-9);
}

}  // namespace
}  // namespace ethoarena::wire
