#include "ethoarena/wire/robot_sim.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ethoarena::wire {
namespace {

TEST(RobotSim, HolonomicMotionWithAccelerationLimit) {
  RobotSimulator sim(
      RobotSimConfig{.start = {.x = 0.0, .y = 0.0, .heading = 0.0}, .failsafe_timeout = 0.0});
  sim.apply({.motion = BaseVelocity{.vx = 0.0, .vy = 0.4, .omega = 0.0}}, 0.0);
  sim.advance(0.1);
  EXPECT_NEAR(sim.velocity().vy, 0.2, 1e-9);  // 2 m/s² for 0.1 s
  sim.advance(2.1);
  EXPECT_NEAR(sim.velocity().vy, 0.4, 1e-9);
  EXPECT_NEAR(sim.pose().x, 0.0, 1e-9);
  EXPECT_NEAR(sim.pose().y, 0.4 * 2.1 - 0.04, 0.005);  // Euler steps of 10 ms
  const RobotStatus status = sim.status();
  EXPECT_NEAR(status.odometry.y, 1.02 * sim.pose().y, 1e-6);
  EXPECT_EQ(status.seq, 1U);
  EXPECT_EQ(sim.status().seq, 2U);
}

TEST(RobotSim, FailsafeStopsWithoutCommands) {
  RobotSimulator sim(RobotSimConfig{.failsafe_timeout = 1.0});
  sim.apply({.motion = BaseVelocity{.vx = 0.5}}, 0.0);
  sim.advance(0.9);
  EXPECT_GT(sim.velocity().vx, 0.4);
  sim.advance(2.0);
  EXPECT_NEAR(sim.velocity().vx, 0.0, 1e-9);
}

TEST(RobotSim, GripperHoldsOnlyAToyInItsJaws) {
  RobotSimulator sim(RobotSimConfig{.toy = {.x = 0.25, .y = 0.0}});
  sim.apply({.gripper = GripperCommand::kClose}, 0.0);
  EXPECT_EQ(sim.gripper(), GripperState::kMoving);
  sim.advance(0.5);
  EXPECT_EQ(sim.gripper(), GripperState::kHolding);
  sim.apply({.motion = BaseVelocity{.omega = 1.0}}, 0.5);
  sim.advance(1.0);
  EXPECT_NEAR(std::hypot(sim.toy().x - sim.pose().x, sim.toy().y - sim.pose().y), 0.25, 1e-9);
  EXPECT_GT(sim.toy().y, 0.0);  // carried round
  sim.apply({.gripper = GripperCommand::kOpen}, 1.0);
  sim.advance(1.5);
  EXPECT_EQ(sim.gripper(), GripperState::kOpen);

  RobotSimulator miss(RobotSimConfig{.toy = {.x = 1.0, .y = 0.0}});
  miss.apply({.gripper = GripperCommand::kClose}, 0.0);
  miss.advance(0.5);
  EXPECT_EQ(miss.gripper(), GripperState::kClosedEmpty);
}

TEST(RobotSim, TargetPoseCommand) {
  RobotSimulator sim(RobotSimConfig{.odometry_scale = 1.0, .failsafe_timeout = 0.0});
  sim.apply({.motion = Pose2{.x = 0.5, .y = -0.5, .heading = 1.0}}, 0.0);
  sim.advance(5.0);
  EXPECT_NEAR(sim.pose().x, 0.5, 0.01);
  EXPECT_NEAR(sim.pose().y, -0.5, 0.01);
  EXPECT_NEAR(sim.pose().heading, 1.0, 0.01);
}

}  // namespace
}  // namespace ethoarena::wire
