#include "ethoarena/automaton/fusion.hpp"

#include <gtest/gtest.h>

namespace ethoarena::automaton {
namespace {

TEST(Fusion, WeightedSumOfMovementVectors) {
  const Fusion f({.sharpness = 0.0, .min_weight = 0.0, .max_speed = 10});
  const std::vector<MovementProposal> p = {{{1, 0}, 0.5, 0}, {{0, 1}, 0.25, 0}};
  const Eigen::Vector2d v = f.fuse_movement(p);
  EXPECT_NEAR(v.x(), 0.5, 1e-12);  // Σw < 1: not normalised, a weak wish moves slowly
  EXPECT_NEAR(v.y(), 0.25, 1e-12);
}

TEST(Fusion, StayProposalDampsMotion) {
  const Fusion f({.sharpness = 0.0, .min_weight = 0.0});
  const std::vector<MovementProposal> p = {{{1, 0}, 1.0, 0}, {{0, 0}, 1.0, -1}};
  EXPECT_NEAR(f.fuse_movement(p).x(), 0.5, 1e-12);
}

TEST(Fusion, ConflictResolutionLetsTheStrongerPullWin) {
  // Two opposite targets of similar weight would cancel in a plain sum.
  const std::vector<MovementProposal> p = {{{1, 0}, 0.8, 0}, {{-1, 0}, 0.6, 0}};
  const Eigen::Vector2d plain = Fusion({.sharpness = 0.0}).fuse_movement(p);
  const Eigen::Vector2d resolved = Fusion({.sharpness = 3.0}).fuse_movement(p);
  EXPECT_GT(resolved.x(), 2 * plain.x());
  const auto w = Fusion({.sharpness = 3.0}).resolved_weights(p);
  EXPECT_DOUBLE_EQ(w[0], 0.8);
  EXPECT_NEAR(w[1], 0.6 * std::pow(0.75, 3), 1e-12);
}

TEST(Fusion, DifferentGroupsDoNotConflict) {
  const std::vector<MovementProposal> p = {{{1, 0}, 0.8, 0}, {{0, 1}, 0.4, 1}};
  const auto w = Fusion({.sharpness = 3.0}).resolved_weights(p);
  EXPECT_DOUBLE_EQ(w[1], 0.4);
}

TEST(Fusion, ClampsToMaxSpeedAndIgnoresTinyWeights) {
  const Fusion f({.sharpness = 0.0, .min_weight = 0.1, .max_speed = 1.0});
  const std::vector<MovementProposal> p = {{{3, 0}, 1.0, 0}, {{0, 5}, 0.05, 0}};
  const Eigen::Vector2d v = f.fuse_movement(p);
  EXPECT_NEAR(v.norm(), 1.0, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
}

TEST(Fusion, ParallelActionsAreWeightedMeansPerActuator) {
  const Fusion f({.min_weight = 0.0});
  const std::vector<ParallelProposal> p = {{0, 3.0, 1.0}, {0, 1.0, 1.0}, {1, 7.0, 0.5}};
  const std::vector<double> fallback = {0.0, 0.0, 9.0};
  const auto out = f.fuse_parallel(p, fallback);
  EXPECT_DOUBLE_EQ(out[0], 2.0);
  EXPECT_DOUBLE_EQ(out[1], 7.0);
  EXPECT_DOUBLE_EQ(out[2], 9.0);
}

}  // namespace
}  // namespace ethoarena::automaton
