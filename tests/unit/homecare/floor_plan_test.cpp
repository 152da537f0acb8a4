// The floor plan: the robot (Pioneer radius) reaches every room of the apartment through the
// doorways, never through a wall, and the front door stays closed.
#include "ethoarena/homecare/floor_plan.hpp"

#include <gtest/gtest.h>

#include "homecare_test_support.hpp"

namespace ethoarena::homecare {
namespace {

TEST(FloorPlan, RobotReachesEveryPatrolPointAndTheCaregiverFromTheDock) {
  const Apartment& a = testing::scene().apartment;
  const FloorPlan nav(a, 0.30, true);
  const Vec2 dock = a.place(a.dock_place).at;
  ASSERT_TRUE(nav.free(dock));
  for (const auto& name : a.patrol) {
    const auto f = nav.field_to(a.place(name).at);
    EXPECT_TRUE(std::isfinite(f.distance(dock))) << name;
    // The path is at least the straight line and stays on free cells.
    EXPECT_GE(f.distance(dock) + 0.1, (a.place(name).at - dock).norm()) << name;
  }
  const auto path = nav.path(dock, a.place(a.caregiver_place).at);
  ASSERT_GE(path.size(), 3u);  // not a straight line: around the living-room wall
  for (std::size_t i = 1; i + 1 < path.size(); ++i)
    EXPECT_TRUE(nav.free(path[i]));
}

TEST(FloorPlan, WallsBlockAndDoorwaysOpen) {
  const Apartment& a = testing::scene().apartment;
  const FloorPlan nav(a, 0.30, true);
  // Living (x < 6.5) to kitchen (x > 6.5) at y = 0.5: wall; at y = 1.5: the doorway.
  EXPECT_FALSE(nav.line_free({6.0, 0.5}, {7.0, 0.5}));
  EXPECT_TRUE(nav.line_free({6.0, 1.5}, {7.0, 1.5}));
  // The front door is closed: nothing outside is reachable (the plan ends at y = 8 anyway) and
  // the door cells are walls.
  EXPECT_FALSE(nav.free({8.8, 7.95}));
  // Furniture blocks the robot but not the resident's plan with furniture allowed.
  const FloorPlan walk(a, 0.2, false);
  EXPECT_FALSE(nav.free(a.place("sofa").at));
  EXPECT_TRUE(walk.free(a.place("sofa").at));
}

TEST(FloorPlan, DirectionLeadsDownhillToTheGoal) {
  const Apartment& a = testing::scene().apartment;
  const FloorPlan nav(a, 0.30, true);
  const Vec2 goal = a.place("kitchen_centre").at;
  const auto f = nav.field_to(goal);
  Vec2 p = a.place(a.dock_place).at;
  for (int i = 0; i < 4000 && (p - goal).norm() > 0.1; ++i)
    p += f.direction(p) * 0.02;
  EXPECT_LT((p - goal).norm(), 0.1);
}

}  // namespace
}  // namespace ethoarena::homecare
