#include "ethoarena/render/camera.hpp"

#include <gtest/gtest.h>

#include "test_scene.hpp"

namespace ethoarena::render {
namespace {

TEST(Camera, TargetProjectsToImageCentre) {
  const Camera c = Camera::overview(testing::standard_scene(), 640, 480);
  const auto p = c.project(c.target, 640, 480);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), 320.0, 1e-9);
  EXPECT_NEAR(p->y(), 240.0, 1e-9);
}

TEST(Camera, OverviewShowsEveryFloorCorner) {
  const Scene s = testing::standard_scene();
  const Camera c = Camera::overview(s, 640, 480);
  for (const double x : {0.0, s.width}) {
    for (const double y : {0.0, s.depth}) {
      const auto p = c.project({x, y, 0.0}, 640, 480);
      ASSERT_TRUE(p.has_value());
      EXPECT_GT(p->x(), 0.0);
      EXPECT_LT(p->x(), 640.0);
      EXPECT_GT(p->y(), 0.0);
      EXPECT_LT(p->y(), 480.0);
    }
  }
}

TEST(Camera, FarSideOfTheRoomIsHigherInTheImage) {
  const Scene s = testing::standard_scene();
  const Camera c = Camera::overview(s, 640, 480);
  const auto near_point = c.project({3.0, 0.5, 0.0}, 640, 480);
  const auto far_point = c.project({3.0, 4.5, 0.0}, 640, 480);
  ASSERT_TRUE(near_point && far_point);
  EXPECT_LT(far_point->y(), near_point->y());
  const auto left = c.project({0.5, 2.5, 0.0}, 640, 480);
  const auto right = c.project({5.5, 2.5, 0.0}, 640, 480);
  ASSERT_TRUE(left && right);
  EXPECT_LT(left->x(), right->x());
}

TEST(Camera, PointBehindTheCameraDoesNotProject) {
  const Camera c = Camera::overview(testing::standard_scene(), 640, 480);
  const Eigen::Vector3d behind = c.eye + (c.eye - c.target);
  EXPECT_FALSE(c.project(behind, 640, 480).has_value());
}

}  // namespace
}  // namespace ethoarena::render
